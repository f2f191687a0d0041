#pragma once
// The DEM cushion part of a case file: the embedded DEM's particles, contact law, time
// step and the packing of the cushion (seed paper Sect. 2, Table 1). Every value is read
// through TableReader (errors name file, line and key) and checked where it is read;
// the derived stability limit of Δt is checked here too, with the limit in the message.
// docs/case-keys.md lists every key with its unit and range:
//
//   [dem]            time_step (s), seed, cache (bool), cache_dir, overlap_warning_ratio
//   [dem.particles]  d_min, d_max (m), density (kg/m³)
//   [dem.contact]    normal_stiffness, shear_stiffness (N/m), normal_damping_ratio,
//                    shear_damping_ratio, friction_angle (deg), no_tension
//   [dem.packing]    width, thickness (m), deposition_friction_angle (deg),
//                    boundary_disc_diameter (m), time_step (s), target_void_ratio,
//                    calibrate_deposition_friction, void_ratio_tolerance, max_calibration_runs,
//                    fill_factor, rest_speed, deposition_rest_speed (m/s), max_deposition_time,
//                    max_settle_time (s), interior_margin (m)
#include "rockshed/dem/packing.hpp"
#include "rockshed/dem/world.hpp"

#include <string>
#include <string_view>

namespace rockshed::io {

struct DemCase {
    std::string file;           ///< the case file
    std::string title;          ///< optional [case] title
    dem::PackingParams packing; ///< the cushion and how it is packed (SI)
    dem::WorldSettings world;   ///< production run: Δt, material, gravity (SI)
    bool cache = true;          ///< reuse packings from the cache
    std::string cache_dir;      ///< "" = default_dem_cache_dir(); relative to the case file
};

class CaseDocument; // io/case_file.hpp

/// Reads and validates the DEM cushion tables of a parsed case file (other tables, a
/// [dem.scene] for instance, are other parts' and left to their readers). Throws
/// InputError naming file, line and key.
DemCase read_dem_case(const CaseDocument& doc);
/// Parses a case file and reads its DEM cushion.
DemCase read_dem_case_file(const std::string& path);
DemCase read_dem_case_string(std::string_view text, const std::string& name = "<string>");

/// $ROCKSHED_CACHE_DIR, else $XDG_CACHE_HOME/rockshed, else $HOME/.cache/rockshed,
/// else "" (no cache).
std::string default_dem_cache_dir();

} // namespace rockshed::io
