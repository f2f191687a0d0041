// The finite cushion in the reports: its keys and values from a hand-built result, the
// "not run" row without T, the bound's labels, the impact report's section, and the
// slab-pressure CSV from a hand-built history.
#include "rockshed/report/finite_cushion_report.hpp"

#include "report_fixtures.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/data_table.hpp"
#include "rockshed/input/design_scenario.hpp"
#include "rockshed/report/case_report.hpp"
#include "rockshed/report/compare_report.hpp"
#include "rockshed/report/html_report.hpp"
#include "rockshed/report/report.hpp"
#include "rockshed/studies/comparison.hpp"

#include <doctest/doctest.h>

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <string>

using namespace rockshed;
using doctest::Approx;
using test::has;

namespace {

core::FiniteCushionResult hand_result() {
    core::FiniteCushionResult f;
    f.regime = core::CushionRegime::Reflected;
    f.peak_block_force = 4.25e6;
    f.time_to_peak_block_force = 0.0125;
    f.penetration = 0.2875;
    f.peak_transmitted_force = 6.5e6;
    f.time_to_peak_transmitted = 0.0175;
    f.transmitted_to_block_ratio = 6.5 / 4.25;
    f.radius_50 = 0.375;
    f.radius_90 = 0.875;
    f.axis_pressure = 5.25e6;
    f.layer_reaction_at_peak = 1.0e6;
    f.bearing_at_peak = 0.25e6;
    f.within_validated_range = true;
    return f;
}

const report::Field* field(const report::Record& r, const std::string& key) {
    for (const report::Field& f : r.fields)
        if (f.column.key == key)
            return &f;
    return nullptr;
}

} // namespace

TEST_SUITE("report/finite_cushion_report") {
    TEST_CASE("the record's keys carry the result's values in SI, each key once") {
        const core::FiniteCushionResult f = hand_result();
        const report::Record r = report::finite_cushion_results(f, core::Dimension::Plane2D);
        std::set<std::string> keys;
        for (const report::Field& x : r.fields)
            CHECK(keys.insert(x.column.key).second);
        for (const char* k : {"peak_force_finite_cushion_N", "penetration_finite_cushion_m",
                              "slab_pressure_radius_50_m", "slab_pressure_radius_90_m",
                              "cushion_regime", "peak_transmitted_force_finite_cushion_N"})
            CHECK(keys.count(k) == 1);
        CHECK(field(r, "peak_force_finite_cushion_N")->value.number() == f.peak_block_force);
        CHECK(field(r, "penetration_finite_cushion_m")->value.number() == f.penetration);
        CHECK(field(r, "bearing_resistance_at_peak_N")->value.number() == f.bearing_at_peak);
        CHECK(field(r, "slab_pressure_radius_90_m")->value.number() == f.radius_90);
        CHECK(field(r, "peak_transmitted_force_finite_cushion_N")->value.number() ==
              f.peak_transmitted_force);
        CHECK(report::cushion_regime_keyword(f) == "reflected");
        CHECK(report::finite_cushion_status(f) == "ok");
        // The same fields without T: no numbers, the status says what is missing.
        const report::Record none =
            report::finite_cushion_results(std::nullopt, core::Dimension::Plane2D);
        REQUIRE(none.fields.size() == r.fields.size());
        CHECK(report::finite_cushion_status(std::nullopt) == "not run (needs: cushion.thickness)");
        CHECK(field(none, "peak_force_finite_cushion_N")->value.kind() ==
              report::Cell::Kind::Absent);
    }

    TEST_CASE("impact report: the section in text (kN/m, the regime) and the keys in JSON") {
        const input::Case c = test::flat_case();
        core::FiniteCushionResult f = hand_result();
        f.warnings = {"finite cushion: outside the validated range (a test)"};
        f.within_validated_range = false;
        const std::string text = report::impact_report(
            c, test::model_result(), report::ReportFormat::Text, "9.9", {}, {}, f);
        CHECK(has(text, "Results (finite cushion"));
        CHECK(has(text, "4250.0 kN/m"));
        CHECK(has(text, "reflected"));
        CHECK(has(text, "finite cushion: outside the validated range (a test)"));
        CHECK(has(text, "extrapolated (see the warnings)"));
        const std::string json = report::impact_report(
            c, test::model_result(), report::ReportFormat::Json, "9.9", {}, {}, f);
        CHECK(has(json, "\"peak_force_finite_cushion_N\": 4250000"));
        CHECK(has(json, "\"cushion_regime\": \"reflected\""));
        CHECK(has(json, "\"slab_pressure_radius_50_m\": 0.375"));
        // Without the finite cushion the impact report is as before: no such key.
        CHECK(
            !has(report::impact_report(c, test::model_result(), report::ReportFormat::Json, "9.9"),
                 "finite_cushion"));
    }

    TEST_CASE("the bound is labelled a bound") {
        core::FiniteCushionResult f = hand_result();
        f.regime = core::CushionRegime::ReachesSlab;
        report::Document doc;
        doc.add(report::finite_cushion_results(f, core::Dimension::Axisymmetric3D));
        const std::string text = report::render(doc, report::ReportFormat::Text);
        CHECK(has(text, "a bound: the block reaches the slab"));
        CHECK(has(text, "radius holding 90 % of F_t"));
        CHECK(has(text, "reaches_slab"));
    }

    TEST_CASE("the two slab models disagreeing on the block reaching the slab: a note names "
              "the design figures") {
        core::TransmissionResult on_slab; // the transmitted-force model: the block on the slab
        on_slab.valid = false;
        core::FiniteCushionResult stopped = hand_result(); // the finite cushion stops it
        stopped.regime = core::CushionRegime::QuasiStatic;
        stopped.within_validated_range = false;
        const std::string a = report::slab_models_note(on_slab, stopped, 1.9208, 0.5,
                                                       core::Dimension::Axisymmetric3D);
        CHECK(has(a, "the two models of the load on the slab disagree"));
        CHECK(has(a, "the transmitted-force model gives no F_t, its first wave (which knows no "
                     "base) going 1.921 m deep, past T = 0.500 m"));
        CHECK(has(a, "stops the block at S = 0.287 m (quasi_static)"));
        CHECK(has(a, "The design figures are the finite cushion's, F_f = 4250.0 kN and F_t = "
                     "6500.0 kN (extrapolated: see its warnings)"));
        // The other way: the transmitted-force model keeps the block off, the finite cushion
        // compacts the layer: its bound is the design's, said to be a bound.
        core::TransmissionResult off_slab;
        off_slab.valid = true;
        off_slab.peak_transmitted_force = 3.0e6;
        core::FiniteCushionResult bound = hand_result();
        bound.regime = core::CushionRegime::ReachesSlab;
        bound.compacted_thickness = 0.05;
        const std::string b =
            report::slab_models_note(off_slab, bound, 0.3, 0.5, core::Dimension::Plane2D);
        CHECK(has(b, "gives F_t = 3000.0 kN/m with the block off the slab"));
        CHECK(has(b, "h_c = 0.050 m (reaches_slab)"));
        CHECK(has(b, "F_f = 4250.0 kN/m and F_t = 6500.0 kN/m, a bound and not a prediction"));
        CHECK_FALSE(has(b, "extrapolated"));
        // Agreeing, or one model not run: no note.
        CHECK(report::slab_models_note(off_slab, stopped, 0.3, 0.5, core::Dimension::Plane2D)
                  .empty());
        CHECK(report::slab_models_note(on_slab, bound, 0.3, 0.5, core::Dimension::Plane2D).empty());
        CHECK(report::slab_models_note(std::nullopt, stopped, 0.3, 0.5, core::Dimension::Plane2D)
                  .empty());
        CHECK(report::slab_models_note(on_slab, std::nullopt, 0.3, 0.5, core::Dimension::Plane2D)
                  .empty());
    }

    TEST_CASE("the 10 t flat strike scene: impact, compare and report say which model to use") {
        // docs/slab3d/strike/strike_10t_flat.toml on 0.9 m in place of its 0.5 m: the
        // transmitted-force model has the block on the slab (invalid), the finite cushion a
        // quasi_static number. (On 0.5 m, and since κ's growth with T on 0.7 m too, both have
        // it on the slab, the finite cushion as its reaches_slab bound: no disagreement.)
        input::Case c = *input::read_case_file(std::string(ROCKSHED_SOURCE_DIR) +
                                                   "/docs/slab3d/strike/strike_10t_flat.toml",
                                               {.model = true})
                             .model;
        c.impact_model.thickness = 0.9;
        const core::ImpactResult r = core::simulate_impact(c.impact_model, c.solver);
        const auto slab = core::slab_load(c.impact_model, r.summary);
        const auto finite = core::finite_cushion(c.impact_model, r.summary);
        REQUIRE(slab.has_value());
        REQUIRE_FALSE(slab->valid);
        REQUIRE(finite.regime == core::CushionRegime::QuasiStatic);
        const std::string expected = report::slab_models_note(
            slab, finite, r.summary.penetration_at_end, 0.9, core::Dimension::Axisymmetric3D);
        CHECK(has(expected,
                  fmt::format("F_f = {:.1f} kN and F_t = {:.1f} kN", finite.peak_block_force / 1e3,
                              finite.peak_transmitted_force / 1e3)));
        const std::string text = report::impact_report(c, r, report::ReportFormat::Text, "9.9",
                                                       slab, std::nullopt, finite);
        CHECK(has(text, "Notes\n  - " + expected));
        const report::CompareReport cmp = report::build_compare_report(
            c, studies::compare_methods(r, slab, finite, std::nullopt, input::design_scenario(c),
                                        c.codes));
        CHECK(std::find(cmp.notes.begin(), cmp.notes.end(), expected) != cmp.notes.end());
        report::HtmlReportInputs in;
        in.case_data = &c;
        in.result = &r;
        const std::optional<core::TransmissionResult> s = slab;
        const std::optional<core::FiniteCushionResult> f = finite;
        in.slab = &s;
        in.finite = &f;
        in.compare = &cmp;
        in.version = "9.9";
        const std::string page =
            report::render(report::case_report_document(in), report::ReportFormat::Text);
        CHECK(has(page, "Which model to use\n  - " + expected));
    }

    TEST_CASE("slab-pressure CSV: a header, one line per time and radius, SI") {
        input::Case c = test::flat_case(core::Dimension::Axisymmetric3D);
        core::SlabPressureHistory h;
        h.times = {0.0, 5e-4};
        h.radii = {0.0, 0.5, 1.0};
        h.force = {0.0, 1000.0};
        h.bound = {false, true};
        h.pressure = {0.0, 0.0, 0.0, 900.0, 300.0, 25.0};
        core::FiniteCushionResult f = hand_result();
        const std::string csv = report::slab_pressure_csv(c, h, f);
        std::istringstream in(csv);
        std::string line;
        std::vector<std::string> data;
        int comments = 0;
        while (std::getline(in, line)) {
            if (line.rfind("#", 0) == 0)
                ++comments;
            else
                data.push_back(line);
        }
        CHECK(comments == 2);
        REQUIRE(data.size() == 1 + 6);
        CHECK(data[0] == "t_s,r_m,p_Pa,transmitted_force_N,bound");
        const std::vector<std::string> row = input::split_csv_line(data[5], "p.csv", 6);
        REQUIRE(row.size() == 5);
        CHECK(std::stod(row[0]) == 5e-4);
        CHECK(std::stod(row[1]) == 0.5);
        CHECK(std::stod(row[2]) == 300.0);
        CHECK(std::stod(row[3]) == 1000.0);
        CHECK(row[4] == "1");
        CHECK(has(csv, "regime reflected"));
        // 2D: x instead of r, per metre.
        const std::string csv2d = report::slab_pressure_csv(test::flat_case(), h, f);
        CHECK(has(csv2d, "t_s,x_m,p_Pa,transmitted_force_N_per_m,bound\n"));
    }
}
