#include "rockshed/studies/calibration.hpp"

#include "study_fixtures.hpp"

#include <doctest/doctest.h>

#include <stdexcept>
#include <string>
#include <vector>

using namespace rockshed;
using doctest::Approx;

TEST_SUITE("studies/calibration") {
    TEST_CASE("both definitions on the calibration scenes; no target, no k_n search") {
        const studies::SceneCase c = test::small_scene_case();
        std::vector<std::string> stages;
        dem::CalibrationCallbacks cb;
        cb.stage = [&](const std::string& s) { stages.push_back(s); };
        const studies::CalibrationResult r =
            studies::run_calibration(c, studies::fixed_packing(test::small_cushion()), cb);
        CHECK_FALSE(r.search.has_value());
        REQUIRE(r.calibration.loading.size() == 2);
        CHECK(r.calibration.loading[0].velocity == 15.0);
        CHECK(r.calibration.loading[1].velocity == 20.0);
        CHECK(r.calibration.loading[1].plateau);
        // The loading Vσ is the fitted slope ρ Vσ over the cushion's density.
        CHECK(r.calibration.wave_speed_loading ==
              Approx(r.calibration.fit.slope_origin / r.calibration.density));
        CHECK(r.calibration.density == test::small_cushion().report.interior.dry_density);
        CHECK(stages.size() >= 3); // the free fall and each loading run say so
    }

    TEST_CASE("with a target Vσ: the k_n search runs from the case's contact law") {
        studies::SceneCase c = test::small_scene_case();
        c.calibration.velocities = {20.0};
        c.calibration.target_wave_speed = 150.0;
        c.calibration.definition = dem::WaveSpeedDefinition::Arrival;
        c.calibration.search.max_iterations = 1;
        c.calibration.search.resettle_time = 0.01;
        const studies::CalibrationResult r =
            studies::run_calibration(c, studies::fixed_packing(test::small_cushion()));
        REQUIRE(r.search.has_value());
        CHECK(r.search->target == 150.0);
        CHECK(r.search->definition == dem::WaveSpeedDefinition::Arrival);
        CHECK(r.search->iterations.size() == 1);
        // k_s keeps the case's ratio to k_n.
        CHECK(r.search->shear_stiffness / r.search->normal_stiffness ==
              Approx(c.world.material.shear_stiffness / c.world.material.normal_stiffness));
    }

    TEST_CASE("the packing asked for is the case's cushion") {
        studies::SceneCase c = test::small_scene_case();
        c.packing.seed += 1; // the fixed packing is of seed 5: refused
        CHECK_THROWS_AS(studies::run_calibration(c, studies::fixed_packing(test::small_cushion())),
                        std::invalid_argument);
    }
}
