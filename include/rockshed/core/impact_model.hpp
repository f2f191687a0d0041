#pragma once
// The analytical impact model of the seed paper (Sect. 5.1, Fig. 10):
//   σ(v) = ρ · Vσ · v          dynamic stress under the block        [Pa]
//   F    = σ · A'(S)           impact force on the block             [N or N/m]
//   M dv/dt = M g − F,  dS/dt = v
// Results are for the first (main) wave only: the model has no static bearing and no
// wave reflected from the base of the cushion.
#include "rockshed/core/geometry.hpp"
#include "rockshed/core/units.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rockshed::core {

struct ImpactModel {
    BlockGeometry block;                ///< shape and dimension
    double mass = 0.0;                  ///< M [kg] (2D: kg per metre of depth)
    double impact_velocity = 0.0;       ///< v0 [m/s], downward positive, >= 0
    double density = 0.0;               ///< ρ, cushion dry density [kg/m³]
    double wave_speed = 0.0;            ///< Vσ, stress-wave velocity [m/s]
    double thickness = 0.0;             ///< T, cushion thickness [m] (0 = not given: no check)
    bool gravity = true;                ///< weight M g acts during the impact
    double g = units::standard_gravity; ///< [m/s²]

    double gravity_acceleration() const { return gravity ? g : 0.0; }
    /// τ = M / (ρ Vσ A'max) [s]: the time constant of the fully engaged block.
    double time_constant() const;
    /// v_c = M g / (ρ Vσ A'max) [m/s]: the creep velocity after the first wave.
    double creep_velocity() const;
    /// Throws ParameterError on non-physical values (names the case-file key).
    void validate() const;
};

enum class Integrator {
    Adaptive, ///< Dormand–Prince 5(4), error-controlled, exact on constant-A' segments
    Paper,    ///< the paper's explicit momentum march (Fig. 10), fixed δt
};

struct IntegratorEntry {
    Integrator kind;
    std::string_view keyword;
    std::string_view name;
    std::string_view source;
};
const std::vector<IntegratorEntry>& integrator_table();
const IntegratorEntry& integrator_entry(Integrator kind);

/// When the first wave ends (after the peak; docs/model.md):
enum class EndCriterion {
    Force,    ///< F − M g has fallen to end_fraction of F_peak − M g
    Velocity, ///< v − v_c has fallen to end_fraction of v0 − v_c (continuous across steps of A')
};

struct SolverSettings {
    Integrator integrator = Integrator::Adaptive;
    double dt = 5.0e-5;         ///< [s] paper scheme step δt (paper: 0.05 ms)
    double duration = 0.0;      ///< [s] upper bound of simulated time; 0 = default
                                ///<     (paper: 2000 δt; adaptive: until the first wave ends)
    double rtol = 1.0e-10;      ///< adaptive: relative error tolerance per step
    double end_fraction = 0.01; ///< first wave ends when F − Mg falls to this fraction
                                ///<     of its peak (after the peak), non-dimensional
    EndCriterion end_criterion = EndCriterion::Force; ///< what end_fraction applies to
    double output_interval = 0.0;                     ///< [s] waveform sampling; 0 = every step
    /// Adaptive: keep the waveform's samples. Off, the run gives its summary only (the
    /// same, bit for bit: tests), without a sample's geometry per step (batch, Monte
    /// Carlo). The paper scheme always keeps them.
    bool keep_waveform = true;
    /// Write the run's notes (text only: no figure or warning depends on them). The Monte
    /// Carlo reads none and turns them off; its warnings are kept.
    bool notes = true;
    /// Adaptive: the events (the force peak, the end of the first wave, a kink of A') are
    /// located to this fraction of the step [-]: on the step's dense output, then Newton
    /// corrections on trial steps until one is within it (a bracket of it by regula falsi
    /// where the dense output does not bracket the event); 0 = by regula falsi on trial
    /// steps to round-off (the default). The Monte Carlo locates to its rtol
    /// (docs/model.md).
    double event_tolerance = 0.0;
};

/// The most waveform samples a run may keep: 2 million. From memory and time: a sample
/// is 64 bytes in memory and about 150 bytes as a CSV row, so 2e6 samples are ~0.4 GB
/// in all and take about a second to write; the seed paper's waveforms have 2000
/// (Fig. 10). A paper-scheme duration / dt or an output_interval past it is refused
/// before the samples are made (ParameterError naming the key).
inline constexpr std::size_t max_waveform_samples = 2'000'000;

/// One point of the waveform. SI units; 2D values are per metre of depth.
struct WaveformSample {
    double time = 0.0;           ///< t [s]
    double penetration = 0.0;    ///< S [m]
    double velocity = 0.0;       ///< v [m/s]
    double stress = 0.0;         ///< σ = ρ Vσ v [Pa]
    double contact_area = 0.0;   ///< A [m² | m]
    double projected_area = 0.0; ///< A' [m² | m]
    double contact_angle = 0.0;  ///< θ [rad]
    double force = 0.0;          ///< F = σ A' [N | N/m]
};

struct ImpactSummary {
    double peak_force = 0.0;             ///< [N | N/m]
    double time_to_peak = 0.0;           ///< [s]
    double penetration_at_peak = 0.0;    ///< [m]
    double stress_at_peak = 0.0;         ///< σ = ρ Vσ v at the peak [Pa]
    double contact_area_at_peak = 0.0;   ///< A [m² | m]
    double projected_area_at_peak = 0.0; ///< A' [m² | m]
    double contact_angle_at_peak = 0.0;  ///< θ [rad]
    double first_wave_duration = 0.0;    ///< [s] from impact to the end of the first wave
    double impulse = 0.0;                ///< ∫F dt over the first wave [N·s | N·s/m]
    double penetration_at_end = 0.0;     ///< S at the end of the first wave [m]
    double velocity_at_end = 0.0;        ///< [m/s]
    double impact_velocity = 0.0;        ///< v0 [m/s]
    double creep_velocity = 0.0;         ///< M g /(ρ Vσ A'max) [m/s]
    double time_constant = 0.0;          ///< M /(ρ Vσ A'max) [s]
    bool first_wave_complete = false;    ///< false if the run stopped before the end criterion
    long steps = 0;                      ///< integration steps taken (accepted)
    long rejected_steps = 0;             ///< adaptive: rejected trial steps
    std::vector<std::string> warnings;   ///< conditions the report must show
    std::vector<std::string> notes;      ///< remarks on the validity of the result
};

struct ImpactResult {
    ImpactSummary summary;
    std::vector<WaveformSample> waveform;
};

/// Runs the model. Throws ParameterError for bad inputs and ComputationError when the
/// chosen scheme cannot give a trustworthy result (e.g. the paper scheme past its
/// stability limit): an unstable run is never returned as a result.
ImpactResult simulate_impact(const ImpactModel& model, const SolverSettings& settings);

/// Throws ParameterError naming the key of a setting out of its range, or a paper-scheme
/// duration / dt past max_waveform_samples (simulate_impact checks it too).
void validate_settings(const SolverSettings& settings);

/// Stability limit of the paper scheme: δt < τ = M /(ρ Vσ A'max) keeps the momentum
/// update 1 − δt/τ positive (no sign-flipping oscillation) [s].
double paper_scheme_step_limit(const ImpactModel& model);

/// The gravity-free model integrates exactly in S (M dv = −ρ Vσ A'(S) dS):
/// v(S) = v0 − ρ Vσ Vd(S) / M. An independent reference for every integrator.
double velocity_without_gravity(const ImpactModel& model, double penetration);

} // namespace rockshed::core
