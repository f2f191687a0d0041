#pragma once
// The analytical model (seed paper Sect. 5.1) against the DEM on the same scene (Sect.
// 5.2, Fig. 14), with each definition of Vσ (docs/validation.md, "Stress-wave
// velocity: three definitions"): the calibration over packing seeds gives the Vσ
// values, the model runs with each against the mean DEM free fall, and the recommended
// one is said. With other scenes, the cross-validation: the recommended Vσ of this
// scene predicts theirs.
#include "rockshed/core/impact_model.hpp"
#include "rockshed/studies/calibration.hpp"
#include "rockshed/studies/model_vs_dem.hpp"
#include "rockshed/studies/scene_case.hpp"

#include <vector>

namespace rockshed::studies {

struct CheckResult {
    CalibrationResult calibration; ///< the seeds, the three definitions, the recommendation
    /// The model against the mean DEM free fall: arrival, loading fit, waveform (the
    /// means over the seeds), loading at v0 alone, the case's (each only if it is > 0).
    std::vector<CheckRun> runs;
    std::size_t best = 0; ///< index of the run of the recommended definition
    const dem::DemRunResult& dem() const { return calibration.mean_dem; }
    double first_wave_end() const { return calibration.mean_first_wave_end; }
    /// The run of `kind`, or nullptr if the check has none (e.g. no run at v0 alone).
    const CheckRun* run(CheckRunKind kind) const;
};

/// Runs the calibration (run_calibration, without a k_n search) on c.calibration.seeds
/// seeds on `jobs` threads, then the model with each Vσ against the mean DEM. Throws
/// what the calibration throws.
CheckResult run_check(const SceneCase& c, const PackingSource& packings, unsigned jobs = 1,
                      const StudyProgress& progress = {});

/// One scene predicted by a Vσ calibrated elsewhere.
struct Prediction {
    SceneEnsemble dem; ///< the scene's free falls over the seeds
    CheckRun model;    ///< the model (on the DEM's scene, mean ρ) against the mean free fall
    std::size_t second_wave_seeds = 0; ///< seeds whose free fall shows a second wave
    double second_wave_peak = 0.0;     ///< its mean peak over those seeds [N/m]
    double second_wave_time = 0.0;     ///< its mean time [s]
};

/// The model with Vσ = `wave_speed` against each scene's DEM (seeds from each scene's
/// own seed), all DEM runs together on `jobs` threads; bit-identical for any `jobs`.
std::vector<Prediction> predict_scenes(const std::vector<SceneCase>& scenes, double wave_speed,
                                       std::size_t seeds, const PackingSource& packings,
                                       unsigned jobs, const StudyProgress& progress = {});

} // namespace rockshed::studies
