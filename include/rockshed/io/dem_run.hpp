#pragma once
// DEM impact and loading runs from a case file (issue 5): the analytical case
// ([block], [impact], [cushion]), the DEM cushion ([dem], [dem.particles],
// [dem.contact], [dem.packing]; io/dem_case.hpp) and the run itself:
//
//   [dem.scene]        mode ("free_fall" | "constant_velocity"), velocity (m/s),
//                      surface_disc_diameter (m), block_height (m), interior_spacing (m),
//                      min_size_ratio, min_width_ratio, duration, max_duration (s),
//                      end_penetration (m), output_interval, average_window (s),
//                      cell_size, observation_penetration, gap (m), arrival_threshold (N/m),
//                      snapshot_interval (s)
//   [dem.calibration]  velocities (m/s list), target_wave_speed (m/s), definition
//                      ("arrival" | "loading"), tolerance, max_iterations, resettle_time (s)
//
// Every value goes through TableReader (errors: file:line: [table] key: what).
#include "rockshed/dem/calibration.hpp"
#include "rockshed/dem/scene.hpp"
#include "rockshed/io/case.hpp"
#include "rockshed/io/dem_case.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rockshed::io {

struct DemCalibrationSettings {
    std::vector<double> velocities;          ///< loading velocities [m/s]
    std::optional<double> target_wave_speed; ///< [m/s]
    dem::WaveSpeedDefinition definition = dem::WaveSpeedDefinition::Arrival;
    dem::StiffnessSearchSettings search;
};

struct DemRunCase {
    Case model;             ///< the analytical case (same block, impact, cushion)
    DemCase dem;            ///< cushion, contact law, packing
    dem::SceneParams scene; ///< the run
    core::BlockProfile envelope = core::BlockProfile::flat(1.0); ///< A'(S) of the block of discs
    DemCalibrationSettings calibration;
    std::vector<std::string> choices; ///< what was chosen and why (printed)
    std::vector<std::string> warnings;
};

/// Reads and checks the whole DEM run case; throws InputError naming file, line, key.
DemRunCase read_dem_run_case_file(const std::string& path);

/// The packing of the case: from the cache (or generated); `cache_dir` "" = the case's.
dem::CachedPacking dem_run_packing(const DemRunCase& c, const std::string& cache_dir, bool no_cache,
                                   const dem::ProgressCallback& progress = {});

/// The scenes of `dem calibrate`: the case's block in free fall, and a flat punch of the
/// same width at constant velocity (A' constant past S = d/2: a plateau).
dem::CalibrationScenes calibration_scenes(const DemRunCase& c);

/// A particle snapshot as a VTK XML UnstructuredGrid (.vtu): one vertex cell per disc,
/// point data radius, velocity (vector), stress (σxx, σyy, σxy), mean_stress, body, kind.
std::string vtk_unstructured_grid(const dem::ParticleSnapshot& snap);

} // namespace rockshed::io

// The model-against-DEM check and the reports of the DEM runs.
#include "rockshed/io/dem_check.hpp"
#include "rockshed/io/dem_run_report.hpp"
