#include "rockshed/core/uncertainty.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/hash.hpp"
#include "rockshed/core/parallel.hpp"
#include "rockshed/core/units.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace rockshed::core {

namespace {

std::string num(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return buf;
}

// Horner on ascending coefficients c[0] + c[1] x + … + c[7] x⁷.
double horner(const std::array<double, 8>& c, double x) {
    double acc = c[7];
    for (int k = 6; k >= 0; --k)
        acc = acc * x + c[static_cast<std::size_t>(k)];
    return acc;
}

// AS241 (PPND16) coefficients, Wichura 1988, ascending powers.
constexpr std::array<double, 8> as241_a{3.3871328727963666080e0,  1.3314166789178437745e+2,
                                        1.9715909503065514427e+3, 1.3731693765509461125e+4,
                                        4.5921953931549871457e+4, 6.7265770927008700853e+4,
                                        3.3430575583588128105e+4, 2.5090809287301226727e+3};
constexpr std::array<double, 8> as241_b{1.0,
                                        4.2313330701600911252e+1,
                                        6.8718700749205790830e+2,
                                        5.3941960214247511077e+3,
                                        2.1213794301586595867e+4,
                                        3.9307895800092710610e+4,
                                        2.8729085735721942674e+4,
                                        5.2264952788528545610e+3};
constexpr std::array<double, 8> as241_c{1.42343711074968357734e0,  4.63033784615654529590e0,
                                        5.76949722146069140550e0,  3.64784832476320460504e0,
                                        1.27045825245236838258e0,  2.41780725177450611770e-1,
                                        2.27238449892691845833e-2, 7.74545014278341407640e-4};
constexpr std::array<double, 8> as241_d{1.0,
                                        2.05319162663775882187e0,
                                        1.67638483018380384940e0,
                                        6.89767334985100004550e-1,
                                        1.48103976427480074590e-1,
                                        1.51986665636164571966e-2,
                                        5.47593808499534494600e-4,
                                        1.05075007164441684324e-9};
constexpr std::array<double, 8> as241_e{6.65790464350110377720e0,  5.46378491116411436990e0,
                                        1.78482653991729133580e0,  2.96560571828504891230e-1,
                                        2.65321895265761230930e-2, 1.24266094738807843860e-3,
                                        2.71155556874348757815e-5, 2.01033439929228813265e-7};
constexpr std::array<double, 8> as241_f{1.0,
                                        5.99832206555887937690e-1,
                                        1.36929880922735805310e-1,
                                        1.48753612908506148525e-2,
                                        7.86869131145613259100e-4,
                                        1.84631831751005468180e-5,
                                        1.42151175831644588870e-7,
                                        2.04426310338993978564e-15};

// Ranks (1-based) l and u of the order statistics with P(l <= B <= u-1) >= confidence,
// B ~ Binomial(n, p), equal tails: l the largest with P(B <= l-1) <= α, u the smallest
// with P(B >= u) <= α, α = (1 - confidence)/2. The pmf is summed in log space over a
// window of ±12 standard deviations (the mass outside is below 1e-30).
struct Ranks {
    std::size_t low = 0, high = 0;
};

Ranks binomial_ranks(std::size_t n, double p, double confidence) {
    const double alpha = 0.5 * (1.0 - confidence);
    const double nd = static_cast<double>(n);
    const double sd = std::sqrt(nd * p * (1.0 - p));
    const double lo_d = std::max(0.0, std::floor(nd * p - 12.0 * sd - 10.0));
    const double hi_d = std::min(nd, std::ceil(nd * p + 12.0 * sd + 10.0));
    const auto k0 = static_cast<std::size_t>(lo_d);
    const auto k1 = static_cast<std::size_t>(hi_d);
    const double log_n_fact = std::lgamma(nd + 1.0);
    const double lp = std::log(p), lq = std::log1p(-p);
    std::vector<double> pmf(k1 - k0 + 1);
    for (std::size_t k = k0; k <= k1; ++k) {
        const double kd = static_cast<double>(k);
        pmf[k - k0] = std::exp(log_n_fact - std::lgamma(kd + 1.0) - std::lgamma(nd - kd + 1.0) +
                               kd * lp + (nd - kd) * lq);
    }
    const std::string what = "too few samples (" + std::to_string(n) + ") for a " +
                             num(100.0 * confidence) + " % interval of the " + num(100.0 * p) +
                             " % quantile";
    // Lower rank: cumulative from the left.
    double below = 0.0; // P(B <= k)
    std::size_t l = 0;
    for (std::size_t k = k0; k <= k1; ++k) {
        below += pmf[k - k0];
        if (below <= alpha)
            l = k + 1; // P(B <= (k+1) - 1) <= alpha
        else
            break;
    }
    if (l == 0)
        throw ParameterError("samples", what);
    // Upper rank: cumulative from the right.
    double above = 0.0; // P(B >= k)
    std::size_t u = 0;
    for (std::size_t k = k1; k >= k0 && k >= 1; --k) {
        above += pmf[k - k0];
        if (above <= alpha)
            u = k;
        else
            break;
        if (k == k0)
            break;
    }
    if (u == 0 || u > n)
        throw ParameterError("samples", what);
    return {l, u};
}

constexpr int max_attempts = 1000; // redraws of one input before the sample is an error

} // namespace

std::uint64_t splitmix64_mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

std::uint64_t splitmix64_next(std::uint64_t& state) {
    state += 0x9E3779B97F4A7C15ULL;
    return splitmix64_mix(state);
}

// The start of sample i's sequence: the seed and the index mixed separately, so that
// neighbouring indices (and neighbouring seeds) start far apart in the state space.
SampleStream::SampleStream(std::uint64_t seed, std::uint64_t sample_index)
    : state_(splitmix64_mix(seed ^ 0x6A09E667F3BCC909ULL) ^
             splitmix64_mix(sample_index + 0xBB67AE8584CAA73BULL)) {}

double SampleStream::uniform() {
    const std::uint64_t u = next_u64() >> 11; // 53 bits
    return (static_cast<double>(u) + 0.5) * 0x1.0p-53;
}

double SampleStream::standard_normal() {
    return normal_quantile(uniform());
}

double normal_quantile(double p) {
    if (!(p > 0.0 && p < 1.0))
        throw ParameterError("p", "the normal quantile needs p in (0, 1) (got " + num(p) + ")");
    const double q = p - 0.5;
    if (std::fabs(q) <= 0.425) {
        const double r = 0.180625 - q * q;
        return q * horner(as241_a, r) / horner(as241_b, r);
    }
    double r = std::sqrt(-std::log(q < 0.0 ? p : 1.0 - p));
    double z = 0.0;
    if (r <= 5.0) {
        r -= 1.6;
        z = horner(as241_c, r) / horner(as241_d, r);
    } else {
        r -= 5.0;
        z = horner(as241_e, r) / horner(as241_f, r);
    }
    return q < 0.0 ? -z : z;
}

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

std::vector<double> correlation_cholesky(const std::vector<double>& matrix, std::size_t k) {
    if (k == 0 || matrix.size() != k * k)
        throw ParameterError("correlation", "needs a " + std::to_string(k) + " × " +
                                                std::to_string(k) + " matrix (got " +
                                                std::to_string(matrix.size()) + " entries)");
    Eigen::MatrixXd r(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k));
    for (std::size_t i = 0; i < k; ++i)
        for (std::size_t j = 0; j < k; ++j) {
            const double x = matrix[i * k + j];
            const std::string at =
                "entry (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ") = " + num(x);
            if (!std::isfinite(x) || std::fabs(x) > 1.0)
                throw ParameterError("correlation", at + " is not a correlation in [−1, 1]");
            if (i == j && x != 1.0)
                throw ParameterError("correlation", at + ": the diagonal must be 1");
            if (x != matrix[j * k + i])
                throw ParameterError("correlation",
                                     at + " differs from entry (" + std::to_string(j + 1) + ", " +
                                         std::to_string(i + 1) + "): the matrix must be symmetric");
            r(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = x;
        }
    const Eigen::LLT<Eigen::MatrixXd> llt(r);
    const Eigen::MatrixXd l = llt.matrixL();
    // LLT reports a non-positive pivot; a pivot at rounding level is a singular matrix too.
    bool definite = llt.info() == Eigen::Success;
    for (Eigen::Index i = 0; definite && i < l.rows(); ++i)
        definite = l(i, i) > 1e-8;
    if (!definite)
        throw ParameterError("correlation", "is not positive definite (no Cholesky factor): the "
                                            "correlations contradict each other");
    std::vector<double> out(k * k, 0.0);
    for (std::size_t i = 0; i < k; ++i)
        for (std::size_t j = 0; j <= i; ++j)
            out[i * k + j] = l(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    return out;
}

namespace {

// Before sorting (a NaN breaks the order).
void require_finite(const std::vector<double>& v) {
    for (const double x : v)
        if (!std::isfinite(x))
            throw ComputationError("a Monte Carlo sample is not finite; no statistics are given");
}

// Count, mean, std and their standard errors, min, max, kurtosis of a sorted sample (at
// least 2 finite values).
SampleStatistics moments(const std::vector<double>& v, double confidence) {
    const std::size_t n = v.size();
    if (n < 2)
        throw ParameterError("samples",
                             "statistics need at least 2 samples (got " + std::to_string(n) + ")");
    if (!(confidence > 0.0 && confidence < 1.0))
        throw ParameterError("confidence", "must be in (0, 1) (got " + num(confidence) + ")");
    SampleStatistics s;
    s.count = n;
    s.min = v.front();
    s.max = v.back();
    const double nd = static_cast<double>(n);
    // Two passes (mean, then central moments), Neumaier-compensated sums.
    auto compensated = [&](auto term) {
        double sum = 0.0, c = 0.0;
        for (const double x : v) {
            const double t = term(x);
            const double y = sum + t;
            c += std::fabs(sum) >= std::fabs(t) ? (sum - y) + t : (t - y) + sum;
            sum = y;
        }
        return sum + c;
    };
    s.mean = compensated([](double x) { return x; }) / nd;
    const double m2 = compensated([&](double x) { return (x - s.mean) * (x - s.mean); }) / nd;
    const double m4 = compensated([&](double x) {
                          const double d = (x - s.mean) * (x - s.mean);
                          return d * d;
                      }) /
                      nd;
    const double var = m2 * nd / (nd - 1.0);
    s.stddev = std::sqrt(var);
    s.mean_standard_error = s.stddev / std::sqrt(nd);
    if (m2 > 0.0) {
        s.kurtosis = m4 / (m2 * m2);
        s.heavy_tailed = s.kurtosis > heavy_tail_kurtosis;
    }
    if (s.stddev > 0.0 && n > 3) {
        const double var_of_var = (m4 - var * var * (nd - 3.0) / (nd - 1.0)) / nd;
        s.stddev_standard_error = std::sqrt(std::max(var_of_var, 0.0)) / (2.0 * s.stddev);
    }
    return s;
}

// The p-quantiles of a sorted sample whose top `exceeding` values stand for samples above
// every number (+∞): each estimate and interval end that ranks there is flagged.
void add_quantiles(SampleStatistics& s, const std::vector<double>& v, std::size_t exceeding,
                   const std::vector<double>& probabilities, double confidence) {
    const std::size_t n = v.size() + exceeding;
    const double nd = static_cast<double>(n);
    const std::size_t finite = v.size();
    auto at = [&](std::size_t i) { return v[i]; }; // i < finite
    for (const double p : probabilities) {
        if (!(p > 0.0 && p < 1.0))
            throw ParameterError("probabilities",
                                 "a quantile needs p in (0, 1) (got " + num(p) + ")");
        QuantileEstimate q;
        q.probability = p;
        const double h = (nd - 1.0) * p;
        const auto i = static_cast<std::size_t>(std::floor(h));
        const double frac = h - static_cast<double>(i);
        const std::size_t top = frac > 0.0 && i + 1 < n ? i + 1 : i; // the highest rank used
        if (top >= finite)
            q.exceeded = true;
        else if (exceeding == 0) // as before the exceedances: the same bits
            q.value = i + 1 < n ? at(i) + frac * (at(i + 1) - at(i)) : at(n - 1);
        else
            q.value = top == i ? at(i) : at(i) + frac * (at(i + 1) - at(i));
        if (exceeding == 0 && s.max == s.min) {
            q.low = q.high = s.min; // a constant sample: no spread to bound
        } else {
            const Ranks r = binomial_ranks(n, p, confidence);
            q.low = r.low - 1 < finite ? at(r.low - 1) : s.max;
            q.high_exceeded = r.high - 1 >= finite;
            q.high = q.high_exceeded ? 0.0 : at(r.high - 1);
            if (r.low - 1 >= finite) // the whole interval above every number
                q.low = 0.0;
        }
        s.quantiles.push_back(q);
    }
}

} // namespace

SampleStatistics summarize_with_exceedances(std::vector<double> values, std::size_t exceeding,
                                            const std::vector<double>& probabilities,
                                            double confidence) {
    require_finite(values);
    std::sort(values.begin(), values.end());
    SampleStatistics s = moments(values, confidence);
    add_quantiles(s, values, exceeding, probabilities, confidence);
    return s;
}

SampleStatistics summarize(std::vector<double> v, const std::vector<double>& probabilities,
                           double confidence) {
    require_finite(v);
    std::sort(v.begin(), v.end());
    SampleStatistics s = moments(v, confidence);
    add_quantiles(s, v, 0, probabilities, confidence);
    return s;
}

ProbabilityEstimate wilson_interval(std::size_t count, std::size_t samples, double confidence) {
    if (samples == 0 || count > samples)
        throw ParameterError("samples", "a probability needs 0 <= count <= samples > 0 (got " +
                                            std::to_string(count) + " of " +
                                            std::to_string(samples) + ")");
    if (!(confidence > 0.0 && confidence < 1.0))
        throw ParameterError("confidence", "must be in (0, 1) (got " + num(confidence) + ")");
    const double n = static_cast<double>(samples);
    const double p = static_cast<double>(count) / n;
    const double z = normal_quantile(1.0 - 0.5 * (1.0 - confidence));
    const double z2n = z * z / n;
    // Wilson 1927: the p with |p̂ − p| = z sqrt(p(1 − p)/n), solved for p.
    const double centre = (p + 0.5 * z2n) / (1.0 + z2n);
    const double half = z / (1.0 + z2n) * std::sqrt(p * (1.0 - p) / n + 0.25 * z2n / n);
    ProbabilityEstimate e;
    e.count = count;
    e.samples = samples;
    e.value = p;
    // At p̂ = 0 (or 1) the bound is exactly 0 (1); rounding would leave 1e-19.
    e.low = count == 0 ? 0.0 : std::max(0.0, centre - half);
    e.high = count == samples ? 1.0 : std::min(1.0, centre + half);
    return e;
}

namespace {

/// The uncertain inputs must be parameters of the shape, each given once, Vσ either
/// as a distribution or by the regression, and not both height and velocity.
void check_uncertain_inputs(const ShapeParameters& shape, const UncertaintyModel& inputs) {
    for (std::size_t a = 0; a < inputs.inputs.size(); ++a) {
        const StudyParameter pa = inputs.inputs[a].parameter;
        const auto& ea = study_parameter_entry(pa);
        if (!applies_to(pa, shape.kind))
            throw ParameterError(std::string(ea.keyword),
                                 "is not a parameter of shape \"" +
                                     std::string(shape_entry(shape.kind).keyword) + "\"");
        if (pa == StudyParameter::WaveSpeed && inputs.wave_speed_regression)
            throw ParameterError("wave_speed",
                                 "is given both as a distribution and by the regression");
        for (std::size_t b = a + 1; b < inputs.inputs.size(); ++b) {
            const StudyParameter pb = inputs.inputs[b].parameter;
            if (pb == pa)
                throw ParameterError(std::string(ea.keyword), "is given twice");
            const bool vh = (pa == StudyParameter::Height && pb == StudyParameter::Velocity) ||
                            (pa == StudyParameter::Velocity && pb == StudyParameter::Height);
            if (vh)
                throw ParameterError("velocity", "give height or velocity as uncertain, not both");
        }
    }
}

/// The finite cushion of one sample, peaks only (docs/model.md, "The finite cushion").
FiniteCushionOutput finite_cushion_output(const ImpactModel& model, const ImpactSummary& first_wave,
                                          const MonteCarloSettings& settings) {
    FiniteCushionSettings fs;
    fs.peak_only = true;
    fs.steps_per_travel = settings.finite_cushion_steps_per_travel;
    const FiniteCushionResult f = finite_cushion(model, first_wave, fs);
    return {f.peak_block_force, f.penetration, f.peak_transmitted_force, f.regime,
            f.within_validated_range};
}

/// One sample's outputs and what happened on the way.
struct SampleRun {
    SampleOutput output;
    std::uint32_t rejected = 0; ///< draws refused (outside the physical range) before the kept one
    std::uint32_t below_floor = 0; ///< Vσ draws at or below the floor, redrawn
    std::uint32_t above_limit = 0; ///< density draws above the density limit, redrawn
    bool reaches_slab = false;     ///< the block reaches the slab: no F_t
};

/// The Gaussian copula of the correlated inputs: their positions in the inputs and the
/// Cholesky factor of their correlation.
struct Copula {
    std::vector<std::size_t> index; ///< into UncertaintyModel::inputs, in the matrix's order
    std::vector<double> lower;      ///< L, row-major k × k
};

std::string no_draw(const StudyParameterEntry& e, std::size_t sample) {
    return "Monte Carlo sample " + std::to_string(sample) + ": no draw of " +
           std::string(e.keyword) + " within its physical range in " +
           std::to_string(max_attempts) + " attempts";
}

/// Whether a draw of `p` is kept: within its physical range (else counted in
/// `rejected`) and, for the density, at most `density_limit` (else in `above`).
bool keep_draw(StudyParameter p, double x, double density_limit, std::uint32_t& rejected,
               std::uint32_t& above) {
    const auto& e = study_parameter_entry(p);
    if (!e.contains(x / e.si_per_case_unit)) {
        ++rejected;
        return false;
    }
    if (p == StudyParameter::Density && x > density_limit) {
        ++above;
        return false;
    }
    return true;
}

/// A draw of `in` within its parameter's physical range (redrawn up to max_attempts).
double draw_in_range(const UncertainInput& in, SampleStream& rng, std::size_t sample,
                     std::uint32_t& rejected, double density_limit, std::uint32_t& above) {
    const auto& e = study_parameter_entry(in.parameter);
    for (int attempt = 0; attempt < max_attempts; ++attempt) {
        const double x = in.distribution.sample(rng);
        if (keep_draw(in.parameter, x, density_limit, rejected, above))
            return x;
    }
    throw ParameterError(std::string(e.keyword), no_draw(e, sample));
}

/// The correlated inputs of one sample into `values`: y = L z for standard normals z, each
/// input its distribution's value at y; the whole vector redrawn while one is refused.
void draw_correlated(const UncertaintyModel& inputs, const Copula& c, SampleStream& rng,
                     std::size_t sample, std::vector<ParameterValue>& values, SampleRun& run) {
    const std::size_t k = c.index.size();
    const double limit = inputs.density_limit.value_or(std::numeric_limits<double>::infinity());
    std::vector<double> z(k);
    for (int attempt = 0; attempt < max_attempts; ++attempt) {
        for (double& zj : z)
            zj = rng.standard_normal();
        bool kept = true;
        for (std::size_t a = 0; a < k && kept; ++a) {
            double y = 0.0;
            for (std::size_t b = 0; b <= a; ++b)
                y += c.lower[a * k + b] * z[b];
            const UncertainInput& in = inputs.inputs[c.index[a]];
            const double x = in.distribution.from_normal(y);
            kept = keep_draw(in.parameter, x, limit, run.rejected, run.above_limit);
            values[c.index[a]].value = x;
        }
        if (kept)
            return;
    }
    throw ParameterError("correlation", "Monte Carlo sample " + std::to_string(sample) +
                                            ": no draw of the correlated inputs within their "
                                            "physical ranges in " +
                                            std::to_string(max_attempts) + " attempts");
}

/// Every input of sample i, in input order: the correlated ones by the copula, the others
/// one by one.
std::vector<ParameterValue> draw_inputs(const UncertaintyModel& inputs, const Copula* copula,
                                        SampleStream& rng, std::size_t i, SampleRun& run) {
    const double limit = inputs.density_limit.value_or(std::numeric_limits<double>::infinity());
    std::vector<ParameterValue> values;
    values.reserve(inputs.inputs.size() + 1);
    for (const auto& in : inputs.inputs)
        values.push_back({in.parameter, 0.0});
    if (copula)
        draw_correlated(inputs, *copula, rng, i, values, run);
    for (std::size_t k = 0; k < inputs.inputs.size(); ++k)
        if (!copula ||
            std::find(copula->index.begin(), copula->index.end(), k) == copula->index.end())
            values[k].value =
                draw_in_range(inputs.inputs[k], rng, i, run.rejected, limit, run.above_limit);
    return values;
}

std::string floor_failure(std::size_t sample, double floor) {
    return "Monte Carlo sample " + std::to_string(sample) + ": no draw of Vσ above the floor " +
           num(floor) + " m/s in " + std::to_string(max_attempts) + " attempts";
}

/// A draw of Vσ from the regression (its predictor drawn first), redrawn while not above
/// the floor.
double draw_regression_wave_speed(const WaveSpeedRegressionInput& reg, SampleStream& rng,
                                  std::size_t sample, double floor, std::optional<double> x_given,
                                  SampleRun& run) {
    double vs = 0.0, x = 0.0;
    for (int attempt = 0;; ++attempt) {
        if (attempt == max_attempts)
            throw ParameterError("wave_speed", floor_failure(sample, floor));
        if (x_given) {
            x = *x_given;
            vs = reg.sample_at(rng, x);
        } else {
            vs = reg.sample(rng, x);
        }
        if (vs > floor && std::isfinite(vs)) {
            run.below_floor += static_cast<std::uint32_t>(attempt);
            break;
        }
    }
    run.output.predictor = x;
    run.output.extrapolated = x < reg.fit.x_min || x > reg.fit.x_max;
    return vs;
}

/// v0 of a sample: the last drawn height or velocity, else the case's.
double sample_impact_velocity(const ImpactModel& base, const std::vector<ParameterValue>& values) {
    double v0 = base.impact_velocity;
    for (const auto& pv : values) {
        if (pv.parameter == StudyParameter::Height)
            v0 = std::sqrt(2.0 * units::standard_gravity * pv.value); // as with_parameters
        else if (pv.parameter == StudyParameter::Velocity)
            v0 = pv.value;
    }
    return v0;
}

/// "mass = 2000 kg, height = 40 m": the drawn values in the case file's units.
std::string describe(const std::vector<ParameterValue>& values) {
    std::string s;
    for (const auto& pv : values) {
        const auto& e = study_parameter_entry(pv.parameter);
        s += (s.empty() ? "" : ", ") + std::string(e.keyword) + " = " +
             num(pv.value / e.si_per_case_unit) + " " + std::string(e.case_unit);
    }
    return s;
}

/// Sample `i`: its own random stream (seed, i), the draws in input order, then Vσ
/// above the floor (a plain Vσ input redrawn, or the regression), the model.
SampleRun run_sample(const ImpactModel& base, const ShapeParameters& shape,
                     const SolverSettings& solver, const UncertaintyModel& inputs,
                     const Copula* copula, const MonteCarloSettings& settings, std::size_t i) {
    SampleRun run;
    SampleStream rng(settings.seed, i);
    std::vector<ParameterValue> values = draw_inputs(inputs, copula, rng, i, run);
    // The model's front σ = ρ Vσ v runs ahead of the block only while Vσ > v (docs/studies.md).
    const double floor = std::max(sample_impact_velocity(base, values), inputs.wave_speed_floor);
    for (std::size_t k = 0; k < inputs.inputs.size(); ++k) {
        if (inputs.inputs[k].parameter != StudyParameter::WaveSpeed)
            continue;
        for (int attempt = 0; values[k].value <= floor; ++attempt) {
            if (attempt == max_attempts)
                throw ParameterError("wave_speed", floor_failure(i, floor));
            ++run.below_floor;
            values[k].value =
                draw_in_range(inputs.inputs[k], rng, i, run.rejected,
                              std::numeric_limits<double>::infinity(), run.above_limit);
        }
    }
    if (inputs.wave_speed_regression) {
        // A drawn density gives the density measure of a regression derived from it.
        const auto& reg = *inputs.wave_speed_regression;
        std::optional<double> x;
        for (const auto& pv : values)
            if (reg.from_density && pv.parameter == StudyParameter::Density)
                x = reg.from_density->at(pv.value);
        values.push_back(
            {StudyParameter::WaveSpeed, draw_regression_wave_speed(reg, rng, i, floor, x, run)});
    }
    ShapeParameters shape_i = shape; // with_parameters sets the drawn shape parameters here
    ImpactModel model;
    ImpactSummary r;
    std::optional<TransmissionResult> slab;
    ImpactModel finite_model; // the sample's (governing) block for the finite cushion
    std::optional<FiniteCushionOutput> finite;
    TransmissionSettings ts;
    ts.keep_waveform = false;
    ts.peak_only = true; // the statistics need the peak only
    ts.steps_per_travel = settings.transmission_steps_per_travel;
    try {
        model = with_parameters(base, shape_i, values, inputs.sizing);
        SolverSettings summary_only = solver; // a sample is a summary
        summary_only.keep_waveform = false;
        if (inputs.sizing.rule == BlockSizing::Rule::Envelope) {
            // Every posture at the sample's mass; the sample is the governing one.
            PostureEnvelope env =
                evaluate_envelope(model, inputs.sizing.rock_density, summary_only, ts);
            r = env.governing_posture().first_wave;
            slab = env.governing_posture().slab;
            finite_model = model;
            finite_model.block.profile = make_profile(env.governing_posture().shape);
        } else {
            r = simulate_impact(model, summary_only).summary;
            if (settings.transmitted_force)
                slab = slab_load(model, r, ts);
            finite_model = model;
        }
        if (settings.finite_cushion && finite_model.thickness > 0.0)
            finite = finite_cushion_output(finite_model, r, settings);
    } catch (const ParameterError& e) {
        throw ParameterError(e.key(), "Monte Carlo sample " + std::to_string(i) + " (" +
                                          describe(values) + "): " + e.what());
    } catch (const ComputationError& e) {
        throw ComputationError("Monte Carlo sample " + std::to_string(i) + " (" + describe(values) +
                               "): " + e.what());
    }
    SampleOutput& o = run.output;
    if (settings.transmitted_force && slab) {
        if (slab->valid)
            o.peak_transmitted_force = slab->peak_transmitted_force;
        else
            run.reaches_slab = true;
    }
    o.finite_cushion = finite;
    o.peak_force = r.peak_force;
    o.penetration = r.penetration_at_end;
    o.first_wave_duration = r.first_wave_duration;
    o.wave_speed = model.wave_speed;
    o.impact_velocity = model.impact_velocity;
    o.thickness = model.thickness;
    o.first_wave_complete = r.first_wave_complete;
    o.warned = !r.warnings.empty();
    if (settings.keep_samples)
        for (std::size_t k = 0; k < inputs.inputs.size(); ++k)
            o.inputs.push_back(values[k].value);
    return run;
}

/// The finite cushion's statistics and fingerprint over the samples that ran it.
void collect_finite_cushion(MonteCarloResult& res, const std::vector<SampleRun>& runs,
                            const MonteCarloSettings& settings) {
    std::vector<double> ff, pen, ft;
    FiniteCushionStatistics st;
    st.regime_counts.assign(cushion_regime_table().size(), 0);
    Fnv1a h;
    for (const SampleRun& run : runs) {
        if (!run.output.finite_cushion)
            continue;
        const FiniteCushionOutput& f = *run.output.finite_cushion;
        ff.push_back(f.peak_block_force), pen.push_back(f.penetration),
            ft.push_back(f.peak_transmitted_force);
        h.add(f.peak_block_force), h.add(f.penetration), h.add(f.peak_transmitted_force);
        ++st.regime_counts[static_cast<std::size_t>(f.regime)];
        st.outside_validated_range += !f.within_validated_range;
    }
    res.finite_cushion_fingerprint = h.value();
    if (ff.size() < 2)
        return;
    const std::size_t n = ff.size();
    st.p_reaches_slab =
        wilson_interval(st.regime_counts[static_cast<std::size_t>(CushionRegime::ReachesSlab)], n,
                        settings.confidence);
    st.peak_block_force = summarize(std::move(ff), settings.probabilities, settings.confidence);
    st.penetration = summarize(std::move(pen), settings.probabilities, settings.confidence);
    st.peak_transmitted_force =
        summarize(std::move(ft), settings.probabilities, settings.confidence);
    res.finite_cushion = std::move(st);
}

/// The counts, the fingerprint (in index order) and the statistics of the samples.
MonteCarloResult collect(std::vector<SampleRun> runs, const UncertaintyModel& inputs,
                         const MonteCarloSettings& settings) {
    const std::size_t n = runs.size();
    MonteCarloResult res;
    res.samples = n;
    res.seed = settings.seed;
    const auto* reg = inputs.wave_speed_regression ? &*inputs.wave_speed_regression : nullptr;
    res.extrapolation_allowed = reg && reg->allow_extrapolation;
    Fnv1a h;
    std::vector<double> force(n), pen(n), dur(n), transmitted;
    std::size_t over_half = 0, over_full = 0;
    bool thickness_given = n > 0;
    bool slab_run = false; // any sample ran the load on the slab
    for (std::size_t i = 0; i < n; ++i) {
        const SampleOutput& o = runs[i].output;
        force[i] = o.peak_force;
        pen[i] = o.penetration;
        dur[i] = o.first_wave_duration;
        h.add(force[i]);
        h.add(pen[i]);
        h.add(dur[i]);
        if (o.peak_transmitted_force) {
            transmitted.push_back(*o.peak_transmitted_force);
            h.add(*o.peak_transmitted_force);
        }
        res.samples_reaching_slab += runs[i].reaches_slab;
        res.density_above_limit += runs[i].above_limit;
        slab_run = slab_run || o.peak_transmitted_force || runs[i].reaches_slab;
        res.rejected_draws += runs[i].rejected;
        res.wave_speed_below_floor += runs[i].below_floor;
        res.incomplete_waves += !o.first_wave_complete;
        res.samples_with_warnings += o.warned;
        res.extrapolated_predictor += o.extrapolated;
        thickness_given = thickness_given && o.thickness > 0.0;
        over_half += o.penetration > 0.5 * o.thickness;
        over_full += o.penetration > o.thickness;
    }
    if (reg && res.extrapolated_predictor > 0 && !reg->allow_extrapolation)
        throw ParameterError(
            "wave_speed",
            std::to_string(res.extrapolated_predictor) + " of " + std::to_string(n) +
                " Monte Carlo samples draw " + reg->predictor_name + " outside the regression's " +
                "data [" + num(reg->fit.x_min) + ", " + num(reg->fit.x_max) +
                "] %, where the deterministic run refuses to extrapolate the line: narrow the " +
                "predictor's distribution or set allow_extrapolation = true");
    res.fingerprint = h.value();
    if (thickness_given) {
        res.p_penetration_over_half_thickness = wilson_interval(over_half, n, settings.confidence);
        res.p_penetration_over_thickness = wilson_interval(over_full, n, settings.confidence);
    }
    res.peak_force = summarize(std::move(force), settings.probabilities, settings.confidence);
    res.penetration = summarize(std::move(pen), settings.probabilities, settings.confidence);
    res.first_wave_duration =
        summarize(std::move(dur), settings.probabilities, settings.confidence);
    if (slab_run)
        res.p_reach_slab = wilson_interval(res.samples_reaching_slab, n, settings.confidence);
    // A sample whose block reaches the slab exceeds every F_t: it stays in the tail.
    if (transmitted.size() >= 2)
        res.peak_transmitted_force =
            summarize_with_exceedances(std::move(transmitted), res.samples_reaching_slab,
                                       settings.probabilities, settings.confidence);
    collect_finite_cushion(res, runs, settings);
    if (settings.keep_samples) {
        res.outputs.reserve(n);
        for (SampleRun& r : runs)
            res.outputs.push_back(std::move(r.output));
    }
    return res;
}

/// The copula of the model's correlation: each variable an uncertain input given once,
/// the matrix a correlation (correlation_cholesky). Throws ParameterError ("correlation").
std::optional<Copula> make_copula(const UncertaintyModel& inputs) {
    if (!inputs.correlation)
        return std::nullopt;
    const InputCorrelation& r = *inputs.correlation;
    Copula c;
    for (const StudyParameter p : r.variables) {
        const auto it = std::find_if(inputs.inputs.begin(), inputs.inputs.end(),
                                     [&](const UncertainInput& in) { return in.parameter == p; });
        const std::string key(study_parameter_entry(p).keyword);
        if (it == inputs.inputs.end())
            throw ParameterError("correlation", "\"" + key +
                                                    "\" is not an uncertain input with a "
                                                    "distribution of its own");
        const auto k = static_cast<std::size_t>(it - inputs.inputs.begin());
        if (std::find(c.index.begin(), c.index.end(), k) != c.index.end())
            throw ParameterError("correlation", "\"" + key + "\" is listed twice");
        c.index.push_back(k);
    }
    if (c.index.size() < 2)
        throw ParameterError("correlation", "needs at least 2 variables");
    c.lower = correlation_cholesky(r.matrix, c.index.size());
    return c;
}

} // namespace

MonteCarloResult run_monte_carlo(const ImpactModel& base, const ShapeParameters& shape,
                                 const SolverSettings& solver, const UncertaintyModel& inputs,
                                 const MonteCarloSettings& settings) {
    const std::size_t n = settings.samples;
    if (n < 2)
        throw ParameterError("samples", "a Monte Carlo needs at least 2 samples (got " +
                                            std::to_string(n) + ")");
    check_uncertain_inputs(shape, inputs);
    const std::optional<Copula> copula = make_copula(inputs);
    const Copula* c = copula ? &*copula : nullptr;
    std::vector<SampleRun> runs(n);
    parallel_for(
        n, settings.jobs,
        [&](std::size_t i) { runs[i] = run_sample(base, shape, solver, inputs, c, settings, i); },
        64);
    return collect(std::move(runs), inputs, settings);
}

} // namespace rockshed::core
