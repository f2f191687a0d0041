#include "rockshed/input/dem_case.hpp"

#include "rockshed/input/case_file.hpp"
#include "rockshed/input/toml_reader.hpp"

#include <doctest/doctest.h>

#include <filesystem>

#include <cmath>
#include <cstdlib>

using doctest::Approx;
using rockshed::input::DemCase;
using rockshed::input::InputError;

namespace {

// The DEM cushion part of a case, as dem pack reads it.
DemCase read_cushion(const std::string& text, const std::string& name) {
    return *rockshed::input::read_case_string(text, {.dem_cushion = true}, name).dem_cushion;
}

} // namespace

TEST_SUITE("input/dem_case_reader") {
    TEST_CASE("an empty [dem] gives the seed paper's Table 1 and scene") {
        const DemCase c = read_cushion("[dem]\n", "c.toml");
        CHECK(c.world.time_step == 2e-5);
        CHECK(c.packing.d_min == 0.02);
        CHECK(c.packing.d_max == 0.04);
        CHECK(c.packing.density == 2650.0);
        CHECK(c.world.material.normal_stiffness == 2e7);
        CHECK(c.world.material.shear_stiffness == 5e6);
        CHECK(c.world.material.friction_coefficient == Approx(0.466).epsilon(1e-3));
        CHECK(c.packing.width == 5.0);
        CHECK(c.packing.thickness == 0.9);
        CHECK(c.cache);
    }

    TEST_CASE("a packing stage of more than 10 million steps is refused at its key") {
        auto error_of = [](const std::string& text) {
            try {
                (void)read_cushion(text, "c.toml");
            } catch (const rockshed::input::InputError& e) {
                return std::string(e.what());
            }
            return std::string("no error");
        };
        // 600 s at 5e-5 s: 1.2e7 steps (the default 4 s is 8e4).
        CHECK(error_of("[dem]\n[dem.packing]\nmax_deposition_time = 600.0\n") ==
              "c.toml:3: [dem.packing] max_deposition_time: 600 s at a time step of 5e-05 s is "
              "1.2e+07 steps, more than the bound of 1e+07 for one stage of the DEM (README "
              "\"What happens on bad input\"): shorten max_deposition_time or lengthen "
              "time_step");
        CHECK(
            error_of("[dem]\n[dem.packing]\nmax_settle_time = 501.0\n")
                .find("c.toml:3: [dem.packing] max_settle_time: 501 s at a time step of 5e-05 s is "
                      "1e+07 steps") == 0);
        // A tiny time step makes the default 4 s too long: the time step is named.
        CHECK(error_of("[dem]\ntime_step = 1e-7\n[dem.packing]\ntime_step = 1e-7\n")
                  .find("c.toml:4: [dem.packing] time_step: 4 s at a time step of 1e-07 s is 4e+07 "
                        "steps") == 0);
        // Below the bound: accepted (499 s at 5e-5 s is 9.98e6 steps).
        CHECK(error_of("[dem]\n[dem.packing]\nmax_settle_time = 499.0\n") == "no error");
    }

    TEST_CASE("values are read in SI, angles in degrees") {
        const DemCase c = read_cushion(R"(
[case]
title = "t"
[dem]
time_step = 1.0e-5
seed = 42
cache = false
[dem.particles]
d_min = 0.025
d_max = 0.035
[dem.contact]
friction_angle = 30.0
no_tension = "spring_only"
[dem.packing]
width = 2.0
thickness = 0.5
deposition_friction_angle = 0.0
)",
                                       "c.toml");
        CHECK(c.title == "t");
        CHECK(c.world.time_step == 1e-5);
        CHECK(c.packing.seed == 42);
        CHECK_FALSE(c.cache);
        CHECK(c.packing.d_min == 0.025);
        CHECK(c.packing.material.friction_coefficient == Approx(std::tan(30.0 * M_PI / 180.0)));
        CHECK(c.world.material.no_tension == rockshed::dem::NoTension::SpringOnly);
        CHECK(c.packing.deposition_friction_coefficient == 0.0);
        CHECK(c.packing.width == 2.0);
    }

    TEST_CASE("errors name file, line and key") {
        CHECK_THROWS_WITH_AS(read_cushion("[dem]\n[dem.particles]\nd_min = -0.02\n", "c.toml"),
                             "c.toml:3: [dem.particles] d_min: must be > 0 m (got -0.02)",
                             InputError);
        CHECK_THROWS_WITH_AS(
            read_cushion("[dem]\n[dem.particles]\nd_min = 0.03\nd_max = 0.02\n", "c.toml"),
            "c.toml:4: [dem.particles] d_max: must be >= d_min = 0.03 m, got 0.02", InputError);
        CHECK_THROWS_WITH_AS(
            read_cushion("[dem]\n[dem.contact]\nfriction_angle = 95\n", "c.toml"),
            doctest::Contains("c.toml:3: [dem.contact] friction_angle: must be in [0, 90) deg"),
            InputError);
        CHECK_THROWS_WITH_AS(read_cushion("[dem]\n[dem.contact]\nkn = 1e7\n", "c.toml"),
                             doctest::Contains("c.toml:3: [dem.contact] kn"), InputError);
        CHECK_THROWS_WITH_AS(read_cushion("[case]\n", "c.toml"),
                             doctest::Contains("c.toml: [dem]: missing (required table)"),
                             InputError);
        CHECK_THROWS_WITH_AS(
            read_cushion("[dem]\n[dem.contact]\nno_tension = \"some\"\n", "c.toml"),
            doctest::Contains("c.toml:3: [dem.contact] no_tension: unknown value"), InputError);
    }

    TEST_CASE("the cushion of a whole case file is sized for its block, as the runs size it") {
        // The tables of a DEM run are another part: dem pack reads the cushion of every
        // DEM case file.
        const DemCase c = read_cushion(R"([block]
mass = 2000.0
dimension = "2d"
shape = "flat"
diameter = 1.0
[impact]
height = 30.0
[cushion]
density = 2145.0
wave_speed = 98.3
thickness = 1.2
[dem]
seed = 7
[dem.packing]
width = 3.0
[dem.scene]
mode = "free_fall"
[dem.calibration]
velocities = [7.0, 14.0]
)",
                                       "c.toml");
        CHECK(c.packing.seed == 7);
        CHECK(c.packing.width == 3.0);
        CHECK_FALSE(c.width_derived);
        CHECK(c.packing.thickness == 1.2); // [dem.packing] gives none: [cushion] thickness
        CHECK(c.thickness_from_cushion);
        // `dem pack` reads every shipped DEM case: examples/dem_*.toml and the
        // cross-validation scenes of docs/validation/cases/, [dem.scene] and
        // [dem.calibration] included.
        const std::string root = ROCKSHED_SOURCE_DIR;
        int read = 0;
        for (const char* dir : {"/examples", "/docs/validation/cases"})
            for (const auto& entry : std::filesystem::directory_iterator(root + dir)) {
                const std::string name = entry.path().filename().string();
                if (entry.path().extension() != ".toml" ||
                    (std::string(dir) == "/examples" && name.rfind("dem_", 0) != 0))
                    continue;
                CAPTURE(name);
                CHECK_NOTHROW(
                    rockshed::input::read_case_file(entry.path().string(), {.dem_cushion = true}));
                ++read;
            }
        CHECK(read >= 14); // 10 examples, 4 cross-validation scenes
    }

    TEST_CASE("unknown key with a hint, unknown table, misplaced key") {
        CHECK_THROWS_WITH_AS(
            read_cushion("[dem]\n[dem.particles]\nd_mn = 0.03\n", "c.toml"),
            "c.toml:3: [dem.particles] d_mn: unknown key; did you mean \"d_min\"? (known keys "
            "here: d_min, d_max, density)",
            InputError);
        CHECK_THROWS_WITH_AS(read_cushion("[dem]\n[dem.partcles]\nd_min = 0.03\n", "c.toml"),
                             doctest::Contains("c.toml:2: [dem.partcles]: unknown table; did you "
                                               "mean [dem.particles]?"),
                             InputError);
        CHECK_THROWS_WITH_AS(
            read_cushion("[dem]\nnormal_stiffness = 1e7\n", "c.toml"),
            doctest::Contains("c.toml:2: [dem] normal_stiffness: unknown key; it is "
                              "a key of [dem.contact]"),
            InputError);
    }

    TEST_CASE("bad values state the range, on the key's line") {
        CHECK_THROWS_WITH_AS(read_cushion("[dem]\n[dem.packing]\nfill_factor = 5\n", "c.toml"),
                             "c.toml:3: [dem.packing] fill_factor: must be in [1, 3] (got 5)",
                             InputError);
        CHECK_THROWS_WITH_AS(read_cushion("[dem]\nseed = -1\n", "c.toml"),
                             "c.toml:2: [dem] seed: must be >= 0 (got -1)", InputError);
        CHECK_THROWS_WITH_AS(
            read_cushion("[dem]\n[dem.packing]\nmax_calibration_runs = 0\n", "c.toml"),
            "c.toml:3: [dem.packing] max_calibration_runs: must be in [1, 50] (got 0)", InputError);
    }

    TEST_CASE("a time step above the stability limit is refused with the limit") {
        CHECK_THROWS_WITH_AS(
            read_cushion("[dem]\ntime_step = 1e-3\n", "c.toml"),
            doctest::Contains(
                "c.toml:2: [dem] time_step: 0.001 s exceeds the stability limit 7.875e-05 s"),
            InputError);
        CHECK_THROWS_WITH_AS(
            read_cushion("[dem]\n[dem.packing]\ntime_step = 2e-4\n", "c.toml"),
            doctest::Contains(
                "c.toml:3: [dem.packing] time_step: 0.0002 s exceeds the stability limit"),
            InputError);
    }

    TEST_CASE("a box too narrow for the clumps is refused") {
        CHECK_THROWS_WITH_AS(
            read_cushion("[dem]\n[dem.packing]\nwidth = 0.1\n", "c.toml"),
            doctest::Contains("c.toml:3: [dem.packing] width: must hold at least two"), InputError);
    }

    TEST_CASE("a relative cache_dir is taken relative to the case file") {
        const DemCase c = read_cushion("[dem]\ncache_dir = \"cache\"\n", "cases/c.toml");
        CHECK(c.cache_dir == "cases/cache");
    }

    TEST_CASE("a case's cache_dir stays in the case's folder or the user cache") {
        setenv("ROCKSHED_CACHE_DIR", "/tmp/rockshed-cache-test", 1);
        const DemCase user = read_cushion(
            "[dem]\ncache_dir = \"/tmp/rockshed-cache-test/packings\"\n", "cases/c.toml");
        CHECK(user.cache_dir == "/tmp/rockshed-cache-test/packings");
        CHECK_THROWS_WITH_AS(
            read_cushion("[dem]\ncache_dir = \"/var/cache/x\"\n", "cases/c.toml"),
            "cases/c.toml:2: [dem] cache_dir: \"/var/cache/x\" is outside the case's folder and "
            "the user cache (/tmp/rockshed-cache-test): a case file may not make rockshed write "
            "there; give the folder with --cache-dir",
            InputError);
        CHECK_THROWS_WITH_AS(
            read_cushion("[dem]\ncache_dir = \"../../x\"\n", "cases/c.toml"),
            doctest::Contains("[dem] cache_dir: \"cases/../../x\" is outside the case's folder"),
            InputError);
        CHECK_THROWS_AS(
            read_cushion("[dem]\ncache_dir = \"/tmp/rockshed-cache-test-2\"\n", "cases/c.toml"),
            InputError); // a sibling with the same prefix is not inside
        unsetenv("ROCKSHED_CACHE_DIR");
    }

    TEST_CASE("the cache directory follows ROCKSHED_CACHE_DIR") {
        setenv("ROCKSHED_CACHE_DIR", "/tmp/rockshed-cache-test", 1);
        CHECK(rockshed::input::default_dem_cache_dir() == "/tmp/rockshed-cache-test");
        unsetenv("ROCKSHED_CACHE_DIR");
        CHECK(rockshed::input::default_dem_cache_dir() != "/tmp/rockshed-cache-test");
    }
}

TEST_SUITE("input/dem_case_reader plausibility") {
    TEST_CASE("a grain density in t/m3 written as kg/m3 is warned, a unit string is read") {
        const auto slip = read_cushion(
            "[dem]\nseed = 1\ntime_step = \"0.5 us\"\n[dem.particles]\ndensity = 2.65\n", "d.toml");
        REQUIRE(slip.warnings.size() == 1);
        CHECK(slip.warnings[0].find("[dem.particles] density 2.65 kg/m³ is unusually small") == 0);
        const auto units = read_cushion(
            "[dem]\nseed = 1\ntime_step = \"0.5 us\"\n[dem.particles]\ndensity = \"2.65 "
            "t/m3\"\nd_min = \"8 mm\"\nd_max = \"12 mm\"\n",
            "d.toml");
        CHECK(units.warnings.empty());
        CHECK(units.packing.density == doctest::Approx(2650.0));
        CHECK(units.packing.d_min == doctest::Approx(0.008));
    }
}
