#include "rockshed/studies/calibration.hpp"

#include "study_fixtures.hpp"

#include "rockshed/core/error.hpp"

#include <doctest/doctest.h>

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

using namespace rockshed;
using doctest::Approx;

namespace {

// The small cushion of every seed asked for, each generated once for the executable.
studies::PackingSource seeded_packings() {
    static std::mutex mutex;
    static std::map<std::uint64_t, dem::Packing> made;
    return [](const dem::PackingParams& p) {
        const std::lock_guard<std::mutex> lock(mutex);
        auto it = made.find(p.seed);
        if (it == made.end())
            it = made.emplace(p.seed, dem::generate_packing(p)).first;
        return it->second;
    };
}

bool same_samples(const dem::DemRunResult& a, const dem::DemRunResult& b) {
    if (a.samples.size() != b.samples.size())
        return false;
    for (std::size_t i = 0; i < a.samples.size(); ++i)
        if (a.samples[i].impact_force_avg != b.samples[i].impact_force_avg ||
            a.samples[i].penetration != b.samples[i].penetration)
            return false;
    return true;
}

} // namespace

TEST_SUITE("studies/calibration") {
    TEST_CASE("the definitions on the calibration scenes, no target, no k_n search") {
        studies::SceneCase c = test::small_scene_case();
        c.calibration.seeds = 1;
        std::vector<std::string> stages;
        const studies::CalibrationResult r =
            studies::run_calibration(c, studies::fixed_packing(test::small_cushion()), 1,
                                     [&](const std::string& s) { stages.push_back(s); });
        CHECK_FALSE(r.search.has_value());
        REQUIRE(r.runs.size() == 1);
        const dem::WaveSpeedCalibration& cal = r.runs[0].calibration;
        REQUIRE(cal.loading.size() == 2);
        CHECK(cal.loading[0].velocity == 15.0);
        CHECK(cal.loading[1].velocity == 20.0);
        CHECK(cal.density == test::small_cushion().report.interior.dry_density);
        CHECK(r.seeds == std::vector<std::uint64_t>{c.packing.seed});
        // T = 0.2 m: the reflected wave is back (2T/c − w/2 ≈ 1 ms) before the punch
        // reaches even S = 2 d_max at 20 m/s (4 ms): no loading Vσ, and it says so.
        CHECK(cal.wave_speed_loading == 0.0);
        CHECK(cal.fit_runs == 0);
        REQUIRE(!cal.warnings.empty());
        CHECK(cal.warnings.back().find("no loading wave speed") != std::string::npos);
        REQUIRE(r.definitions.size() == 2); // arrival and waveform
        CHECK(r.definitions[1].definition == dem::WaveSpeedDefinition::Waveform);
        // One seed: the statistics are that seed's values.
        CHECK(r.definition(dem::WaveSpeedDefinition::Waveform).wave_speed.mean ==
              r.runs[0].waveform.wave_speed);
        CHECK(r.peak_force.mean == cal.free_fall.summary.peak_impact_force);
        CHECK(stages.size() >= 3 * 2); // each run says when it runs and when it is done
        CHECK(r.runs[0].waveform.wave_speed > 0.0);
        CHECK(r.runs[0].waveform.l2_error <= r.runs[0].waveform.l2_below);
        CHECK(r.runs[0].waveform.l2_error <= r.runs[0].waveform.l2_above);
    }

    TEST_CASE("three seeds: -j 1 and -j 3 give bit-identical results") {
        studies::SceneCase c = test::small_scene_case();
        c.calibration.seeds = 3;
        const studies::CalibrationResult a = studies::run_calibration(c, seeded_packings(), 1);
        const studies::CalibrationResult b = studies::run_calibration(c, seeded_packings(), 3);
        REQUIRE(a.runs.size() == 3);
        CHECK(a.seeds == std::vector<std::uint64_t>{5, 6, 7});
        for (std::size_t k = 0; k < 3; ++k) {
            CHECK(same_samples(a.runs[k].calibration.free_fall, b.runs[k].calibration.free_fall));
            CHECK(a.runs[k].waveform.wave_speed == b.runs[k].waveform.wave_speed);
            CHECK(a.runs[k].calibration.wave_speed_loading ==
                  b.runs[k].calibration.wave_speed_loading);
        }
        for (std::size_t d = 0; d < a.definitions.size(); ++d) {
            CHECK(a.definitions[d].wave_speed.mean == b.definitions[d].wave_speed.mean);
            CHECK(a.definitions[d].score == b.definitions[d].score);
        }
        CHECK(a.recommended == b.recommended);
        CHECK(same_samples(a.mean_dem, b.mean_dem));
        // Other seeds are other packings: the peaks differ, and the statistics are theirs.
        CHECK(a.peak_force.values[0] != a.peak_force.values[1]);
        CHECK(a.peak_force.stddev > 0.0);
        CHECK(a.peak_force.interval_low < a.peak_force.mean);
    }

    TEST_CASE("with a target Vσ: the k_n search runs from the case's contact law") {
        studies::SceneCase c = test::small_scene_case();
        c.calibration.seeds = 1;
        c.calibration.velocities = {20.0};
        c.calibration.target_wave_speed = 150.0;
        c.calibration.definition = dem::WaveSpeedDefinition::Waveform;
        c.calibration.search.max_iterations = 1;
        c.calibration.search.resettle_time = 0.01;
        const studies::CalibrationResult r =
            studies::run_calibration(c, studies::fixed_packing(test::small_cushion()));
        REQUIRE(r.search.has_value());
        CHECK(r.search->target == 150.0);
        CHECK(r.search->definition == dem::WaveSpeedDefinition::Waveform);
        REQUIRE(r.search->iterations.size() == 1);
        CHECK(r.search->iterations[0].wave_speed > 0.0);
        // k_s keeps the case's ratio to k_n.
        CHECK(r.search->shear_stiffness / r.search->normal_stiffness ==
              Approx(c.world.material.shear_stiffness / c.world.material.normal_stiffness));
    }

    TEST_CASE("the packing asked for is the case's cushion, at least one seed") {
        studies::SceneCase c = test::small_scene_case();
        c.calibration.seeds = 1;
        c.packing.seed += 1; // the fixed packing is of seed 5: refused
        CHECK_THROWS_AS(studies::run_calibration(c, studies::fixed_packing(test::small_cushion())),
                        std::invalid_argument);
        c.calibration.seeds = 0;
        CHECK_THROWS_AS(studies::run_calibration(c, studies::fixed_packing(test::small_cushion())),
                        ParameterError);
    }
}
