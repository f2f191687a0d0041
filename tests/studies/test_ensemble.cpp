#include "rockshed/studies/ensemble.hpp"

#include "rockshed/core/error.hpp"
#include "study_fixtures.hpp"

#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <cstring>

using namespace rockshed;
using doctest::Approx;

namespace {

// Two samples are the same to the bit (the determinism the ensemble promises).
bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

} // namespace

TEST_SUITE("studies/ensemble") {
    TEST_CASE("seeds follow one another from the first") {
        CHECK(studies::packing_seeds(7, 3) == std::vector<std::uint64_t>{7, 8, 9});
        CHECK(studies::packing_seeds(1, 0).empty());
        const studies::SceneCase c = studies::with_packing_seed(test::small_scene_case(), 42);
        CHECK(c.packing.seed == 42);
        CHECK(dem::packing_key(c.packing) != dem::packing_key(test::small_scene_case().packing));
    }

    TEST_CASE("statistics over seeds: mean, n - 1 standard deviation, Student t interval") {
        // 1, 2, 3: mean 2, s = 1; t(0.975, 2) = 4.302652729749464 (closed form for two
        // degrees of freedom: t = (2p − 1)/√(2p(1 − p)) with p = 0.975), half-width t s/√3.
        const studies::SeedStatistics s = studies::seed_statistics({1.0, 2.0, 3.0});
        CHECK(s.count == 3);
        CHECK(s.mean == Approx(2.0).epsilon(1e-15));
        CHECK(s.stddev == Approx(1.0).epsilon(1e-15));
        const double p = 0.975, t = (2.0 * p - 1.0) / std::sqrt(2.0 * p * (1.0 - p));
        const double half = t / std::sqrt(3.0);
        CHECK(s.interval_low == Approx(2.0 - half).epsilon(1e-9));
        CHECK(s.interval_high == Approx(2.0 + half).epsilon(1e-9));
        CHECK(s.values == std::vector<double>{1.0, 2.0, 3.0});
        // One seed: no spread, the interval is the value.
        const studies::SeedStatistics one = studies::seed_statistics({5.0});
        CHECK(one.stddev == 0.0);
        CHECK(one.interval_low == 5.0);
        CHECK(one.interval_high == 5.0);
        CHECK_THROWS_AS(studies::seed_statistics({}), ParameterError);
        CHECK_THROWS_AS(studies::seed_statistics({1.0, NAN}), ParameterError);
        CHECK_THROWS_AS(studies::seed_statistics({1.0, 2.0}, 1.0), ParameterError);
    }

    TEST_CASE("an ensemble: one packing per seed, results in input order, identical for any -j") {
        const studies::SceneCase base = test::small_scene_case();
        std::vector<studies::SceneCase> scenes;
        for (const std::uint64_t seed : {1u, 2u, 1u}) // seed 1 twice: one packing for both
            scenes.push_back(studies::with_packing_seed(base, seed));
        std::atomic<int> generated{0};
        const studies::PackingSource source = [&](const dem::PackingParams& p) {
            ++generated;
            return dem::generate_packing(p);
        };
        const auto one = studies::run_scenes(scenes, source, 1);
        CHECK(generated == 2);
        const auto three = studies::run_scenes(scenes, source, 3);
        REQUIRE(one.size() == 3);
        REQUIRE(three.size() == 3);
        for (std::size_t i = 0; i < 3; ++i) {
            REQUIRE(one[i].samples.size() == three[i].samples.size());
            for (std::size_t k = 0; k < one[i].samples.size(); ++k)
                CHECK(same_bits(one[i].samples[k].impact_force, three[i].samples[k].impact_force));
        }
        // The two runs on seed 1 are the same run; seed 2 is another packing.
        CHECK(same_bits(one[0].summary.peak_impact_force, one[2].summary.peak_impact_force));
        CHECK_FALSE(same_bits(one[0].summary.peak_impact_force, one[1].summary.peak_impact_force));
    }
}
