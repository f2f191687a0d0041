// The check of a parsed case file against the schema: file, line and key of the first
// unknown name, the known names of its table, and a hint.
#include "rockshed/input/case_schema.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

using rockshed::input::case_schema;
using rockshed::input::InputError;
using rockshed::input::TomlDocument;

namespace {

const std::string source_dir = ROCKSHED_SOURCE_DIR;

void check(const std::string& text) {
    const TomlDocument doc = TomlDocument::from_string(text, "c.toml");
    case_schema().check(doc.root(), doc.file());
}

} // namespace

TEST_SUITE("input/case_schema_check") {

    TEST_CASE("the check accepts every table of every part") {
        CHECK_NOTHROW(check("[case]\ntitle = \"t\"\n[block]\nmass = 1\n[impact]\n[cushion]\n"
                            "wave_speed = { data = \"d.csv\" }\n[solver]\n[codes]\n[dem]\n"
                            "[dem.particles]\n[dem.contact]\n[dem.packing]\n[dem.scene]\n"
                            "[dem.calibration]\n[sweep]\n[sweep.second]\n[uncertainty]\n"
                            "[uncertainty.mass]\n[uncertainty.wave_speed.predictor]\n"));
    }

    TEST_CASE("a unit written into a key's name: the unit goes into the value") {
        CHECK_THROWS_WITH_AS(
            check("[block]\nmass = 1\nmass_t = 2\n"),
            doctest::Contains("c.toml:3: [block] mass_t: unknown key; did you mean "
                              "\"mass\"?; a unit goes into the value: mass = "
                              "\"2 t\""),
            InputError);
        CHECK_THROWS_WITH_AS(check("[impact]\nheight_cm = 2\n"),
                             doctest::Contains("a unit goes into the value: height = \"2 cm\""),
                             InputError);
        // A suffix that is no unit of the key's quantity: no such hint.
        std::string other = "no error";
        try {
            check("[block]\nmass = 1\nmass_x = 2\n");
        } catch (const InputError& e) {
            other = e.what();
        }
        CHECK(other.find("c.toml:3: [block] mass_x: unknown key") == 0);
        CHECK(other.find("a unit goes into the value") == std::string::npos);
    }

    TEST_CASE("the check names the first unknown name by line, with a hint") {
        CHECK_THROWS_WITH_AS(
            check("[dem]\nseed = 1\n[dem.packing]\nwidht = 2.0\n[dem.scen]\n"),
            "c.toml:4: [dem.packing] widht: unknown key; did you mean \"width\"? "
            "(known keys here: width, thickness, deposition_friction_angle, "
            "boundary_disc_diameter, time_step, target_void_ratio, "
            "calibrate_deposition_friction, void_ratio_tolerance, "
            "max_calibration_runs, fill_factor, rest_speed, deposition_rest_speed, "
            "max_deposition_time, max_settle_time, interior_margin)",
            InputError);
        CHECK_THROWS_WITH_AS(
            check("[dem]\nseed = 1\n[dem.scen]\nmode = \"free_fall\"\n"),
            "c.toml:3: [dem.scen]: unknown table; did you mean [dem.scene]? (known "
            "tables here: [dem.particles], [dem.contact], [dem.packing], "
            "[dem.scene], [dem.calibration], [dem.scene3d])",
            InputError);
    }

    TEST_CASE("of several problems, the first in the file is named") {
        // [block] sorts before [sweep], but the typo in [sweep] comes first in the file.
        CHECK_THROWS_WITH_AS(check("[sweep]\nvalu = [1.0]\n[block]\nmas = 1.0\n"),
                             doctest::Contains("c.toml:2: [sweep] valu: unknown key; did you mean "
                                               "\"values\"?"),
                             InputError);
    }

    TEST_CASE("an implicit unknown table is named at the line of its first value") {
        CHECK_THROWS_WITH_AS(
            check("[case]\ntitle = \"t\"\n\n[dme.scene]\nmode = \"free_fall\"\n"),
            doctest::Contains("c.toml:4: [dme]: unknown table; did you mean [dem]?"), InputError);
    }

    TEST_CASE("a table given as a value, and a misplaced key") {
        CHECK_THROWS_WITH_AS(check("[dem]\nscene = 1\n"),
                             "c.toml:2: [dem] scene: expected a table [dem.scene], got a value",
                             InputError);
        CHECK_THROWS_WITH_AS(
            check("[dem]\nd_min = 0.01\n"),
            doctest::Contains("c.toml:2: [dem] d_min: unknown key; it is a key of "
                              "[dem.particles], [dem.scene3d] (known keys here: time_step, seed"),
            InputError);
        CHECK_THROWS_WITH_AS(
            check("[solver]\nmode = \"free_fall\"\n"),
            doctest::Contains("c.toml:2: [solver] mode: unknown key; it is a key of "
                              "[dem.scene]"),
            InputError);
    }

    TEST_CASE("every shipped case file passes the check") {
        for (const auto& dir : {source_dir + "/examples", source_dir + "/examples/batch",
                                source_dir + "/tests/cli/cases"})
            for (const auto& entry : std::filesystem::directory_iterator(dir)) {
                // bad_codes.toml is the CLI test of an unknown key.
                if (entry.path().extension() != ".toml" ||
                    entry.path().filename() == "bad_codes.toml")
                    continue;
                CAPTURE(entry.path().string());
                const TomlDocument doc = TomlDocument::from_file(entry.path().string());
                CHECK_NOTHROW(case_schema().check(doc.root(), doc.file()));
            }
    }
}
