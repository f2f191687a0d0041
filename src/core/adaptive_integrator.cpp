// The analytical model's adaptive integrator: Dormand–Prince 5(4) with event location,
// exact on the segments of constant projected area (seed paper Sect. 5.1 equations,
// impact_equations.hpp).
#include "dormand_prince.hpp"
#include "impact_equations.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace rockshed::core::model_detail {

namespace {

/// The final bracket [lo, hi] of a root of g, with g's (unweighted) values at its ends, or
/// the root itself where g was 0 exactly.
struct Bracket {
    double lo = 0.0, hi = 0.0;     ///< [s]
    double g_lo = 0.0, g_hi = 0.0; ///< g there
    bool exact = false;            ///< g(hi) = 0: hi is the root
};

/// Brackets h in (0, h_hi] where g(h) = 0, given g(0) and g(h_hi) of opposite signs
/// (Illinois variant of regula falsi; Dahlquist & Björck, Sect. 6.2), to a bracket of
/// `width` h.
template <class G> Bracket illinois(G&& g, double g_lo, double h_hi, double g_hi, double width) {
    Bracket b{0.0, h_hi, g_lo, g_hi};
    double w_lo = g_lo, w_hi = g_hi; // the ends' values, one halved where it is kept twice
    int side = 0;
    for (int it = 0; it < 100; ++it) {
        double h = (b.lo * w_hi - b.hi * w_lo) / (w_hi - w_lo);
        if (!(h > b.lo && h < b.hi))
            h = 0.5 * (b.lo + b.hi);
        const double gh = g(h);
        if (gh == 0.0) {
            b.hi = h, b.g_hi = 0.0, b.exact = true;
            return b;
        }
        if ((gh > 0.0) == (w_lo > 0.0)) {
            b.lo = h, b.g_lo = w_lo = gh;
            if (side == -1)
                w_hi *= 0.5;
            side = -1;
        } else {
            b.hi = h, b.g_hi = w_hi = gh;
            if (side == 1)
                w_lo *= 0.5;
            side = 1;
        }
        if (b.hi - b.lo <= width * b.hi)
            break;
    }
    return b;
}

/// Finds h in (0, h_hi] where g(step(h)) = 0, given g(0) and g(h_hi) of opposite
/// signs, to a bracket of `tolerance` h (round-off when smaller): the end of the final
/// bracket (the event has happened at or before it).
template <class G> double locate(G&& g, double g_lo, double h_hi, double g_hi, double tolerance) {
    const double width = std::max(4.0 * std::numeric_limits<double>::epsilon(), tolerance);
    return illinois(g, g_lo, h_hi, g_hi, width).hi;
}

/// As locate, for a cheap g (the dense output): to a bracket of `tolerance` h, then the
/// secant through the final bracket's (unweighted) ends, which gives the root to about
/// the bracket's square.
template <class G>
double secant_root(G&& g, double g_lo, double h_hi, double g_hi, double tolerance) {
    const Bracket b = illinois(g, g_lo, h_hi, g_hi, tolerance);
    if (b.exact)
        return b.hi;
    return std::clamp(b.lo - b.g_lo * (b.hi - b.lo) / (b.g_hi - b.g_lo), b.lo, b.hi);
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
                if (seg + 1 >= profile_.segments().size())
                    break;
                ++seg;
                y.S = profile_.segments()[seg].z_lo;  // exactly on the kink
                wave_.offer(t, y, eq_.force(y, seg)); // the peak may sit on a kink
                record(t, y, seg);
            }
        }
        result_.summary.first_wave_complete = ended;
        result_.summary.steps = steps_;
        result_.summary.rejected_steps = rejected_;
        finish_summary(m_, wave_, t, y, result_.summary);
        add_physics_notes(m_, set_.notes, result_.summary);
        return std::move(result_);
    }

  private:
    void record(double t, const State& y, std::size_t seg) {
        (void)seg;
        if (!set_.keep_waveform)
            return; // the summary comes from wave_, not from the samples
        if (result_.waveform.size() >= max_waveform_samples) {
            if (set_.output_interval > 0.0)
                require_sample_bound(
                    static_cast<double>(max_waveform_samples) + 1.0, "output_interval",
                    "output_interval = " + num(set_.output_interval) + " s over the first wave");
            require_sample_bound(static_cast<double>(max_waveform_samples) + 1.0, "duration",
                                 "one per adaptive step up to t = " + ms(t));
        }
        result_.waveform.push_back(sample_at(m_, t, y.S, y.v));
    }

    double error_norm(const State& y0, const DpStep& st) const {
        const double rt = set_.rtol;
        const double eS =
            std::abs(st.err.S) / (atol_[0] + rt * std::max(std::abs(y0.S), std::abs(st.y.S)));
        const double ev =
            std::abs(st.err.v) / (atol_[1] + rt * std::max(std::abs(y0.v), std::abs(st.y.v)));
        const double eJ =
            std::abs(st.err.J) / (atol_[2] + rt * std::max(std::abs(y0.J), std::abs(st.y.J)));
        return std::max({eS, ev, eJ});
    }

    /// An accepted step, for its events: from y with the rate k1, its stages and its h.
    struct EventStep {
        const State& y;
        const State& k1;
        const DpStep& st;
        double h;
        std::size_t seg;
        const Equations* eq;
        /// A trial step of hh from y (the solution only).
        State step_to(double hh) const { return dormand_prince<false>(*eq, y, k1, hh, seg); }
    };
    /// An event inside a step: its h from the step's start and the state there.
    struct Event {
        double h;
        State y;
    };

    /// Where g(state) = 0 in (0, h_hi] (h_hi at most the step's h), given g at the step's
    /// start g_lo and at h_hi g_hi of opposite signs, and the state there (a trial step to
    /// it). With event_tolerance 0, by regula falsi on trial steps to round-off; with a
    /// tolerance, on the step's dense output, then corrected on trial steps (dense_event).
    template <class G>
    Event locate_event(G&& g, const EventStep& ev, double g_lo, double h_hi, double g_hi) const {
        const double tol = set_.event_tolerance;
        if (tol > 0.0)
            if (const std::optional<Event> e = dense_event(g, ev, g_lo, h_hi, tol))
                return *e;
        const double h =
            locate([&](double hh) { return g(ev.step_to(hh)); }, g_lo, h_hi, g_hi, tol);
        return {h, ev.step_to(h)};
    }

    /// The event to `tol` of the step: the root of g on the step's dense output (regula
    /// falsi on the polynomial to a bracket of 1e-4 h, then a secant), then Newton corrections on
    /// trial steps with g's slope along the dense output until a correction is within tol h, that
    /// last one applied to the trial step's state to first order; usually one trial step in all,
    /// where the regula falsi on trial steps takes about seven. None when the dense output
    /// does not bracket the root or the corrections do not settle in four trial steps (then
    /// regula falsi on trial steps).
    template <class G>
    std::optional<Event> dense_event(G&& g, const EventStep& ev, double g_lo, double h_hi,
                                     double tol) const {
        const DenseOutput dense(ev.y, ev.k1, ev.st, ev.h);
        const auto g_dense = [&](double hh) { return g(dense.at(hh)); };
        const double g_end = g_dense(h_hi);
        if (g_end == 0.0 || (g_end > 0.0) == (g_lo > 0.0))
            return std::nullopt;
        double h = secant_root(g_dense, g_lo, h_hi, g_end, 1e-4);
        // dg/dh there: a central difference on the polynomial over ±1e-6 of the step (its
        // truncation below 1e-10 of the slope, its round-off about as small)
        const double a = std::max(0.0, h - 1e-6 * h_hi), b = std::min(h_hi, h + 1e-6 * h_hi);
        const double slope = (g_dense(b) - g_dense(a)) / (b - a);
        if (!(std::abs(slope) > 0.0) || !std::isfinite(slope))
            return std::nullopt;
        for (int it = 0; it < 4; ++it) {
            const State yh = ev.step_to(h);
            const double correction = g(yh) / slope; // Newton: h − g(h)/g'(h)
            const double h_new = h - correction;
            if (!(h_new > 0.0 && h_new <= h_hi))
                return std::nullopt;
            // A small correction δ: the state moved along the rate, y(h − δ) = y(h) − δ y'(h)
            // + O(δ²). Taken for δ ≤ tol h (a larger one, 0.1 √tol h, measured: up to 4e-8
            // of S from round-off, the δ² term; bench/results/uncertainty.md).
            if (std::abs(correction) <= tol * h_hi)
                return Event{h_new, yh + (-correction) * ev.eq->rate(yh, ev.seg)};
            h = h_new;
        }
        return std::nullopt;
    }

    // One segment with Dormand–Prince. Returns true when the first wave ended.
    bool rk_segment(double& t, State& y, std::size_t seg) {
        const ProfileSegment& s = profile_.segments()[seg];
        const double z_end = s.z_hi;
        const double tau = m_.time_constant();
        if (h_ <= 0.0) {
            const double traverse = y.v > 0.0 ? (z_end - y.S) / y.v : tau;
            h_ = 1e-3 * std::min(tau, traverse);
            if (!(h_ > 0.0))
                h_ = 1e-3 * tau;
        }
        double dfdt0 = eq_.force_rate(y, seg);
        State k1 = eq_.rate(y, seg); // the rate at y: then each accepted step's k7 (FSAL)
        for (;;) {
            if (t >= t_max_)
                return false;
            double h = std::min(h_, t_max_ - t);
            DpStep st = dormand_prince(eq_, y, k1, h, seg);
            const double err = error_norm(y, st);
            if (!(err <= 1.0)) {
                ++rejected_;
                if (!std::isfinite(err) && h < 1e-300)
                    throw ComputationError(
                        "the adaptive integrator failed (non-finite error) at t = " + ms(t));
                h_ = h * std::max(0.2, 0.9 * std::pow(std::max(err, 1e-300), -0.2));
                if (h_ < 1e-14 * std::max(t, tau))
                    throw ComputationError(
                        "the adaptive integrator's step fell below round-off at t = " + ms(t));
                continue;
            }
            ++steps_;
            h_ = h * std::min(5.0, 0.9 * std::pow(std::max(err, 1e-300), -0.2));
            require_finite(st.y, t + h);
            const EventStep ev{y, k1, st, h, seg, &eq_};
            State y1 = st.y; // the state at the step's end (the kink's, once located)

            // Event 1: the end of the segment (a kink of A').
            bool leaves = y1.S >= z_end;
            if (leaves) {
                const Event kink = locate_event([&](const State& x) { return x.S - z_end; }, ev,
                                                y.S - z_end, h, y1.S - z_end);
                h = kink.h;
                y1 = kink.y;
            }
            // Event 2: the force peak inside the step (dF/dt from + to −).
            const double dfdt1 = eq_.force_rate(y1, seg);
            if (dfdt0 > 0.0 && dfdt1 < 0.0) {
                const Event peak = locate_event(
                    [&](const State& x) { return eq_.force_rate(x, seg); }, ev, dfdt0, h, dfdt1);
                wave_.offer(t + peak.h, peak.y, eq_.force(peak.y, seg));
            }
            const double f1 = eq_.force(y1, seg);
            wave_.offer(t + h, y1, f1);
            // Event 3: the end of the first wave (or, without an impact wave, the
            // force reaching (1 − f) of the weight: the block has settled into creep).
            if (wave_.no_wave || (wave_.has_peak() && t + h > wave_.peak_time)) {
                const double g0 = wave_.end_function(eq_.force(y, seg), y.v);
                const double g1 = wave_.end_function(f1, y1.v);
                if (g1 <= 0.0) {
                    Event end{h, ev.step_to(h)};
                    if (g0 > 0.0)
                        end = locate_event(
                            [&](const State& x) {
                                return wave_.end_function(eq_.force(x, seg), x.v);
                            },
                            ev, g0, h, g1);
                    y = end.y;
                    t += end.h;
                    record(t, y, seg);
                    return true;
                }
            }
            t += h;
            y = y1;
            if (leaves) {
                y.S = z_end;
                return false; // the caller records the kink
            }
            record(t, y, seg);
            dfdt0 = dfdt1;
            k1 = st.k7; // eq_.rate(y, seg): y is the step's solution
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
        auto decay_time = [&](double from, double to) {
            return from > to ? tau * std::log(from / to) : 0.0;
        };
        double dt_end = never;
        if (wave_.no_wave) {
            // No impact wave: the force rises to within end_fraction of M g = c_area v_c.
            dt_end = decay_time(v_c - y0.v, wave_.end_fraction * v_c);
        } else if (wave_.has_peak() && wave_.criterion == EndCriterion::Force) {
            // F − M g = c_area (v − v_c) falls to f (F_peak − M g).
            dt_end = decay_time(c_area * (y0.v - v_c),
                                wave_.end_fraction * (wave_.peak_force - wave_.weight));
        } else if (wave_.has_peak()) {
            // v − v_c,max = (v_c − v_c,max) + (v_s − v_c) e^{−t/τ} falls to f (v0 − v_c,max).
            const double target =
                wave_.end_fraction * (wave_.impact_velocity - wave_.creep_velocity);
            const double room = target - (v_c - wave_.creep_velocity);
            if (y0.v - wave_.creep_velocity <= target)
                dt_end = 0.0;
            else if (room > 0.0 && y0.v > v_c)
                dt_end = decay_time(y0.v - v_c, room);
        }
        // Leaving the segment (a vertical part of a user profile below its last point).
        double dt_exit = never;
        if (std::isfinite(s.z_hi)) {
            const bool reaches = v_c > 0.0 || y0.S + y0.v * tau > s.z_hi;
            if (reaches) {
                double lo = 0.0, hi = (s.z_hi - y0.S) / std::max({y0.v, v_c, 1e-300});
                // Bounded: 2100 doublings pass any double; a final S that rounds below
                // z_hi never leaves the segment (dt_exit stays never).
                for (int k = 0; k < 2100 && std::isfinite(hi) && exact(hi).S < s.z_hi; ++k)
                    hi *= 2.0;
                const bool leaves = std::isfinite(hi) && exact(hi).S >= s.z_hi;
                for (int i = 0; leaves && i < 200 &&
                                hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * hi;
                     ++i) {
                    const double mid = 0.5 * (lo + hi);
                    (exact(mid).S < s.z_hi ? lo : hi) = mid;
                }
                dt_exit = leaves ? hi : never;
            }
        }
        const double dt_stop = std::min({dt_end, dt_exit, t_max_ - t0});
        if (!std::isfinite(dt_stop))
            throw ComputationError(
                "the block creeps on a constant-area part of the profile without end; "
                "give [solver] duration");
        // Samples on the exact solution, for the waveform.
        const double spacing = set_.output_interval > 0.0 ? set_.output_interval : tau / 10.0;
        const int n = static_cast<int>(std::min(1.0e6, std::ceil(dt_stop / spacing)));
        for (int i = 1; i < n; ++i) {
            const State yi = exact(i * spacing);
            record(t0 + i * spacing, yi, seg);
            if (!wave_.has_peak())
                wave_.offer(t0 + i * spacing, yi, c_area * yi.v);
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

// Uniform resampling of the adaptive waveform by cubic Hermite interpolation of S(t)
// (with dS/dt = v) and of v(t) (with dv/dt from the equations); the summary figures
// come from the integrator itself, not from these samples.
std::vector<WaveformSample> resample(const ImpactModel& m, const std::vector<WaveformSample>& w,
                                     double interval) {
    if (w.size() < 2 || interval <= 0.0)
        return w;
    const double g = m.gravity_acceleration();
    auto accel = [&](const WaveformSample& p) { return g - p.force / m.mass; };
    std::vector<WaveformSample> out;
    const double t_end = w.back().time;
    require_sample_bound(std::floor(t_end / interval) + 2.0, "output_interval",
                         "output_interval = " + num(interval) + " s over " + ms(t_end));
    std::size_t k = 0;
    for (long i = 0;; ++i) {
        const double t = std::min(static_cast<double>(i) * interval, t_end);
        while (k + 2 < w.size() && w[k + 1].time < t)
            ++k;
        const WaveformSample& a = w[k];
        const WaveformSample& b = w[k + 1];
        const double h = b.time - a.time;
        double S = a.penetration, v = a.velocity;
        if (h > 0.0) {
            const double u = std::clamp((t - a.time) / h, 0.0, 1.0);
            const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
            const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
            S = h00 * a.penetration + h10 * h * a.velocity + h01 * b.penetration +
                h11 * h * b.velocity;
            v = h00 * a.velocity + h10 * h * accel(a) + h01 * b.velocity + h11 * h * accel(b);
        }
        out.push_back(sample_at(m, t, S, v));
        if (t >= t_end)
            break;
    }
    return out;
}

} // namespace

ImpactResult run_adaptive(const ImpactModel& m, const SolverSettings& s) {
    ImpactResult r = AdaptiveRun(m, s).run();
    if (s.output_interval > 0.0)
        r.waveform = resample(m, r.waveform, s.output_interval);
    return r;
}

} // namespace rockshed::core::model_detail
