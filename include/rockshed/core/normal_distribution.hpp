#pragma once
// The standard normal distribution: Φ, ϕ and ∫Φ, in one place for the Monte Carlo
// (uncertainty) and the load spread over the slab (transmitted_force).

#include "rockshed/core/units.hpp"

#include <cmath>

namespace rockshed::core {

/// Φ(x) = ½ erfc(−x/√2), the standard normal distribution function.
inline double normal_cdf(double x) {
    return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

/// ϕ(x) = e^{−x²/2}/√(2π), the standard normal density.
inline double normal_pdf(double x) {
    return std::exp(-0.5 * x * x) / std::sqrt(2.0 * units::pi);
}

/// ∫Φ(x) dx = x Φ(x) + ϕ(x) (the antiderivative of Φ, zero at −∞).
inline double normal_cdf_integral(double x) {
    return x * normal_cdf(x) + normal_pdf(x);
}

} // namespace rockshed::core
