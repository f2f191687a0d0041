// The distributions of the Monte Carlo's inputs, the density measure and the wave-speed
// regression's draw (include/rockshed/core/uncertainty.hpp).
#include "rockshed/core/error.hpp"
#include "rockshed/core/uncertainty.hpp"
#include "uncertainty_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace rockshed::core {

using uncertainty_detail::num;

Distribution Distribution::normal(double mean, double stddev) {
    if (!std::isfinite(mean))
        throw ParameterError("mean", "must be finite (got " + num(mean) + ")");
    if (!(stddev >= 0.0) || !std::isfinite(stddev))
        throw ParameterError("std", "must be >= 0 (got " + num(stddev) + ")");
    Distribution d;
    d.kind = DistributionKind::Normal;
    d.location = mean;
    d.scale = stddev;
    return d;
}

Distribution Distribution::lognormal(double mean, double stddev) {
    if (!(mean > 0.0) || !std::isfinite(mean))
        throw ParameterError("mean", "a lognormal needs a mean > 0 (got " + num(mean) + ")");
    if (!(stddev >= 0.0) || !std::isfinite(stddev))
        throw ParameterError("std", "must be >= 0 (got " + num(stddev) + ")");
    const double cv = stddev / mean;
    const double s2 = std::log1p(cv * cv);
    Distribution d;
    d.kind = DistributionKind::LogNormal;
    d.location = std::log(mean) - 0.5 * s2;
    d.scale = std::sqrt(s2);
    return d;
}

Distribution Distribution::uniform(double low, double high) {
    if (!std::isfinite(low) || !std::isfinite(high) || !(high > low))
        throw ParameterError("high", "a uniform needs finite low < high (got [" + num(low) + ", " +
                                         num(high) + "])");
    Distribution d;
    d.kind = DistributionKind::Uniform;
    d.low = low;
    d.high = high;
    return d;
}

Distribution Distribution::student_t(double location, double scale, int dof) {
    if (!std::isfinite(location))
        throw ParameterError("mean", "must be finite (got " + num(location) + ")");
    if (!(scale >= 0.0) || !std::isfinite(scale))
        throw ParameterError("scale", "must be >= 0 (got " + num(scale) + ")");
    if (dof < 1)
        throw ParameterError("dof", "Student's t needs >= 1 degree of freedom (got " +
                                        std::to_string(dof) + ")");
    Distribution d;
    d.kind = DistributionKind::StudentT;
    d.location = location;
    d.scale = scale;
    d.dof = dof;
    return d;
}

double Distribution::sample(SampleStream& rng) const {
    switch (kind) {
    case DistributionKind::Normal:
        return location + scale * rng.standard_normal();
    case DistributionKind::LogNormal:
        return std::exp(location + scale * rng.standard_normal());
    case DistributionKind::Uniform:
        return low + (high - low) * rng.uniform();
    case DistributionKind::StudentT: {
        // Bailey's polar method: (u, v) uniform in the unit disc, w = u² + v²;
        // T = u · sqrt(ν (w^(−2/ν) − 1) / w) is exactly t-distributed with ν dof.
        const double nu = static_cast<double>(dof);
        for (;;) {
            const double u = 2.0 * rng.uniform() - 1.0;
            const double v = 2.0 * rng.uniform() - 1.0;
            const double w = u * u + v * v;
            if (w > 1.0 || w <= 0.0)
                continue;
            const double t = u * std::sqrt(nu * (std::pow(w, -2.0 / nu) - 1.0) / w);
            return location + scale * t;
        }
    }
    }
    return location;
}

double Distribution::from_normal(double y) const {
    // Φ(y) kept inside the open interval the inverse cdfs need.
    auto u = [&] { return std::clamp(normal_cdf(y), 0x1.0p-53, 1.0 - 0x1.0p-53); };
    switch (kind) {
    case DistributionKind::Normal:
        return location + scale * y;
    case DistributionKind::LogNormal:
        return std::exp(location + scale * y);
    case DistributionKind::Uniform:
        return low + (high - low) * u();
    case DistributionKind::StudentT:
        return location + scale * student_t_quantile(u(), static_cast<double>(dof));
    }
    return location;
}

double Distribution::mean() const {
    switch (kind) {
    case DistributionKind::Normal:
        return location;
    case DistributionKind::LogNormal:
        return std::exp(location + 0.5 * scale * scale);
    case DistributionKind::Uniform:
        return 0.5 * (low + high);
    case DistributionKind::StudentT:
        if (dof <= 1)
            throw ParameterError("dof", "Student's t with 1 degree of freedom has no mean");
        return location;
    }
    return location;
}

double Distribution::stddev() const {
    switch (kind) {
    case DistributionKind::Normal:
        return scale;
    case DistributionKind::LogNormal: {
        const double s2 = scale * scale;
        return std::exp(location + 0.5 * s2) * std::sqrt(std::expm1(s2));
    }
    case DistributionKind::Uniform:
        return (high - low) / std::sqrt(12.0);
    case DistributionKind::StudentT:
        if (dof <= 2)
            throw ParameterError("dof",
                                 "Student's t with <= 2 degrees of freedom has no finite variance");
        return scale * std::sqrt(static_cast<double>(dof) / static_cast<double>(dof - 2));
    }
    return scale;
}

double Distribution::quantile(double p) const {
    if (!(p > 0.0 && p < 1.0))
        throw ParameterError("p", "a quantile needs p in (0, 1) (got " + num(p) + ")");
    switch (kind) {
    case DistributionKind::Normal:
        return location + scale * normal_quantile(p);
    case DistributionKind::LogNormal:
        return std::exp(location + scale * normal_quantile(p));
    case DistributionKind::Uniform:
        return low + (high - low) * p;
    case DistributionKind::StudentT:
        return location + scale * student_t_quantile(p, static_cast<double>(dof));
    }
    return location;
}

double DensityMeasure::at(double density) const {
    if (kind == Kind::Dc)
        return 100.0 * density / max_dry_density;   // Dc = ρ/ρ_max
    const double e = grain_density / density - 1.0; // e = ρ_s/ρ − 1
    return 100.0 * (max_void_ratio - e) / (max_void_ratio - min_void_ratio);
}

double DensityMeasure::max_density() const {
    return kind == Kind::Dc ? max_dry_density : grain_density / (1.0 + min_void_ratio);
}

double WaveSpeedRegressionInput::sample(SampleStream& rng, double& x_out) const {
    const double x = predictor_distribution ? predictor_distribution->sample(rng) : predictor;
    x_out = x;
    return sample_at(rng, x);
}

double WaveSpeedRegressionInput::sample_at(SampleStream& rng, double x) const {
    const double n = static_cast<double>(fit.n);
    const double dx = x - fit.x_mean;
    const double se = fit.residual_se * std::sqrt(1.0 + 1.0 / n + dx * dx / fit.sxx);
    double e = 0.0;
    switch (scatter) {
    case Scatter::None:
        break;
    case Scatter::Normal:
        e = rng.standard_normal();
        break;
    case Scatter::StudentT:
        e = Distribution::student_t(0.0, 1.0, static_cast<int>(fit.degrees_of_freedom()))
                .sample(rng);
        break;
    }
    return fit.at(x) + se * e;
}
} // namespace rockshed::core
