#pragma once
// The analytical model (seed paper Sect. 5.1) against the DEM on the same scene (Sect.
// 5.2, Fig. 14), with each definition of Vσ (docs/validation.md, "Stress-wave velocity:
// the two definitions do not agree"): the DEM's free fall and loading runs give the
// Vσ values, the model runs with each, and each run is scored against the DEM's force
// over its first wave.
#include "rockshed/core/impact_model.hpp"
#include "rockshed/dem/calibration.hpp"
#include "rockshed/dem/scene.hpp"
#include "rockshed/studies/scene_case.hpp"

#include <string_view>
#include <vector>

namespace rockshed::studies {

/// Which Vσ a model run of the check uses.
enum class CheckRunKind {
    Arrival,         ///< T / t_p of the DEM free fall (seed paper Sect. 2.4)
    LoadingFit,      ///< σ = ρ Vσ v fitted over the loading velocities (Sects. 3–4)
    LoadingAtImpact, ///< the constant-velocity run at v0 only
    Case,            ///< the case's Vσ (its [cushion] wave_speed)
};
/// The name reports give the run, e.g. "arrival (DEM free fall, T/t_p)".
std::string_view check_run_name(CheckRunKind kind);

/// One model run scored against the DEM.
struct CheckRun {
    CheckRunKind kind = CheckRunKind::Case;
    double wave_speed = 0.0; ///< Vσ of the run [m/s]
    core::ImpactResult model;
    double peak_force_error = 0.0;   ///< (model − DEM)/DEM [-]
    double time_to_peak_error = 0.0; ///< model − DEM [s]
    /// ‖F_model − F_DEM‖₂ / ‖F_DEM‖₂ over the DEM's first wave, on the DEM's samples of
    /// the moving average [-]
    double first_wave_l2_error = 0.0;
    double penetration_error = 0.0; ///< (S_model,end − S_DEM,max)/S_DEM,max [-]
    double runtime_s = 0.0;         ///< wall clock of the model run [s]
};

struct CheckResult {
    dem::DemRunResult dem;                 ///< the free-fall run
    dem::WaveSpeedCalibration calibration; ///< loading runs over the velocities (and the free fall)
    double first_wave_end = 0.0;           ///< end of the DEM's first wave [s]
    std::vector<CheckRun> runs;            ///< in the order of CheckRunKind, those with a Vσ
    std::size_t best = 0;                  ///< index of the run closest to the DEM (smallest L2)
    core::ImpactModel model; ///< the model as run (ρ of the DEM, block with the disc rounding)
    /// The run of `kind`, or nullptr if the check has none (e.g. no run at v0 alone).
    const CheckRun* run(CheckRunKind kind) const;
};

/// The end of the DEM's first wave [s]: the trough of the moving average before the
/// second wave (the wave reflected from the base, seed paper Sect. 5.2.2), i.e. the
/// first minimum after the peak that is followed by a rise of 10 % of the peak; else
/// where it falls to 1 % of the peak; else the end of the run.
double first_wave_end(const dem::DemRunResult& dem);

/// ‖F_model − F_DEM‖₂ / ‖F_DEM‖₂ over the DEM samples in (0, end], the model's force
/// interpolated linearly to the DEM's times (its last value past its end) [-]; 0 if
/// the DEM force is zero there.
double first_wave_l2_error(const core::ImpactResult& model, const std::vector<dem::DemSample>& dem,
                           double end);

/// The model run with Vσ = `wave_speed` on `model`, scored against the DEM free fall.
CheckRun check_run(CheckRunKind kind, double wave_speed, const core::ImpactModel& model,
                   const core::SolverSettings& solver, const dem::DemRunResult& dem,
                   double first_wave_end);

/// Runs the DEM calibration of the scene (free fall + loading runs across the
/// calibration's velocities) on the packing of c.packing, then the model on the DEM's
/// scene with each Vσ: arrival, loading fit, loading at v0, the case's (each only if it
/// is > 0). Throws std::runtime_error if no Vσ is > 0, and what the DEM throws.
CheckResult run_check(const SceneCase& c, const PackingSource& packings,
                      const dem::RunCallbacks& callbacks = {});

} // namespace rockshed::studies
