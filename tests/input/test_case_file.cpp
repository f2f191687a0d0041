// One parsed case file serves every command's parts.
#include "rockshed/input/case_file.hpp"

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
        const input::Study s = studies.study();
        CHECK(s.base.impact_model.mass == 150.0);
        CHECK(s.sweep->axes[0].values == std::vector<double>{100.0, 200.0});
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
        CHECK_THROWS_AS(input::CaseFile{}.study(), std::logic_error);
    }

    TEST_CASE("names are checked once for the whole file, whatever the part asked") {
        const std::string typo = every_part + "[uncertainty.velocty]\ndistribution = \"normal\"\n";
        const std::string expected =
            fmt::format("t.toml:{}: [uncertainty.velocty]: unknown table; did you mean "
                        "[uncertainty.velocity]?",
                        lines(every_part) + 1);
        CHECK_THROWS_WITH_AS(input::read_case_string_parts(typo, {.dem_cushion = true}, "t.toml"),
                             doctest::Contains(expected.c_str()), input::InputError);
    }

    TEST_CASE("the document: its folder, its tables, a missing file") {
        const CaseDocument doc = CaseDocument::from_string(every_part, "cases/all.toml");
        CHECK(doc.directory() == "cases");
        CHECK(doc.has_table("dem.scene"));
        CHECK_FALSE(doc.has_table("solver"));
        CHECK_THROWS_WITH_AS(CaseDocument::from_file("/nonexistent/c.toml"),
                             "/nonexistent/c.toml: file: no such case file", input::InputError);
        const input::CaseFile f = input::read_case_file_parts(
            source_dir + "/examples/dem_paper_5_2_type2.toml", input::CaseParts{.dem_run = true});
        CHECK(f.dem_run->calibration.velocities.size() == 4);
    }
}
