// The Monte Carlo's statistics: moments, quantiles with their order-statistic intervals,
// and the Wilson interval of a probability (include/rockshed/core/uncertainty.hpp).
#include "rockshed/core/error.hpp"
#include "rockshed/core/uncertainty.hpp"
#include "uncertainty_sampling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace rockshed::core {

namespace {

using uncertainty_detail::num;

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

// Finite values ascending, as std::sort orders them (the same sequence: for finite doubles
// the ascending order is unique but for the sign of a zero). A Monte Carlo's 1e6 values by
// an LSD radix sort on their bits, byte by byte, skipping the bytes all values share (linear
// in the count, where std::sort's n log n was some 2 % of a 1e6-sample run); fewer (below
// 2^15) by std::sort.
void sort_values(std::vector<double>& v) {
    constexpr std::size_t radix_from = 1u << 15;
    if (v.size() < radix_from) {
        std::sort(v.begin(), v.end());
        return;
    }
    // The key: the bits of x with the sign bit flipped for x >= 0 and all bits flipped for
    // x < 0 ascend as x does.
    std::vector<std::uint64_t> key(v.size()), spare(v.size());
    std::array<std::array<std::size_t, 256>, 8> count{};
    for (std::size_t i = 0; i < v.size(); ++i) {
        std::uint64_t b = 0;
        std::memcpy(&b, &v[i], sizeof b);
        key[i] = b >> 63 ? ~b : b | (std::uint64_t{1} << 63);
        for (int d = 0; d < 8; ++d)
            ++count[d][(key[i] >> (8 * d)) & 0xff];
    }
    for (int d = 0; d < 8; ++d) {
        std::array<std::size_t, 256>& c = count[d];
        if (*std::max_element(c.begin(), c.end()) == v.size())
            continue; // every value has this byte: the pass would not move any
        std::size_t start = 0;
        for (std::size_t& n : c)
            start += std::exchange(n, start); // the bucket's first place
        for (const std::uint64_t k : key)
            spare[c[(k >> (8 * d)) & 0xff]++] = k;
        key.swap(spare);
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::uint64_t b = key[i] >> 63 ? key[i] & ~(std::uint64_t{1} << 63) : ~key[i];
        std::memcpy(&v[i], &b, sizeof b);
    }
}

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
    sort_values(values);
    SampleStatistics s = moments(values, confidence);
    add_quantiles(s, values, exceeding, probabilities, confidence);
    return s;
}

SampleStatistics summarize(std::vector<double> v, const std::vector<double>& probabilities,
                           double confidence) {
    require_finite(v);
    sort_values(v);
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

} // namespace rockshed::core
