// Case files: every kind of bad input gives an error naming file, line and key.
#include "rockshed/core/units.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/toml_reader.hpp"

#include <doctest/doctest.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <string>

using doctest::Approx;
using rockshed::input::Case;
using rockshed::input::InputError;
using rockshed::input::WaveSpeedKind;

namespace {

// The model part of a case, as impact and compare read it.
Case read_model(const std::string& text, const std::string& name = "<string>") {
    return *rockshed::input::read_case_string(text, {.model = true}, name).model;
}
Case read_model_file(const std::string& path) {
    return *rockshed::input::read_case_file(path, {.model = true}).model;
}

const std::string block_cap = R"([block]
mass = 2000.0
dimension = "2d"
shape = "cap"
diameter = 1.0
cap_radius = 0.8
cap_height = 0.175
)";
const std::string rest = R"(
[impact]
height = 40.0

[cushion]
density = 2145.0
wave_speed = 98.3
thickness = 0.9
material = "sand"
)";

std::string with(const std::string& block, const std::string& more = rest) {
    return block + more;
}

// The message of the error reading `text` as the case `name`, "no error" if none.
std::string read_error(const std::string& text, const std::string& name) {
    try {
        read_model(text, name);
    } catch (const InputError& e) {
        return std::string(e.what());
    }
    return std::string("no error");
}

} // namespace

TEST_SUITE("input/case_reader") {

    TEST_CASE("a valid case reads into SI structs") {
        const Case c = read_model(with(block_cap), "c.toml");
        CHECK(c.impact_model.mass == 2000.0);
        CHECK(c.impact_model.impact_velocity ==
              Approx(std::sqrt(2 * rockshed::units::standard_gravity * 40.0)));
        CHECK(c.fall_height.value() == 40.0);
        CHECK(c.impact_model.block.profile.kinks().size() == 1);
        CHECK(c.impact_model.gravity);
        CHECK(c.solver.integrator == rockshed::core::Integrator::Adaptive);
        CHECK(c.wave_speed.kind == WaveSpeedKind::Given);
        CHECK(c.material == rockshed::input::CushionMaterial::Sand);
    }

    TEST_CASE("the cushion's material: every keyword of its table reads as its choice") {
        namespace in = rockshed::input;
        std::string without = rest;
        without.replace(without.find("material = \"sand\"\n"), 18, "");
        CHECK(read_model(with(block_cap, without)).material == in::CushionMaterial::Other);
        for (const auto& e : in::cushion_material_table()) {
            const Case c = read_model(
                with(block_cap, without + "material = \"" + std::string(e.keyword) + "\"\n"));
            CHECK(c.material == e.value);
            CHECK(in::keyword(c.material) == e.keyword);
        }
        CHECK(read_error(with(block_cap, without + "material = \"clay\"\n"), "c.toml")
                  .find("material") != std::string::npos);
        CHECK(in::keyword(WaveSpeedKind::Regression) == "regression");
        CHECK(in::keyword(in::PredictorOrigin::VoidRatios) == "void_ratios");
    }

    TEST_CASE("solver keys") {
        const Case c = read_model(
            with(block_cap,
                 rest + "\n[solver]\nintegrator = \"paper\"\ndt = 1e-5\ngravity = false\n"),
            "c.toml");
        CHECK(c.solver.integrator == rockshed::core::Integrator::Paper);
        CHECK(c.solver.dt == 1e-5);
        CHECK_FALSE(c.impact_model.gravity);
        CHECK_THROWS_WITH_AS(
            read_model(with(block_cap, rest + "\n[solver]\ndt = 1e-5\n"), "c.toml"),
            doctest::Contains("c.toml:19: [solver] dt: applies to integrator = \"paper\" only"),
            InputError);
    }

    TEST_CASE("unknown key, with a suggestion and every key of the table") {
        CHECK_THROWS_WITH_AS(
            read_model(with(block_cap + "diamter = 2.0\n"), "c.toml"),
            "c.toml:8: [block] diamter: unknown key; did you mean \"diameter\"? (known keys here: "
            "mass, dimension, shape, posture, rock_density, size_from_mass, diameter, edge_radius, "
            "cap_radius, "
            "cap_height, apex_angle, "
            "points)",
            InputError);
        CHECK_THROWS_WITH_AS(
            read_model(with(block_cap, "[impact]\nhieght = 40.0\n"), "c.toml"),
            "c.toml:9: [impact] hieght: unknown key; did you mean \"height\"? (known keys here: "
            "height, velocity)",
            InputError);
    }

    TEST_CASE("a misspelt required key is an unknown key that names the missing one") {
        CHECK_THROWS_WITH_AS(
            read_model("[block]\nmas = 2000.0\ndimension = \"2d\"\n" + rest, "c.toml"),
            doctest::Contains("c.toml:2: [block] mas: unknown key; did you mean \"mass\"? "
                              "(\"mass\" is required and missing)"),
            InputError);
    }

    TEST_CASE("unknown table, with a suggestion") {
        CHECK_THROWS_WITH_AS(
            read_model(with(block_cap, rest + "[solvr]\n"), "c.toml"),
            doctest::Contains("c.toml:17: [solvr]: unknown table; did you mean [solver]? (known "
                              "tables here: [case], [block],"),
            InputError);
        CHECK_THROWS_WITH_AS(
            read_model(with(block_cap, rest + "[scene]\nmode = \"free_fall\"\n"), "c.toml"),
            doctest::Contains("c.toml:17: [scene]: unknown table; did you mean [dem.scene]?"),
            InputError);
        CHECK_THROWS_WITH_AS(
            read_model(with(block_cap, rest + "[block.extra]\n"), "c.toml"),
            doctest::Contains(
                "c.toml:17: [block.extra]: unknown table ([block] has no sub-tables)"),
            InputError);
    }

    TEST_CASE("a misplaced key names the table it belongs to") {
        CHECK_THROWS_WITH_AS(
            read_model(with(block_cap, "[impact]\nheight = 40.0\nthickness = 0.9\n"), "c.toml"),
            doctest::Contains(
                "c.toml:10: [impact] thickness: unknown key; it is a key of [cushion], "
                "[cushion.dem_calibration], [dem.packing] (known keys here: height, velocity)"),
            InputError);
        CHECK_THROWS_WITH_AS(
            read_model("mass = 2.0\n" + with(block_cap), "c.toml"),
            doctest::Contains("c.toml:1: mass: unknown key; it is a key of [block] (the top level "
                              "holds tables only: [case], [block]"),
            InputError);
    }

    TEST_CASE("the tables of other parts are accepted and left to their readers") {
        const Case c =
            read_model(with(block_cap, rest + "[dem]\nseed = 3\n[dem.scene]\nmode = \"free_fall\"\n"
                                              "[sweep]\nparameter = \"mass\"\nvalues = [1.0]\n"),
                       "c.toml");
        CHECK(c.impact_model.mass == 2000.0);
        // ...but their names are checked all the same.
        CHECK_THROWS_WITH_AS(
            read_model(with(block_cap, rest + "[dem.scene]\nmod = \"free_fall\"\n"), "c.toml"),
            doctest::Contains("c.toml:18: [dem.scene] mod: unknown key; did you mean \"mode\"?"),
            InputError);
    }

    TEST_CASE("missing key, wrong type, out of range, non-finite") {
        CHECK_THROWS_WITH_AS(read_model("[block]\ndimension = \"2d\"\n" + rest, "c.toml"),
                             "c.toml:1: [block] mass: missing (required key): add mass = a number "
                             "in kg to [block] (the block mass (2D: per metre of depth))",
                             InputError);
        CHECK_THROWS_WITH_AS(read_model(with("[block]\nmass = true\n"), "c.toml"),
                             "c.toml:2: [block] mass: expected a number in kg, or a string with "
                             "its unit (kg, t, g), got a boolean",
                             InputError);
        CHECK_THROWS_WITH_AS(read_model(with("[block]\nmass = -5.0\n"), "c.toml"),
                             "c.toml:2: [block] mass: must be > 0 kg (got -5)", InputError);
        CHECK_THROWS_WITH_AS(read_model(with("[block]\nmass = nan\n"), "c.toml"),
                             "c.toml:2: [block] mass: must be finite and > 0 kg (got nan)",
                             InputError);
        CHECK_THROWS_WITH_AS(read_model(with(block_cap, "[impact]\nheight = inf\n"), "c.toml"),
                             doctest::Contains("[impact] height: must be finite"), InputError);
        CHECK_THROWS_WITH_AS(
            read_model(with("[block]\nmass = 1.0\ndimension = \"2D\"\n"), "c.toml"),
            "c.toml:3: [block] dimension: unknown value \"2D\"; expected one of \"2d\", \"3d\"",
            InputError);
    }

    TEST_CASE("both height and velocity, or neither") {
        CHECK_THROWS_WITH_AS(
            read_model(with(block_cap, "[impact]\nheight = 4.0\nvelocity = 9.0\n"), "c.toml"),
            "c.toml:10: [impact] velocity: give either height or velocity, not both", InputError);
        CHECK_THROWS_WITH_AS(read_model(with(block_cap, "[impact]\n"), "c.toml"),
                             doctest::Contains("[impact]: missing: give height"), InputError);
    }

    TEST_CASE("v0 = 0 without gravity: nothing moves the block, an error at v0's key naming "
              "the gravity line") {
        const std::string still = "\n[cushion]\ndensity = 2145.0\nwave_speed = 98.3\n"
                                  "thickness = 0.9\n[solver]\ngravity = false\n";
        // block_cap is 7 lines: [impact] on line 8, its key on 9, a blank line, gravity on 16.
        CHECK(read_error(with(block_cap, "[impact]\nvelocity = 0.0\n" + still), "c.toml") ==
              "c.toml:9: [impact] velocity: v0 = 0 m/s with [solver] gravity = false (line 16): "
              "nothing would move the block (no impact velocity and no weight), so there is no "
              "impact to compute; give velocity > 0 m/s, or remove gravity = false");
        CHECK(read_error(with(block_cap, "[impact]\nheight = \"0 m\"\n" + still), "c.toml") ==
              "c.toml:9: [impact] height: H = 0 m gives v0 = 0 m/s with [solver] gravity = false "
              "(line 16): nothing would move the block (no impact velocity and no weight), so "
              "there is no impact to compute; give height > 0 m, or remove gravity = false");
        // Either alone moves the block: v0 = 0 under gravity, or v0 > 0 without it.
        const std::string cushion = "\n[cushion]\ndensity = 2145.0\nwave_speed = 98.3\n"
                                    "thickness = 0.9\n";
        CHECK(read_model(with(block_cap, "[impact]\nvelocity = 0.0\n" + cushion))
                  .impact_model.impact_velocity == 0.0);
        CHECK_FALSE(
            read_model(with(block_cap, "[impact]\nvelocity = 1.0\n" + still)).impact_model.gravity);
    }

    TEST_CASE("inconsistent geometry points at the key") {
        const std::string wide = R"([block]
mass = 2000.0
dimension = "2d"
shape = "cap"
diameter = 0.6
cap_radius = 0.8
cap_height = 0.175
)";
        CHECK_THROWS_WITH_AS(
            read_model(with(wide), "c.toml"),
            doctest::Contains("c.toml:7: [block] cap_height: the cap is wider than the block"),
            InputError);
        const std::string mixed = R"([block]
mass = 2000.0
dimension = "2d"
shape = "flat"
diameter = 1.0
cap_radius = 0.8
)";
        CHECK_THROWS_WITH_AS(
            read_model(with(mixed), "c.toml"),
            doctest::Contains("c.toml:6: [block] cap_radius: does not apply to shape \"flat\""),
            InputError);
        const std::string poly = R"([block]
mass = 2000.0
dimension = "3d"
shape = "profile"
points = [[0.0, 0.0], [0.3, 0.1], [0.2, 0.2]]
)";
        CHECK_THROWS_WITH_AS(
            read_model(with(poly), "c.toml"),
            doctest::Contains("c.toml:5: [block] points: point 3: the profile must be monotone"),
            InputError);
    }

    TEST_CASE("a cushion thicker than 100 m is no cushion: an error with the range, not a run "
              "refused without its key") {
        // 1e6 m used to reach the transmitted-force model, which refused it ("would take
        // 4.8e7 steps") naming no file, line or key.
        const std::string cushion = "\n[cushion]\ndensity = 2145.0\nwave_speed = 98.3\n";
        CHECK(read_error(with(block_cap, rest.substr(0, rest.find("\n[cushion]")) + cushion +
                                             "thickness = 1e6\n"),
                         "c.toml") ==
              "c.toml:15: [cushion] thickness: must be in (0, 100] m (got 1e+06)");
        CHECK(read_model(with(block_cap, rest.substr(0, rest.find("\n[cushion]")) + cushion +
                                             "thickness = 100.0\n"))
                  .impact_model.thickness == 100.0);
    }

    TEST_CASE("cushion values out of range") {
        const std::string bad = "\n[impact]\nvelocity = 10.0\n\n[cushion]\ndensity = "
                                "0.0\nwave_speed = 98.3\nthickness = 0.9\n";
        CHECK_THROWS_WITH_AS(read_model(with(block_cap, bad), "c.toml"),
                             "c.toml:13: [cushion] density: must be > 0 kg/m³ (got 0)", InputError);
        CHECK_THROWS_WITH_AS(
            read_model(with(block_cap, rest + "\n[solver]\nend_fraction = 1.5\n"), "c.toml"),
            "c.toml:19: [solver] end_fraction: must be in (0, 1) (got 1.5)", InputError);
    }

    TEST_CASE("syntax errors and missing files") {
        CHECK_THROWS_WITH_AS(read_model("[block\nmass = 1\n", "c.toml"),
                             doctest::Contains("c.toml:1:7: [block]: the table header has no "
                                               "closing ']'"),
                             InputError);
        CHECK_THROWS_WITH_AS(read_model_file("/nonexistent/case.toml"),
                             doctest::Contains("no such case file"), InputError);
    }

    TEST_CASE("every bundled example with a block reads") {
        for (const auto& entry :
             std::filesystem::directory_iterator(std::string(ROCKSHED_SOURCE_DIR) + "/examples")) {
            const std::string name = entry.path().filename().string();
            if (entry.path().extension() != ".toml" || name == "dem_paper_cushion.toml" ||
                name == "dem_small_box.toml")
                continue;
            CAPTURE(name);
            CHECK_NOTHROW(read_model_file(entry.path().string()));
        }
    }

    TEST_CASE("posture envelope: a natural block of mass and rock density, run as its governing "
              "posture") {
        const std::string natural = "[block]\nmass = 10000.0\ndimension = \"3d\"\nposture = "
                                    "\"envelope\"\nrock_density = 2700.0\n";
        // The example's cushion: 20 m onto 1.0 m of gravel, Vσ = 350 m/s.
        const std::string gravel = "[impact]\nheight = 20.0\n[cushion]\ndensity = 1700.0\n"
                                   "wave_speed = 350.0\nthickness = 1.0\n";
        const Case c = read_model(with(natural, gravel), "n.toml");
        REQUIRE(c.rock_density.has_value());
        CHECK(*c.rock_density == 2700.0);
        REQUIRE(c.envelope.has_value());
        // The 10 t block on 1.0 m: the flat face (the cube's face, D = 2a/√π) governs, and
        // the case runs it, not the sphere of its volume.
        const rockshed::core::PostureOutcome& g = c.envelope->governing_posture();
        CHECK(g.posture == rockshed::core::Posture::FlatFace);
        CHECK(c.shape.kind == rockshed::core::ShapeKind::Flat);
        CHECK(c.shape.diameter ==
              Approx(2.0 * std::cbrt(10000.0 / 2700.0) / std::sqrt(rockshed::units::pi))
                  .epsilon(1e-14));
        CHECK(c.impact_model.block.profile.max_radius() == Approx(0.5 * c.shape.diameter));
        CHECK(c.sizing.rule == rockshed::core::BlockSizing::Rule::Envelope);
        CHECK_FALSE(read_model(with(block_cap), "c.toml").rock_density.has_value());
        auto error_of = [](const std::string& text) { return read_error(text, "n.toml"); };
        CHECK(error_of(with(natural + "shape = \"flat\"\n")) ==
              "n.toml:6: [block] shape: posture = \"envelope\" derives the block's shapes from its "
              "mass and rock_density: remove shape and its keys");
        CHECK(
            error_of(with("[block]\nmass = 100.0\ndimension = \"2d\"\nposture = \"envelope\"\n"
                          "rock_density = 2700.0\n")) ==
            "n.toml:4: [block] posture: \"envelope\" is for a 3D block (dimension = \"3d\"): a 2D "
            "block has no corner");
        CHECK(error_of(with(block_cap + "rock_density = 2700.0\n")) ==
              "n.toml:8: [block] rock_density: applies to posture = \"envelope\" or "
              "size_from_mass = true only");
        CHECK(
            error_of(with("[block]\nmass = 10000.0\ndimension = \"3d\"\nposture = \"envelope\"\n"))
                .find("[block] rock_density: missing") != std::string::npos);
        // Denser than any natural solid (osmium, iridium: 22.6 t/m³) is no rock: an error with
        // the valid range, not a warning; 0 and NaN too.
        const std::string envelope = "[block]\nmass = 10000.0\ndimension = \"3d\"\nposture = "
                                     "\"envelope\"\nrock_density = ";
        CHECK(error_of(with(envelope + "1e5\n")) ==
              "n.toml:5: [block] rock_density: must be in (0, 22600] kg/m³ (got 100000)");
        CHECK(error_of(with(envelope + "\"27 t/m3\"\n")) ==
              "n.toml:5: [block] rock_density: must be in (0, 22600] kg/m³ (got 27000)");
        CHECK(error_of(with(envelope + "0.0\n")) ==
              "n.toml:5: [block] rock_density: must be in (0, 22600] kg/m³ (got 0)");
        CHECK(error_of(with(envelope + "nan\n")) ==
              "n.toml:5: [block] rock_density: must be finite and in (0, 22600] kg/m³ (got nan)");
        CHECK(error_of(with(envelope + "22600.0\n")).find("rock_density") == std::string::npos);
    }

    TEST_CASE("posture envelope: a posture the model refuses is the posture key's InputError") {
        // A cushion of 1e308 m (found by the fuzzer) used to reach every posture's
        // transmitted-force run, which core refuses with a ComputationError (infinitely many
        // steps); past the cushion's 100 m bound it is now the thickness key's range error,
        // before any posture runs. A ComputationError of a posture is the posture key's
        // InputError: the corner below.
        const std::string text = "[block]\nmass = 20266.0\ndimension = \"3d\"\nposture = "
                                 "\"envelope\"\nrock_density = 9000.0\n[impact]\nheight = "
                                 "20.0\n[cushion]\ndensity = 1700.0\nthickness = 1e308\n"
                                 "wave_speed = 175.1\n";
        CHECK(read_error(text, "n.toml") ==
              "n.toml:10: [cushion] thickness: must be in (0, 100] m (got 1e+308)");
        // One posture refused, the others run (10 t at 3 m/s onto 1 mm): the envelope
        // names the governing posture only with every posture's numbers, so the case
        // fails, naming the corner and its model.
        const std::string one = read_error(
            "[block]\nmass = 10000.0\ndimension = \"3d\"\nposture = \"envelope\"\n"
            "rock_density = 2700.0\n[impact]\nvelocity = 3.0\n[cushion]\ndensity = 1700.0\n"
            "thickness = 0.001\nwave_speed = 350.0\n",
            "n.toml");
        CHECK(one.find("n.toml:4: [block] posture: \"envelope\" runs every posture on this "
                       "cushion and names the governing one only when each has its numbers: "
                       "posture corner (cone, D = ") == 0);
        CHECK(one.find("the transmitted-force model") != std::string::npos);
        CHECK(one.find("posture sphere") == std::string::npos);
        // No impact at all (v0 = 0 without gravity, every posture without a first-wave
        // peak) is refused before the postures run: the velocity key's error, which names
        // the gravity line, not each posture's refusal.
        const std::string none = read_error(
            "[block]\nmass = 10000.0\ndimension = \"3d\"\nposture = \"envelope\"\n"
            "rock_density = 2700.0\n[impact]\nvelocity = 0.0\n[cushion]\ndensity = 1700.0\n"
            "thickness = 1.0\nwave_speed = 350.0\n[solver]\ngravity = false\n",
            "n.toml");
        CHECK(none.find("n.toml:7: [impact] velocity: v0 = 0 m/s with [solver] gravity = false "
                        "(line 13): nothing would move the block") == 0);
        CHECK(none.find("posture") == std::string::npos);
    }

    TEST_CASE("a diameter derived from mass and rock_density past the size bound is "
              "rock_density's error") {
        // 10 t of a rock of 1e-300 kg/m³: D ~ 2.7e101 m, past the 200 m bound; the case has
        // no diameter key, so the error points at rock_density (line 5), for the envelope
        // and for size_from_mass alike.
        const std::string cushion = "[impact]\nheight = 20.0\n[cushion]\ndensity = 1700.0\n"
                                    "thickness = 1.0\nwave_speed = 350.0\n";
        for (const std::string rule :
             {"posture = \"envelope\"\n", "size_from_mass = true\nshape = \"hemisphere\"\n"}) {
            const std::string text = "[block]\nmass = 10000.0\ndimension = \"3d\"\n" + rule;
            CAPTURE(rule);
            const std::string message =
                read_error(text + "rock_density = 1e-300\n" + cushion, "d.toml");
            const int line = rule.find("envelope") != std::string::npos ? 5 : 6;
            CHECK(message.find("d.toml:" + std::to_string(line) +
                               ": [block] rock_density: the block's diameter D = 2.673e+101 m "
                               "derived from mass and rock_density must be <= 200 m") == 0);
        }
        // The corner alone past it (a = 158 m): the envelope's refusal names that posture.
        const std::string corner = read_error("[block]\nmass = 1.065e10\ndimension = \"3d\"\n"
                                              "posture = \"envelope\"\nrock_density = 2700.0\n" +
                                                  cushion,
                                              "d.toml");
        CHECK(corner.find("d.toml:4: [block] posture: \"envelope\" runs every posture") == 0);
        CHECK(corner.find("posture corner (cone, D = 203.2 m): its equivalent shape: must be <= "
                          "200 m") != std::string::npos);
        CHECK(corner.find("posture sphere") == std::string::npos);
    }

    TEST_CASE("size_from_mass: D from mass and rock_density, for the shapes that have one") {
        const std::string sized = "[block]\nmass = 5000.0\ndimension = \"3d\"\nshape = "
                                  "\"hemisphere\"\nsize_from_mass = true\nrock_density = 2650.0\n";
        const Case c = read_model(with(sized), "s.toml");
        CHECK(c.sizing.rule == rockshed::core::BlockSizing::Rule::FromMass);
        CHECK(c.shape.diameter ==
              Approx(std::cbrt(6.0 * 5000.0 / (2650.0 * rockshed::units::pi))).epsilon(1e-14));
        auto error_of = [](const std::string& text) { return read_error(text, "s.toml"); };
        CHECK(error_of(with(sized + "diameter = 1.5\n")) ==
              "s.toml:7: [block] diameter: size_from_mass = true derives D from mass and "
              "rock_density: remove diameter");
        CHECK(error_of(with("[block]\nmass = 5000.0\ndimension = \"3d\"\nshape = \"cone\"\n"
                            "apex_angle = 90.0\nsize_from_mass = true\nrock_density = 2650.0\n")) ==
              "s.toml:6: [block] size_from_mass: shape \"cone\" does not take its size from its "
              "mass: hemisphere and flat do (docs/model.md)");
        CHECK(error_of(with("[block]\nmass = 5000.0\ndimension = \"3d\"\nshape = "
                            "\"hemisphere\"\nsize_from_mass = true\n"))
                  .find("[block] rock_density: missing") != std::string::npos);
    }
    TEST_CASE("a DEM-calibrated Vσ in a case of another density, block or dimension is warned") {
        // The 2D type-2 block (D = 1 m) on 2145 kg/m³, T = 0.9 m; calibrated at 1650 kg/m³
        // with D = 1.0 m and T = 0.9 m in 2D: only the density differs, by 2145/1650 − 1.
        const std::string cal = "[cushion.dem_calibration]\ndensity = 1650.0\ndiameter = "
                                "1.0\nthickness = 0.9\n";
        const Case c = read_model(with(block_cap, rest + cal), "c.toml");
        REQUIRE(c.warnings.size() == 1);
        CHECK(c.warnings[0] ==
              fmt::format("[cushion] wave_speed was calibrated by the DEM with a cushion density "
                          "1650 kg/m³; this case has 2145 kg/m³ ({:+.1f} %, more than 2 %): Vσ "
                          "rises steeply with the density (about 12 m/s per % of Dc on the seed "
                          "paper's sand line); recalibrate for this case",
                          100.0 * (2145.0 / 1650.0 - 1.0)));
        // Within 2 % of the density and 10 % of D and T, and 2D: no warning.
        const std::string near = "[cushion.dem_calibration]\ndensity = 2120.0\ndiameter = "
                                 "1.05\nthickness = 0.85\ndimension = \"2d\"\n";
        CHECK(read_model(with(block_cap, rest + near), "c.toml").warnings.empty());
        // A 3D block of D = 1.5 m: the block and the dimension differ too.
        const std::string block_3d = "[block]\nmass = 2000.0\ndimension = \"3d\"\nshape = "
                                     "\"hemisphere\"\ndiameter = 1.5\n";
        const Case c3 = read_model(
            with(block_3d, rest + "[cushion.dem_calibration]\ndensity = 2145.0\ndiameter = 1.0\n"),
            "c.toml");
        REQUIRE(c3.warnings.size() == 2);
        CHECK(c3.warnings[0].find("a block diameter 1 m; this case has 1.5 m (+50.0 %, more than "
                                  "10 %)") != std::string::npos);
        CHECK(c3.warnings[1].find("calibrated on a 2D DEM and this case is 3D") !=
              std::string::npos);
    }
} // TEST_SUITE

TEST_SUITE("input/case_reader units") {

    const std::string boulder = R"([block]
mass = "5 t"
dimension = "3d"
shape = "hemisphere"
diameter = "150 cm"

[impact]
height = "30 m"

[cushion]
density = "1.6 t/m3"
wave_speed = "540 km/h"
thickness = "1200 mm"

[codes]
lame_constant = "1000 kN/m2"
friction_angle = "35 deg"
)";

    TEST_CASE("a string carries its unit: the case reads the same SI values as plain numbers") {
        const Case c = read_model(boulder, "u.toml");
        const Case si = read_model(R"([block]
mass = 5000
dimension = "3d"
shape = "hemisphere"
diameter = 1.5
[impact]
height = 30
[cushion]
density = 1600
wave_speed = 150
thickness = 1.2
[codes]
lame_constant = 1e6
friction_angle = 35
)",
                                   "si.toml");
        CHECK(c.impact_model.mass == Approx(si.impact_model.mass));
        CHECK(c.shape.diameter == Approx(si.shape.diameter));
        CHECK(c.impact_model.impact_velocity == Approx(si.impact_model.impact_velocity));
        CHECK(c.impact_model.density == Approx(si.impact_model.density));
        CHECK(c.impact_model.wave_speed == Approx(si.impact_model.wave_speed));
        CHECK(c.impact_model.thickness == Approx(si.impact_model.thickness));
        CHECK(c.codes.lame_constant.value() == Approx(*si.codes.lame_constant));
        CHECK(c.codes.friction_angle.value() == Approx(*si.codes.friction_angle));
        // The echo: as given, in file order, in the key's unit.
        REQUIRE(c.given_with_units.size() == 8);
        CHECK(c.given_with_units[0].key == "[block] mass");
        CHECK(c.given_with_units[0].text == "5 t");
        CHECK(c.given_with_units[4].key == "[cushion] wave_speed");
        CHECK(c.given_with_units[4].value == Approx(150.0));
        CHECK(si.given_with_units.empty());
        CHECK(c.warnings.empty());
        CHECK(si.warnings.empty());
    }

    TEST_CASE("a unit of another quantity is an error naming file, line, key, unit and units") {
        CHECK_THROWS_WITH_AS(read_model(with("[block]\nmass = \"2 m\"\n"), "c.toml"),
                             "c.toml:2: [block] mass: \"2 m\": m is not a unit of mass (accepted: "
                             "kg, t, g); m is a unit of length",
                             InputError);
        CHECK_THROWS_WITH_AS(
            read_model(with(block_cap, rest + "[codes]\nfriction_angle = \"35 kPa\"\n"), "c.toml"),
            "c.toml:18: [codes] friction_angle: \"35 kPa\": kPa is not a unit of angle (accepted: "
            "deg, °, rad); kPa is a unit of pressure",
            InputError);
        // The range is checked on the converted value, in the key's unit.
        CHECK_THROWS_WITH_AS(read_model(with("[block]\nmass = \"-2 t\"\n"), "c.toml"),
                             "c.toml:2: [block] mass: must be > 0 kg (got -2000)", InputError);
    }

    TEST_CASE("implausible values are warnings with the likely slip, not errors") {
        std::string slips = with(block_cap, rest);
        slips.replace(slips.find("mass = 2000.0"), 13, "mass = 5");
        slips.replace(slips.find("density = 2145.0"), 16, "density = 1.6");
        const Case c = read_model(slips + "[codes]\nlame_constant = 1000\n", "c.toml");
        REQUIRE(c.warnings.size() == 3);
        CHECK(c.warnings[0] ==
              "[block] mass 5 kg is unusually small for a rockfall block (did you mean \"5 t\"?)");
        CHECK(c.warnings[1].find("(did you mean \"1.6 t/m3\"?)") != std::string::npos);
        CHECK(c.warnings[2].find("(did you mean \"1000 kN/m2\"?)") != std::string::npos);
        CHECK(c.impact_model.mass == 5.0); // used as given
    }

    TEST_CASE("a misspelt required key: did you mean, at the misspelling's line") {
        // [impact] is read without a schema check error here: `heigt` is unknown to the
        // schema, so the check names it first, with the known keys and the near miss.
        CHECK_THROWS_WITH_AS(read_model(with(block_cap, "\n[impact]\nheigt = 40.0\n"), "c.toml"),
                             "c.toml:10: [impact] heigt: unknown key; did you mean \"height\"? "
                             "(known keys here: height, velocity)",
                             InputError);
    }
}

TEST_SUITE("input/case_reader density measures") {
    TEST_CASE("a dry density beyond the Proctor maximum or the limit void ratios is warned") {
        const std::string head = "[block]\nmass = 2000.0\ndimension = \"3d\"\nshape = \"flat\"\n"
                                 "diameter = 1.0\n[impact]\nheight = 10.0\n[cushion]\n"
                                 "wave_speed = 150\nthickness = 1.0\n";
        const Case dense = read_model(head + "density = 1900\nmax_dry_density = 1800\n");
        REQUIRE(dense.warnings.size() == 1);
        CHECK(dense.warnings[0].find("denser than the Proctor maximum") != std::string::npos);
        CHECK(dense.density_measures.degree_of_compaction.value() ==
              Approx(100.0 * 1900.0 / 1800.0));
        // e = 2650/1900 - 1 = 0.395 < e_min = 0.5: Dr > 100 %.
        const Case beyond = read_model(
            head +
            "density = 1900\nmin_void_ratio = 0.5\nmax_void_ratio = 0.9\ngrain_density = 2650\n");
        REQUIRE(beyond.warnings.size() == 1);
        CHECK(beyond.warnings[0].find("is outside [0, 100] %") != std::string::npos);
        CHECK(beyond.warnings[0].find("denser") != std::string::npos);
        const Case inside =
            read_model(head + "density = 1600\nmax_dry_density = 1800\nmin_void_ratio = 0.5\n"
                              "max_void_ratio = 0.9\ngrain_density = 2650\n");
        CHECK(inside.warnings.empty());
    }
}
