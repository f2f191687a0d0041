#pragma once
// The wave column's parts shared by the transmitted-force model (transmitted_force.cpp)
// and the finite-cushion model (finite_cushion.cpp): the travel kernel (a delay line and
// a chain of first-order lags), the block's exact relaxation weight and the returning
// wave's share φ looked up inline. Private to rockshed::core (docs/model.md, "The
// transmitted force").
#include "rockshed/core/geometry.hpp"
#include "rockshed/core/units.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace rockshed::core::wave_detail {

constexpr int lag_stages = 4; // the travel kernel's lag: an Erlang distribution of 4 stages

/// A first-order lag chain and a delay line on a fixed step: the travel kernel K.
/// Second order in the step: each stage is integrated exactly for an input linear between
/// its samples (first-order hold), and the delay line interpolates linearly.
class TravelKernel {
  public:
    TravelKernel(double delay, double lag_time, double dt, std::size_t capacity)
        : delay_(delay), lag_time_(lag_time) {
        set_step(dt);
        history_.reserve(capacity);
    }
    /// Doubles the step from the latest sample on (a run whose inputs have become slow):
    /// keeps the samples n, n − 2, …, 0 of the history (n, the latest index, even) as the
    /// new history, the lag stages as they are (their state at the latest sample).
    void double_step() {
        std::size_t j = 0;
        for (std::size_t i = 0; i < history_.size(); i += 2)
            history_[j++] = history_[i];
        history_.resize(j);
        set_step(2.0 * dt_);
    }
    /// Feed the input at step n (time n dt); the output at step n joins the history.
    void push(double input) {
        if (history_.empty()) { // at rest before the first sample (t < 0: no input)
            last_input_ = input;
            history_.push_back(0.0);
            return;
        }
        // y' = (u − y)/θ with u linear from u_prev to u over the step, exactly:
        // y_n = e y_{n−1} + (1 − h) u_n + (h − e) u_{n−1}, e = e^{−dt/θ}, h = (θ/dt)(1 − e).
        // Stage k's previous input u_{n−1} is stage k − 1's previous output y_{n−1} (its
        // state before this step), so only the first stage's is kept.
        double previous = last_input_;
        last_input_ = input;
        for (int k = 0; k < lag_stages; ++k) {
            const double y = decay_ * stage_[k] + new_weight_ * input + old_weight_ * previous;
            previous = stage_[k];
            stage_[k] = y;
            input = y;
        }
        history_.push_back(input);
    }
    /// The kernel's output at step position n (fractional), i.e. the lag's output
    /// delay/dt steps earlier, linear between samples; 0 before the input began.
    double delayed(double n) const { return at(tap(n, delay_steps_)); }
    /// The kernel's own delay d/dt [steps].
    double delay_steps() const { return delay_steps_; }
    /// The same for a delay of `delay_steps` steps (a column that shortens).
    double delayed_by(double n, double delay_steps) const { return at(tap(n, delay_steps)); }

    /// Where a look-up at step position n, `delay_steps` back, falls in the history: the
    /// same for every kernel fed in lockstep (histories of one length), so such kernels
    /// share one (`at`).
    struct Tap {
        double pos = 0.0;     ///< the position in the history [steps]
        std::ptrdiff_t k = 0; ///< the sample at or before it
        double f = 0.0;       ///< its fraction of a step past sample k [-]
        bool inside = false;  ///< between two samples
        bool zero = true;     ///< before the input began
    };
    Tap tap(double n, double delay_steps) const {
        Tap t;
        t.pos = n - delay_steps;
        if (t.pos < 0.0 || history_.empty())
            return t;
        // Signed indices: one instruction to and from double (the same values as unsigned
        // ones: a run has at most max_steps samples, far below 2^53).
        t.zero = false;
        t.k = static_cast<std::ptrdiff_t>(t.pos);
        t.inside = t.k + 1 < static_cast<std::ptrdiff_t>(history_.size());
        t.f = t.pos - static_cast<double>(t.k);
        return t;
    }
    /// The output at a tap of this kernel's (or of one fed in lockstep with it).
    double at(const Tap& t) const {
        if (t.inside)
            return (1.0 - t.f) * history_[t.k] + t.f * history_[t.k + 1];
        return t.zero ? 0.0 : past_last(t.pos);
    }

  private:
    /// A delay shorter than a step (a column shortened to less than the lags' mean, or κ
    /// near 1/2): the step's own sample is not known yet, so the last two are extrapolated
    /// (second order; holding the last one would delay the wave by a step, first order),
    /// never below 0 (the kernels carry forces ≥ 0). Out of line: rare.
    [[gnu::noinline]] double past_last(double pos) const {
        const std::size_t last = history_.size() - 1;
        if (last == 0)
            return history_.back();
        const double f = pos - static_cast<double>(last);
        return std::max(0.0, history_[last] + f * (history_[last] - history_[last - 1]));
    }
    void set_step(double dt) {
        dt_ = dt;
        decay_ = std::exp(-dt / lag_time_);
        // −expm1(−x)/x, x = dt/θ: the hold's weight (θ/dt)(1 − e^{−dt/θ})
        const double hold = -std::expm1(-dt / lag_time_) * lag_time_ / dt;
        new_weight_ = 1.0 - hold;
        old_weight_ = hold - decay_;
        delay_steps_ = delay_ / dt;
    }
    double delay_, lag_time_;
    double dt_ = 0.0;
    double decay_ = 0.0;      ///< e = e^{−dt/θ} [-]
    double new_weight_ = 0.0; ///< 1 − h, the weight of u_n [-]
    double old_weight_ = 0.0; ///< h − e, the weight of u_{n−1} [-]
    double delay_steps_ = 0.0;
    std::array<double, lag_stages> stage_{};
    double last_input_ = 0.0; ///< the first stage's previous input u_{n−1}
    std::vector<double> history_;
};

/// q(x) = (1 − e^{−x})/x: for x ≤ 0.1 (the step keeps x = Z dt/M ≤ dt/τ_b ≤ 1/20) its
/// Taylor series Σ (−x)^k/(k+1)! to k = 8, truncated below 3e-16 relative; else exactly.
/// The series by Estrin's scheme (pairs, then powers x², x⁴): 4 dependent multiply-adds
/// where Horner's takes 8 (q is on the step's critical path); within 4e-16 of the closed
/// form (tests/core/test_wave_column.cpp).
inline double relaxation_weight(double x) {
    if (!(x <= 0.1))
        return -std::expm1(-x) / x;
    const double x2 = x * x, x4 = x2 * x2;
    const double p01 = 1.0 - x * (1.0 / 2.0), p23 = 1.0 / 6.0 - x * (1.0 / 24.0);
    const double p45 = 1.0 / 120.0 - x * (1.0 / 720.0), p67 = 1.0 / 5040.0 - x * (1.0 / 40320.0);
    const double p03 = p01 + x2 * p23, p47 = p45 + x2 * p67;
    return p03 + x4 * (p47 + x4 * (1.0 / 362880.0));
}

/// The returning wave's share φ(b, s) of core::returning_share, looked up inline (the
/// slab models' steps): the table of φ(u = b/s) of the dimension (transmitted_force.cpp
/// builds it once), linear between its points; beyond its last point the edge loss
/// (3D, 2/(√(2π) u)) or the closed form (2D). The same numbers as returning_share.
class ReturnShare {
  public:
    explicit ReturnShare(Dimension dim); // transmitted_force.cpp: finds the table
    /// φ for the footprint's half-width (3D: radius) b [m] and the spread's sd s [m] [-].
    double operator()(double b, double s) const {
        if (b <= 0.0)
            return 0.0;
        if (s <= 0.0)
            return 1.0;
        return of(b / s);
    }
    /// φ(u), u = b/s ≥ 0 [-].
    double of(double u) const {
        if (u >= table_max)
            return beyond_table(u);
        const double pos = u * scale_;
        const int k = std::min(static_cast<int>(pos), last_interval_);
        const double f = pos - k;
        return (1.0 - f) * values_[k] + f * values_[k + 1];
    }
    static constexpr double table_max = 12.0; ///< the tables' last u [-]

  private:
    double beyond_table(double u) const {
        if (strip_)
            return strip_share_beyond(u);
        return std::max(0.0, 1.0 - 2.0 / (std::sqrt(2.0 * units::pi) * u));
    }
    static double strip_share_beyond(double u); // the 2D closed form (transmitted_force.cpp)
    const double* values_ = nullptr;
    double scale_ = 0.0;    ///< (points − 1)/table_max [-]
    int last_interval_ = 0; ///< points − 2
    bool strip_ = false;    ///< 2D (the strip's closed form beyond the table)
};

/// A step index as a double: through a signed integer, one instruction (the same value as
/// from the unsigned index: a run has at most max_steps steps, far below 2^53).
inline double step_position(std::size_t n) {
    return static_cast<double>(static_cast<std::ptrdiff_t>(n));
}

/// The travel kernel's shape: a delay d and `lag_stages` first-order lags θ (an Erlang
/// distribution) with mean d + n θ = τ and standard deviation √n θ = κ τ (docs/model.md).
struct KernelShape {
    double lag_time = 0.0; ///< θ [s]
    double delay = 0.0;    ///< d [s]
};

inline KernelShape kernel_shape(double travel_time, double dispersion) {
    const double n = static_cast<double>(lag_stages);
    KernelShape s;
    s.lag_time = dispersion * travel_time / std::sqrt(n);
    s.delay = travel_time - n * s.lag_time;
    return s;
}

} // namespace rockshed::core::wave_detail
