#pragma once
// The load on the slab: the force transmitted through the cushion to a rigid slab, and
// the second wave on the block when the wave reflected from the slab returns
// (docs/model.md, "The transmitted force"; calibrated on the DEM thickness study,
// docs/slab-load.md).
//
// The block drives a one-dimensional wave column of impedance Z = ρ Vσ A'(S) (the seed
// paper's σ = ρ Vσ v, Sect. 5.1) that stands on a rigid slab:
//   at the block:  F_f = Z v + 2 N_u,  N_d = F_f − N_u      (no tension: F_f, N_d ≥ 0)
//   at the slab:   F_t = 2 a (K ∗ N_d)                         (rigid base doubles the stress)
//   back up:       N_u = φ(S) a (K ∗ F_t/2)
// N_d, N_u are the down- and up-going wave forces at the top; K the travel kernel through
// the cushion (a pure delay and a four-stage lag: mean τ = T/(k_c Vσ), standard deviation
// κ τ); a = exp(−T/λ) the amplitude kept on one crossing (granular damping); φ the share
// of the returning wave that meets the block again (the wave spreads with depth, standard
// deviation z tan β). Before the return (t < 2τ) F_f is the seed paper's first wave.
#include "rockshed/core/impact_model.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rockshed::core {

/// The model's constants, calibrated on the DEM thickness study (docs/slab-load.md,
/// bench/slab_model_fit.cpp). Dimensionless unless a unit is given.
struct TransmissionConstants {
    double travel_speed_ratio = 1.0; ///< k_c: mean speed of the wave's body over Vσ [-], > 0
    double dispersion = 0.2;         ///< κ: sd of the travel time over its mean [-], in (0, 0.5)
    double damping_length = 5.0;     ///< λ: a = exp(−T/λ) per crossing [m], > 0
    double spread_angle = 0.49;      ///< β: the load spreads with sd z tan β [rad], in (0, π/2)
    void validate() const;
};

/// The constants the program uses (the calibration's result, docs/slab-load.md).
TransmissionConstants calibrated_transmission_constants();

/// Where the constants were calibrated: scenes outside are warned, not refused.
struct TransmissionValidity {
    double min_pulse_ratio = 0.0; ///< Π = t_pulse / (2T/Vσ) [-]
    double max_pulse_ratio = 0.0;
    double min_size_ratio = 0.0; ///< D/T [-]
    double max_size_ratio = 0.0;
    double min_pulse_duration = 0.0;    ///< t_pulse = impulse / peak of the first wave [s]
    double min_impact_velocity = 0.0;   ///< v0 [m/s]
    double max_penetration_ratio = 0.0; ///< S_end / T [-]
};
TransmissionValidity transmission_validity();

struct TransmissionSettings {
    double steps_per_travel =
        20.0; ///< N: step ≤ τ/N, ≤ 15 θ/N and ≤ τ_b/20 [-], ≥ 10 (bench/results/model.md)
    double round_trips_after_first_wave = 2.0; ///< run on for this many 2τ after it [-]
    long max_steps = 2'000'000;                ///< bound on the steps (a longer run is refused)
    /// Store the samples. Without them the run stops once nothing it reports can change:
    /// F_t below half its peak 2τ after both the peak of F_t and the first wave's peak, and
    /// past the second wave's window (the same results as the full run: tests).
    bool keep_waveform = true;
    /// Only the peak of F_t and its time (Monte Carlo): no load spread, no second wave, and
    /// the run stops at the first of the conditions above.
    bool peak_only = false;
    /// Write the warnings' text. Off (Monte Carlo), `valid` and `extrapolated` are set as
    /// ever and `warnings` stays empty.
    bool warning_text = true;
};

/// One instant of the coupled run. 2D values are per metre of depth.
struct TransmissionSample {
    double time = 0.0;              ///< t [s] from the first contact
    double block_force = 0.0;       ///< F_f on the block, the returning wave included [N | N/m]
    double transmitted_force = 0.0; ///< F_t on the slab, over the static load [N | N/m]
    double penetration = 0.0;       ///< S [m]
    double velocity = 0.0;          ///< v [m/s]
};

/// The load spread over the slab at the peak of F_t: the block's footprint (half-width or
/// radius b) smeared with a Gaussian of standard deviation T tan β.
struct LoadSpread {
    double footprint_half_width = 0.0; ///< b [m] (3D: radius)
    double spread_sd = 0.0;            ///< T tan β [m]
    double half_width_50 = 0.0;        ///< half-width (3D: radius) holding 50 % of F_t [m]
    double half_width_90 = 0.0;        ///< the same for 90 % [m]
    double axis_pressure = 0.0;        ///< pressure under the impact point [Pa] (2D: N/m per m)
};

struct TransmissionResult {
    double peak_transmitted_force = 0.0;      ///< max F_t [N | N/m]
    double time_to_peak_transmitted = 0.0;    ///< [s] from the first contact
    double transmitted_to_impact_ratio = 0.0; ///< max F_t over the first wave's peak F_f [-]
    LoadSpread spread;                        ///< at the peak of F_t
    bool second_wave_found = false;           ///< else the two below are 0, not results
    double second_wave_time = 0.0;            ///< [s] of the second block-force peak
    double second_wave_peak_force = 0.0;      ///< [N | N/m]
    double travel_time = 0.0;                 ///< τ = T/(k_c Vσ) [s]
    double pulse_ratio = 0.0;                 ///< Π = (impulse / peak) / (2T/Vσ) [-]
    double size_ratio = 0.0;                  ///< D/T [-]
    long steps = 0;                           ///< steps the run took [-]
    bool valid = true; ///< false: not a slab load (the block reaches the slab)
    /// true: outside the calibrated ranges of transmission_validity() (a warning says which)
    bool extrapolated = false;
    std::vector<std::string> warnings; ///< conditions the report must show
    std::vector<TransmissionSample> waveform;
};

/// The coupled run for `model` after its first wave `first_wave` (simulate_impact's
/// summary on the same model). Needs T > 0 (ParameterError "thickness" otherwise).
TransmissionResult simulate_transmission(const ImpactModel& model, const ImpactSummary& first_wave,
                                         const TransmissionConstants& constants,
                                         const TransmissionSettings& settings = {});

/// The load on the slab of `model` with the calibrated constants, when the model gives a
/// cushion thickness T > 0 (else none: the model needs T). The one place the program's
/// commands (impact, compare, batch, check, uncertainty) run it from.
std::optional<TransmissionResult> slab_load(const ImpactModel& model,
                                            const ImpactSummary& first_wave,
                                            const TransmissionSettings& settings = {});

/// The coupled run's sample at time t, linear between its samples, the first or last one
/// outside them (t in s; the waveform must not be empty).
TransmissionSample sample_at(const std::vector<TransmissionSample>& waveform, double t);

/// The load spread of a footprint of half-width (3D: radius) b [m] smeared with sd s [m]
/// over the slab, for a force F [N | N/m].
LoadSpread load_spread(double b, double s, double force, Dimension dim);

/// The pressure on the slab at distance x [m] from the impact point, for the spread `s`
/// of a force F: 2D the smeared strip, F/(2b) [Φ((b−x)/sd) − Φ((−b−x)/sd)] [Pa]; 3D the
/// Gaussian of the same second moment, F/(2π s_eq²) e^{−x²/2s_eq²} [Pa].
double slab_pressure(const LoadSpread& s, double force, double x, Dimension dim);

/// The share of a footprint's load, smeared with sd s, that falls back on the footprint
/// (φ of the returning wave) [-], in [0, 1].
double returning_share(double b, double s, Dimension dim);

/// The second wave on a sampled block force (the rule of the DEM's read-out, docs/dem.md;
/// the coupled run reads it up to 4τ after the first wave's peak: the first reflection):
/// after the peak, the first minimum followed by a rise of 10 % of the peak is the trough;
/// the second peak is the largest force after it up to the first fall of 10 % of the peak
/// below it. Times in s, forces in N or N/m.
struct SecondWave {
    bool found = false;
    double trough_time = 0.0;
    double time = 0.0;
    double peak_force = 0.0;
};
SecondWave find_second_wave(const std::vector<double>& time, const std::vector<double>& force);

} // namespace rockshed::core
