#pragma once
// The DEM cushion part of a case file: [dem] (time step, seed, cache), [dem.particles],
// [dem.contact] and [dem.packing] — the embedded DEM's grains, contact law and the
// packing of the cushion (seed paper Sect. 2, Table 1; docs/case-keys.md lists every key
// with its unit and range). Every value is read through TableReader (errors name file,
// line and key) against the schema's range; the cushion as a whole is checked by
// dem::validate, its errors placed at the key's table; the stability limit of both
// time steps (dem::stable_time_step) is checked here too, with the limit in the message.
#include "rockshed/dem/packing.hpp"
#include "rockshed/dem/world.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rockshed::input {

struct DemCase {
    std::string file;           ///< the case file
    std::string title;          ///< optional [case] title
    dem::PackingParams packing; ///< the cushion and how it is packed (SI)
    dem::WorldSettings world;   ///< production run: Δt, material, gravity (SI)
    bool cache = true;          ///< reuse packings from the cache
    std::string cache_dir;      ///< "" = default_dem_cache_dir(); relative to the case file
    /// W derived from the block (dem::default_cushion_width), not given in [dem.packing].
    bool width_derived = false;
    /// T taken from [cushion] thickness, not given in [dem.packing].
    bool thickness_from_cushion = false;
    /// Implausible values of the DEM tables (input/plausibility.hpp).
    std::vector<std::string> warnings;
};

struct Case;        // input/case.hpp
class CaseDocument; // input/case_file.hpp
class TableReader;  // input/toml_reader.hpp

/// The most steps one stage of the DEM may take (a packing's deposition or settling, a
/// calibration's resettling, a run): 10 million, 100 to 1000 times the paper's (5 s of
/// packing at 5e-5 s, 0.2 s of run at 2e-5 s). Every loop of the DEM's time ends by its
/// stage's time, so this bounds them all.
inline constexpr double max_dem_stage_steps = 1.0e7;

/// Refuses a stage of `time` [s] at `time_step` [s] of more than max_dem_stage_steps:
/// an InputError at `time_key` of `time_table` if that table gives it, else at
/// `step_key` of `step_table` (the time step made a default time too long).
void require_dem_stage_steps(const std::optional<TableReader>& time_table,
                             const std::string& time_key, double time,
                             const TableReader& step_table, const std::string& step_key,
                             double time_step);

/// Reads and validates the DEM cushion tables of a parsed case file (other tables, a
/// [dem.scene] for instance, are other parts' and left to their readers). When the file
/// has a block ([block]), the cushion is sized from it as every DEM command runs it:
/// the width and thickness [dem.packing] omits are W = dem::default_cushion_width(D)
/// and T = [cushion] thickness. Throws InputError naming file, line and key.
DemCase read_dem_case(const CaseDocument& doc);
/// The same, sized from the model part already read from the document. A command reads
/// it as the dem_cushion part of read_case_file (input/case_file.hpp).
DemCase read_dem_case(const CaseDocument& doc, const Case& model);

/// $ROCKSHED_CACHE_DIR, else $XDG_CACHE_HOME/rockshed, else $HOME/.cache/rockshed,
/// else "" (no cache).
std::string default_dem_cache_dir();

/// The packing cache of a case: "" (no cache) with `no_cache` or [dem] cache = false,
/// else `cache_dir` if given, else the case's cache_dir, else default_dem_cache_dir().
std::string packing_cache_dir(const DemCase& c, const std::string& cache_dir, bool no_cache);

} // namespace rockshed::input
