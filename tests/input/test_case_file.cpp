// One parsed case file serves every command's parts.
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/study.hpp"

#include <fmt/format.h>

#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

namespace input = rockshed::input;
namespace dem = rockshed::dem;
using input::CaseDocument;
using input::CaseParts;
using input::InputError;

namespace {

const std::string source_dir = ROCKSHED_SOURCE_DIR;

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The small DEM scene of the CLI tests (a 2D flat block of 150 kg/m at 4 m/s on a
// 1.0 m x 0.2 m cushion) with a title, a sweep and a Monte Carlo: every part.
const std::string every_part = "[case]\ntitle = \"every part\"\n" +
                               read_text(source_dir + "/tests/cli/cases/dem_small.toml") + R"(
[sweep]
parameter = "mass"
values = [100.0, 200.0]
[uncertainty]
samples = 1000
[uncertainty.velocity]
distribution = "normal"
std = 0.5
)";

int lines(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

} // namespace

TEST_SUITE("input/case_file") {

    TEST_CASE("one parse serves every command's parts") {
        const CaseDocument doc = CaseDocument::from_string(every_part, "all.toml");
        // impact, compare, report: the model.
        const input::CaseFile for_model = input::read_case_parts(doc, {.model = true});
        REQUIRE(for_model.model);
        CHECK_FALSE(for_model.dem_cushion);
        CHECK_FALSE(for_model.sweep);
        CHECK(for_model.model->impact_model.mass == 150.0);
        // dem pack: the DEM cushion only, sized for the block as the runs size it.
        const input::CaseFile pack = input::read_case_parts(doc, {.dem_cushion = true});
        CHECK_FALSE(pack.model);
        REQUIRE(pack.dem_cushion);
        CHECK(pack.dem_cushion->packing.width == 1.0);
        CHECK(pack.dem_cushion->packing.thickness == 0.2); // [dem.packing] gives none: [cushion]
        // dem impact, check: the run, on the model and the cushion it needs.
        const input::CaseFile run = input::read_case_parts(doc, {.dem_run = true});
        REQUIRE(run.dem_run);
        REQUIRE(run.model);
        REQUIRE(run.dem_cushion);
        CHECK(dem::packing_key(run.dem_run->dem.packing) ==
              dem::packing_key(pack.dem_cushion->packing)); // the cushion dem pack packs
        CHECK(run.dem_run->scene.block.mass == 150.0);
        CHECK(run.dem_run->calibration.velocities == std::vector<double>{15.0, 20.0});
        // batch, uncertainty: the model and its studies.
        const input::CaseFile studies =
            input::read_case_parts(doc, {.sweep = true, .uncertainty = true});
        REQUIRE(studies.sweep);
        REQUIRE(studies.uncertainty);
        CHECK(studies.sweep->size() == 2);
        CHECK(studies.uncertainty->settings.samples == 1000);
        REQUIRE(studies.model);
        CHECK(studies.model->impact_model.mass == 150.0);
        CHECK(studies.sweep->axes[0].values == std::vector<double>{100.0, 200.0});
        CHECK_FALSE(studies.dem_run);
        // Everything at once, and the title with every part.
        const input::CaseFile all = input::read_case_parts(doc, input::parts_present(doc));
        CHECK(all.title == "every part");
        CHECK(all.model);
        CHECK(all.dem_cushion);
        CHECK(all.dem_run);
        CHECK(all.sweep);
        CHECK(all.uncertainty);
        CHECK(all.dem_run->model.title == "every part");
    }

    TEST_CASE("parts not in the file: studies stay empty, a needed part is an error") {
        const std::string model_only = every_part.substr(0, every_part.find("[dem]"));
        const CaseDocument doc = CaseDocument::from_string(model_only, "m.toml");
        const input::CaseParts present = input::parts_present(doc);
        CHECK(present.model);
        CHECK_FALSE(present.dem_cushion);
        CHECK_FALSE(present.dem_run);
        const input::CaseFile f = input::read_case_parts(doc, {.sweep = true, .uncertainty = true});
        CHECK_FALSE(f.sweep);
        CHECK_FALSE(f.uncertainty);
        CHECK_THROWS_WITH_AS(
            input::read_case_parts(doc, {.dem_cushion = true}),
            doctest::Contains("m.toml: [dem]: missing (required table): this "
                              "command needs it; docs/case-keys.md lists its keys"),
            input::InputError);
        CHECK_THROWS_AS(input::batch_case_of(input::CaseFile{}, "x.toml"), std::logic_error);
    }

    TEST_CASE("a part reads only its own tables: a bad value elsewhere is not its error") {
        // Names are checked for the whole file; values only by the part that reads them.
        auto with = [](const std::string& table, const std::string& line) {
            std::string text = every_part;
            text.replace(text.find(table) + table.size(), 0, line);
            return text;
        };
        const std::string bad_packing = with("[dem.packing]\n", "fill_factor = 5\n");
        CHECK(input::read_case_string(bad_packing, {.model = true}, "p.toml").model);
        CHECK(input::read_case_string(bad_packing, {.sweep = true, .uncertainty = true}, "p.toml")
                  .uncertainty);
        CHECK_THROWS_WITH_AS(input::read_case_string(bad_packing, {.dem_cushion = true}, "p.toml"),
                             doctest::Contains("p.toml:"), input::InputError);
        CHECK_THROWS_WITH_AS(input::read_case_string(bad_packing, {.dem_cushion = true}, "p.toml"),
                             doctest::Contains("[dem.packing] fill_factor"), input::InputError);
        const std::string bad_scene = with("[dem.scene]\n", "gap = -1.0\n");
        CHECK(input::read_case_string(bad_scene, {.dem_cushion = true}, "s.toml").dem_cushion);
        CHECK_THROWS_WITH_AS(input::read_case_string(bad_scene, {.dem_run = true}, "s.toml"),
                             doctest::Contains("[dem.scene] gap"), input::InputError);
        const std::string bad_mc = with("[uncertainty]\n", "samples_of = 3\n");
        CHECK_THROWS_AS(input::read_case_string(bad_mc, {.model = true}, "u.toml"),
                        input::InputError); // an unknown key: the names, for every part
        const std::string bad_samples = with("[uncertainty]\n", "confidence = 1.5\n");
        const input::CaseFile m = input::read_case_string(bad_samples, {.dem_run = true}, "u.toml");
        CHECK(m.dem_run);
        CHECK_FALSE(m.uncertainty);
        CHECK_THROWS_WITH_AS(input::read_case_string(bad_samples, {.uncertainty = true}, "u.toml"),
                             doctest::Contains("[uncertainty] confidence"), input::InputError);
    }

    TEST_CASE("a missing required table names the file and the table") {
        const std::string cushion_only =
            "[dem]\n[dem.packing]\nwidth = 1.0\nthickness = 0.2\ninterior_margin = 0.04\n";
        CHECK(input::read_case_string(cushion_only, {.dem_cushion = true}, "d.toml").dem_cushion);
        for (const CaseParts parts : {CaseParts{.model = true}, CaseParts{.dem_run = true},
                                      CaseParts{.dem3d = true}, CaseParts{.sweep = true}})
            CHECK_THROWS_WITH_AS(input::read_case_string(cushion_only, parts, "cases/d.toml"),
                                 "cases/d.toml: [block]: missing (required table): this command "
                                 "needs it; docs/case-keys.md lists its keys",
                                 input::InputError);
        const std::string model_only = every_part.substr(0, every_part.find("[dem]"));
        CHECK_THROWS_WITH_AS(input::read_case_string(model_only, {.dem_run = true}, "m.toml"),
                             doctest::Contains("m.toml: [dem]: missing (required table)"),
                             input::InputError);
    }

    TEST_CASE("the 3D scene is a part like the others, on the model it reads") {
        std::string three_d = every_part.substr(0, every_part.find("[dem]"));
        three_d.replace(three_d.find("dimension = \"2d\""), 16, "dimension = \"3d\"");
        const input::CaseFile f = input::read_case_string(three_d, {.dem3d = true}, "3d.toml");
        REQUIRE(f.model);
        REQUIRE(f.dem3d);
        CHECK_FALSE(f.dem_run);
        CHECK(input::is_3d_case(*f.model));
        CHECK(f.dem3d->scene.block.mass == f.model->impact_model.mass);
        CHECK(f.dem3d->scene.thickness == 0.2); // [cushion] thickness
        // A 2D case is refused at [block] dimension, with the line.
        CHECK_THROWS_WITH_AS(input::read_case_string(every_part, {.dem3d = true}, "2d.toml"),
                             doctest::Contains("[block] dimension"), input::InputError);
    }

    TEST_CASE("names are checked once for the whole file, whatever the part asked") {
        const std::string typo = every_part + "[uncertainty.velocty]\ndistribution = \"normal\"\n";
        const std::string expected =
            fmt::format("t.toml:{}: [uncertainty.velocty]: unknown table; did you mean "
                        "[uncertainty.velocity]?",
                        lines(every_part) + 1);
        CHECK_THROWS_WITH_AS(input::read_case_string(typo, {.dem_cushion = true}, "t.toml"),
                             doctest::Contains(expected.c_str()), input::InputError);
    }

    TEST_CASE("the document: its folder, its tables, a missing file") {
        const CaseDocument doc = CaseDocument::from_string(every_part, "cases/all.toml");
        CHECK(doc.directory() == "cases");
        CHECK(doc.has_table("dem.scene"));
        CHECK_FALSE(doc.has_table("solver"));
        CHECK_THROWS_WITH_AS(CaseDocument::from_file("/nonexistent/c.toml"),
                             "/nonexistent/c.toml: file: no such case file", input::InputError);
        const input::CaseFile f = input::read_case_file(
            source_dir + "/examples/dem_paper_5_2_type2.toml", input::CaseParts{.dem_run = true});
        CHECK(f.dem_run->calibration.velocities.size() == 4);
    }
}
