#include "rockshed/dem/guards.hpp"

#include "message_text.hpp"
#include "rockshed/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rockshed::dem {

using detail::num;

PhysicsGuard::PhysicsGuard(const World& w, GuardLimits limits) : limits_(limits) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, bottom = lo, d_max = 0.0;
    for (std::uint32_t b = 0; b < w.body_count(); ++b) {
        const std::uint32_t d0 = w.body_first_disc(b);
        for (std::uint32_t d = d0; d < d0 + w.body_disc_count(b); ++d)
            d_max = std::max(d_max, 2.0 * w.disc_radius(d));
        if (w.body_motion(b) == Motion::Kinematic)
            energy_source_ = true;
        if (w.body_motion(b) == Motion::Free)
            continue;
        const BodyState s = w.body_state(b);
        lo = std::min(lo, s.x);
        hi = std::max(hi, s.x);
        bottom = std::min(bottom, s.y);
        has_box_ = true;
    }
    x_lo_ = lo;
    x_hi_ = hi;
    y_lo_ = bottom;
    margin_ = limits_.box_margin_diameters * d_max;
    energy0_ = energy(w);
}

// Σ over free bodies of m v²/2 + m g (y − floor), the floor below the box's lowest
// fixed body by the margin [J per metre of depth].
double PhysicsGuard::energy(const World& w) const {
    const WorldSettings& ws = w.settings();
    const double floor = has_box_ ? y_lo_ - margin_ : 0.0;
    double e = 0.0;
    for (std::uint32_t b = 0; b < w.body_count(); ++b) {
        if (w.body_motion(b) != Motion::Free)
            continue;
        const BodyState s = w.body_state(b);
        const double m = w.body_mass(b);
        e += 0.5 * m * (s.vx * s.vx + s.vy * s.vy) - m * ws.gravity_y * (s.y - floor) -
             m * ws.gravity_x * s.x;
    }
    return e;
}

std::string likely_causes(const World& w) {
    const WorldSettings& s = w.settings();
    return "likely causes: normal_stiffness k_n = " + num(s.material.normal_stiffness, 3) +
           " N/m too low for the weight of the grains or the block (their density or mass), "
           "or time_step = " +
           num(s.time_step, 3) + " s too large (stable limit " + num(w.stable_time_step(), 3) +
           " s); docs/dem.md \"Physics guards\"";
}

void PhysicsGuard::check(const World& w, const std::string& stage) const {
    const WorldStats& st = w.stats();
    if (!(st.max_overlap_ratio <= limits_.max_overlap_ratio))
        throw ComputationError(stage + ": an overlap reached " + num(st.max_overlap_ratio, 4) +
                               " x the smaller radius at t = " + num(st.max_overlap_ratio_time, 4) +
                               " s (limit " + num(limits_.max_overlap_ratio) +
                               ", past crossed centres): not a physical result; " +
                               likely_causes(w));
    if (!energy_source_ && energy0_ > 0.0) {
        const double e = energy(w);
        if (!(e <= limits_.max_energy_growth * energy0_))
            throw ComputationError(
                stage + ": the energy of the free bodies grew from " + num(energy0_, 4) + " to " +
                num(e, 4) + " J/m at t = " + num(w.time(), 4) + " s without a source (limit " +
                num(limits_.max_energy_growth) + " x): not a physical result; " + likely_causes(w));
    }
    if (!has_box_)
        return;
    for (std::uint32_t b = 0; b < w.body_count(); ++b) {
        if (w.body_motion(b) != Motion::Free)
            continue;
        const BodyState s = w.body_state(b);
        const bool below = s.y < y_lo_ - margin_;
        const bool outside = s.x < x_lo_ - margin_ || s.x > x_hi_ + margin_;
        if (below || outside || !std::isfinite(s.x) || !std::isfinite(s.y))
            throw ComputationError(stage + ": a body left the box (" +
                                   (below ? "through the base" : "through a side wall") +
                                   ": centre at x = " + num(s.x, 4) + " m, y = " + num(s.y, 4) +
                                   " m, the box x in [" + num(x_lo_, 4) + ", " + num(x_hi_, 4) +
                                   "] m above y = " + num(y_lo_, 4) +
                                   " m) at t = " + num(w.time(), 4) +
                                   " s: not a physical result; " + likely_causes(w));
    }
}

} // namespace rockshed::dem
