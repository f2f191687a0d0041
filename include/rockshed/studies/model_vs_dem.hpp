#pragma once
// The analytical model (seed paper Sect. 5.1) scored against a DEM free fall on the same
// scene (Sect. 5.2, Fig. 14): the first wave's end, the L2 error over it, the peak
// error; the mean DEM waveform over packing seeds; and the "waveform" Vσ, the one with
// which the model's first wave is closest to the DEM's (docs/validation.md,
// "Stress-wave velocity: three definitions").
#include "rockshed/core/impact_model.hpp"
#include "rockshed/core/transmitted_force.hpp"
#include "rockshed/dem/scene.hpp"

#include <optional>
#include <string_view>
#include <vector>

namespace rockshed::studies {

/// Which Vσ a model run uses.
enum class CheckRunKind {
    Arrival,         ///< T / t_p of the DEM free fall (seed paper Sect. 2.4)
    LoadingFit,      ///< σ = ρ Vσ v fitted over the loading plateaus (Sects. 3–4)
    Waveform,        ///< the model's first wave closest to the DEM's (fit_waveform_wave_speed)
    LoadingAtImpact, ///< the constant-velocity run at v0 only
    Case,            ///< the case's Vσ (its [cushion] wave_speed)
    Calibrated,      ///< the Vσ recommended by the calibration on another scene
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
    /// The load on the slab (core::slab_load, the coupled run with the returning wave),
    /// when the model has a thickness T (none without).
    std::optional<core::TransmissionResult> slab;
    /// The coupled run's block force F_f (the first wave with the wave returning from
    /// the slab) against the DEM over the same first-wave window as first_wave_l2_error;
    /// when `slab` ran and is valid, else the two below are 0, not results.
    bool return_compared = false;
    /// (max F_f,coupled over [0, first-wave end] − DEM peak)/DEM peak [-]
    double peak_force_error_with_return = 0.0;
    /// ‖F_f,coupled − F_DEM‖₂ / ‖F_DEM‖₂ over the DEM's first wave (first_wave_l2_error's
    /// samples; the coupled run's last value past its end) [-]
    double first_wave_l2_error_with_return = 0.0;
    /// The DEM's F_t compared (the slab load is valid and the DEM has an F_t over static);
    /// else the F_t and second-wave errors below are 0, not results.
    bool transmitted_compared = false;
    double transmitted_peak_error = 0.0; ///< (F_t,model − F_t,DEM)/F_t,DEM [-]
    /// ‖F_t,model − F_t,DEM‖₂ / ‖F_t,DEM‖₂ over the DEM's samples up to the model's run end [-]
    double transmitted_l2_error = 0.0;
    bool second_wave_compared = false;   ///< both show a second wave on the block
    double second_wave_time_error = 0.0; ///< (t_model − t_DEM)/t_DEM [-]
    double second_wave_peak_error = 0.0; ///< (F_model − F_DEM)/F_DEM [-]
    /// How the run is ranked: |peak error| + first-wave L2 [-] (docs/validation.md).
    double score() const;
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

/// ‖F_f − F_DEM‖₂ / ‖F_DEM‖₂ of the coupled run's block force (core::sample_at on its
/// waveform; its last value past its end) over the DEM samples in (0, end] [-]; 0 if the
/// DEM force is zero there. The waveform must not be empty.
double first_wave_l2_error(const std::vector<core::TransmissionSample>& coupled,
                           const std::vector<dem::DemSample>& dem, double end);

/// The largest block force F_f of the coupled run over [0, end] (its samples there and
/// its value at `end`) [N | N/m]. The waveform must not be empty.
double peak_block_force(const std::vector<core::TransmissionSample>& coupled, double end);

/// The model run with Vσ = `wave_speed` on `model`, scored against the DEM free fall
/// (its summary's peak, time to peak and largest penetration; L2 on its samples), and,
/// when the model has a thickness, its load on the slab (core::slab_load): its block
/// force with the returning wave over the same window, its F_t against the DEM's.
CheckRun check_run(CheckRunKind kind, double wave_speed, const core::ImpactModel& model,
                   const core::SolverSettings& solver, const dem::DemRunResult& dem,
                   double first_wave_end);

/// The DEM free fall over packing seeds as one run to compare with: its samples are
/// the means of the seeds' moving averages (impact force, penetration, velocity) on
/// the first seed's sample times, each seed interpolated linearly, over the times all
/// seeds reach; its summary's peak impact force, time to peak and largest penetration
/// are the means of the seeds' (the expected peak, not the peak of the mean curve,
/// which the seeds' different peak times lower). Throws ParameterError (key "runs")
/// without runs.
dem::DemRunResult mean_free_fall(const std::vector<dem::DemRunResult>& runs);

/// The end of the first wave of a mean free fall: read_first_wave on its samples with
/// their own peak.
double mean_first_wave_end(const dem::DemRunResult& mean);

/// How the waveform Vσ is searched: a bracket on ln Vσ by steps of `bracket_factor`
/// from `start`, within [low, high], then golden-section search to `tolerance`.
struct WaveformFitSettings {
    double start = 100.0;          ///< first Vσ [m/s]
    double low = 10.0;             ///< lowest Vσ tried [m/s]
    double high = 2000.0;          ///< highest Vσ tried [m/s]
    double bracket_factor = 1.5;   ///< step of the bracket [-]
    double tolerance = 1e-4;       ///< width of the final interval in ln Vσ (0.01 %) [-]
    double sensitivity_step = 0.1; ///< the L2 is reported at (1 ∓ this) × the optimum [-]
};

/// The Vσ that minimises the first-wave L2 error of the model against the DEM.
struct WaveformFit {
    double wave_speed = 0.0;       ///< the optimum [m/s]
    double l2_error = 0.0;         ///< the residual: first-wave L2 at the optimum [-]
    double peak_error = 0.0;       ///< (model − DEM)/DEM at the optimum [-]
    double l2_below = 0.0;         ///< L2 at (1 − step) × the optimum [-]
    double l2_above = 0.0;         ///< L2 at (1 + step) × the optimum [-]
    double sensitivity_step = 0.1; ///< that step [-]
    /// d²L2 / d(ln Vσ)² at the optimum from the three points [-]: L2 grows by about
    /// curvature × δ²/2 for a relative change δ of Vσ.
    double curvature = 0.0;
    int evaluations = 0;   ///< model runs
    bool at_bound = false; ///< the optimum is at low or high: not a minimum inside
};

/// Minimises first_wave_l2_error over Vσ for the model on the DEM's scene, against the
/// DEM run's samples up to `first_wave_end`. Throws ParameterError (key "wave_speed")
/// for a bad setting.
WaveformFit fit_waveform_wave_speed(const core::ImpactModel& model,
                                    const core::SolverSettings& solver,
                                    const dem::DemRunResult& dem, double first_wave_end,
                                    const WaveformFitSettings& settings = {});

} // namespace rockshed::studies
