// The Monte Carlo's random numbers: SplitMix64 against its published sequence, the
// per-sample streams, the uniform draws and AS241 against erfc (src/core/uncertainty_random.cpp).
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

TEST_SUITE("core/uncertainty_random") {
    TEST_CASE("SplitMix64 reproduces the published sequence from state 0") {
        std::uint64_t state = 0;
        CHECK(splitmix64_next(state) == 0xE220A8397B1DCDAFULL);
        CHECK(splitmix64_next(state) == 0x6E789E6AA1B965F4ULL);
    }

    TEST_CASE("a sample's stream depends on (seed, index) only") {
        SampleStream a(7, 12345), b(7, 12345), c(7, 12346), d(8, 12345);
        const double a1 = a.uniform();
        CHECK(a1 == b.uniform());
        CHECK(a1 != c.uniform());
        CHECK(a1 != d.uniform());
    }

    TEST_CASE("uniform draws lie in the open unit interval with mean 1/2") {
        const std::size_t n = 100000;
        double sum = 0.0;
        bool open_interval = true;
        for (std::size_t i = 0; i < n; ++i) {
            SampleStream rng(3, i);
            const double u = rng.uniform();
            open_interval = open_interval && u > 0.0 && u < 1.0;
            sum += u;
        }
        CHECK(open_interval);
        // Var(U) = 1/12.
        CHECK(std::fabs(sum / static_cast<double>(n) - 0.5) <
              4.0 * std::sqrt(1.0 / 12.0 / static_cast<double>(n)));
    }

    TEST_CASE("AS241 inverts the normal cdf (erfc) to near machine precision, tails included") {
        for (double p : {1e-300, 1e-50, 1e-12, 1e-6, 0.001, 0.01, 0.05, 0.075, 0.1, 0.3, 0.5, 0.7,
                         0.9, 0.95, 0.99}) {
            const double z = normal_quantile(p);
            // Relative error of the cdf at z; the cdf of the upper half is taken from the
            // lower tail to keep the comparison free of cancellation.
            const double back = p < 0.5 ? normal_cdf(z) : 1.0 - normal_cdf(-z);
            CHECK(std::fabs(back - p) <= 1e-13 * p);
            if (p >= 1e-3)
                CHECK(normal_quantile(1.0 - p) ==
                      Approx(-z).epsilon(1e-12)); // symmetry (1 − p exact enough)
        }
        CHECK(normal_quantile(0.975) == Approx(1.959963984540054).epsilon(1e-15));
        CHECK(normal_quantile(0.5) == 0.0);
        CHECK_THROWS_AS(normal_quantile(0.0), ParameterError);
        CHECK_THROWS_AS(normal_quantile(1.0), ParameterError);
    }
} // TEST_SUITE
