// The field tables of [solver] and [dem.calibration]: the schema's keys are the tables'
// rows (quantity, range, the struct's default in the text), the readers fill every row's
// member, and a value outside a row's range is an error naming file, line, key and range.
#include "rockshed/input/settings_fields.hpp"

#include "rockshed/input/case_file.hpp"
#include "rockshed/input/dem_run.hpp"

#include <doctest/doctest.h>

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace input = rockshed::input;
using input::Quantity;

namespace {

const std::string source_dir = ROCKSHED_SOURCE_DIR;

// The analytical base case (examples/paper_5_2_type1.toml's block, impact and cushion),
// lines 1-11; [solver] on line 12, its key on line 13.
const std::string model = "[block]\nmass = 2000.0\ndimension = \"2d\"\nshape = \"flat\"\n"
                          "diameter = 1.0\n[impact]\nheight = 40.0\n[cushion]\ndensity = "
                          "2145.0\nwave_speed = 98.3\nthickness = 0.9\n";

// examples/dem_small_impact.toml (no [dem.calibration]), a DEM run case.
std::string dem_case() {
    std::ifstream in(source_dir + "/examples/dem_small_impact.toml", std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

int lines_of(const std::string& text) {
    int n = 0;
    for (const char ch : text)
        n += ch == '\n';
    return n;
}

std::string error_of(const std::string& text, input::CaseParts parts) {
    try {
        (void)input::read_case_string(text, parts, "s.toml");
    } catch (const input::InputError& e) {
        return e.what();
    }
    return "no error";
}

// A value inside each row's range and not its default (every row must have one here).
const std::map<std::string, double> inside{
    {"dt", 1e-4},           {"duration", 0.002},       {"rtol", 1e-8},
    {"end_fraction", 0.05}, {"output_interval", 1e-4}, {"seeds", 4.0},
    {"tolerance", 0.02},    {"max_iterations", 7.0},   {"resettle_time", 0.02},
};

// A value outside the row's range: below its lower end (at it, if that end is open).
double outside(const rockshed::core::Range& r) {
    return r.lo_inclusive ? r.lo - 1.0 : r.lo;
}

// The schema's key of each row: its quantity, range, and the meaning with the default.
template <class S>
void check_keys(const std::vector<input::SettingsField<S>>& fields, const char* table) {
    const auto& spec = *input::case_schema().table(table);
    for (const auto& f : fields) {
        CAPTURE(f.key);
        const input::KeySpec* k = spec.key(f.key);
        REQUIRE(k != nullptr);
        CHECK(k->type == (f.quantity == Quantity::Count ? input::ValueType::Integer
                                                        : input::ValueType::Number));
        CHECK(k->quantity == f.quantity);
        CHECK(k->range.lo == f.range.lo);
        CHECK(k->range.hi == f.range.hi);
        CHECK(k->range.lo_inclusive == f.range.lo_inclusive);
        CHECK(k->range.hi_inclusive == f.range.hi_inclusive);
        CHECK(k->doc.find(std::string(f.meaning) + fmt::format("; default {:g}", f.get(S{}))) == 0);
    }
}

} // namespace

TEST_SUITE("input/settings_fields") {

    TEST_CASE("the schema's [solver] and [dem.calibration] keys are the tables' rows") {
        check_keys(input::solver_field_table(), "solver");
        check_keys(input::calibration_field_table(), "dem.calibration");
        // The defaults are the structs' (what a case without the key runs).
        CHECK(input::case_schema().table("solver")->key("rtol")->doc.find("default 1e-10") !=
              std::string::npos);
        CHECK(input::case_schema().table("dem.calibration")->key("seeds")->doc.find("default 3") !=
              std::string::npos);
        // The keys beside the tables, in the schema's order around them.
        const auto& solver = input::case_schema().table("solver")->keys;
        REQUIRE(solver.size() == input::solver_field_table().size() + 3);
        CHECK(solver.front().key == "integrator");
        CHECK(solver[solver.size() - 2].key == "end_criterion");
        CHECK(solver.back().key == "gravity");
    }

    TEST_CASE("[solver]: every row is read into its member, and out of range names its range") {
        for (const input::SolverField& f : input::solver_field_table()) {
            const std::string key(f.key);
            CAPTURE(key);
            REQUIRE(inside.count(key) == 1);
            const double v = inside.at(key);
            CHECK(v != f.get(rockshed::core::SolverSettings{}));
            // dt is the paper scheme's step (the adaptive integrator refuses it).
            const std::string paper = key == "dt" ? "integrator = \"paper\"\n" : "";
            const std::string text = model + "[solver]\n" + fmt::format("{} = {:g}\n", key, v);
            const input::CaseFile c =
                input::read_case_string(text + paper, {.model = true}, "s.toml");
            CHECK(f.get(c.model->solver) == v);
            const std::string bad =
                model + "[solver]\n" + fmt::format("{} = {:g}\n", key, outside(f.range)) + paper;
            const std::string message = error_of(bad, {.model = true});
            CHECK(message.find("s.toml:13: [solver] " + key + ": must be " +
                               f.range.describe(input::unit_of(f.quantity))) == 0);
        }
        CHECK(error_of(model + "[solver]\nrtoll = 1e-8\n", {.model = true})
                  .find("s.toml:13: [solver] rtoll: unknown key; did you mean \"rtol\"?") == 0);
    }

    TEST_CASE("[dem.calibration]: every row is read into its member, and out of range names its "
              "range") {
        const std::string base = dem_case() + "[dem.calibration]\n";
        const int line = lines_of(base) + 1;
        for (const input::CalibrationField& f : input::calibration_field_table()) {
            const std::string key(f.key);
            CAPTURE(key);
            REQUIRE(inside.count(key) == 1);
            const double v = inside.at(key);
            CHECK(v != f.get(rockshed::studies::CalibrationSettings{}));
            const input::CaseFile c = input::read_case_string(
                base + fmt::format("{} = {:g}\n", key, v), {.dem_run = true}, "s.toml");
            CHECK(f.get(c.dem_run->calibration) == v);
            const std::string message = error_of(
                base + fmt::format("{} = {:g}\n", key, outside(f.range)), {.dem_run = true});
            CHECK(message.find(fmt::format("s.toml:{}: [dem.calibration] {}: must be {}", line, key,
                                           f.range.describe(input::unit_of(f.quantity)))) == 0);
        }
        CHECK(error_of(base + "seed = 4\n", {.dem_run = true})
                  .find(fmt::format("s.toml:{}: [dem.calibration] seed: unknown key; did you mean "
                                    "\"seeds\"?",
                                    line)) == 0);
    }
}
