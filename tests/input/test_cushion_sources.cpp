#include "rockshed/input/cushion_sources.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/core/wave_speed_regression.hpp"
#include "rockshed/input/case_file.hpp"

#include "temp_dir.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <string>
#include <vector>

using namespace rockshed::input;
namespace core = rockshed::core;

namespace {

const std::string source_dir = ROCKSHED_SOURCE_DIR;

// The readers on a document checked against the case schema, as read_case gives them.
WaveSpeedSource regression(const std::string& toml, std::vector<std::string>* warnings = nullptr,
                           double density = 1600.0) {
    const CaseDocument doc = CaseDocument::from_string(toml, "case.toml");
    TableReader root = doc.root();
    TableReader cushion = root.table("cushion");
    const DensityMeasures measures = read_density_measures(cushion, density);
    TableReader ws = cushion.table("wave_speed");
    std::vector<std::string> ignored;
    return read_wave_speed_regression(ws, source_dir, measures, warnings ? *warnings : ignored);
}

core::DesignInputs codes(const std::string& toml) {
    const CaseDocument doc = CaseDocument::from_string(toml, "case.toml");
    TableReader root = doc.root();
    TableReader c = root.table("codes");
    return read_design_inputs(c);
}

} // namespace

TEST_SUITE("input/cushion_sources") {

    TEST_CASE("wave speed from the regression: value, interval and provenance") {
        const WaveSpeedSource s =
            regression("[cushion]\nwave_speed = { data = \"data/seed_paper_table2.csv\", material "
                       "= \"sand\", predictor = \"Dc\", "
                       "value = 89.1 }\n");
        // The same line fitted independently from the printed sand points.
        const core::LinearFit fit =
            core::fit_line({89.1, 85.8, 95.8, 88.2, 94.9, 88.2}, {180, 106, 214, 129, 237, 150});
        const core::LinePrediction p = core::predict(fit, 89.1, false);
        CHECK(s.kind == WaveSpeedKind::Regression);
        CHECK(s.value == doctest::Approx(p.value));
        CHECK(s.prediction_low == doctest::Approx(p.low));
        CHECK(s.prediction_high == doctest::Approx(p.high));
        CHECK(s.material == "Sand");
        CHECK(s.predictor == DensityPredictor::Dc);
        CHECK(s.predictor_value == 89.1);
        CHECK_FALSE(s.extrapolated);
        CHECK(s.data_file.find("seed_paper_table2.csv") != std::string::npos);
        CHECK(std::fabs(s.value - 154.0) < 1.5); // the paper's Vσmod of S-m2-h2 (whole m/s)
        // The line itself is kept, so that studies do not fit it again.
        CHECK(s.fit.slope == doctest::Approx(fit.slope));
        CHECK(s.fit.intercept == doctest::Approx(fit.intercept));
        CHECK(s.fit.n == 6);
    }

    TEST_CASE(
        "Dc from the dry density and the Proctor maximum: the regression at Dc = rho/rho_max") {
        std::vector<std::string> warnings;
        const WaveSpeedSource s = regression(
            "[cushion]\nmax_dry_density = \"1.8 t/m3\"\nwave_speed = { data = "
            "\"data/seed_paper_table2.csv\", material = \"sand\", predictor = \"Dc\" }\n",
            &warnings, 1600.0);
        const double dc = 100.0 * 1600.0 / 1800.0;
        const core::LinearFit fit =
            core::fit_line({89.1, 85.8, 95.8, 88.2, 94.9, 88.2}, {180, 106, 214, 129, 237, 150});
        CHECK(s.predictor_value == doctest::Approx(dc));
        CHECK(s.predictor_origin == PredictorOrigin::MaxDryDensity);
        CHECK(s.value == doctest::Approx(core::predict(fit, dc, false).value));
        CHECK(warnings.empty()); // sand: R² = 0.88 on 6 points
        // A value that says the same is accepted; one that contradicts the densities is not.
        CHECK(regression("[cushion]\nmax_dry_density = 1800\nwave_speed = { data = "
                         "\"data/seed_paper_table2.csv\", material = \"sand\", predictor = "
                         "\"Dc\", value = 88.9 }\n",
                         nullptr, 1600.0)
                  .predictor_origin == PredictorOrigin::Given);
        CHECK_THROWS_WITH_AS(
            regression("[cushion]\nmax_dry_density = 1800\nwave_speed = { data = "
                       "\"data/seed_paper_table2.csv\", material = \"sand\", predictor = "
                       "\"Dc\", value = 92 }\n",
                       nullptr, 1600.0),
            "case.toml:3: [cushion.wave_speed] value: Dc = 92 % contradicts Dc = 88.89 % from "
            "[cushion] density and max_dry_density (Dc = ρ/ρ_max); give one of them",
            InputError);
        CHECK_THROWS_WITH_AS(
            regression("[cushion]\nwave_speed = { data = \"data/seed_paper_table2.csv\", material "
                       "= \"sand\", predictor = \"Dc\" }\n"),
            "case.toml:2: [cushion.wave_speed] value: missing: give value (Dc in %), or [cushion] "
            "max_dry_density to derive it",
            InputError);
    }

    TEST_CASE("Dr from the void ratios and the grain density") {
        // e = rho_s/rho_d - 1 = 2650/1600 - 1 = 0.65625; Dr = (0.9 - e)/(0.9 - 0.5) = 60.9 %.
        const std::string cushion =
            "[cushion]\nmin_void_ratio = 0.5\nmax_void_ratio = 0.9\ngrain_density = 2650\n";
        const CaseDocument doc = CaseDocument::from_string(cushion, "case.toml");
        TableReader root = doc.root();
        TableReader t = root.table("cushion");
        const DensityMeasures m = read_density_measures(t, 1600.0);
        CHECK(m.void_ratio.value() == doctest::Approx(2650.0 / 1600.0 - 1.0));
        CHECK(m.relative_density.value() ==
              doctest::Approx(100.0 * (0.9 - (2650.0 / 1600.0 - 1.0)) / (0.9 - 0.5)));
        CHECK_FALSE(m.degree_of_compaction);
        std::vector<std::string> warnings;
        const WaveSpeedSource s = regression(
            cushion + "wave_speed = { data = \"data/seed_paper_table2.csv\", material = \"sand\", "
                      "predictor = \"Dr\" }\n",
            &warnings, 1600.0);
        CHECK(s.predictor_value == doctest::Approx(*m.relative_density));
        CHECK(s.predictor_origin == PredictorOrigin::VoidRatios);
        // Incomplete or inconsistent inputs are errors at their key.
        CHECK_THROWS_WITH_AS(regression("[cushion]\nmin_void_ratio = 0.5\nwave_speed = 100\n"),
                             doctest::Contains("[cushion] max_void_ratio: missing: min_void_ratio, "
                                               "max_void_ratio and grain_density give Dr together"),
                             InputError);
        CHECK_THROWS_WITH_AS(
            regression("[cushion]\nmin_void_ratio = 0.9\nmax_void_ratio = 0.5\ngrain_density = "
                       "2650\nwave_speed = { data = \"x\", material = \"sand\", predictor = "
                       "\"Dr\" }\n"),
            "case.toml:3: [cushion] max_void_ratio: must be greater than min_void_ratio = 0.9 "
            "(got 0.5)",
            InputError);
    }

    TEST_CASE("a weak regression is warned with what it means for the interval of Vsigma") {
        // The gravel points of Table 2 on Dc: R² ≈ 0.01.
        std::vector<std::string> warnings;
        const WaveSpeedSource s = regression(
            "[cushion]\nwave_speed = { data = \"data/seed_paper_table2.csv\", material = "
            "\"gravel\", predictor = \"Dc\", value = 88 }\n",
            &warnings);
        REQUIRE(s.fit.r2 < 0.5);
        REQUIRE(warnings.size() == 1);
        CHECK(warnings[0].find(fmt::format("R² = {:.2f}", s.fit.r2)) != std::string::npos);
        CHECK(warnings[0].find(fmt::format("[{:.1f}, {:.1f}] m/s", s.prediction_low,
                                           s.prediction_high)) != std::string::npos);
        CHECK(warnings[0].find("check the design at both ends of that interval") !=
              std::string::npos);
    }

    TEST_CASE(
        "a site's own drop-test table with the same columns works as data, few points warned") {
        const std::string dir = rockshed::test::unique_temp_dir("site-table");
        std::ofstream(dir + "/site.csv")
            << "specimen,material,Dc_percent,Dr_percent,wave_speed_m_s\n"
               "A,site sand,86,30,120\nB,site sand,90,45,160\nC,site sand,94,60,205\n";
        const CaseDocument doc = CaseDocument::from_string(
            "[cushion]\nwave_speed = { data = \"site.csv\", material = \"site sand\", "
            "predictor = \"Dc\", value = 90 }\n",
            dir + "/case.toml");
        TableReader root = doc.root();
        TableReader cushion = root.table("cushion");
        TableReader ws = cushion.table("wave_speed");
        std::vector<std::string> warnings;
        const WaveSpeedSource s = read_wave_speed_regression(ws, doc.directory(), {}, warnings);
        const core::LinearFit fit = core::fit_line({86, 90, 94}, {120, 160, 205});
        CHECK(s.value == doctest::Approx(fit.at(90.0)));
        CHECK(s.material == "site sand");
        REQUIRE(warnings.size() == 1);
        CHECK(warnings[0].find("only 3 points (Student t with 1 degrees of freedom)") !=
              std::string::npos);
        std::filesystem::remove_all(dir);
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

    TEST_CASE("wave speed regression: a density slip out of the data is named as such") {
        // ρ_max = 1.8 (t/m³ written as kg/m³): Dc = 100 · 1600/1.8 ≈ 88 889 %, far outside
        // the sand data; the message names the likely slip, not only allow_extrapolation.
        const std::string text =
            "[cushion]\ndensity = 1600.0\nmax_dry_density = 1.8\nwave_speed = { data = "
            "\"data/seed_paper_table2.csv\", material = \"Sand\", predictor = \"Dc\" }\n";
        auto message = [](const std::string& t) {
            try {
                regression(t);
            } catch (const InputError& e) {
                return std::string(e.what());
            }
            return std::string("no error");
        };
        const std::string m = message(text);
        CHECK(m.find("the likely slip is a density: max_dry_density = 1.8 kg/m³ looks like t/m³ "
                     "(did you mean \"1.8 t/m3\"?)") != std::string::npos);
        CHECK(m.find("if the value is right, set allow_extrapolation = true") != std::string::npos);
        // A density denser than its Proctor maximum (1600 over 1372: Dc = 116.6 %).
        std::string swapped = text;
        swapped.replace(swapped.find("max_dry_density = 1.8"), 21, "max_dry_density = 1372.0");
        CHECK(message(swapped).find("ρ = 1600 kg/m³ is denser than ρ_max = 1372 kg/m³") !=
              std::string::npos);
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
        const std::string no_file =
            "case.toml:2: [cushion.wave_speed] data: no such data file \"data/missing.csv\" (a "
            "relative path is relative to the case file's folder: " +
            source_dir + "/data/missing.csv)";
        CHECK_THROWS_WITH_AS(
            regression(
                "[cushion]\nwave_speed = { data = \"data/missing.csv\", material = \"sand\", "
                "predictor = \"Dr\", value = 20 }\n"),
            no_file.c_str(), InputError);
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
            codes("[codes]\nlame_constant = \"1000 kN/m\"\n"),
            "case.toml:2: [codes] lame_constant: \"1000 kN/m\": kN/m is not a unit of pressure "
            "(accepted: Pa, kPa, MPa, GPa, N/m2, N/m², kN/m2, kN/m², MN/m2, MN/m², N/mm2, N/mm²); "
            "kN/m is a unit of stiffness",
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
                "[cushion.dem_calibration], [dem.particles]"),
            InputError);
    }

} // TEST_SUITE
