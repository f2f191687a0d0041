#include "rockshed/studies/scene_case.hpp"

#include "study_fixtures.hpp"

#include <doctest/doctest.h>

#include <stdexcept>

using namespace rockshed;
using doctest::Approx;

TEST_SUITE("studies/scene_case") {
    TEST_CASE("calibration scenes: the block in free fall at the scene's v, a flat punch of D") {
        studies::SceneCase c = test::small_scene_case();
        c.scene.mode = dem::LoadingMode::ConstantVelocity;
        c.scene.velocity = 3.0; // [dem.scene] velocity: the free fall runs at it, not the model's
        c.scene.duration = 0.5;
        const dem::CalibrationScenes s = studies::calibration_scenes(c);
        CHECK(s.free_fall.mode == dem::LoadingMode::FreeFall);
        CHECK(s.free_fall.velocity == 3.0);
        CHECK(s.loading.velocity == 3.0);
        CHECK(studies::model_on_dem_scene(c, 2000.0).impact_velocity == 3.0);
        CHECK(s.free_fall.duration == 0.0); // automatic: until the first wave is over
        CHECK(s.free_fall_envelope.max_radius() == c.envelope.max_radius());
        CHECK(s.loading.mode == dem::LoadingMode::ConstantVelocity);
        CHECK(s.loading.block.profile.max_radius() == Approx(0.15));
        CHECK(s.loading.block.profile.profile_height() == 0.0); // a flat punch
        // The punch's edge is rounded by its discs (d = 0.03 m): A' = D − 2 r at S = 0.
        CHECK(s.loading_envelope.at(0.0, core::Dimension::Plane2D).projected_area ==
              Approx(0.3 - 2.0 * 0.015));
        CHECK(s.velocities == std::vector<double>{15.0, 20.0});
        CHECK(s.wave_speed_guess == 40.0);
    }

    TEST_CASE("without velocities: 1/4 to 1 x the scene's velocity, no Vσ: the default guess") {
        studies::SceneCase c = test::small_scene_case();
        c.calibration.velocities.clear();
        c.scene.velocity = 8.0;
        c.model.wave_speed = 0.0;
        const dem::CalibrationScenes s = studies::calibration_scenes(c);
        CHECK(s.velocities == std::vector<double>{2.0, 4.0, 6.0, 8.0});
        CHECK(s.velocities == studies::default_loading_velocities(8.0));
        CHECK(s.wave_speed_guess == dem::CalibrationScenes{}.wave_speed_guess);
    }

    TEST_CASE("the model on the DEM's scene: the envelope's A'(S) and the packing's density") {
        const studies::SceneCase c = test::small_scene_case();
        const core::ImpactModel m = studies::model_on_dem_scene(c, 2000.0);
        CHECK(m.density == 2000.0);
        CHECK(m.block.profile.at(0.005, core::Dimension::Plane2D).projected_area ==
              c.envelope.at(0.005, core::Dimension::Plane2D).projected_area);
        CHECK(m.wave_speed == c.model.wave_speed);
        CHECK(m.mass == c.model.mass);
    }

    TEST_CASE("a fixed packing is given for its own parameters only") {
        const dem::Packing& pk = test::small_cushion();
        const studies::PackingSource source = studies::fixed_packing(pk);
        CHECK(source(pk.params).bodies.size() == pk.bodies.size());
        dem::PackingParams other = pk.params;
        other.seed += 1;
        CHECK_THROWS_WITH_AS(source(other), doctest::Contains("other parameters"),
                             std::invalid_argument);
    }

    TEST_CASE("a generating source gives the packing of the parameters it is asked for") {
        dem::PackingParams p = test::small_cushion_params();
        p.width = 0.4; // a few clumps: fast
        p.thickness = 0.12;
        const dem::Packing pk = studies::generated_packings()(p);
        CHECK(dem::packing_key(pk.params) == dem::packing_key(p));
        CHECK(pk.report.clumps > 0);
    }
}
