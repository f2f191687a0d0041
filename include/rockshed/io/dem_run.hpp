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
#include "rockshed/io/packing_cache.hpp"
#include "rockshed/io/report.hpp"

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
CachedPacking dem_run_packing(const DemRunCase& c, const std::string& cache_dir, bool no_cache,
                                   const dem::ProgressCallback& progress = {});

/// The scenes of `dem calibrate`: the case's block in free fall, and a flat punch of the
/// same width at constant velocity (A' constant past S = d/2: a plateau).
dem::CalibrationScenes calibration_scenes(const DemRunCase& c);

/// Report of `dem impact`.
std::string dem_run_report(const DemRunCase& c, const dem::DemRunResult& r,
                           const CachedPacking& pk, ReportFormat format,
                           const std::string& version);
/// Waveform CSV in SI (one row per 0.5 ms sample).
std::string dem_waveform_csv(const dem::DemRunResult& r);
/// Report of `dem calibrate`.
std::string dem_calibration_report(const DemRunCase& c, const dem::WaveSpeedCalibration& cal,
                                   const std::optional<dem::StiffnessSearch>& search,
                                   ReportFormat format, const std::string& version);

/// The analytical model against the DEM on the same scene (`rockshed check`).
struct CheckRun {
    std::string name;        ///< which Vσ, e.g. "loading (DEM, constant velocity)"
    double wave_speed = 0.0; ///< [m/s]
    core::ImpactResult model;
    double peak_force_error = 0.0;   ///< (model − DEM)/DEM [-]
    double time_to_peak_error = 0.0; ///< model − DEM [s]
    double first_wave_l2_error =
        0.0; ///< ‖F_model − F_DEM‖₂ / ‖F_DEM‖₂ over the DEM's first wave [-]
    double penetration_error = 0.0; ///< (S_model,end − S_DEM,max)/S_DEM,max [-]
    double runtime_s = 0.0;
};
struct CheckResult {
    dem::DemRunResult dem; ///< the free-fall run
    dem::WaveSpeedCalibration
        calibration; ///< loading runs over the case's velocity range (and the free fall)
    double first_wave_end = 0.0; ///< end of the DEM's first wave [s]
    std::vector<CheckRun> runs;
    std::size_t best = 0;    ///< index of the run closest to the DEM (L2)
    core::ImpactModel model; ///< the model as run (ρ of the DEM, block with the disc rounding)
};
/// Runs the DEM scene (the calibration: free fall + loading runs across the case's
/// velocities) and the model with each Vσ: arrival, loading fit, loading at v0, the case's.
CheckResult run_check(const DemRunCase& c, const dem::Packing& packing,
                      const dem::RunCallbacks& cb = {});
std::string check_report(const DemRunCase& c, const CheckResult& r, ReportFormat format,
                         const std::string& version);

/// A particle snapshot as a VTK XML UnstructuredGrid (.vtu): one vertex cell per disc,
/// point data radius, velocity (vector), stress (σxx, σyy, σxy), mean_stress, body, kind.
std::string vtk_unstructured_grid(const dem::ParticleSnapshot& snap);

} // namespace rockshed::io
