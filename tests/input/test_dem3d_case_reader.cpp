// The 3D LAMMPS scene of a case: [dem.scene3d] on the case's block, impact and cushion;
// errors at the key's own table and line.
#include "rockshed/input/dem3d_case.hpp"

#include "rockshed/input/case_file.hpp"
#include "rockshed/input/toml_reader.hpp"

#include "dem3d_model_case.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

namespace input = rockshed::input;
namespace lammps = rockshed::lammps;

namespace {

// A capped cylinder D = 1 m of 2000 kg at 6.26 m/s on T = 0.9 m (lines 1-13).
const std::string& model = rockshed::test::dem3d_model_case;

// The 3D scene part of a case, as dem pack and dem impact read a 3D case.
input::Dem3dCase read_scene3d(const std::string& text) {
    return *input::read_case_string(text, {.dem3d = true}, "c.toml").dem3d;
}

input::Dem3dCase read(const std::string& more) {
    return read_scene3d(model + more);
}

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

std::string error_of(const std::string& text) {
    try {
        (void)read_scene3d(text);
    } catch (const input::InputError& e) {
        return e.what();
    }
    return "no error";
}

// The error of `text` names `part` (file:line: [table] key).
void expect_error(const std::string& text, const std::string& part) {
    const std::string e = error_of(text);
    CHECK_MESSAGE(has(e, part), e);
}

} // namespace

TEST_SUITE("input/dem3d_case_reader") {

    TEST_CASE("without [dem.scene3d]: the block, v0 and T of the case, D/d_max = 12, W = 3 D") {
        const input::Dem3dCase c = read("");
        const lammps::Scene3dDefinition& d = c.scene;
        CHECK(d.block.mass == 2000.0);
        CHECK(d.block.velocity == 6.26);
        CHECK(d.thickness == 0.9);
        CHECK(d.block.profile.max_radius() == doctest::Approx(0.5));
        CHECK(d.d_max == doctest::Approx(1.0 / 12.0));
        CHECK(d.d_min == doctest::Approx(1.0 / 24.0));
        CHECK(d.cushion_width == doctest::Approx(3.0));
        CHECK(d.sides == lammps::SideBoundary::Periodic);
        CHECK(d.deposition == lammps::Deposition::Aimed);
        CHECK(!c.choices.empty());
    }

    TEST_CASE("[dem.scene3d] deposition: the free pour with its two levers") {
        const input::Dem3dCase c = read(R"([dem.scene3d]
deposition = "free"
deposition_friction = 0.2
deposition_rolling_friction = 0.05
)");
        CHECK(c.scene.deposition == lammps::Deposition::Free);
        CHECK(c.scene.deposition_friction == 0.2);
        CHECK(c.scene.deposition_rolling_friction == 0.05);
        CHECK(read("[dem.scene3d]\ndeposition = \"aimed\"\n").scene.deposition ==
              lammps::Deposition::Aimed);
        // An aimed target the pour cannot reach: at the key, with the reachable range.
        const std::string e = error_of(model + "[dem.scene3d]\ntarget_void_ratio = 0.9\n");
        CHECK_MESSAGE(has(e, "c.toml:15: [dem.scene3d] target_void_ratio"), e);
        CHECK_MESSAGE(has(e, "the aimed pour reaches, 0.551 to 0.708"), e);
        expect_error(model + "[dem.scene3d]\ndeposition = \"gentle\"\n",
                     "c.toml:15: [dem.scene3d] deposition");
        // A free pour's lever beside the aimed pour (the default), which sets its own: an
        // error at the lever, not a value silently unused.
        CHECK(error_of(model + "[dem.scene3d]\ndeposition_friction = 0.1\n") ==
              "c.toml:15: [dem.scene3d] deposition_friction: applies to deposition = \"free\" "
              "only (the aimed pour, the default, sets the pour's friction and rolling resistance "
              "from target_void_ratio)");
        expect_error(
            model + "[dem.scene3d]\ndeposition = \"aimed\"\ndeposition_rolling_friction = 0.1\n",
            "c.toml:16: [dem.scene3d] deposition_rolling_friction: applies to deposition "
            "= \"free\" only");
    }

    TEST_CASE("[dem.scene3d] keys reach the definition, ratios of D included") {
        const input::Dem3dCase c = read(R"([dem.scene3d]
width_ratio = 2.5
size_ratio = 8.0
d_min = 0.1
sides = "fixed_spheres"
friction_angle = 30.0
rings = 6
seed = 7
wave_speed = 50.0
settle_time = "200 ms"
block_sphere_diameter = 0.04
)");
        const lammps::Scene3dDefinition& d = c.scene;
        CHECK(d.cushion_width == doctest::Approx(2.5));
        CHECK(d.d_max == doctest::Approx(0.125));
        CHECK(d.d_min == doctest::Approx(0.1));
        CHECK(d.sides == lammps::SideBoundary::FixedSpheres);
        CHECK(d.friction == doctest::Approx(std::tan(M_PI / 6.0)));
        CHECK(d.rings == 6);
        CHECK(d.seed == 7u);
        CHECK(d.wave_speed == 50.0);
        CHECK(d.settle_time == doctest::Approx(0.2));
        CHECK(d.block.sphere_diameter == 0.04);
    }

    TEST_CASE("a value out of validate()'s range names file, line and key") {
        // d_max = 0.5 m: W = 3 m < D + 4 d_max = 3 m is fine; T = 0.9 < 3 d_max = 1.5 fails at
        // the key that gave T.
        expect_error(model + "[dem.scene3d]\nd_max = 0.5\n", "c.toml:13: [cushion] thickness");
        const std::string e = error_of(model + "[dem.scene3d]\nrings = 5000\n");
        CHECK_MESSAGE(has(e, "c.toml:15: [dem.scene3d] rings"), e);
        CHECK_MESSAGE(has(e, "[1, 1000]"), e);
        expect_error(model + "[dem.scene3d]\ngap = 2.0\n", "c.toml:15: [dem.scene3d] gap");
        expect_error(model + "[dem.scene3d]\nfriction_angle = 80.0\n",
                     "c.toml:15: [dem.scene3d] friction_angle");
        expect_error(model + "[dem.scene3d]\nseed = 0\n", "c.toml:15: [dem.scene3d] seed");
    }

    TEST_CASE("without [dem.scene3d], a default out of range names the key the value came from") {
        // T = 0.2 m < 3 d_max = 3 / 12 m with the default grains: at [cushion] thickness.
        std::string thin = model;
        thin.replace(thin.find("thickness = 0.9"), 15, "thickness = 0.2");
        expect_error(thin, "c.toml:13: [cushion] thickness");
        // T = 20 m: the default 1.5 s of pouring is shorter than the pour's free fall; the
        // default is named, and where to set it.
        std::string thick = model;
        thick.replace(thick.find("thickness = 0.9"), 15, "thickness = 20.0");
        expect_error(thick, "c.toml:3: [block] dimension: the 3D scene's default deposition_time");
        expect_error(thick, "(set it in [dem.scene3d])");
    }

    TEST_CASE("a key twice, an unknown key, a 2D case and a missing T are errors") {
        expect_error(model + "[dem.scene3d]\nd_max = 0.1\nsize_ratio = 10.0\n",
                     "[dem.scene3d] size_ratio");
        expect_error(model + "[dem.scene3d]\nwidht = 3.0\n", "c.toml:15: [dem.scene3d] widht");
        std::string two_d = model;
        two_d.replace(two_d.find("\"3d\""), 4, "\"2d\"");
        expect_error(two_d, "c.toml:3: [block] dimension");
        std::string no_t = model.substr(0, model.find("thickness"));
        expect_error(no_t, "[cushion] thickness");
    }

} // TEST_SUITE
