#include "rockshed/core/impact_model.hpp"

#include "rockshed/core/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <cstdio>

namespace rockshed::core {

namespace {

std::string num(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", x);
    return buf;
}

std::string ms(double seconds) { return num(units::to_ms(seconds)) + " ms"; }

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

State operator+(const State& a, const State& b) { return {a.S + b.S, a.v + b.v, a.J + b.J}; }
State operator*(double h, const State& a) { return {h * a.S, h * a.v, h * a.J}; }

class Equations {
public:
    Equations(const ImpactModel& m)
        : model_(m), c_(m.density * m.wave_speed), g_(m.gravity_acceleration()) {}

    /// Derivative on segment `seg` of the profile (one smooth piece per step).
    State rate(const State& y, std::size_t seg) const {
        const double a_proj = model_.block.profile.projected_area_on_segment(y.S, seg, model_.block.dimension);
        const double force = c_ * y.v * a_proj; // F = σ A', σ = ρ Vσ v (Sect. 5.1)
        return {y.v, g_ - force / model_.mass, force};
    }
    double force(const State& y, std::size_t seg) const {
        return c_ * y.v * model_.block.profile.projected_area_on_segment(y.S, seg, model_.block.dimension);
    }
    /// dF/dt = ρ Vσ (A' dv/dt + v² dA'/dS), on one segment.
    double force_rate(const State& y, std::size_t seg) const {
        const ContactGeometry cg = model_.block.profile.at_segment(y.S, seg, model_.block.dimension);
        const double accel = g_ - c_ * y.v * cg.projected_area / model_.mass;
        const double geometric = y.v == 0.0 ? 0.0 : y.v * y.v * cg.projected_area_slope;
        return c_ * (cg.projected_area * accel + geometric);
    }
    double c() const { return c_; }
    double g() const { return g_; }

private:
    const ImpactModel& model_;
    double c_;
    double g_;
};

WaveformSample sample_at(const ImpactModel& m, double t, double S, double v) {
    const ContactGeometry cg = m.block.at(S);
    WaveformSample w;
    w.time = t;
    w.penetration = S;
    w.velocity = v;
    w.stress = m.density * m.wave_speed * v;   // σ = ρ Vσ v (Sect. 5.1)
    w.contact_area = cg.contact_area;
    w.projected_area = cg.projected_area;
    w.contact_angle = cg.contact_angle;
    w.force = w.stress * cg.projected_area;    // F = σ A' (Sect. 5.1, Fig. 12)
    return w;
}

void require_finite(const State& y, double t) {
    if (!std::isfinite(y.S) || !std::isfinite(y.v) || !std::isfinite(y.J))
        throw ComputationError("the integration produced a non-finite state at t = " + ms(t));
}

// ---------------------------------------------------------------------------------
// Dormand–Prince 5(4) (Dormand & Prince 1980, J. Comp. Appl. Math. 6:19–26; tableau
// as in Hairer, Nørsett & Wanner, Solving ODEs I, Table II.5.2). The 5th-order
// solution is propagated; the embedded 4th-order one gives the error estimate.
// ---------------------------------------------------------------------------------
struct DpStep {
    State y;
    State err;
};

DpStep dormand_prince(const Equations& eq, const State& y, double h, std::size_t seg) {
    static constexpr double a21 = 1.0 / 5.0;
    static constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
    static constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
    static constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                            a54 = -212.0 / 729.0;
    static constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0,
                            a64 = 49.0 / 176.0, a65 = -5103.0 / 18656.0;
    static constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0,
                            b5 = -2187.0 / 6784.0, b6 = 11.0 / 84.0;
    // e = b(5th) − b(4th)
    static constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0,
                            e5 = -17253.0 / 339200.0, e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
    const State k1 = eq.rate(y, seg);
    const State k2 = eq.rate(y + (h * a21) * k1, seg);
    const State k3 = eq.rate(y + (h * a31) * k1 + (h * a32) * k2, seg);
    const State k4 = eq.rate(y + (h * a41) * k1 + (h * a42) * k2 + (h * a43) * k3, seg);
    const State k5 = eq.rate(y + (h * a51) * k1 + (h * a52) * k2 + (h * a53) * k3 + (h * a54) * k4, seg);
    const State k6 = eq.rate(
        y + (h * a61) * k1 + (h * a62) * k2 + (h * a63) * k3 + (h * a64) * k4 + (h * a65) * k5, seg);
    const State y5 = y + (h * b1) * k1 + (h * b3) * k3 + (h * b4) * k4 + (h * b5) * k5 + (h * b6) * k6;
    const State k7 = eq.rate(y5, seg);
    const State err = (h * e1) * k1 + (h * e3) * k3 + (h * e4) * k4 + (h * e5) * k5 + (h * e6) * k6 +
                      (h * e7) * k7;
    return {y5, err};
}

/// Finds h in (0, h_hi] where g(step(h)) = 0, given g(0) and g(h_hi) of opposite
/// signs (Illinois variant of regula falsi; Dahlquist & Björck, Sect. 6.2).
template <class G> double locate(G&& g, double g_lo, double h_hi, double g_hi) {
    double lo = 0.0, hi = h_hi;
    int side = 0;
    for (int it = 0; it < 100; ++it) {
        double h = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
        if (!(h > lo && h < hi)) h = 0.5 * (lo + hi);
        const double gh = g(h);
        if (gh == 0.0) return h;
        if ((gh > 0.0) == (g_lo > 0.0)) {
            lo = h;
            g_lo = gh;
            if (side == -1) g_hi *= 0.5;
            side = -1;
        } else {
            hi = h;
            g_hi = gh;
            if (side == 1) g_lo *= 0.5;
            side = 1;
        }
        if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * hi) break;
    }
    return hi; // the end of the final bracket: the event has happened at or before it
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
        if (no_wave) return (1.0 - end_fraction) * weight - force; // settles into creep
        if (!has_peak()) return 1.0;                                // still rising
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

void add_physics_notes(const ImpactModel& m, ImpactSummary& s) {
    if (!s.first_wave_complete)
        s.warnings.push_back("the first wave did not end within the simulated duration (" +
                             ms(s.first_wave_duration) + "); figures are up to that time");
    if (m.impact_velocity <= m.creep_velocity())
        s.warnings.push_back("no impact wave: the impact velocity " + num(m.impact_velocity) +
                             " m/s is not above the creep velocity M g/(ρ Vσ A'max) = " +
                             num(m.creep_velocity()) + " m/s; the force only rises towards the weight");
    if (m.thickness > 0.0) {
        if (s.penetration_at_end >= m.thickness)
            s.warnings.push_back("the penetration " + num(s.penetration_at_end) +
                                 " m reaches the cushion thickness " + num(m.thickness) +
                                 " m: the block strikes the slab, which the model does not represent");
        else if (s.penetration_at_end >= 0.5 * m.thickness)
            s.warnings.push_back("the penetration " + num(s.penetration_at_end) +
                                 " m exceeds half the cushion thickness " + num(m.thickness) +
                                 " m: the base of the cushion (not modelled) will stiffen the response");
        const double reflection = 2.0 * m.thickness / m.wave_speed; // down and back at Vσ
        if (reflection < s.first_wave_duration)
            s.notes.push_back("the stress wave reflected from the base returns at 2T/Vσ = " +
                              ms(reflection) + ", within the first wave (" + ms(s.first_wave_duration) +
                              "); the model does not include that reflected wave (seed paper Sect. 5.2.2)");
    }
    s.notes.push_back("first (main) wave only: no static bearing, no reflected wave (seed paper Sect. 5.2.2)");
}

// ---------------------------------------------------------------------------------
// The adaptive integrator. The profile is walked segment by segment; the end of each
// segment (a kink of A') is located exactly, so no step straddles a kink.
//   - On segments where A' is constant (vertical walls, which include the whole
//     flat base), the equations are linear with constant coefficients and are solved
//     in closed form: v = v_c + (v_s − v_c) e^{−t/τ}, τ = M/(ρVσA'), v_c = g τ.
//   - Elsewhere, Dormand–Prince 5(4) with error control and event location for the
//     segment end, the force peak (dF/dt = 0) and the end of the first wave.
// ---------------------------------------------------------------------------------
class AdaptiveRun {
public:
    AdaptiveRun(const ImpactModel& m, const SolverSettings& s)
        : m_(m), set_(s), eq_(m), profile_(m.block.profile) {
        wave_.configure(m, s);
        t_max_ = s.duration > 0.0 ? s.duration : std::numeric_limits<double>::infinity();
        const double v_scale = std::max({m.impact_velocity, m.creep_velocity(), 1e-6});
        atol_ = {s.rtol * std::max(profile_.max_radius(), 1e-6), s.rtol * v_scale,
                 s.rtol * m.mass * v_scale};
    }

    ImpactResult run() {
        State y{0.0, m_.impact_velocity, 0.0};
        double t = 0.0;
        std::size_t seg = 0;
        record(t, y, seg);
        wave_.offer(t, y, eq_.force(y, seg)); // a flat base peaks at the instant of impact
        bool ended = false;
        while (!ended && t < t_max_) {
            const ProfileSegment& s = profile_.segments()[seg];
            const bool constant_area = s.kind == ProfileSegment::Kind::Line && s.r_hi == s.r_lo;
            ended = constant_area ? exact_segment(t, y, seg) : rk_segment(t, y, seg);
            if (!ended && t < t_max_) {
                if (seg + 1 >= profile_.segments().size()) break;
                ++seg;
                y.S = profile_.segments()[seg].z_lo; // exactly on the kink
                wave_.offer(t, y, eq_.force(y, seg)); // the peak may sit on a kink
                record(t, y, seg);
            }
        }
        result_.summary.first_wave_complete = ended;
        result_.summary.steps = steps_;
        result_.summary.rejected_steps = rejected_;
        finish_summary(m_, wave_, t, y, result_.summary);
        add_physics_notes(m_, result_.summary);
        return std::move(result_);
    }

private:
    void record(double t, const State& y, std::size_t seg) {
        (void)seg;
        result_.waveform.push_back(sample_at(m_, t, y.S, y.v));
    }

    double error_norm(const State& y0, const DpStep& st) const {
        const double rt = set_.rtol;
        const double eS = std::abs(st.err.S) / (atol_[0] + rt * std::max(std::abs(y0.S), std::abs(st.y.S)));
        const double ev = std::abs(st.err.v) / (atol_[1] + rt * std::max(std::abs(y0.v), std::abs(st.y.v)));
        const double eJ = std::abs(st.err.J) / (atol_[2] + rt * std::max(std::abs(y0.J), std::abs(st.y.J)));
        return std::max({eS, ev, eJ});
    }

    // One segment with Dormand–Prince. Returns true when the first wave ended.
    bool rk_segment(double& t, State& y, std::size_t seg) {
        const ProfileSegment& s = profile_.segments()[seg];
        const double z_end = s.z_hi;
        const double tau = m_.time_constant();
        if (h_ <= 0.0) {
            const double traverse = y.v > 0.0 ? (z_end - y.S) / y.v : tau;
            h_ = 1e-3 * std::min(tau, traverse);
            if (!(h_ > 0.0)) h_ = 1e-3 * tau;
        }
        double dfdt0 = eq_.force_rate(y, seg);
        for (;;) {
            if (t >= t_max_) return false;
            double h = std::min(h_, t_max_ - t);
            DpStep st = dormand_prince(eq_, y, h, seg);
            const double err = error_norm(y, st);
            if (!(err <= 1.0)) {
                ++rejected_;
                if (!std::isfinite(err) && h < 1e-300)
                    throw ComputationError("the adaptive integrator failed (non-finite error) at t = " + ms(t));
                h_ = h * std::max(0.2, 0.9 * std::pow(std::max(err, 1e-300), -0.2));
                if (h_ < 1e-14 * std::max(t, tau))
                    throw ComputationError("the adaptive integrator's step fell below round-off at t = " + ms(t));
                continue;
            }
            ++steps_;
            h_ = h * std::min(5.0, 0.9 * std::pow(std::max(err, 1e-300), -0.2));
            require_finite(st.y, t + h);
            auto step_to = [&](double hh) { return dormand_prince(eq_, y, hh, seg).y; };

            // Event 1: the end of the segment (a kink of A').
            bool leaves = st.y.S >= z_end;
            if (leaves) {
                h = locate([&](double hh) { return step_to(hh).S - z_end; }, y.S - z_end, h, st.y.S - z_end);
                st.y = step_to(h);
            }
            // Event 2: the force peak inside the step (dF/dt from + to −).
            const double dfdt1 = eq_.force_rate(st.y, seg);
            if (dfdt0 > 0.0 && dfdt1 < 0.0) {
                const double hp = locate([&](double hh) { return eq_.force_rate(step_to(hh), seg); }, dfdt0, h, dfdt1);
                const State yp = step_to(hp);
                wave_.offer(t + hp, yp, eq_.force(yp, seg));
            }
            const double f1 = eq_.force(st.y, seg);
            wave_.offer(t + h, st.y, f1);
            // Event 3: the end of the first wave (or, without an impact wave, the
            // force reaching (1 − f) of the weight: the block has settled into creep).
            if (wave_.no_wave || (wave_.has_peak() && t + h > wave_.peak_time)) {
                const double g0 = wave_.end_function(eq_.force(y, seg), y.v);
                const double g1 = wave_.end_function(f1, st.y.v);
                if (g1 <= 0.0) {
                    double he = h;
                    if (g0 > 0.0)
                        he = locate([&](double hh) {
                            const State yh = step_to(hh);
                            return wave_.end_function(eq_.force(yh, seg), yh.v);
                        }, g0, h, g1);
                    y = step_to(he);
                    t += he;
                    record(t, y, seg);
                    return true;
                }
            }
            t += h;
            y = st.y;
            if (leaves) {
                y.S = z_end;
                return false; // the caller records the kink
            }
            record(t, y, seg);
            dfdt0 = dfdt1;
        }
    }

    // One constant-area segment (a wall), in closed form. Returns true when the first
    // wave ended there. The wall is the last segment, so it never ends by itself.
    bool exact_segment(double& t, State& y, std::size_t seg) {
        const ProfileSegment& s = profile_.segments()[seg];
        const ContactGeometry cg = profile_.at_segment(y.S, seg, m_.block.dimension);
        const double c_area = eq_.c() * cg.projected_area; // ρ Vσ A'
        const double tau = m_.mass / c_area;               // time constant [s]
        const double v_c = eq_.g() * tau;                  // creep velocity on this segment [m/s]
        const State y0 = y;
        const double t0 = t;
        constexpr double never = std::numeric_limits<double>::infinity();
        auto exact = [&](double dt) {
            const double decay = std::exp(-dt / tau);
            State out;
            out.v = v_c + (y0.v - v_c) * decay;
            out.S = y0.S + v_c * dt + (y0.v - v_c) * tau * -std::expm1(-dt / tau);
            out.J = y0.J + c_area * (out.S - y0.S); // ∫ρVσA' v dt = ρVσA' ΔS
            return out;
        };
        ++steps_;
        // F = c_area v is monotone here: its peak, if any, is at the start (offered by the
        // caller). The end of the wave in closed form, v − v_c = (v_s − v_c) e^{−t/τ}:
        auto decay_time = [&](double from, double to) { return from > to ? tau * std::log(from / to) : 0.0; };
        double dt_end = never;
        if (wave_.no_wave) {
            // No impact wave: the force rises to within end_fraction of M g = c_area v_c.
            dt_end = decay_time(v_c - y0.v, wave_.end_fraction * v_c);
        } else if (wave_.has_peak() && wave_.criterion == EndCriterion::Force) {
            // F − M g = c_area (v − v_c) falls to f (F_peak − M g).
            dt_end = decay_time(c_area * (y0.v - v_c), wave_.end_fraction * (wave_.peak_force - wave_.weight));
        } else if (wave_.has_peak()) {
            // v − v_c,max = (v_c − v_c,max) + (v_s − v_c) e^{−t/τ} falls to f (v0 − v_c,max).
            const double target = wave_.end_fraction * (wave_.impact_velocity - wave_.creep_velocity);
            const double room = target - (v_c - wave_.creep_velocity);
            if (y0.v - wave_.creep_velocity <= target) dt_end = 0.0;
            else if (room > 0.0 && y0.v > v_c) dt_end = decay_time(y0.v - v_c, room);
        }
        // Leaving the segment (a vertical part of a user profile below its last point).
        double dt_exit = never;
        if (std::isfinite(s.z_hi)) {
            const bool reaches = v_c > 0.0 || y0.S + y0.v * tau > s.z_hi;
            if (reaches) {
                double lo = 0.0, hi = (s.z_hi - y0.S) / std::max({y0.v, v_c, 1e-300});
                while (exact(hi).S < s.z_hi) hi *= 2.0;
                for (int i = 0; i < 200 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * hi; ++i) {
                    const double mid = 0.5 * (lo + hi);
                    (exact(mid).S < s.z_hi ? lo : hi) = mid;
                }
                dt_exit = hi;
            }
        }
        const double dt_stop = std::min({dt_end, dt_exit, t_max_ - t0});
        if (!std::isfinite(dt_stop))
            throw ComputationError("the block creeps on a constant-area part of the profile without end; "
                                   "give [solver] duration");
        // Samples on the exact solution, for the waveform.
        const double spacing = set_.output_interval > 0.0 ? set_.output_interval : tau / 10.0;
        const int n = static_cast<int>(std::min(1.0e6, std::ceil(dt_stop / spacing)));
        for (int i = 1; i < n; ++i) {
            const State yi = exact(i * spacing);
            record(t0 + i * spacing, yi, seg);
            if (!wave_.has_peak()) wave_.offer(t0 + i * spacing, yi, c_area * yi.v);
        }
        y = exact(dt_stop);
        t = t0 + dt_stop;
        require_finite(y, t);
        const bool ended = dt_end <= dt_stop;
        if (!ended && dt_stop == dt_exit) {
            y.S = s.z_hi; // exactly on the kink; the caller records it
            return false;
        }
        record(t, y, seg);
        return ended;
    }

    const ImpactModel& m_;
    const SolverSettings& set_;
    Equations eq_;
    const BlockProfile& profile_;
    FirstWave wave_;
    ImpactResult result_;
    std::array<double, 3> atol_{};
    double t_max_ = 0.0;
    double h_ = 0.0;
    long steps_ = 0;
    long rejected_ = 0;
};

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
            "goes negative); use dt < " + ms(limit) + " (below " + ms(0.1 * limit) +
            " for ~5 % accuracy) or integrator = \"adaptive\"");
    const long n_steps = s.duration > 0.0 ? static_cast<long>(std::ceil(s.duration / dt)) : 2000; // paper: 2000 steps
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
        y.v = momentum / m.mass;                    // v(i) = I(i−1)/M
        y.S += y.v * dt;                            // S(i)
        const WaveformSample w = sample_at(m, t, y.S, y.v); // σ(i), A'(i), F(i)
        momentum += (g * m.mass - w.force) * dt;    // I(i) = I(i−1) − F δt + M g δt
        y.J += w.force * dt;
        if (!std::isfinite(momentum) || y.v < 0.0)
            throw ComputationError("the paper scheme became unstable at step " + std::to_string(i) +
                                   " (t = " + ms(t) + "): " +
                                   (y.v < 0.0 ? "the velocity went negative" : "non-finite state") +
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
        r.summary.warnings.push_back("the paper scheme's step dt = " + ms(dt) + " is " +
                                     num(dt / limit) + " of the time constant " + ms(limit) +
                                     ": its first-order error is of order dt/(2τ) = " +
                                     num(50.0 * dt / limit) + " %");
    add_physics_notes(m, r.summary);
    return r;
}

// Uniform resampling of the adaptive waveform by cubic Hermite interpolation of S(t)
// (with dS/dt = v) and of v(t) (with dv/dt from the equations); the summary figures
// come from the integrator itself, not from these samples.
std::vector<WaveformSample> resample(const ImpactModel& m, const std::vector<WaveformSample>& w,
                                     double interval) {
    if (w.size() < 2 || interval <= 0.0) return w;
    const double g = m.gravity_acceleration();
    auto accel = [&](const WaveformSample& p) { return g - p.force / m.mass; };
    std::vector<WaveformSample> out;
    const double t_end = w.back().time;
    std::size_t k = 0;
    for (long i = 0;; ++i) {
        const double t = std::min(static_cast<double>(i) * interval, t_end);
        while (k + 2 < w.size() && w[k + 1].time < t) ++k;
        const WaveformSample& a = w[k];
        const WaveformSample& b = w[k + 1];
        const double h = b.time - a.time;
        double S = a.penetration, v = a.velocity;
        if (h > 0.0) {
            const double u = std::clamp((t - a.time) / h, 0.0, 1.0);
            const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
            const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
            S = h00 * a.penetration + h10 * h * a.velocity + h01 * b.penetration + h11 * h * b.velocity;
            v = h00 * a.velocity + h10 * h * accel(a) + h01 * b.velocity + h11 * h * accel(b);
        }
        out.push_back(sample_at(m, t, S, v));
        if (t >= t_end) break;
    }
    return out;
}

void validate_settings(const SolverSettings& s) {
    if (!(s.dt > 0.0) || !std::isfinite(s.dt)) throw ParameterError("dt", "must be > 0 s (got " + num(s.dt) + ")");
    if (!(s.duration >= 0.0) || !std::isfinite(s.duration))
        throw ParameterError("duration", "must be >= 0 s (0 = default) (got " + num(s.duration) + ")");
    if (!(s.rtol >= 1e-14 && s.rtol <= 1e-2))
        throw ParameterError("rtol", "must be in [1e-14, 1e-2] (got " + num(s.rtol) + ")");
    if (!(s.end_fraction > 0.0 && s.end_fraction < 1.0))
        throw ParameterError("end_fraction", "must be in (0, 1) (got " + num(s.end_fraction) + ")");
    if (!(s.output_interval >= 0.0) || !std::isfinite(s.output_interval))
        throw ParameterError("output_interval", "must be >= 0 s (got " + num(s.output_interval) + ")");
}

} // namespace

double ImpactModel::time_constant() const {
    return mass / (density * wave_speed * block.profile.max_projected_area(block.dimension));
}

double ImpactModel::creep_velocity() const { return gravity_acceleration() * time_constant(); }

void ImpactModel::validate() const {
    if (!(mass > 0.0) || !std::isfinite(mass)) throw ParameterError("mass", "must be > 0 kg (got " + num(mass) + ")");
    if (!(impact_velocity >= 0.0) || !std::isfinite(impact_velocity))
        throw ParameterError("velocity", "must be >= 0 m/s (got " + num(impact_velocity) + ")");
    if (!(density > 0.0) || !std::isfinite(density))
        throw ParameterError("density", "must be > 0 kg/m³ (got " + num(density) + ")");
    if (!(wave_speed > 0.0) || !std::isfinite(wave_speed))
        throw ParameterError("wave_speed", "must be > 0 m/s (got " + num(wave_speed) + ")");
    if (!(thickness >= 0.0) || !std::isfinite(thickness))
        throw ParameterError("thickness", "must be >= 0 m (got " + num(thickness) + ")");
    if (!(g > 0.0) || !std::isfinite(g)) throw ParameterError("g", "must be > 0 m/s² (got " + num(g) + ")");
}

const std::vector<IntegratorEntry>& integrator_table() {
    static const std::vector<IntegratorEntry> table{
        {Integrator::Adaptive, "adaptive",
         "Dormand–Prince 5(4), error-controlled; exact on constant-area segments; events at kinks, peak, end of wave",
         "Dormand & Prince 1980; Hairer, Nørsett & Wanner, Solving ODEs I, Sect. II.4–II.6"},
        {Integrator::Paper, "paper", "the paper's explicit momentum march, fixed dt (default 0.05 ms, 2000 steps)",
         "seed paper Sect. 5.1, Fig. 10"},
    };
    return table;
}

const IntegratorEntry& integrator_entry(Integrator kind) {
    for (const auto& e : integrator_table())
        if (e.kind == kind) return e;
    throw std::logic_error("integrator missing from integrator_table()");
}

double paper_scheme_step_limit(const ImpactModel& model) { return model.time_constant(); }

double velocity_without_gravity(const ImpactModel& model, double penetration) {
    // M dv = −ρ Vσ A'(S) dS  ⇒  v(S) = v0 − ρ Vσ Vd(S)/M  (seed paper Sect. 5.1; docs/model.md)
    return model.impact_velocity -
           model.density * model.wave_speed * model.block.at(penetration).displaced_volume / model.mass;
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
    case Integrator::Paper: r = run_paper(model, settings); break;
    case Integrator::Adaptive: {
        r = AdaptiveRun(model, settings).run();
        if (settings.output_interval > 0.0) r.waveform = resample(model, r.waveform, settings.output_interval);
        break;
    }
    }
    for (const auto& w : r.waveform)
        if (!std::isfinite(w.force) || !std::isfinite(w.penetration) || !std::isfinite(w.velocity))
            throw ComputationError("the waveform contains a non-finite value; no result is given");
    return r;
}

} // namespace rockshed::core
