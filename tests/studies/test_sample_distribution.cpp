#include "rockshed/studies/sample_distribution.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

using namespace rockshed;
using doctest::Approx;

namespace {

std::vector<double> one_to_hundred() {
    std::vector<double> v(100);
    std::iota(v.begin(), v.end(), 1.0);
    std::reverse(v.begin(), v.end()); // order does not matter
    return v;
}

} // namespace

TEST_SUITE("studies/sample_distribution") {

    TEST_CASE("1 to 100 in 10 bins: 10 values each, P(X ≥ x) from 1 down to 1/n") {
        const auto d = studies::output_distribution(one_to_hundred(), 0, 10, 50);
        CHECK(d.samples == 100);
        CHECK(d.histogram.low == 1.0);
        CHECK(d.histogram.width == Approx(9.9));
        CHECK(d.histogram.counts == std::vector<std::size_t>(10, 10));
        const auto& e = d.exceedance;
        REQUIRE(e.value.size() >= 20);
        CHECK(e.value.front() == 1.0);
        CHECK(e.probability.front() == 1.0);
        CHECK(e.value.back() == 100.0);
        CHECK(e.probability.back() == Approx(0.01));
        for (std::size_t i = 1; i < e.value.size(); ++i) {
            CHECK(e.value[i] > e.value[i - 1]);
            CHECK(e.probability[i] < e.probability[i - 1]);
            // The empirical P(X ≥ x) of the integers 1..100: (101 − x)/100.
            CHECK(e.probability[i] == Approx((101.0 - e.value[i]) / 100.0));
        }
    }

    TEST_CASE("samples above every value raise the curve: P(X ≥ max) = (1 + above)/n") {
        const auto d = studies::output_distribution(one_to_hundred(), 10, 10, 50);
        CHECK(d.samples == 110);
        CHECK(d.exceedance.probability.back() == Approx(11.0 / 110.0));
        CHECK(d.exceedance.probability.front() == 1.0);
    }

    TEST_CASE("equal values: one bin, and no value or too few points refused") {
        const auto d = studies::output_distribution({2.0, 2.0, 2.0}, 0, 10, 10);
        CHECK(d.histogram.width == 0.0);
        CHECK(d.histogram.counts == std::vector<std::size_t>{3});
        CHECK_THROWS_AS(studies::output_distribution({}, 0, 10, 10), std::invalid_argument);
        CHECK_THROWS_AS(studies::output_distribution({1.0}, 0, 10, 1), std::invalid_argument);
    }

    TEST_CASE("Monte Carlo: F_f of every sample, F_t with the samples on the slab above all") {
        core::MonteCarloResult r;
        for (int i = 1; i <= 20; ++i) {
            core::SampleOutput o;
            o.peak_force = 1000.0 * i;
            o.thickness = 0.9;
            if (i <= 15)
                o.peak_transmitted_force = 2000.0 * i; // 5 samples reach the slab
            r.outputs.push_back(o);
        }
        const auto d = studies::monte_carlo_distributions(r, 5, 20);
        CHECK(d.peak_force.samples == 20);
        REQUIRE(d.transmitted_force.has_value());
        CHECK(d.transmitted_force->samples == 20);
        CHECK(d.transmitted_force->above_all == 5);
        CHECK(d.transmitted_force->exceedance.probability.back() == Approx(6.0 / 20.0));
        r.outputs.clear();
        CHECK_THROWS_AS(studies::monte_carlo_distributions(r), std::invalid_argument);
    }
}
