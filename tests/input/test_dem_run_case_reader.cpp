// The DEM run part: [dem.scene] and [dem.calibration] on the model and the DEM cushion
// of the same file, the run's cushion, and DEM errors at the key's own table.
#include "rockshed/input/dem_run.hpp"

#include "rockshed/input/case_file.hpp"
#include "rockshed/input/toml_reader.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

namespace input = rockshed::input;
namespace dem = rockshed::dem;
using input::InputError;

namespace {

const std::string source_dir = ROCKSHED_SOURCE_DIR;

// The DEM run part of a case, as dem impact, calibrate and check read it.
input::DemRunCase read_run(const std::string& text, const std::string& name) {
    return *input::read_case_string(text, {.dem_run = true}, name).dem_run;
}

// A 0.3 m flat block of 150 kg/m at 4 m/s on a 1.0 m x 0.2 m cushion (lines 1-16).
const std::string model = R"([block]
mass = 150.0
dimension = "2d"
shape = "flat"
diameter = 0.3
[impact]
velocity = 4.0
[cushion]
density = 2145.0
wave_speed = 98.3
thickness = 0.2
[dem]
seed = 5
[dem.packing]
width = 1.0
interior_margin = 0.04
)";
// Lines 17-20.
const std::string scene = R"([dem.scene]
surface_disc_diameter = 0.03
min_size_ratio = 5.0
cell_size = 0.05
)";

input::DemRunCase run(const std::string& more) {
    return read_run(model + scene + more, "r.toml");
}

std::string error_of(const std::string& text) {
    try {
        (void)read_run(text, "r.toml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST_SUITE("input/dem_run_case_reader") {

    TEST_CASE("a valid run: the scene, the calibration and the model's block") {
        const input::DemRunCase c = run("mode = \"constant_velocity\"\nvelocity = 2.5\n"
                                        "[dem.calibration]\nvelocities = [1.0, 2.0]\n"
                                        "target_wave_speed = 120.0\ndefinition = \"loading\"\n");
        CHECK(c.scene.mode == dem::LoadingMode::ConstantVelocity);
        CHECK(c.scene.velocity == 2.5);
        CHECK(c.scene.block.surface_disc_diameter == 0.03);
        CHECK(c.scene.block.mass == 150.0);
        CHECK(c.scene.block.profile.max_radius() == doctest::Approx(0.15));
        CHECK(c.calibration.velocities == std::vector<double>{1.0, 2.0});
        CHECK(*c.calibration.target_wave_speed == 120.0);
        CHECK(c.calibration.definition == dem::WaveSpeedDefinition::Loading);
        CHECK(c.model.impact_model.impact_velocity == 4.0);
        CHECK(c.dem.packing.width == 1.0);
        CHECK(c.dem.packing.thickness == 0.2); // from [cushion] thickness
    }

    TEST_CASE("a run or a resettling of more than 10 million steps is refused at its key") {
        // 250 s at the default 2e-5 s: 1.25e7 steps (the default cap 0.2 s is 1e4).
        CHECK(error_of(model + scene + "max_duration = 250.0\n") ==
              "r.toml:21: [dem.scene] max_duration: 250 s at a time step of 2e-05 s is 1.25e+07 "
              "steps, more than the bound of 1e+07 for one stage of the DEM (README \"What "
              "happens on bad input\"): shorten max_duration or lengthen time_step");
        CHECK(error_of(model + scene + "duration = 300.0\n")
                  .find("r.toml:21: [dem.scene] duration: 300 s at a time step of 2e-05 s is "
                        "1.5e+07") == 0);
        CHECK(error_of(model + scene + "[dem.calibration]\nresettle_time = 250.0\n")
                  .find("r.toml:22: [dem.calibration] resettle_time: 250 s") == 0);
        CHECK(error_of(model + scene + "max_duration = 199.0\n") == "no error"); // below 1e7
    }

    TEST_CASE("the model's plausibility warnings reach the run's warnings, first") {
        std::string light = model;
        light.replace(light.find("mass = 150.0"), 12, "mass = 1.5");
        const input::DemRunCase c = read_run(light + scene, "r.toml");
        REQUIRE_FALSE(c.warnings.empty());
        CHECK(c.warnings.front().rfind("[block] mass 1.5 kg is unusually small for a rockfall "
                                       "block",
                                       0) == 0);
    }

    TEST_CASE("defaults: the impact velocity, four calibration velocities up to v0") {
        const input::DemRunCase c = run("");
        CHECK(c.scene.mode == dem::LoadingMode::FreeFall);
        CHECK(c.scene.velocity == 4.0);
        CHECK(c.calibration.velocities == std::vector<double>{1.0, 2.0, 3.0, 4.0});
        CHECK_FALSE(c.choices.empty());
    }

    TEST_CASE("the width: 5 m and at least 4 D when [dem.packing] does not give it") {
        std::string wide = model;
        wide.replace(wide.find("diameter = 0.3"), 14, "diameter = 1.6");
        wide.replace(wide.find("width = 1.0\n"), 12, "");
        const input::DemRunCase c = read_run(
            wide + "[dem.scene]\nsurface_disc_diameter = 0.03\ncell_size = 0.05\n", "w.toml");
        CHECK(c.dem.packing.width == doctest::Approx(6.4)); // seed paper Sect. 2.2: 4 D
    }

    TEST_CASE("unknown key with a hint, unknown table, misplaced key") {
        CHECK(
            error_of(model + scene + "duraton = 0.1\n")
                .find("r.toml:21: [dem.scene] duraton: unknown key; did you mean \"duration\"?") ==
            0);
        CHECK(error_of(model + scene + "[dem.calibraton]\nvelocities = [1.0]\n")
                  .find("r.toml:21: [dem.calibraton]: unknown table; did you mean "
                        "[dem.calibration]?") == 0);
        CHECK(error_of(model + "mode = \"free_fall\"\n" + scene)
                  .find("r.toml:17: [dem.packing] mode: unknown key; it is a key of [dem.scene]") ==
              0);
    }

    TEST_CASE("a bad value names file, line, key and the range") {
        CHECK(error_of(model + scene + "gap = -0.1\n") ==
              "r.toml:21: [dem.scene] gap: must be >= 0 m (got -0.1)");
        CHECK(error_of(model + scene + "[dem.calibration]\nvelocities = [1.0, 0.0]\n") ==
              "r.toml:22: [dem.calibration] velocities: item 2: must be > 0 m/s (got 0)");
        CHECK(error_of(model + scene + "[dem.calibration]\nmax_iterations = 60\n") ==
              "r.toml:22: [dem.calibration] max_iterations: must be in [1, 50] (got 60)");
    }

    TEST_CASE("the DEM's checks name the table the value came from") {
        // The block is wider than the box: [dem.packing] width, where it is given.
        std::string wide = model;
        wide.replace(wide.find("diameter = 0.3"), 14, "diameter = 1.2");
        CHECK(error_of(wide + scene)
                  .find("r.toml:15: [dem.packing] width: the block (D = 1.2 m) "
                        "is wider than the box") == 0);
        // The cushion is thinner than 3 particles: [cushion] thickness, which the run takes.
        std::string thin = model;
        thin.replace(thin.find("thickness = 0.2"), 15, "thickness = 0.1");
        CHECK(error_of(thin + scene)
                  .find("r.toml:11: [cushion] thickness: the cushion T = 0.1 m is "
                        "thinner than 3 particles") == 0);
        // The output interval is not a multiple of the time step: [dem.scene].
        CHECK(error_of(model + scene + "output_interval = 0.00051\n")
                  .find("r.toml:21: [dem.scene] output_interval: 0.00051 s is not a multiple of "
                        "the time step") == 0);
        // The grain size guard: d_max is not given (Table 1), so the run's table is named.
        std::string coarse = model + scene;
        coarse.replace(coarse.find("min_size_ratio = 5.0"), 20, "min_size_ratio = 10.0");
        CHECK(error_of(coarse).find("r.toml:17: [dem.scene] d_max: D / d_max = 7.5 is below "
                                    "min_size_ratio = 10") == 0);
    }

    TEST_CASE("discs too large to round the block name the disc diameter") {
        std::string large = model + scene;
        large.replace(large.find("surface_disc_diameter = 0.03"), 28,
                      "surface_disc_diameter = 0.50");
        CHECK(error_of(large) ==
              "r.toml:18: [dem.scene] surface_disc_diameter: discs of radius 0.25 m cannot round "
              "the block's edge (edge_radius must be in [0, diameter/2] = [0, 0.15] m (got 0.25))");
    }

    TEST_CASE("a default the run cannot use names the table that would hold the key") {
        std::string margin = model;
        margin.replace(margin.find("interior_margin = 0.04\n"), 23, "");
        CHECK(error_of(margin + scene)
                  .find("r.toml:14: [dem.packing] interior_margin: must be >= 0 m and leave a "
                        "window") == 0);
    }

    TEST_CASE("the embedded DEM is 2D") {
        std::string three_d = model;
        three_d.replace(three_d.find("\"2d\""), 4, "\"3d\"");
        CHECK(error_of(three_d + scene) ==
              "r.toml:3: [block] dimension: the embedded DEM is 2D (per metre of depth): "
              "dimension must be \"2d\"");
    }

    TEST_CASE("every shipped DEM example reads as a run") {
        for (const char* name :
             {"dem_paper_3_flat_D0.5", "dem_paper_3_flat_D1.0", "dem_paper_3_flat_D1.5",
              "dem_paper_3_flat_D2.0", "dem_paper_4_type2", "dem_paper_5_2_type1",
              "dem_paper_5_2_type2", "dem_paper_5_2_type3"}) {
            CAPTURE(name);
            CHECK_NOTHROW(input::read_case_file(source_dir + "/examples/" + name + ".toml",
                                                {.dem_run = true}));
        }
    }

    TEST_CASE("the scene as the workflows take it: the case's model, scene, cushion, velocities") {
        const input::DemRunCase c = run("mode = \"constant_velocity\"\nvelocity = 2.5\n");
        const rockshed::studies::SceneCase s = input::scene_case(c);
        CHECK(s.model.impact_velocity == 4.0);
        CHECK(s.model.wave_speed == 98.3);
        CHECK(s.scene.velocity == 2.5);
        CHECK(s.scene.mode == dem::LoadingMode::ConstantVelocity);
        CHECK(s.envelope.max_radius() == c.envelope.max_radius());
        CHECK(dem::packing_key(s.packing) == dem::packing_key(c.dem.packing));
        CHECK(s.world.time_step == c.dem.world.time_step);
        CHECK(s.calibration.velocities == c.calibration.velocities);
        CHECK(s.solver.rtol == c.model.solver.rtol);
    }

    TEST_CASE("dem pack and the runs size the same cushion: W and T from the block") {
        std::string wide = model;
        wide.replace(wide.find("diameter = 0.3"), 14, "diameter = 1.6");
        wide.replace(wide.find("width = 1.0\n"), 12, "");
        const std::string text =
            wide + "[dem.scene]\nsurface_disc_diameter = 0.03\ncell_size = 0.05\n";
        const input::DemCase cushion =
            *input::read_case_string(text, {.dem_cushion = true}, "w.toml").dem_cushion;
        const input::DemRunCase run_case = read_run(text, "w.toml");
        CHECK(dem::packing_key(cushion.packing) == dem::packing_key(run_case.dem.packing));
        CHECK(cushion.width_derived);
        CHECK(cushion.thickness_from_cushion);
        CHECK(cushion.packing.width == doctest::Approx(6.4));
        CHECK(cushion.packing.thickness == 0.2);
    }
}
