// p(r, t) on the slab from a finite-cushion run (include/rockshed/core/slab_pressure.hpp).
#include "rockshed/core/slab_pressure.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/transmitted_force.hpp"
#include "rockshed/core/units.hpp"

#include <algorithm>
#include <cmath>

namespace rockshed::core {

namespace {

// The footprint's half-width (2D) or radius (3D) of a projected area A' [m].
double footprint(double projected_area, Dimension dim) {
    const double a = std::max(projected_area, 0.0);
    return dim == Dimension::Plane2D ? 0.5 * a : std::sqrt(a / units::pi);
}

// The run's sample at time t, linear between samples (the waveform is ascending in t).
FiniteCushionSample sample_at(const std::vector<FiniteCushionSample>& w, double t) {
    const auto it = std::lower_bound(
        w.begin(), w.end(), t, [](const FiniteCushionSample& s, double x) { return s.time < x; });
    if (it == w.begin())
        return w.front();
    if (it == w.end())
        return w.back();
    const FiniteCushionSample &a = *(it - 1), &b = *it;
    const double f = b.time > a.time ? (t - a.time) / (b.time - a.time) : 1.0;
    FiniteCushionSample s = a;
    s.time = t;
    s.transmitted_force = a.transmitted_force + f * (b.transmitted_force - a.transmitted_force);
    s.penetration = a.penetration + f * (b.penetration - a.penetration);
    return s;
}

// One row of p over the radii for the force F at penetration S (spread depth `depth`).
void add_row(SlabPressureHistory& h, const ImpactModel& m, double tan_beta, double t, double F,
             double S, double depth, bool bound) {
    const Dimension dim = m.block.dimension;
    const double b =
        footprint(m.block.profile.at(std::min(S, m.thickness), dim).projected_area, dim);
    const double sd = std::max(depth, 0.0) * tan_beta;
    h.times.push_back(t);
    h.force.push_back(F);
    h.bound.push_back(bound);
    if (b <= 0.0 && sd <= 0.0) { // the first contact of a convex block: a point load
        for (std::size_t j = 0; j < h.radii.size(); ++j)
            h.pressure.push_back(0.0);
        return;
    }
    const LoadSpread sp = load_spread(b, sd, F, dim); // transmitted_force.hpp
    for (const double r : h.radii)
        h.pressure.push_back(slab_pressure(sp, F, r, dim));
}

} // namespace

std::vector<double> slab_pressure_radii(const ImpactModel& m, const FiniteCushionConstants& k,
                                        std::size_t count) {
    if (count < 2)
        throw ParameterError("radii", "at least 2 points");
    const Dimension dim = m.block.dimension;
    const double r_max = footprint(m.block.profile.max_projected_area(dim), dim) +
                         3.0 * m.thickness * std::tan(k.spread_angle);
    std::vector<double> r(count);
    for (std::size_t i = 0; i < count; ++i)
        r[i] = r_max * static_cast<double>(i) / static_cast<double>(count - 1);
    return r;
}

SlabPressureHistory slab_pressure_history(const ImpactModel& m, const FiniteCushionConstants& k,
                                          const FiniteCushionResult& r,
                                          const std::vector<double>& radii, double interval) {
    if (r.waveform.size() < 2)
        throw ParameterError("waveform", "the run must keep its waveform (keep_waveform)");
    if (!(interval > 0.0) || !std::isfinite(interval))
        throw ParameterError("interval", "> 0 s");
    if (radii.empty() || radii.front() < 0.0 || !std::is_sorted(radii.begin(), radii.end()) ||
        !std::all_of(radii.begin(), radii.end(), [](double x) { return std::isfinite(x); }))
        throw ParameterError("radii", "finite, ascending, from r >= 0");
    const double t_end = r.waveform.back().time;
    const double steps = std::floor(t_end / interval);
    if (!(steps < 1e6))
        throw ParameterError("interval",
                             "at most 1e6 times over the run (" + std::to_string(t_end) + " s)");
    const double tan_beta = std::tan(k.spread_angle);
    SlabPressureHistory h;
    h.radii = radii;
    for (std::size_t i = 0; i <= static_cast<std::size_t>(steps); ++i) {
        const FiniteCushionSample s = sample_at(r.waveform, interval * static_cast<double>(i));
        add_row(h, m, tan_beta, s.time, s.transmitted_force, s.penetration,
                m.thickness - std::min(s.penetration, m.thickness), false);
    }
    if (r.regime == CushionRegime::ReachesSlab) // the bound at the entry, spread over h_c
        add_row(h, m, tan_beta, std::max(r.time_to_peak_transmitted, h.times.back()),
                r.peak_transmitted_force, m.thickness, r.compacted_thickness, true);
    return h;
}

} // namespace rockshed::core
