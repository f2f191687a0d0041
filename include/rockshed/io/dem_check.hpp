#pragma once
// `rockshed check`: the analytical model (seed paper Sect. 5.1) against the DEM on the
// same scene (Sect. 5.2, Fig. 14), with each definition of Vσ (docs/validation.md,
// "Stress-wave velocity: the two definitions do not agree").
#include "rockshed/core/impact_model.hpp"
#include "rockshed/dem/calibration.hpp"
#include "rockshed/dem/packing.hpp"
#include "rockshed/dem/scene.hpp"

#include <string_view>
#include <vector>

namespace rockshed::io {

struct DemRunCase;

/// Which Vσ a model run of the check uses.
enum class CheckRunKind {
    Arrival,         ///< T / t_p of the DEM free fall (seed paper Sect. 2.4)
    LoadingFit,      ///< σ = ρ Vσ v fitted over the loading velocities (Sects. 3–4)
    LoadingAtImpact, ///< the constant-velocity run at v0 only
    Case,            ///< the case's [cushion] wave_speed
};
/// The name reports give the run, e.g. "arrival (DEM free fall, T/t_p)".
std::string_view check_run_name(CheckRunKind kind);

/// The analytical model against the DEM on the same scene.
struct CheckRun {
    CheckRunKind kind = CheckRunKind::Case;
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
        calibration;             ///< loading runs over the case's velocities (and the free fall)
    double first_wave_end = 0.0; ///< end of the DEM's first wave [s]
    std::vector<CheckRun> runs;
    std::size_t best = 0;    ///< index of the run closest to the DEM (L2)
    core::ImpactModel model; ///< the model as run (ρ of the DEM, block with the disc rounding)
    /// The run of `kind`, or nullptr if the check has none (e.g. no run at v0 alone).
    const CheckRun* run(CheckRunKind kind) const;
};
/// Runs the DEM scene (the calibration: free fall + loading runs across the case's
/// velocities) and the model with each Vσ: arrival, loading fit, loading at v0, the case's.
CheckResult run_check(const DemRunCase& c, const dem::Packing& packing,
                      const dem::RunCallbacks& cb = {});

} // namespace rockshed::io
