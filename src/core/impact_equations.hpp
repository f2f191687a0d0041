#pragma once
// The analytical model's equations of motion and first-wave bookkeeping, shared by its
// two integrators: the adaptive one (adaptive_integrator.cpp) and the paper's scheme
// (impact_model.cpp). Private to rockshed::core.
#include "rockshed/core/error.hpp"
#include "rockshed/core/impact_model.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace rockshed::core::model_detail {

/// A number as the messages print it (4 significant digits).
inline std::string num(double x) {
    return message_number(x, 4);
}

inline std::string ms(double seconds) {
    return num(units::to_ms(seconds)) + " ms";
}

// ---------------------------------------------------------------------------------
// The equations of motion, seed paper Sect. 5.1:
//   dS/dt = v,  M dv/dt = M g − ρ Vσ v A'(S),  dJ/dt = F = ρ Vσ v A'(S)
// J (impulse of the cushion force) is integrated as a state so that the impulse
// balance ∫F dt = M (v0 − v) + M g t is a check, not an identity.
// ---------------------------------------------------------------------------------
struct State {
    double S = 0.0; ///< [m]
    double v = 0.0; ///< [m/s]
    double J = 0.0; ///< [N·s]
};

inline State operator+(const State& a, const State& b) {
    return {a.S + b.S, a.v + b.v, a.J + b.J};
}
inline State operator*(double h, const State& a) {
    return {h * a.S, h * a.v, h * a.J};
}

class Equations {
  public:
    Equations(const ImpactModel& m)
        : model_(m), c_(m.density * m.wave_speed), g_(m.gravity_acceleration()) {}

    /// Derivative on segment `seg` of the profile (one smooth piece per step).
    State rate(const State& y, std::size_t seg) const {
        const double a_proj =
            model_.block.profile.projected_area_on_segment(y.S, seg, model_.block.dimension);
        const double force = c_ * y.v * a_proj; // F = σ A', σ = ρ Vσ v (Sect. 5.1)
        return {y.v, g_ - force / model_.mass, force};
    }
    double force(const State& y, std::size_t seg) const {
        return c_ * y.v *
               model_.block.profile.projected_area_on_segment(y.S, seg, model_.block.dimension);
    }
    /// dF/dt = ρ Vσ (A' dv/dt + v² dA'/dS), on one segment.
    double force_rate(const State& y, std::size_t seg) const {
        const AreaSlope a = model_.block.profile.projected_area_and_slope_on_segment(
            y.S, seg, model_.block.dimension);
        const double accel = g_ - c_ * y.v * a.area / model_.mass;
        const double geometric = y.v == 0.0 ? 0.0 : y.v * y.v * a.slope;
        return c_ * (a.area * accel + geometric);
    }
    double c() const { return c_; }
    double g() const { return g_; }

  private:
    const ImpactModel& model_;
    double c_;
    double g_;
};

inline WaveformSample sample_at(const ImpactModel& m, double t, double S, double v) {
    const ContactGeometry cg = m.block.at(S);
    WaveformSample w;
    w.time = t;
    w.penetration = S;
    w.velocity = v;
    w.stress = m.density * m.wave_speed * v; // σ = ρ Vσ v (Sect. 5.1)
    w.contact_area = cg.contact_area;
    w.projected_area = cg.projected_area;
    w.contact_angle = cg.contact_angle;
    w.force = w.stress * cg.projected_area; // F = σ A' (Sect. 5.1, Fig. 12)
    return w;
}

/// Throws ParameterError(key) if a waveform of `samples` samples is past
/// max_waveform_samples; `why` says which inputs make that many.
inline void require_sample_bound(double samples, const char* key, const std::string& why) {
    if (!(samples <= static_cast<double>(max_waveform_samples)))
        throw ParameterError(
            key, "the waveform would have " + (std::isfinite(samples) ? num(samples) : "> 1e308") +
                     " samples (" + why + "), more than the bound of " +
                     num(static_cast<double>(max_waveform_samples)) +
                     " (about 0.4 GB with its CSV; README \"What happens on bad input\")");
}

inline void require_finite(const State& y, double t) {
    if (!std::isfinite(y.S) || !std::isfinite(y.v) || !std::isfinite(y.J))
        throw ComputationError("the integration produced a non-finite state at t = " + ms(t));
}

// Tracks the summary while the integrator walks: the peak, and the end of the first
// wave (F − Mg falls to end_fraction of its peak value after the peak).
struct FirstWave {
    double weight = 0.0;
    double end_fraction = 0.01;
    double peak_force = -std::numeric_limits<double>::infinity();
    double peak_time = 0.0;
    State peak_state;
    bool no_wave = false; ///< v0 <= creep velocity: the force only rises towards the weight
    EndCriterion criterion = EndCriterion::Force;
    double impact_velocity = 0.0; ///< v0 [m/s]
    double creep_velocity = 0.0;  ///< v_c [m/s]
    bool has_peak() const { return peak_force > weight; }
    void offer(double t, const State& y, double force) {
        if (force > peak_force) {
            peak_force = force;
            peak_time = t;
            peak_state = y;
        }
    }
    /// > 0 while the wave lasts; crosses zero at its end.
    double end_function(double force, double velocity) const {
        if (no_wave)
            return (1.0 - end_fraction) * weight - force; // settles into creep
        if (!has_peak())
            return 1.0; // still rising
        if (criterion == EndCriterion::Velocity)
            return (velocity - creep_velocity) - end_fraction * (impact_velocity - creep_velocity);
        return (force - weight) - end_fraction * (peak_force - weight);
    }
    void configure(const ImpactModel& m, const SolverSettings& s) {
        weight = m.mass * m.gravity_acceleration();
        end_fraction = s.end_fraction;
        criterion = s.end_criterion;
        impact_velocity = m.impact_velocity;
        creep_velocity = m.creep_velocity();
        no_wave = m.impact_velocity <= creep_velocity;
    }
};

/// The summary figures from the first wave and the state at its end.
void finish_summary(const ImpactModel& m, const FirstWave& wave, double t_end, const State& end,
                    ImpactSummary& s);

/// The warnings and notes of a run (incomplete wave, no wave, deep penetration, the
/// reflected wave) that both integrators give; the notes only if `notes`.
void add_physics_notes(const ImpactModel& m, bool notes, ImpactSummary& s);

/// The adaptive integrator (adaptive_integrator.cpp), its waveform resampled to
/// s.output_interval when that is > 0.
ImpactResult run_adaptive(const ImpactModel& m, const SolverSettings& s);

} // namespace rockshed::core::model_detail
