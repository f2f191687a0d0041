#include "rockshed/io/compare_report.hpp"

#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <string>

using namespace rockshed::io;
namespace core = rockshed::core;
namespace units = rockshed::units;

namespace {

// The reference's check inputs as a 3D case: m = 1 t, H = 10 m, R = 0.45 m (flat block
// of diameter 0.9 m), e = 1.0 m, M_E = 10 000 kN/m², φ = 35°.
const std::string check_case = R"(
[block]
mass = 1000.0
dimension = "3d"
shape = "flat"
diameter = 0.9
[impact]
height = 10.0
[cushion]
density = 1600.0
wave_speed = 150.0
thickness = 1.0
[codes]
lame_constant = 1.0e6
plate_load_modulus = 1.0e7
friction_angle = 35.0
)";

const CompareRow& row(const CompareReport& r, const std::string& keyword) {
    for (const auto& x : r.rows)
        if (x.keyword == keyword) return x;
    throw std::logic_error("no row " + keyword);
}

CompareReport report_of(const std::string& toml) {
    const Case c = read_case_string(toml, "c.toml");
    return build_compare_report(c, core::simulate_impact(c.model, c.solver));
}

} // namespace

TEST_SUITE("io/compare_report") {

TEST_CASE("3D case: the formulas reproduce the reference's check values through the case file") {
    const CompareReport r = report_of(check_case);
    CHECK(r.rows.size() == 6);
    CHECK(r.rows.front().keyword == "model");
    CHECK(std::fabs(units::to_kN(*row(r, "labiouse-1996").peak_force) - 938.0) <= 0.5);
    CHECK(std::fabs(units::to_kN(*row(r, "astra-2008").peak_force) - 699.0) <= 0.5);
    CHECK(row(r, "astra-2008").confidence == "source not checked");
    CHECK(row(r, "labiouse-1996").confidence == "checked");
    // Not given in [codes]: listed as needs, not run.
    CHECK_FALSE(row(r, "hertz").evaluated);
    CHECK(row(r, "hertz").needs == std::vector<std::string>{"E* ([codes] contact_modulus)"});
    CHECK_FALSE(row(r, "chinese-tunnel").evaluated);
    // The model's row is the model's result, in N on the 3D block.
    const Case c = read_case_string(check_case, "c.toml");
    const auto result = core::simulate_impact(c.model, c.solver);
    CHECK(*row(r, "model").peak_force == result.summary.peak_force);
    CHECK_FALSE(row(r, "model").peak_force_per_m);
}

TEST_CASE("the Japanese check value through a case: 2 t, 10 m, λ = 1000 kN/m²") {
    std::string toml = check_case;
    toml.replace(toml.find("mass = 1000.0"), 13, "mass = 2000.0");
    const CompareReport r = report_of(toml);
    const CompareRow& japan = row(r, "japan-manual");
    CHECK(std::fabs(units::to_kN(*japan.peak_force) - 967.0) <= 0.5);
    bool alpha_default = false;
    for (const auto& q : japan.inputs) alpha_default = alpha_default || (q.symbol == "α" && *q.value == 1.0);
    CHECK(alpha_default);
}

TEST_CASE("2D case: the model is per metre, the formulas need a 3D block mass") {
    const std::string toml = R"(
[block]
mass = 2000.0
dimension = "2d"
shape = "flat"
diameter = 1.0
[impact]
velocity = 28.0
[cushion]
density = 2145.0
wave_speed = 98.3
thickness = 0.9
[codes]
lame_constant = 1.0e6
)";
    const CompareReport r = report_of(toml);
    const CompareRow& model = row(r, "model");
    CHECK_FALSE(model.peak_force);
    CHECK(model.peak_force_per_m);
    CHECK(model.method.find("per metre") != std::string::npos);
    CHECK_FALSE(row(r, "japan-manual").evaluated);
    CHECK(row(r, "japan-manual").needs ==
          std::vector<std::string>{"m ([codes] block_mass: the case is 2D, its [block] mass is per metre)"});
    const std::string json = format_compare_report(r, ReportFormat::Json);
    CHECK(json.find("\"peak_force_N\": null,\n      \"peak_force_N_per_m\":") != std::string::npos);
    const std::string text = format_compare_report(r, ReportFormat::Text);
    CHECK(text.find("kN/m") != std::string::npos);
    CHECK(text.find("not comparable number for number") != std::string::npos);

    // With [codes] block_mass the formulas run on the real block.
    std::string with_mass = toml + "block_mass = 2000.0\n";
    CHECK(row(report_of(with_mass), "japan-manual").evaluated);
}

TEST_CASE("design scenario: radius from the block unless [codes] gives one") {
    const Case c = read_case_string(check_case, "c.toml");
    const core::DesignScenario s = design_scenario(c);
    CHECK(*s.block_radius.value == doctest::Approx(0.45));
    CHECK(s.block_radius.origin == "[block] diameter / 2");
    CHECK(*s.mass.value == 1000.0);
    CHECK(*s.impact_velocity.value == doctest::Approx(std::sqrt(2 * units::standard_gravity * 10.0)));
    const Case c2 = read_case_string(check_case + "block_radius = 0.8\n", "c.toml");
    CHECK(*design_scenario(c2).block_radius.value == 0.8);
    CHECK(design_scenario(c2).block_radius.origin == "[codes] block_radius");
}

TEST_CASE("JSON: a list of {method, peak_force_N, confidence, inputs}; confidence in every format") {
    const CompareReport r = report_of(check_case);
    const std::string json = format_compare_report(r, ReportFormat::Json);
    for (const char* key : {"\"methods\": [", "\"method\": \"Labiouse, Descoeudres & Montani\"", "\"peak_force_N\":",
                            "\"confidence\": \"source not checked\"", "\"inputs\": [", "\"unit\": \"Pa\""})
        CHECK_MESSAGE(json.find(key) != std::string::npos, key);
    for (const char* f : {"text", "markdown", "csv"}) {
        const std::string out = format_compare_report(r, parse_report_format(f));
        CHECK(out.find("source not checked") != std::string::npos);
        CHECK(out.find("checked") != std::string::npos);
    }
    CHECK(
        format_compare_report(r, ReportFormat::Text).find("needs: E* ([codes] contact_modulus)") !=
        std::string::npos);
    CHECK(format_compare_report(r, ReportFormat::Csv)
              .rfind("method,keyword,evaluated,peak_force_N,peak_force_N_per_m,", 0) == 0);
}

TEST_CASE("non-finite numbers never reach a compare report") {
    CompareReport r = report_of(check_case);
    r.rows[1].peak_force = std::nan("");
    for (const char* f : {"text", "markdown", "csv", "json"})
        CHECK_THROWS_AS(format_compare_report(r, parse_report_format(f)), std::runtime_error);
}

TEST_CASE("a case's wave speed from the regression drives the model and is shown with its origin") {
    const std::string data = std::string(ROCKSHED_SOURCE_DIR) + "/data/seed_paper_table2.csv";
    std::string toml = check_case;
    toml.replace(toml.find("wave_speed = 150.0"), 18,
                 "wave_speed = { data = \"" + data + "\", material = \"sand\", predictor = \"Dc\", value = 89.1 }");
    const Case c = read_case_string(toml, "c.toml");
    CHECK(c.wave_speed.kind == "regression");
    CHECK(c.model.wave_speed == c.wave_speed.value);
    CHECK(c.wave_speed.prediction_low < c.wave_speed.value);
    CHECK(c.wave_speed.value < c.wave_speed.prediction_high);
    const CompareReport r = build_compare_report(c, core::simulate_impact(c.model, c.solver));
    bool shown = false;
    for (const auto& q : row(r, "model").inputs)
        if (q.symbol == "Vσ") shown = q.origin.find("regression on Dc = 89.1 % of Sand") != std::string::npos &&
                                       q.origin.find("95 % prediction interval") != std::string::npos;
    CHECK(shown);
}

} // TEST_SUITE
