#include "rockshed/io/cushion_sources.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/core/wave_speed_regression.hpp"
#include "rockshed/io/case_file.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

using namespace rockshed::io;
namespace core = rockshed::core;

namespace {

const std::string source_dir = ROCKSHED_SOURCE_DIR;

// The readers on a document checked against the case schema, as read_case gives them.
WaveSpeedSource regression(const std::string& toml) {
    const CaseDocument doc = CaseDocument::from_string(toml, "case.toml");
    TableReader root = doc.root();
    TableReader cushion = root.table("cushion");
    TableReader ws = cushion.table("wave_speed");
    return read_wave_speed_regression(ws, source_dir);
}

core::DesignInputs codes(const std::string& toml) {
    const CaseDocument doc = CaseDocument::from_string(toml, "case.toml");
    TableReader root = doc.root();
    TableReader c = root.table("codes");
    return read_design_inputs(c);
}

} // namespace

TEST_SUITE("io/cushion_sources") {

    TEST_CASE("wave speed from the regression: value, interval and provenance") {
        const WaveSpeedSource s =
            regression("[cushion]\nwave_speed = { data = \"data/seed_paper_table2.csv\", material "
                       "= \"sand\", predictor = \"Dc\", "
                       "value = 89.1 }\n");
        // The same line fitted independently from the printed sand points.
        const core::LinearFit fit =
            core::fit_line({89.1, 85.8, 95.8, 88.2, 94.9, 88.2}, {180, 106, 214, 129, 237, 150});
        const core::LinePrediction p = core::predict(fit, 89.1, false);
        CHECK(s.kind == "regression");
        CHECK(s.value == doctest::Approx(p.value));
        CHECK(s.prediction_low == doctest::Approx(p.low));
        CHECK(s.prediction_high == doctest::Approx(p.high));
        CHECK(s.material == "Sand");
        CHECK(s.predictor == "Dc");
        CHECK(s.predictor_value == 89.1);
        CHECK_FALSE(s.extrapolated);
        CHECK(s.data_file.find("seed_paper_table2.csv") != std::string::npos);
        CHECK(std::fabs(s.value - 154.0) < 1.5); // the paper's Vσmod of S-m2-h2 (whole m/s)
        // The line itself is kept, so that studies do not fit it again.
        CHECK(s.fit.slope == doctest::Approx(fit.slope));
        CHECK(s.fit.intercept == doctest::Approx(fit.intercept));
        CHECK(s.fit.n == 6);
    }

    TEST_CASE("wave speed regression: extrapolation refused unless allowed") {
        const std::string head =
            "[cushion]\nwave_speed = { data = \"data/seed_paper_table2.csv\", material = \"Sand\", "
            "predictor = \"Dr\", value = 90.0";
        CHECK_THROWS_WITH_AS(
            regression(head + " }\n"),
            doctest::Contains(
                "case.toml:2: [cushion.wave_speed] value: 90 % is outside the data range "
                "[2.7, 74] %"),
            InputError);
        CHECK_THROWS_WITH_AS(regression(head + " }\n"),
                             doctest::Contains("set allow_extrapolation = true"), InputError);
        const WaveSpeedSource s = regression(head + ", allow_extrapolation = true }\n");
        CHECK(s.extrapolated);
    }

    TEST_CASE("wave speed regression: bad keys and bad data are clear errors") {
        CHECK_THROWS_WITH_AS(
            regression("[cushion]\nwave_speed = { data = \"data/seed_paper_table2.csv\", material "
                       "= \"clay\", "
                       "predictor = \"Dr\", value = 20 }\n"),
            doctest::Contains("[cushion.wave_speed] material: unknown material \"clay\""),
            InputError);
        CHECK_THROWS_WITH_AS(
            regression("[cushion]\nwave_speed = { data = \"data/seed_paper_table2.csv\", material "
                       "= \"sand\", "
                       "predictor = \"e\", value = 20 }\n"),
            doctest::Contains("[cushion.wave_speed] predictor: unknown value \"e\""), InputError);
        CHECK_THROWS_WITH_AS(regression("[cushion]\nwave_speed = { data = "
                                        "\"data/seed_paper_table2.csv\", material = \"sand\", "
                                        "predictor = \"Dr\", value = 20, extrapolate = true }\n"),
                             doctest::Contains("[cushion.wave_speed] extrapolate: unknown key"),
                             InputError);
        CHECK_THROWS_WITH_AS(
            regression(
                "[cushion]\nwave_speed = { data = \"data/missing.csv\", material = \"sand\", "
                "predictor = \"Dr\", value = 20 }\n"),
            doctest::Contains("missing.csv: file: cannot open the data file"), InputError);
        CHECK_THROWS_WITH_AS(regression("[cushion]\nwave_speed = { material = \"sand\", predictor "
                                        "= \"Dr\", value = 20 }\n"),
                             doctest::Contains("[cushion.wave_speed] data: missing (required key)"),
                             InputError);
    }

    TEST_CASE("[codes]: units (SI, friction angle in degrees) and absent keys") {
        const core::DesignInputs in =
            codes("[codes]\nlame_constant = 1.0e6\nplate_load_modulus = 1.0e7\n"
                  "friction_angle = 35\nunit_weight = 18.0e3\ncontact_modulus = 2.5e6\n"
                  "block_radius = 0.45\nblock_mass = 2000\nalpha = 1.2\n");
        CHECK(*in.lame_constant == 1.0e6);
        CHECK(*in.plate_load_modulus == 1.0e7);
        CHECK(*in.friction_angle == doctest::Approx(35.0 * rockshed::units::pi / 180.0));
        CHECK(*in.unit_weight == 18.0e3);
        CHECK(*in.contact_modulus == 2.5e6);
        CHECK(*in.block_radius == 0.45);
        CHECK(*in.block_mass == 2000.0);
        CHECK(in.alpha_rule == core::AlphaRule::Given);
        CHECK(in.alpha == 1.2);

        const core::DesignInputs empty = codes("[codes]\n");
        CHECK_FALSE(empty.lame_constant);
        CHECK_FALSE(empty.friction_angle);
        CHECK(empty.alpha_rule == core::AlphaRule::Default);

        CHECK(codes("[codes]\nalpha_form = \"D_over_T_pow_0.5\"\n").alpha_rule ==
              core::AlphaRule::SqrtDOverT);
        CHECK(codes("[codes]\nalpha_form = \"T_over_D_pow_-0.58\"\n").alpha_rule ==
              core::AlphaRule::TOverDPower);
    }

    TEST_CASE("[codes]: errors name the file, line and key") {
        CHECK_THROWS_WITH_AS(
            codes("[codes]\nalpha = 1.2\nalpha_form = \"D_over_T_pow_0.5\"\n"),
            "case.toml:3: [codes] alpha_form: give either alpha or alpha_form, not both",
            InputError);
        CHECK_THROWS_WITH_AS(codes("[codes]\nalpha = 0.8\n"),
                             "case.toml:2: [codes] alpha: must be >= 1 (got 0.8)", InputError);
        CHECK_THROWS_WITH_AS(codes("[codes]\nfriction_angle = 95\n"),
                             "case.toml:2: [codes] friction_angle: must be in (0, 90) deg (got 95)",
                             InputError);
        CHECK_THROWS_WITH_AS(codes("[codes]\nlambda = 1e6\n"),
                             doctest::Contains("case.toml:2: [codes] lambda: unknown key"),
                             InputError);
        CHECK_THROWS_WITH_AS(
            codes("[codes]\nlame_constant = \"1000 kN/m2\"\n"),
            "case.toml:2: [codes] lame_constant: expected a number in Pa, got a string",
            InputError);
        CHECK_THROWS_WITH_AS(
            codes("[codes]\nblock_mas = 2000\n"),
            doctest::Contains(
                "case.toml:2: [codes] block_mas: unknown key; did you mean \"block_mass\"?"),
            InputError);
        // A key of another table, written here: the message says where it belongs.
        CHECK_THROWS_WITH_AS(
            codes("[codes]\ndensity = 1600\n"),
            doctest::Contains(
                "case.toml:2: [codes] density: unknown key; it is a key of [cushion], "
                "[dem.particles]"),
            InputError);
    }

} // TEST_SUITE
