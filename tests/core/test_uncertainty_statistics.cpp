// The statistics: moments, quantiles and their binomial intervals, the Wilson interval,
// kurtosis, exceedances (src/core/uncertainty_statistics.cpp).
#include "rockshed/core/error.hpp"
#include "rockshed/core/uncertainty.hpp"

#include "uncertainty_fixtures.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

using namespace rockshed::core;
using namespace rockshed::test;
using doctest::Approx;
using rockshed::ComputationError;
using rockshed::ParameterError;

TEST_SUITE("core/uncertainty_statistics") {
    TEST_CASE("summary statistics of a known sample") {
        // 1..5: mean 3, s² = 2.5; type-7 quantiles interpolate the order statistics.
        const auto s = summarize({5.0, 1.0, 4.0, 2.0, 3.0}, {0.5, 0.25}, 0.5);
        CHECK(s.mean == 3.0);
        CHECK(s.stddev == Approx(std::sqrt(2.5)).epsilon(1e-15));
        CHECK(s.mean_standard_error == Approx(std::sqrt(2.5 / 5.0)).epsilon(1e-15));
        CHECK(s.min == 1.0);
        CHECK(s.max == 5.0);
        CHECK(s.quantiles[0].value == 3.0);
        CHECK(s.quantiles[1].value == 2.0);
        CHECK_THROWS_AS(summarize({1.0}, {0.5}), ParameterError);
    }

    TEST_CASE("quantile interval ranks are the exact binomial ones (independent check by the "
              "incomplete beta)") {
        // With the data 1..n the interval's ends are the ranks l and u themselves.
        const std::size_t n = 1000;
        std::vector<double> v(n);
        for (std::size_t i = 0; i < n; ++i)
            v[i] = static_cast<double>(i + 1);
        for (const double p : {0.05, 0.5, 0.95, 0.99}) {
            CAPTURE(p);
            const auto q = summarize(v, {p}).quantiles[0];
            const auto l = static_cast<double>(q.low), u = static_cast<double>(q.high);
            const double nd = static_cast<double>(n);
            // P(B <= k) = I_{1-p}(n - k, k + 1).
            auto cdf = [&](double k) {
                return k < 0 ? 0.0 : regularized_incomplete_beta(nd - k, k + 1.0, 1.0 - p);
            };
            CHECK(cdf(l - 1.0) <= 0.025);       // lower tail within α
            CHECK(cdf(l) > 0.025);              // and l is the largest such rank
            CHECK(1.0 - cdf(u - 1.0) <= 0.025); // upper tail within α
            CHECK(1.0 - cdf(u - 2.0) > 0.025);  // and u is the smallest such rank
            CHECK(cdf(u - 1.0) - cdf(l - 1.0) >= 0.95);
        }
        CHECK_THROWS_WITH_AS(summarize(std::vector<double>(v.begin(), v.begin() + 100), {0.99}),
                             "too few samples (100) for a 95 % interval of the 99 % quantile",
                             ParameterError);
    }

    TEST_CASE(
        "the quantile intervals cover the true quantile in about 95 % of repeated experiments") {
        const std::size_t n = 1000, repeats = 400;
        const Distribution d = Distribution::normal(0.0, 1.0);
        const std::vector<double> ps{0.05, 0.5, 0.95, 0.99};
        std::vector<int> covered(ps.size(), 0);
        for (std::size_t r = 0; r < repeats; ++r) {
            const auto s = summarize(draws(d, n, 1000 + r), ps);
            for (std::size_t k = 0; k < ps.size(); ++k) {
                const double xi = d.quantile(ps[k]);
                covered[k] += (s.quantiles[k].low <= xi && xi < s.quantiles[k].high) ? 1 : 0;
            }
        }
        // The intervals are conservative (coverage >= 95 % by construction, slightly more
        // from the discreteness); 3 binomial standard errors of 400 trials below 0.95.
        for (std::size_t k = 0; k < ps.size(); ++k) {
            CAPTURE(ps[k]);
            const double coverage = covered[k] / static_cast<double>(repeats);
            CHECK(coverage >= 0.95 - 3.0 * std::sqrt(0.95 * 0.05 / repeats));
            CHECK(coverage <= 0.995);
        }
    }

    TEST_CASE("the Wilson interval solves its quadratic and stays in [0, 1]") {
        const double z = normal_quantile(0.975);
        for (const auto& [k, n] :
             {std::pair<std::size_t, std::size_t>{7, 50}, {0, 1000}, {1000, 1000}, {312, 10000}}) {
            CAPTURE(k);
            CAPTURE(n);
            const ProbabilityEstimate e = wilson_interval(k, n, 0.95);
            const double nd = static_cast<double>(n);
            const double ph = static_cast<double>(k) / nd;
            CHECK(e.value == ph);
            CHECK(e.low <= ph);
            CHECK(ph <= e.high);
            // Each bound p satisfies (p̂ − p)² = z² p (1 − p) / n, unless clamped at 0 or 1.
            for (const double b : {e.low, e.high})
                if (b > 0.0 && b < 1.0)
                    CHECK((ph - b) * (ph - b) == Approx(z * z * b * (1.0 - b) / nd).epsilon(1e-9));
        }
        // No event in n samples: the upper bound is z²/(n + z²), not 0.
        const ProbabilityEstimate none = wilson_interval(0, 1000, 0.95);
        CHECK(none.low == 0.0);
        CHECK(none.high == Approx(z * z / (1000.0 + z * z)).epsilon(1e-12));
        CHECK_THROWS_AS(wilson_interval(3, 2, 0.95), ParameterError);
        CHECK_THROWS_AS(wilson_interval(0, 0, 0.95), ParameterError);
    }

    TEST_CASE("kurtosis flags a heavy-tailed sample and not a normal one") {
        const std::size_t n = 20000;
        const auto normal = summarize(draws(Distribution::normal(0.0, 1.0), n, 3), {0.5});
        CHECK(std::fabs(normal.kurtosis - 3.0) < 4.0 * std::sqrt(24.0 / static_cast<double>(n)));
        CHECK_FALSE(normal.heavy_tailed);
        // Cauchy (t with 1 dof): no finite moment at all.
        const auto cauchy = summarize(draws(Distribution::student_t(0.0, 1.0, 1), n, 3), {0.5});
        CHECK(cauchy.kurtosis > heavy_tail_kurtosis);
        CHECK(cauchy.heavy_tailed);
    }

    TEST_CASE("quantiles with exceedances: samples above every value rank at the top") {
        // 80 values 1 … 80 (shuffled) and 20 samples above them, n = 100 (Hyndman & Fan
        // definition 7: h = 99 p, between the floor(h)+1-th and the next order statistic).
        std::vector<double> v;
        for (int k = 0; k < 80; ++k)
            v.push_back(static_cast<double>((k * 37) % 80 + 1));
        const auto s = summarize_with_exceedances(v, 20, {0.5, 0.75, 0.85});
        CHECK(s.count == 80);
        CHECK(s.mean == Approx(40.5));
        CHECK(s.max == 80.0);
        CHECK(s.quantiles[0].value == Approx(50.5)); // h = 49.5: the 50th and 51st
        CHECK_FALSE(s.quantiles[0].exceeded);
        CHECK_FALSE(s.quantiles[0].high_exceeded);
        CHECK(s.quantiles[1].value == Approx(75.25)); // h = 74.25: the 75th and 76th
        CHECK_FALSE(s.quantiles[1].exceeded);
        CHECK(s.quantiles[2].exceeded); // h = 84.15: the 85th is above every value
        CHECK(s.quantiles[2].high_exceeded);
        // Dropping the 20 (the statistics before) put the 85 % quantile inside the values.
        CHECK(summarize(v, {0.85}).quantiles[0].value == Approx(68.15));
    }
    TEST_CASE("a large sample (the radix sort) gives the order statistics of std::sort") {
        // 50000 values (above the radix sort's threshold): mixed signs, repeats, a wide
        // range of exponents; the quantiles' interpolation (definition 7) on std::sort's order.
        std::vector<double> v;
        for (int i = 0; i < 50000; ++i) {
            const double x = std::sin(1.0 + 0.37 * i) * std::exp(0.001 * (i % 9000));
            v.push_back(i % 7 == 0 ? std::round(x) : x);
        }
        std::vector<double> sorted = v;
        std::sort(sorted.begin(), sorted.end());
        const std::vector<double> ps = {0.05, 0.5, 0.99};
        const SampleStatistics s = summarize(v, ps, 0.95);
        CHECK(s.min == sorted.front());
        CHECK(s.max == sorted.back());
        for (std::size_t k = 0; k < ps.size(); ++k) {
            const double h = (static_cast<double>(sorted.size()) - 1.0) * ps[k];
            const auto i = static_cast<std::size_t>(std::floor(h));
            const double f = h - static_cast<double>(i);
            CHECK(s.quantiles[k].value == sorted[i] + f * (sorted[i + 1] - sorted[i]));
        }
        // The mean against a sum in long double (the values cancel: a plain double sum would
        // lose digits the compensated one keeps).
        long double sum = 0.0L;
        for (const double x : sorted)
            sum += x;
        CHECK(s.mean == Approx(static_cast<double>(sum / 50000.0L)).epsilon(1e-12));
    }
} // TEST_SUITE
