// The distributions of the inputs and the regression's scatter against their closed forms,
// within the sampling error (src/core/uncertainty_distributions.cpp).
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

TEST_SUITE("core/uncertainty_distributions") {
    TEST_CASE(
        "each sampler matches its closed-form mean, std and quantiles within the sampling error") {
        const std::size_t n = 200000;
        const std::vector<double> ps{0.01, 0.05, 0.5, 0.95, 0.99};
        const std::vector<Distribution> dists{
            Distribution::normal(2000.0, 150.0),  Distribution::lognormal(98.3, 20.0),
            Distribution::uniform(35.0, 45.0),    Distribution::student_t(90.0, 5.0, 8),
            Distribution::student_t(0.0, 1.0, 3),
        };
        std::uint64_t seed = 11;
        for (const auto& d : dists) {
            CAPTURE(static_cast<int>(d.kind));
            CAPTURE(d.dof);
            const auto x = draws(d, n, seed++);
            const SampleStatistics s = summarize(x, {0.5});
            if (!(d.kind == DistributionKind::StudentT &&
                  d.dof <= 4)) { // ν = 3: infinite 4th moment
                CHECK(std::fabs(s.mean - d.mean()) <
                      4.0 * d.stddev() / std::sqrt(static_cast<double>(n)));
                CHECK(std::fabs(s.stddev - d.stddev()) < 4.0 * s.stddev_standard_error);
            }
            for (const double p : ps) {
                CAPTURE(p);
                CHECK(std::fabs(fraction_below(x, d.quantile(p)) - p) < cdf_tolerance(p, n));
            }
        }
    }

    TEST_CASE("the lognormal is parametrised by the mean and std of the variable itself") {
        const Distribution d = Distribution::lognormal(100.0, 30.0);
        CHECK(d.mean() == Approx(100.0).epsilon(1e-14));
        CHECK(d.stddev() == Approx(30.0).epsilon(1e-14));
        CHECK(d.quantile(0.5) ==
              Approx(100.0 / std::sqrt(1.09)).epsilon(1e-14)); // median e^μ = m/√(1+cv²)
    }

    TEST_CASE("the regression's scatter reproduces its own 95 % prediction interval") {
        // A line through 6 points; the prediction interval from core::predict (Student t
        // quantile by bisection of the incomplete beta) is independent of the sampler.
        const std::vector<double> x{80.0, 84.0, 86.0, 89.0, 92.0, 95.0};
        const std::vector<double> y{70.0, 84.0, 83.0, 97.0, 101.0, 118.0};
        WaveSpeedRegressionInput reg;
        reg.fit = fit_line(x, y);
        reg.predictor = 89.1;
        const LinePrediction pi = predict(reg.fit, 89.1, false);
        const std::size_t n = 100000;
        for (auto scatter : {WaveSpeedRegressionInput::Scatter::StudentT,
                             WaveSpeedRegressionInput::Scatter::Normal}) {
            reg.scatter = scatter;
            std::vector<double> v(n);
            double xo = 0.0;
            for (std::size_t i = 0; i < n; ++i) {
                SampleStream rng(77, i);
                v[i] = reg.sample(rng, xo);
            }
            const double below = fraction_below(v, pi.low),
                         above = 1.0 - fraction_below(v, pi.high);
            if (scatter == WaveSpeedRegressionInput::Scatter::StudentT) {
                CHECK(std::fabs(below - 0.025) < cdf_tolerance(0.025, n));
                CHECK(std::fabs(above - 0.025) < cdf_tolerance(0.025, n));
            } else {
                // A normal scatter is narrower than the t interval: the tails beyond it hold
                // 2 Φ(−t_{0.975, 4}) = 2 Φ(−2.776) in total.
                const double tail = normal_cdf(-pi.t_quantile);
                CHECK(std::fabs(below - tail) < cdf_tolerance(tail, n));
                CHECK(std::fabs(above - tail) < cdf_tolerance(tail, n));
            }
        }
        reg.scatter = WaveSpeedRegressionInput::Scatter::None;
        reg.predictor_distribution = Distribution::normal(89.1, 1.0);
        SampleStream rng(1, 1);
        double xo = 0.0;
        const double vs = reg.sample(rng, xo);
        CHECK(vs ==
              Approx(reg.fit.at(xo)).epsilon(1e-15)); // no scatter: on the line at the drawn x
    }
} // TEST_SUITE
