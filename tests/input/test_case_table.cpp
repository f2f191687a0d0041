// A case per row of a table on a template: the row's cells replace the template's
// values in its own text (its lines kept), with the units of the header; errors name
// the table's file, line and column, or the template's line of the key.
#include "rockshed/input/case_table.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/input/study.hpp"
#include "rockshed/input/toml_reader.hpp"

#include "temp_dir.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

using namespace rockshed;
using input::InputError;

namespace {

const std::string source_dir = ROCKSHED_SOURCE_DIR;

// A 3D block on a cushion; the Vσ line follows.
const std::string case_head = R"([block]
mass = 2000.0
dimension = "3d"
shape = "hemisphere"
diameter = 1.0
[impact]
height = 10.0
[cushion]
density = 1600.0
thickness = 1.0
)";
const std::string template_text =
    case_head +
    "wave_speed = { data = \"ü.csv\", material = \"sand\", predictor = \"Dc\", value = 89.1 }\n";

// Writes `text` to a file in the build's temporary folder; returns its path.
std::string write(const std::string& name, const std::string& text) {
    static const auto dir = rockshed::test::unique_temp_dir("case-table");
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

} // namespace

TEST_SUITE("input/case_table") {

    TEST_CASE("a row replaces the template's values in place, in the case file's unit") {
        std::vector<input::CaseTableColumn> cols(3);
        cols[0] = {"block.mass [t]", "block",
                   "mass",           "t",
                   1000.0,           input::case_schema().table("block")->key("mass")};
        cols[1] = {"impact.height",
                   "impact",
                   "height",
                   "",
                   1.0,
                   input::case_schema().table("impact")->key("height")};
        cols[2] = {"cushion.wave_speed.value",
                   "cushion.wave_speed",
                   "value",
                   "",
                   1.0,
                   input::case_schema().table("cushion.wave_speed")->key("value")};
        const std::string out =
            input::apply_case_row(template_text, "t.toml", cols, {"5", "", "92.5"}, "c.csv", 3);
        CHECK(out.find("mass = 5000\n") != std::string::npos);
        CHECK(out.find("height = 10.0\n") != std::string::npos); // an empty cell keeps it
        // After a non-ASCII string on the same line (toml++ counts code points).
        CHECK(out.find("predictor = \"Dc\", value = 92.5 }") != std::string::npos);
        // Every line stays where it was.
        CHECK(std::count(out.begin(), out.end(), '\n') ==
              std::count(template_text.begin(), template_text.end(), '\n'));
        CHECK_THROWS_WITH_AS(
            input::apply_case_row(template_text, "t.toml", cols, {"five", "", ""}, "c.csv", 3),
            "c.csv:3: block.mass [t]: expected a number in t, got \"five\"", InputError);
    }

    TEST_CASE("the table's cases: units, every row read as a case file, a bad row fails alone") {
        const std::string tpl = write("template.toml", case_head + "wave_speed = 150.0\n");

        const std::string csv =
            write("cases.csv", "block.mass [t],cushion.density [t/m3],impact.height\n"
                               "5,1.7,30\n"
                               "2,,\n"
                               "-1,,\n");
        const auto cases = input::read_case_table(tpl, csv);
        REQUIRE(cases.size() == 3);
        CHECK(cases[0].readable());
        CHECK(cases[0].name == csv + ":2");
        CHECK(cases[0].model.mass == 5000.0);
        CHECK(cases[0].model.density == doctest::Approx(1700.0).epsilon(1e-15));
        CHECK(cases[0].model.impact_velocity ==
              doctest::Approx(std::sqrt(2.0 * units::standard_gravity * 30.0)).epsilon(1e-15));
        CHECK(cases[1].model.mass == 2000.0);
        CHECK(cases[1].model.density == 1600.0); // the template's
        // A negative mass fails in its own row, at the template's line of [block] mass.
        CHECK_FALSE(cases[2].readable());
        CHECK(cases[2].read_error.find(
                  "template.toml (row 4 of cases.csv):2: [block] mass: must be > 0") !=
              std::string::npos);
    }

    TEST_CASE(
        "header errors: an unknown key, a unit of another quantity, a key the template lacks") {
        const std::string tpl =
            write("t2.toml", "[block]\nmass = 2000.0\ndimension = \"3d\"\nshape = "
                             "\"hemisphere\"\ndiameter = 1.0\n[impact]\nheight = 10.0\n"
                             "[cushion]\ndensity = 1600.0\nwave_speed = 150.0\n");
        CHECK_THROWS_WITH_AS(
            input::read_case_table(tpl, write("a.csv", "block.mas\n5\n")),
            doctest::Contains("column \"block.mas\": [block] mas is not a case key"), InputError);
        CHECK_THROWS_WITH_AS(
            input::read_case_table(tpl, write("b.csv", "block.mass [m]\n5\n")),
            doctest::Contains("column \"block.mass [m]\": m is not a unit of [block] mass "
                              "(kg); accepted: kg, t"),
            InputError);
        const auto lacking =
            input::read_case_table(tpl, write("c.csv", "cushion.thickness\n1.0\n"));
        REQUIRE(lacking.size() == 1);
        CHECK(lacking[0].read_error.find("c.csv:2: cushion.thickness: the template " + tpl +
                                         " gives no [cushion] thickness") != std::string::npos);
        CHECK_THROWS_WITH_AS(
            input::read_case_table(tpl, write("d.csv", "block.mass\n")),
            doctest::Contains("d.csv:1: rows: the file has a header but no data rows"), InputError);
        // One key twice, in other units: refused (the last column used to win silently).
        CHECK_THROWS_WITH_AS(
            input::read_case_table(tpl,
                                   write("e.csv", "block.mass [t],impact.height,block.mass [kg]\n"
                                                  "5,10,5000\n")),
            doctest::Contains("e.csv:1: column \"block.mass [kg]\": the key block.mass is also "
                              "column 1 (\"block.mass [t]\"): one column a key"),
            InputError);
    }

    TEST_CASE("the example table runs on its template with relative data paths") {
        const auto cases = input::read_case_table(source_dir + "/examples/table/template.toml",
                                                  source_dir + "/examples/table/cases.csv");
        REQUIRE(cases.size() == 3);
        for (const auto& c : cases)
            CHECK(c.readable());
        CHECK(cases[1].model.mass == 10000.0);
        CHECK(cases[2].model.block.profile.max_radius() == doctest::Approx(0.55));
    }
}

TEST_SUITE("input/case_table") {
    TEST_CASE("docs/studies.md lists every unit of the table") {
        std::ifstream in(source_dir + "/docs/studies.md");
        const std::string doc((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
        const auto at = doc.find("The units\n  are a table local to this feature");
        REQUIRE(at != std::string::npos);
        const auto end = doc.find("(The unit strings", at);
        REQUIRE(end != std::string::npos);
        // The words of the list, without their trailing punctuation.
        std::set<std::string> words;
        std::istringstream list(doc.substr(at, end - at));
        for (std::string w; list >> w;) {
            while (!w.empty() && (w.back() == ',' || w.back() == ';' || w.back() == '.'))
                w.pop_back();
            words.insert(w);
        }
        for (const auto& u : input::table_unit_table()) {
            CAPTURE(u.unit);
            CHECK(words.count(std::string(u.unit)) == 1);
        }
    }
}
