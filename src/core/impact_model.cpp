#include "rockshed/core/impact_model.hpp"

#include "impact_equations.hpp"
#include "rockshed/core/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rockshed::core {

namespace model_detail {

void finish_summary(const ImpactModel& m, const FirstWave& wave, double t_end, const State& end,
                    ImpactSummary& s) {
    s.peak_force = wave.peak_force;
    s.time_to_peak = wave.peak_time;
    s.penetration_at_peak = wave.peak_state.S;
    const ContactGeometry cg = m.block.at(wave.peak_state.S);
    s.stress_at_peak = m.density * m.wave_speed * wave.peak_state.v; // σ = ρ Vσ v at the peak
    s.contact_area_at_peak = cg.contact_area;
    s.projected_area_at_peak = cg.projected_area;
    s.contact_angle_at_peak = cg.contact_angle;
    s.first_wave_duration = t_end;
    s.impulse = end.J;
    s.penetration_at_end = end.S;
    s.velocity_at_end = end.v;
    s.impact_velocity = m.impact_velocity;
    s.creep_velocity = m.creep_velocity();
    s.time_constant = m.time_constant();
}

void add_physics_notes(const ImpactModel& m, bool notes, ImpactSummary& s) {
    if (!s.first_wave_complete)
        s.warnings.push_back("the first wave did not end within the simulated duration (" +
                             ms(s.first_wave_duration) + "); figures are up to that time");
    if (m.impact_velocity <= m.creep_velocity())
        s.warnings.push_back(
            "no impact wave: the impact velocity " + num(m.impact_velocity) +
            " m/s is not above the creep velocity M g/(ρ Vσ A'max) = " + num(m.creep_velocity()) +
            " m/s; the force only rises towards the weight");
    if (m.thickness > 0.0) {
        if (s.penetration_at_end >= m.thickness)
            s.warnings.push_back(
                "the penetration " + num(s.penetration_at_end) +
                " m reaches the cushion thickness " + num(m.thickness) +
                " m: the block strikes the slab, which the model does not represent");
        else if (s.penetration_at_end >= 0.5 * m.thickness)
            s.warnings.push_back(
                "the penetration " + num(s.penetration_at_end) +
                " m exceeds half the cushion thickness " + num(m.thickness) +
                " m: the base of the cushion (not modelled) will stiffen the response");
        const double reflection = 2.0 * m.thickness / m.wave_speed; // down and back at Vσ
        if (notes && reflection < s.first_wave_duration)
            s.notes.push_back(
                "the stress wave reflected from the base returns at 2T/Vσ = " + ms(reflection) +
                ", within the first wave (" + ms(s.first_wave_duration) +
                "); the paper's first-wave model does not include that reflected wave (seed paper "
                "Sect. 5.2.2); the load on the slab does (core/transmitted_force, docs/model.md)");
    }
    if (notes)
        s.notes.push_back("first (main) wave only: no static bearing, no reflected wave (seed "
                          "paper Sect. 5.2.2)");
}

} // namespace model_detail

using namespace model_detail;

namespace {

// ---------------------------------------------------------------------------------
// The paper's scheme (seed paper Sect. 5.1, Fig. 10), step i:
//   v(i) = I(i−1)/M;  σ(i) = ρ Vσ v(i);  S(i) = S(i−1) + v(i) δt;  A'(i) = A'(S(i));
//   F(i) = σ(i) A'(i);  I(i) = I(i−1) − F(i) δt + M g δt.
// Explicit, first order. With A' at its largest the momentum update is
// I(i) = (1 − δt/τ) I(i−1) + M g δt: δt >= τ flips the sign every step (oscillation,
// negative velocity), so such a δt is refused before running.
// ---------------------------------------------------------------------------------
ImpactResult run_paper(const ImpactModel& m, const SolverSettings& s) {
    const double dt = s.dt;
    const double limit = paper_scheme_step_limit(m);
    if (dt >= limit)
        throw ComputationError(
            "the paper scheme is unstable for this case: dt = " + ms(dt) +
            " is not below the stability limit M/(ρ Vσ A'max) = " + ms(limit) +
            " (the momentum update 1 − dt/τ changes sign, so the force oscillates and the velocity "
            "goes negative); use dt < " +
            ms(limit) + " (below " + ms(0.1 * limit) +
            " for ~5 % accuracy) or integrator = \"adaptive\"");
    const long n_steps = s.duration > 0.0 ? static_cast<long>(std::ceil(s.duration / dt))
                                          : 2000; // paper: 2000 steps
    const double g = m.gravity_acceleration();
    ImpactResult r;
    r.waveform.reserve(static_cast<std::size_t>(n_steps) + 1);
    FirstWave wave;
    wave.configure(m, s);
    double momentum = m.mass * m.impact_velocity; // I(0)
    State y{0.0, m.impact_velocity, 0.0};
    r.waveform.push_back(sample_at(m, 0.0, 0.0, m.impact_velocity));
    wave.offer(0.0, y, r.waveform.back().force);
    bool ended = false;
    double t_end = 0.0;
    State at_end = y;
    for (long i = 1; i <= n_steps; ++i) {
        const double t = static_cast<double>(i) * dt;
        y.v = momentum / m.mass;                            // v(i) = I(i−1)/M
        y.S += y.v * dt;                                    // S(i)
        const WaveformSample w = sample_at(m, t, y.S, y.v); // σ(i), A'(i), F(i)
        momentum += (g * m.mass - w.force) * dt;            // I(i) = I(i−1) − F δt + M g δt
        y.J += w.force * dt;
        if (!std::isfinite(momentum) || y.v < 0.0)
            throw ComputationError(
                "the paper scheme became unstable at step " + std::to_string(i) + " (t = " + ms(t) +
                "): " + (y.v < 0.0 ? "the velocity went negative" : "non-finite state") +
                "; stability limit dt < " + ms(limit));
        r.waveform.push_back(w);
        if (!ended) {
            wave.offer(t, y, w.force);
            const bool after_peak = wave.no_wave || (wave.has_peak() && t > wave.peak_time);
            if (after_peak && wave.end_function(w.force, w.velocity) <= 0.0) {
                ended = true;
                t_end = t;
                at_end = y;
            }
        }
    }
    if (!ended) {
        t_end = static_cast<double>(n_steps) * dt;
        at_end = y;
    }
    r.summary.first_wave_complete = ended;
    r.summary.steps = n_steps;
    finish_summary(m, wave, t_end, at_end, r.summary);
    if (dt > 0.05 * limit)
        r.summary.warnings.push_back(
            "the paper scheme's step dt = " + ms(dt) + " is " + num(dt / limit) +
            " of the time constant " + ms(limit) +
            ": its first-order error is of order dt/(2τ) = " + num(50.0 * dt / limit) + " %");
    add_physics_notes(m, s.notes, r.summary);
    return r;
}

} // namespace

void validate_settings(const SolverSettings& s) {
    if (!(s.dt > 0.0) || !std::isfinite(s.dt))
        throw ParameterError("dt", "must be > 0 s (got " + num(s.dt) + ")");
    if (!(s.duration >= 0.0) || !std::isfinite(s.duration))
        throw ParameterError("duration",
                             "must be >= 0 s (0 = default) (got " + num(s.duration) + ")");
    if (!(s.rtol >= 1e-14 && s.rtol <= 1e-2))
        throw ParameterError("rtol", "must be in [1e-14, 1e-2] (got " + num(s.rtol) + ")");
    if (!(s.event_tolerance >= 0.0 && s.event_tolerance <= 1e-2))
        throw ParameterError("event_tolerance",
                             "must be in [0, 1e-2] (got " + num(s.event_tolerance) + ")");
    if (!(s.end_fraction > 0.0 && s.end_fraction < 1.0))
        throw ParameterError("end_fraction", "must be in (0, 1) (got " + num(s.end_fraction) + ")");
    if (!(s.output_interval >= 0.0) || !std::isfinite(s.output_interval))
        throw ParameterError("output_interval",
                             "must be >= 0 s (got " + num(s.output_interval) + ")");
    if (s.integrator == Integrator::Adaptive && s.duration > 0.0 && s.output_interval > 0.0)
        require_sample_bound(std::floor(s.duration / s.output_interval) + 2.0, "output_interval",
                             "duration / output_interval = " + num(s.duration) + " s / " +
                                 num(s.output_interval) + " s");
    if (s.integrator == Integrator::Paper && s.duration > 0.0)
        require_sample_bound(std::ceil(s.duration / s.dt) + 1.0, "duration",
                             "one per step: duration / dt = " + num(s.duration) + " s / " +
                                 ms(s.dt));
}

double ImpactModel::time_constant() const {
    return mass / (density * wave_speed * block.profile.max_projected_area(block.dimension));
}

double ImpactModel::creep_velocity() const {
    return gravity_acceleration() * time_constant();
}

void ImpactModel::validate() const {
    if (!(mass > 0.0) || !std::isfinite(mass))
        throw ParameterError("mass", "must be > 0 kg (got " + num(mass) + ")");
    if (!(impact_velocity >= 0.0) || !std::isfinite(impact_velocity))
        throw ParameterError("velocity", "must be >= 0 m/s (got " + num(impact_velocity) + ")");
    if (!(density > 0.0) || !std::isfinite(density))
        throw ParameterError("density", "must be > 0 kg/m³ (got " + num(density) + ")");
    if (!(wave_speed > 0.0) || !std::isfinite(wave_speed))
        throw ParameterError("wave_speed", "must be > 0 m/s (got " + num(wave_speed) + ")");
    if (!(thickness >= 0.0) || !std::isfinite(thickness))
        throw ParameterError("thickness", "must be >= 0 m (got " + num(thickness) + ")");
    if (!(g > 0.0) || !std::isfinite(g))
        throw ParameterError("g", "must be > 0 m/s² (got " + num(g) + ")");
}

const std::vector<IntegratorEntry>& integrator_table() {
    static const std::vector<IntegratorEntry> table{
        {Integrator::Adaptive, "adaptive",
         "Dormand–Prince 5(4), error-controlled; exact on constant-area segments; events at kinks, "
         "peak, end of wave",
         "Dormand & Prince 1980; Hairer, Nørsett & Wanner, Solving ODEs I, Sect. II.4–II.6"},
        {Integrator::Paper, "paper",
         "the paper's explicit momentum march, fixed dt (default 0.05 ms, 2000 steps)",
         "seed paper Sect. 5.1, Fig. 10"},
    };
    return table;
}

const IntegratorEntry& integrator_entry(Integrator kind) {
    for (const auto& e : integrator_table())
        if (e.kind == kind)
            return e;
    throw std::logic_error("integrator missing from integrator_table()");
}

double paper_scheme_step_limit(const ImpactModel& model) {
    return model.time_constant();
}

double velocity_without_gravity(const ImpactModel& model, double penetration) {
    // M dv = −ρ Vσ A'(S) dS  ⇒  v(S) = v0 − ρ Vσ Vd(S)/M  (seed paper Sect. 5.1; docs/model.md)
    return model.impact_velocity - model.density * model.wave_speed *
                                       model.block.at(penetration).displaced_volume / model.mass;
}

ImpactResult simulate_impact(const ImpactModel& model, const SolverSettings& settings) {
    model.validate();
    validate_settings(settings);
    if (model.impact_velocity == 0.0 && !model.gravity) {
        ImpactResult r; // nothing moves: no force at all
        r.waveform.push_back(sample_at(model, 0.0, 0.0, 0.0));
        r.summary.first_wave_complete = true;
        r.summary.creep_velocity = 0.0;
        r.summary.time_constant = model.time_constant();
        r.summary.warnings.push_back("no impact: zero impact velocity and no gravity");
        return r;
    }
    ImpactResult r;
    switch (settings.integrator) {
    case Integrator::Paper:
        r = run_paper(model, settings);
        break;
    case Integrator::Adaptive:
        r = run_adaptive(model, settings);
        break;
    }
    for (const auto& w : r.waveform)
        if (!std::isfinite(w.force) || !std::isfinite(w.penetration) || !std::isfinite(w.velocity))
            throw ComputationError("the waveform contains a non-finite value; no result is given");
    const ImpactSummary& s = r.summary; // without the samples: the summary's own figures
    for (const double x : {s.peak_force, s.time_to_peak, s.penetration_at_peak,
                           s.penetration_at_end, s.first_wave_duration, s.impulse})
        if (!std::isfinite(x))
            throw ComputationError("the summary contains a non-finite value; no result is given");
    return r;
}

} // namespace rockshed::core
