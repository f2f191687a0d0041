#pragma once
// Fixtures of the Monte Carlo's tests (tests/core/test_uncertainty*.cpp): empirical cdfs
// and their sampling error, draws of a distribution, the flat block without gravity.
#include "model_fixtures.hpp"
#include "rockshed/core/uncertainty.hpp"

#include <cmath>
#include <vector>

namespace rockshed::test {

// Fraction of `values` at or below x.
inline double fraction_below(const std::vector<double>& values, double x) {
    std::size_t k = 0;
    for (const double v : values)
        k += v <= x ? 1 : 0;
    return static_cast<double>(k) / static_cast<double>(values.size());
}

// 4 standard errors of an empirical cdf at probability p: the count below the true
// quantile is Binomial(n, p).
inline double cdf_tolerance(double p, std::size_t n) {
    return 4.0 * std::sqrt(p * (1.0 - p) / static_cast<double>(n));
}

inline std::vector<double> draws(const core::Distribution& d, std::size_t n, std::uint64_t seed) {
    std::vector<double> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        core::SampleStream rng(seed, i);
        out[i] = d.sample(rng);
    }
    return out;
}

// The flat block without gravity: F(0) = ρ Vσ v0 D is the peak (v only decreases), and
// v(S) = v0 − ρ Vσ D S / M ends the wave (F = 1 % of the peak) at S = 0.99 M v0 /(ρ Vσ D).
inline core::ImpactModel flat_without_gravity() {
    core::ImpactModel m = paper_scene(core::BlockProfile::flat(1.0, 0.0), false);
    m.thickness = 0.0;
    return m;
}

inline core::ShapeParameters flat_shape() {
    core::ShapeParameters s;
    s.kind = core::ShapeKind::Flat;
    s.diameter = 1.0;
    return s;
}

} // namespace rockshed::test
