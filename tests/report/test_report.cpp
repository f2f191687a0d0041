// The report of `rockshed impact`: the same numbers in every format, in the right
// units, from a hand-built case and result.
#include "rockshed/report/html_report.hpp"
#include "rockshed/report/report.hpp"

#include "report_fixtures.hpp"
#include "rockshed/input/data_table.hpp"
#include "rockshed/input/design_scenario.hpp"
#include "rockshed/report/compare_report.hpp"

#include <doctest/doctest.h>

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

using namespace rockshed;
using doctest::Approx;

namespace {

using test::has;

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, sep))
        out.push_back(item);
    return out;
}

/// The fields of one CSV row, read as the program reads its data files.
std::vector<std::string> csv_fields(const std::string& line) {
    return input::split_csv_line(line, "report.csv", 1);
}

std::string impact_text(const input::Case& c, const core::ImpactResult& r, report::ReportFormat f) {
    return report::impact_report(c, r, f, "9.9");
}

} // namespace

TEST_SUITE("report/report") {

    TEST_CASE("Vσ from a regression: F_f and F_t at both ends of its prediction interval") {
        // A flat base without gravity: F_f = ρ Vσ v0 A at the first contact, linear in Vσ.
        input::Case c = test::flat_case();
        c.impact_model.gravity = false;
        c.impact_model.thickness = 0.9;
        c.wave_speed.kind = input::WaveSpeedKind::Regression;
        c.wave_speed.prediction_low = 60.0;
        c.wave_speed.prediction_high = 140.0;
        const core::ImpactResult r = core::simulate_impact(c.impact_model, c.solver);
        const auto slab = core::slab_load(c.impact_model, r.summary);
        const auto ends = studies::wave_speed_ends(c.impact_model, c.solver, 60.0, 140.0);
        REQUIRE(ends.has_value());
        const std::string text =
            report::impact_report(c, r, report::ReportFormat::Text, "9.9", slab, ends);
        REQUIRE(has(text, "Results at the ends of Vσ's 95 % prediction interval"));
        const double a =
            c.impact_model.block.profile.max_projected_area(c.impact_model.block.dimension);
        for (const double vs : {60.0, 140.0}) {
            const double ff =
                c.impact_model.density * vs * c.impact_model.impact_velocity * a; // [N | N/m]
            CHECK(has(text, fmt::format(" {:.1f} ", ff / 1000.0)));
        }
        const std::string json =
            report::impact_report(c, r, report::ReportFormat::Json, "9.9", slab, ends);
        CHECK(has(json, "\"wave_speed_prediction_interval\": ["));
        // compare and the HTML report show the same table beside the central values.
        const report::CompareReport cmp = report::build_compare_report(
            c, studies::compare_methods(r, slab, std::nullopt, ends, input::design_scenario(c),
                                        c.codes));
        CHECK(has(report::format_compare_report(cmp, report::ReportFormat::Text),
                  "Results at the ends of Vσ's 95 % prediction interval"));
        report::HtmlReportInputs in;
        in.case_data = &c;
        in.result = &r;
        in.wave_speed_ends = ends;
        const std::string page = report::html_report(in);
        CHECK(has(page, "<h2>Results at the ends of Vσ's 95 % prediction interval"));
        // … and in the first section, beside the design values.
        CHECK(page.find("data-key=\"peak_force_at_wave_speed_low_N\" data-si=\"" +
                        report::format_exact(ends->low.peak_force, "F_f") + "\"") <
              page.find("<h2>Inputs</h2>"));
        CHECK(has(page, "data-key=\"interval-high_peak_force_N\" data-si=\"" +
                            report::format_exact(ends->high.peak_force, "F_f") + "\""));
        // A low end at or below v0 has no result: a note says why.
        c.wave_speed.prediction_low = 0.5 * c.impact_model.impact_velocity;
        CHECK(has(report::impact_report(c, r, report::ReportFormat::Text, "9.9", slab),
                  "no results at the ends of Vσ's prediction interval"));
    }

    TEST_CASE("inputs given with units, derived Dc and the input warnings reach every format") {
        input::Case c = test::flat_case();
        c.given_with_units = {{"[block] mass", "2 t", 2000.0, "kg"}};
        c.density_measures.max_dry_density = 2400.0;
        c.density_measures.degree_of_compaction = 100.0 * c.impact_model.density / 2400.0;
        c.warnings = {"[codes] lame_constant 1000 Pa is unusually small"};
        const std::string json = impact_text(c, test::model_result(), report::ReportFormat::Json);
        CHECK(has(json, "\"degree_of_compaction_percent\": 89.375"));
        CHECK(has(json, "\"max_dry_density_kg_m3\": 2400"));
        CHECK(has(json, "\"given_with_units\": [\n"));
        CHECK(has(json, "\"given\": \"\\\"2 t\\\"\""));
        CHECK(has(json, "\"value\": 2000"));
        CHECK(
            has(json, "\"warnings\": [\n    \"[codes] lame_constant 1000 Pa is unusually small\""));
        const std::string text = impact_text(c, test::model_result(), report::ReportFormat::Text);
        CHECK(has(text, "Dc = ρ/ρ_max = 89.4 % with ρ_max = 2400 kg/m³"));
        CHECK(has(text, "[block] mass  \"2 t\""));
        CHECK(has(text, "! [codes] lame_constant 1000 Pa is unusually small"));
        const std::string md = impact_text(c, test::model_result(), report::ReportFormat::Markdown);
        CHECK(has(md, "[codes] lame_constant 1000 Pa is unusually small"));
        CHECK(has(md, "\"2 t\""));
        const std::string csv = impact_text(c, test::model_result(), report::ReportFormat::Csv);
        CHECK_FALSE(has(csv, "2 t")); // CSV: one row of SI fields, the warnings counted
        // A density slip is echoed as given, not rounded to "2 kg/m³".
        c.impact_model.density = 1.6;
        CHECK(
            has(impact_text(c, test::model_result(), report::ReportFormat::Text), "ρ = 1.6 kg/m³"));
    }

    TEST_CASE("JSON: the inputs in SI, then the results under unit-suffixed keys, in order") {
        const std::string json =
            impact_text(test::flat_case(), test::model_result(), report::ReportFormat::Json);
        CHECK(json.rfind("{\n  \"rockshed_version\": \"9.9\",\n  \"model\": ", 0) == 0);
        for (const char* part :
             {"\"case\": \"cases/flat.toml\"", "\"dimension\": \"2d\"", "\"per_metre_depth\": true",
              "\"mass_kg\": 2000", "\"wave_speed_source\": \"given\"",
              "\"peak_force_N\": 3707120.94", "\"contact_angle_at_peak_deg\": 28.64788",
              "\"steps\": 47", "\"first_wave_complete\": true", "\"warnings\": []"})
            CHECK_MESSAGE(has(json, part), part);
        // inputs, then the results, then the bookkeeping, warnings and notes
        CHECK(json.find("\"inputs\"") < json.find("\"peak_force_N\""));
        CHECK(json.find("\"time_constant_s\"") < json.find("\"steps\""));
        CHECK(json.find("\"warnings\"") < json.find("\"notes\""));
    }

    TEST_CASE("CSV: one header row and one data row in SI") {
        const auto lines = split(
            impact_text(test::flat_case(), test::model_result(), report::ReportFormat::Csv), '\n');
        REQUIRE(lines.size() == 2);
        const auto head = csv_fields(lines[0]), row = csv_fields(lines[1]);
        REQUIRE(head.size() == row.size());
        CHECK(head.front() == "case");
        CHECK(head.back() == "warnings");
        for (std::size_t i = 0; i < head.size(); ++i) {
            if (head[i] == "peak_force_N")
                CHECK(std::stod(row[i]) == 3707120.94);
            if (head[i] == "time_to_peak_s")
                CHECK(std::stod(row[i]) == 0.0045338);
            if (head[i] == "warnings")
                CHECK(row[i] == ""); // none
        }
    }

    TEST_CASE("text and Markdown in kN per metre and ms for a 2D case, kN for a 3D one") {
        const core::ImpactResult r = test::model_result();
        const std::string text = impact_text(test::flat_case(), r, report::ReportFormat::Text);
        CHECK(has(text, "peak impact force"));
        CHECK(has(text, " 3707.1 kN/m\n"));
        CHECK(has(text, " 4.534 ms\n"));
        CHECK(has(text, " 56.470 kN·s/m\n"));
        CHECK(has(text, " 28.65 deg\n"));
        CHECK(has(text, "per metre of depth"));
        CHECK(has(text, "first (main) wave only"));
        const std::string md = impact_text(test::flat_case(), r, report::ReportFormat::Markdown);
        CHECK(has(md, "| peak impact force | 3707.1 | kN/m |"));
        const std::string text3d = impact_text(test::flat_case(core::Dimension::Axisymmetric3D), r,
                                               report::ReportFormat::Text);
        CHECK(has(text3d, " 3707.1 kN\n"));
        CHECK(has(text3d, " 56.470 kN·s\n"));
        CHECK_FALSE(has(text3d, "kN/m"));
    }

    TEST_CASE("the input echo: block, impact (with the fall height), cushion, solver") {
        input::Case c = test::flat_case();
        c.fall_height = 40.0;
        const auto rows = report::input_rows(c);
        REQUIRE(rows.size() == 5);
        CHECK(rows[0].text ==
              "flat: D = 1.000 m, edge radius 0.000 m; M = 2.000 t per metre of depth");
        CHECK(rows[2].text == "v0 = 28.000 m/s (free fall from H = 40.000 m)");
        CHECK(rows[3].text == "ρ = 2145 kg/m³, Vσ = 98.3 m/s (given), T = 0.900 m, material sand");
        CHECK(has(rows[4].text, "rtol = 1e-10"));
        CHECK(has(impact_text(c, test::model_result(), report::ReportFormat::Json),
                  "\"fall_height_m\": 40"));
    }

    TEST_CASE("warnings appear in every format, marked for a reader") {
        core::ImpactResult r = test::model_result();
        r.summary.warnings = {"penetration beyond the cushion"};
        CHECK(has(impact_text(test::flat_case(), r, report::ReportFormat::Text),
                  "Warnings\n  ! penetration beyond the cushion\n"));
        CHECK(has(impact_text(test::flat_case(), r, report::ReportFormat::Json),
                  "\"warnings\": [\n    \"penetration beyond the cushion\"\n  ]"));
        r.summary.warnings.push_back("a second one, with a comma and \"quotes\"");
        const auto csv_row = csv_fields(
            split(impact_text(test::flat_case(), r, report::ReportFormat::Csv), '\n')[1]);
        CHECK(csv_row.back() ==
              "penetration beyond the cushion; a second one, with a comma and \"quotes\"");
    }

    TEST_CASE("a posture envelope: the warnings of the postures that do not govern reach every "
              "format, labelled by posture") {
        const input::Case c = test::envelope_case_warned();
        REQUIRE(c.envelope->governing_posture().posture == core::Posture::FlatFace);
        const core::ImpactResult r = core::simulate_impact(c.impact_model, c.solver);
        const auto slab = core::slab_load(c.impact_model, r.summary);
        const auto finite = core::finite_cushion(c.impact_model, r.summary);
        const auto text = [&](report::ReportFormat f) {
            return report::impact_report(c, r, f, "9.9", slab, std::nullopt, finite);
        };
        const std::string& w = test::sphere_finite_warning;
        CHECK(has(text(report::ReportFormat::Text), "  ! " + w + "\n"));
        CHECK(has(text(report::ReportFormat::Markdown), w));
        CHECK(has(text(report::ReportFormat::Json), "    \"" + w + "\""));
        const auto csv_row = csv_fields(split(text(report::ReportFormat::Csv), '\n')[1]);
        CHECK(has(csv_row.back(), w));
        // The governing posture's own warnings stay the run's, unlabelled.
        CHECK(
            has(text(report::ReportFormat::Text), "  ! finite cushion extrapolated: D/T = 0.4514"));
    }

    TEST_CASE("a non-finite result is refused in every format, naming its key") {
        core::ImpactResult r = test::model_result();
        r.summary.peak_force = std::numeric_limits<double>::quiet_NaN();
        for (const auto& e : report::report_format_table())
            CHECK_THROWS_WITH_AS(impact_text(test::flat_case(), r, e.format),
                                 doctest::Contains("peak_force_N"), std::runtime_error);
    }

    TEST_CASE("waveform CSV: one row per sample, SI, the angle in degrees") {
        const core::ImpactResult r = test::model_result();
        const auto lines = split(report::waveform_csv(r), '\n');
        CHECK(lines[0] == "t_s,penetration_m,velocity_m_s,stress_Pa,contact_area_m2,projected_area_"
                          "m2,contact_angle_deg,force_N");
        REQUIRE(lines.size() == r.waveform.size() + 1);
        const auto last = split(lines.back(), ',');
        CHECK(std::stod(last[6]) == Approx(0.25 * 180.0 / M_PI));
        CHECK(std::stod(last[7]) == 4.8e5);
    }

    TEST_CASE("the load on the slab: every key in JSON and CSV, finite, the same as the core's") {
        const input::Case c = test::flat_case();
        const core::ImpactResult r = core::simulate_impact(c.impact_model, c.solver);
        const std::optional<core::TransmissionResult> slab =
            core::slab_load(c.impact_model, r.summary);
        REQUIRE(slab.has_value());
        REQUIRE(slab->valid);
        const std::string json =
            report::impact_report(c, r, report::ReportFormat::Json, "9.9", slab);
        for (const char* key :
             {"peak_transmitted_force_N", "time_to_peak_transmitted_s",
              "transmitted_to_impact_ratio", "load_spread_half_width_m", "second_wave_time_s",
              "second_wave_peak_force_N", "slab_load_status"})
            CHECK_MESSAGE(has(json, std::string("\"") + key + "\": "), key);
        CHECK(has(json, "\"slab_load_status\": \"ok\""));
        const std::string csv = report::impact_report(c, r, report::ReportFormat::Csv, "9.9", slab);
        const auto rows = split(csv, '\n');
        REQUIRE(rows.size() >= 2);
        const auto keys = csv_fields(rows[0]), values = csv_fields(rows[1]);
        REQUIRE(keys.size() == values.size());
        for (std::size_t i = 0; i < keys.size(); ++i)
            if (keys[i] == "peak_transmitted_force_N")
                CHECK(std::stod(values[i]) == Approx(slab->peak_transmitted_force).epsilon(1e-6));
        const std::string text =
            report::impact_report(c, r, report::ReportFormat::Text, "9.9", slab);
        CHECK(has(text, "peak transmitted force F_t"));
        CHECK(has(text, "kN/m"));
    }

    TEST_CASE("the load on the slab needs T and is not a result when the block reaches the slab") {
        input::Case c = test::flat_case();
        c.impact_model.thickness = 0.0;
        core::ImpactResult r = core::simulate_impact(c.impact_model, c.solver);
        CHECK_FALSE(core::slab_load(c.impact_model, r.summary).has_value());
        std::string json =
            report::impact_report(c, r, report::ReportFormat::Json, "9.9", std::nullopt);
        CHECK(has(json, "\"peak_transmitted_force_N\": null"));
        CHECK(has(json, "not run (needs: cushion.thickness)"));
        c.impact_model.thickness = 0.05; // thinner than the first wave's penetration
        r = core::simulate_impact(c.impact_model, c.solver);
        const auto slab = core::slab_load(c.impact_model, r.summary);
        REQUIRE(slab.has_value());
        CHECK_FALSE(slab->valid);
        json = report::impact_report(c, r, report::ReportFormat::Json, "9.9", slab);
        CHECK(has(json, "\"peak_transmitted_force_N\": null"));
        CHECK(has(json, "invalid (the block reaches the slab)"));
        CHECK(has(json, "reaches the slab"));
        // The waveform then has no transmitted-force column.
        CHECK_FALSE(has(report::waveform_csv(r, slab), "transmitted_force_N"));
    }

    TEST_CASE(
        "waveform CSV with the load on the slab: two columns more, rows after the first wave") {
        const input::Case c = test::flat_case();
        const core::ImpactResult r = core::simulate_impact(c.impact_model, c.solver);
        const auto slab = core::slab_load(c.impact_model, r.summary);
        REQUIRE(slab.has_value());
        const auto lines = split(report::waveform_csv(r, slab), '\n');
        CHECK(lines[0] == "t_s,penetration_m,velocity_m_s,stress_Pa,contact_area_m2,projected_area_"
                          "m2,contact_angle_deg,force_N,block_force_with_return_N,"
                          "transmitted_force_N");
        REQUIRE(lines.size() > r.waveform.size() + 1);
        const auto after = split(lines.back(), ',');
        REQUIRE(after.size() == 10);
        CHECK(after[1].empty()); // the first wave's columns are empty after it
        CHECK(std::stod(after[0]) > r.waveform.back().time);
        double peak = 0.0;
        for (std::size_t i = 1; i < lines.size(); ++i)
            peak = std::max(peak, std::stod(split(lines[i], ',')[9]));
        CHECK(peak == Approx(slab->peak_transmitted_force).epsilon(0.01));
    }

    TEST_CASE("dimension words") {
        CHECK(report::dimension_keyword(core::Dimension::Plane2D) == "2d");
        CHECK(report::dimension_keyword(core::Dimension::Axisymmetric3D) == "3d");
        CHECK(report::force_unit(core::Dimension::Plane2D) == "kN/m");
        CHECK(report::dimension_phrase(core::Dimension::Axisymmetric3D) == "3D axisymmetric");
    }

} // TEST_SUITE
