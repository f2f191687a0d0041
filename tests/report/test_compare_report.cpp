// `rockshed compare`: the model and the design formulas side by side, from a hand-built
// case (the reference's check inputs) and the model run on it.
#include "rockshed/report/compare_report.hpp"

#include "report_fixtures.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/design_scenario.hpp"
#include "rockshed/report/finite_cushion_report.hpp"
#include "rockshed/report/report.hpp"

#include <fmt/format.h>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

using namespace rockshed::report;
using namespace rockshed::input;
namespace input = rockshed::input;
namespace core = rockshed::core;
namespace units = rockshed::units;
namespace test = rockshed::test;

namespace {

using test::has;

// The reference's check inputs as a 3D case: m = 1 t, H = 10 m, R = 0.45 m (flat block
// of diameter 0.9 m), e = 1.0 m, M_E = 10 000 kN/m², φ = 35°.
Case check_case(double mass = 1000.0) {
    Case c = test::flat_case(core::Dimension::Axisymmetric3D);
    c.shape.diameter = 0.9;
    c.impact_model.block.profile = core::make_profile(c.shape);
    c.impact_model.mass = mass;
    c.fall_height = 10.0;
    c.impact_model.impact_velocity = std::sqrt(2.0 * units::standard_gravity * 10.0);
    c.impact_model.density = 1600.0;
    c.impact_model.wave_speed = 150.0;
    c.impact_model.thickness = 1.0;
    c.codes.lame_constant = 1.0e6;
    c.codes.plate_load_modulus = 1.0e7;
    c.codes.friction_angle = units::deg_to_rad(35.0);
    return c;
}

const CompareRow& row(const CompareReport& r, const std::string& keyword) {
    for (const auto& x : r.rows)
        if (x.keyword == keyword)
            return x;
    throw std::logic_error("no row " + keyword);
}

// The methods of a case around a model already run (studies::compare_methods): the
// formulas on the case's scenario.
rockshed::studies::Comparison methods(const Case& c, const core::ImpactResult& model,
                                      const std::optional<core::TransmissionResult>& slab = {},
                                      const std::optional<core::FiniteCushionResult>& finite = {}) {
    return rockshed::studies::compare_methods(model, slab, finite, {}, design_scenario(c), c.codes);
}

// The model, and the finite cushion when T is given (no load on the slab: its row says
// what it needs).
CompareReport report_of(const Case& c) {
    const core::ImpactResult first = core::simulate_impact(c.impact_model, c.solver);
    return build_compare_report(
        c,
        methods(c, first, {}, rockshed::studies::finite_cushion_of(c.impact_model, first.summary)));
}

} // namespace

TEST_SUITE("report/compare_report") {

    TEST_CASE("3D case: the formulas reproduce the reference's check values") {
        const CompareReport r = report_of(check_case());
        // the model, its load on the slab, the finite cushion's two, the five formulas
        CHECK(r.rows.size() == 9);
        CHECK(r.rows.front().keyword == "model");
        CHECK(r.rows[1].keyword == "model-slab");
        CHECK(r.rows[1].gives == core::LoadTarget::Slab);
        CHECK_FALSE(r.rows[1].evaluated); // no slab load given: it says what it needs
        CHECK(r.rows[1].needs == std::vector<std::string>{"T ([cushion] thickness)"});
        CHECK(r.rows[2].keyword == "model-finite");
        CHECK(r.rows[2].gives == core::LoadTarget::Block);
        CHECK(r.rows[3].keyword == "model-finite-slab");
        CHECK(r.rows[3].gives == core::LoadTarget::Slab);
        for (std::size_t i : {2, 3}) // the case gives T: the finite cushion runs on it
            CHECK(r.rows[i].evaluated == (check_case().impact_model.thickness > 0.0));
        for (std::size_t i = 4; i < r.rows.size(); ++i)
            CHECK(r.rows[i].gives == core::LoadTarget::Block); // the reference: block forces
        CHECK(std::fabs(units::to_kN(*row(r, "labiouse-1996").peak_force) - 938.0) <= 0.5);
        CHECK(std::fabs(units::to_kN(*row(r, "astra-2008").peak_force) - 699.0) <= 0.5);
        CHECK(row(r, "astra-2008").confidence == MethodConfidence::SourceNotChecked);
        CHECK(row(r, "labiouse-1996").confidence == MethodConfidence::Checked);
        CHECK(row(r, "model-slab").confidence == MethodConfidence::CalibratedModel);
        CHECK(method_confidence_label(MethodConfidence::SourceNotChecked) ==
              core::confidence_label(core::Confidence::SourceNotChecked));
        const std::string csv = format_compare_report(r, ReportFormat::Csv);
        for (const auto& e : method_confidence_table()) // every method's, in its row
            CHECK(has(csv, std::string(e.label)));
        // Not given in [codes]: listed as needs, not run.
        CHECK_FALSE(row(r, "hertz").evaluated);
        CHECK(row(r, "hertz").needs == std::vector<std::string>{"E* ([codes] contact_modulus)"});
        CHECK_FALSE(row(r, "chinese-tunnel").evaluated);
        // The model's row is the model's result, in N on the 3D block.
        const Case c = check_case();
        CHECK(*row(r, "model").peak_force ==
              core::simulate_impact(c.impact_model, c.solver).summary.peak_force);
        CHECK_FALSE(row(r, "model").peak_force_per_m);
    }

    TEST_CASE("with T: the finite cushion's block force and load on the slab are the model's") {
        Case c = check_case();
        c.impact_model.thickness = 0.9;
        const core::ImpactResult first = core::simulate_impact(c.impact_model, c.solver);
        const CompareReport r = report_of(c);
        const core::FiniteCushionResult f = core::finite_cushion(c.impact_model, first.summary);
        REQUIRE(row(r, "model-finite").evaluated);
        CHECK(*row(r, "model-finite").peak_force == f.peak_block_force);
        CHECK(*row(r, "model-finite").penetration == f.penetration);
        CHECK(*row(r, "model-finite-slab").peak_force == f.peak_transmitted_force);
        CHECK(row(r, "model-finite").notes.front().rfind("regime ", 0) == 0);
    }

    TEST_CASE("the Japanese check value: 2 t, 10 m, λ = 1000 kN/m², α = 1 by default") {
        const CompareReport r = report_of(check_case(2000.0));
        const CompareRow& japan = row(r, "japan-manual");
        CHECK(std::fabs(units::to_kN(*japan.peak_force) - 967.0) <= 0.5);
        bool alpha_default = false;
        for (const auto& q : japan.inputs)
            alpha_default = alpha_default || (q.symbol == "α" && *q.value == 1.0);
        CHECK(alpha_default);
    }

    TEST_CASE("2D case: the model is per metre, the formulas need a 3D block mass") {
        input::Case c = test::flat_case();
        c.codes.lame_constant = 1.0e6;
        const CompareReport r = report_of(c);
        const CompareRow& model = row(r, "model");
        CHECK_FALSE(model.peak_force);
        CHECK(model.peak_force_per_m);
        CHECK(has(model.method, "per metre"));
        CHECK_FALSE(row(r, "japan-manual").evaluated);
        CHECK(row(r, "japan-manual").needs ==
              std::vector<std::string>{
                  "m ([codes] block_mass: the case is 2D, its [block] mass is per metre)"});
        const std::string json = format_compare_report(r, ReportFormat::Json);
        CHECK(has(json, "\"peak_force_N\": null,\n      \"peak_force_N_per_m\":"));
        const std::string text = format_compare_report(r, ReportFormat::Text);
        CHECK(has(text, "peak force [kN/m]"));
        CHECK(has(text, "not comparable number for number"));
        // With [codes] block_mass the formulas run on the real block.
        c.codes.block_mass = 2000.0;
        CHECK(row(report_of(c), "japan-manual").evaluated);
    }

    TEST_CASE("design scenario: radius from the block unless [codes] gives one") {
        input::Case c = check_case();
        const core::DesignScenario s = input::design_scenario(c);
        CHECK(*s.block_radius.value == doctest::Approx(0.45));
        CHECK(s.block_radius.origin == "[block] diameter / 2");
        CHECK(*s.mass.value == 1000.0);
        CHECK(*s.impact_velocity.value ==
              doctest::Approx(std::sqrt(2 * units::standard_gravity * 10.0)));
        CHECK(s.impact_velocity.origin == "[impact] height, v = √(2 g H)");
        c.codes.block_radius = 0.8;
        CHECK(*input::design_scenario(c).block_radius.value == 0.8);
        CHECK(input::design_scenario(c).block_radius.origin == "[codes] block_radius");
    }

    TEST_CASE("every format: confidence, the status of a method not run, inputs in display and SI "
              "units") {
        const CompareReport r = test::compare_3d();
        const std::string text = format_compare_report(r, ReportFormat::Text);
        CHECK(has(text, "peak force [kN]"));
        CHECK(has(text, " 425.6 "));
        CHECK(has(text, "not run (needs: E* ([codes] contact_modulus))"));
        CHECK(has(text, "Japan Road Association manual: inputs"));
        CHECK(has(text, "1000 kN/m²")); // λ = 1e6 Pa for a reader
        const std::string csv = format_compare_report(r, ReportFormat::Csv);
        CHECK(csv.rfind(
                  "method,gives,keyword,evaluated,peak_force_N,peak_force_N_per_m,penetration_m,"
                  "confidence,needs,"
                  "inputs,notes,case_warnings,status,status_reason\n",
                  0) == 0);
        CHECK(has(
            csv,
            "\nJapan Road Association "
            "manual,force on the block,japan-manual,true,368300,,,checked,,λ=1000000 Pa ([codes] "
            "lame_constant),,,ok,\n"));
        CHECK(has(csv,
                  "\nGeneral Hertz contact,force on the block,hertz,false,,,,checked,E* ([codes] "
                  "contact_modulus),,,,not run,needs: E* ([codes] contact_modulus)\n"));
        // the method's notes in their own column (the other formats list them)
        CHECK(has(csv, ",m=2000 kg ([block] mass),first wave only,,ok,\n"));
        const std::string json = format_compare_report(r, ReportFormat::Json);
        for (const char* part :
             {"\"case_file\": \"c.toml\"", "\"dimension\": \"3d\"", "\"methods\": [",
              "\"evaluated\": false", "\"unit\": \"Pa\"", "\"needs\": [\n        \"E*"})
            CHECK_MESSAGE(has(json, part), part);
        for (const auto& e : report_format_table())
            CHECK(has(format_compare_report(r, e.format), "checked"));
    }

    TEST_CASE("CSV: the case's warnings on every row, beside each method's notes") {
        CompareReport r = test::compare_3d();
        r.warnings = {"density 900 kg/m³ is implausibly low", "a weak fit"};
        const std::string csv = format_compare_report(r, ReportFormat::Csv);
        std::size_t rows = 0, with_warnings = 0;
        for (std::size_t at = csv.find('\n'); at != std::string::npos && at + 1 < csv.size();
             at = csv.find('\n', at + 1)) {
            const std::string line = csv.substr(at + 1, csv.find('\n', at + 1) - at - 1);
            ++rows;
            with_warnings +=
                has(line, ",density 900 kg/m³ is implausibly low; a weak fit,") ? 1 : 0;
        }
        CHECK(rows == r.rows.size());
        CHECK(with_warnings == rows);
        // the human formats keep them in the warnings list, not in a column
        CHECK_FALSE(has(format_compare_report(r, ReportFormat::Text), "low; a weak fit"));
        CHECK(has(format_compare_report(r, ReportFormat::Text), "a weak fit"));
    }

    TEST_CASE("non-finite numbers never reach a compare report") {
        CompareReport r = test::compare_3d();
        r.rows[1].peak_force = std::numeric_limits<double>::quiet_NaN();
        for (const auto& e : report_format_table())
            CHECK_THROWS_WITH_AS(format_compare_report(r, e.format),
                                 doctest::Contains("peak_force_N"), std::runtime_error);
    }

    TEST_CASE("inputs given with units say so beside their origin, and the case's warnings show") {
        input::Case c = check_case();
        c.given_with_units = {{"[block] mass", "2 t", 2000.0, "kg"}};
        c.warnings = {"[codes] friction_angle 0.61 deg is unusually small"};
        const CompareReport r = report_of(c);
        std::string origin;
        for (const auto& q : row(r, "model").inputs)
            if (q.symbol == "m")
                origin = q.origin;
        CHECK(origin == "[block] mass (given \"2 t\")");
        for (auto f : {ReportFormat::Text, ReportFormat::Markdown, ReportFormat::Json})
            CHECK(format_compare_report(r, f).find(
                      "[codes] friction_angle 0.61 deg is unusually small") != std::string::npos);
    }

    TEST_CASE("a wave speed from the regression is shown with its origin and interval") {
        input::Case c = check_case();
        c.wave_speed = input::WaveSpeedSource{};
        c.wave_speed.kind = input::WaveSpeedKind::Regression;
        c.wave_speed.value = 155.0;
        c.wave_speed.data_file = "data/seed_paper_table2.csv";
        c.wave_speed.material = "Sand";
        c.wave_speed.predictor = input::DensityPredictor::Dc;
        c.wave_speed.predictor_value = 89.1;
        c.wave_speed.prediction_low = 94.9;
        c.wave_speed.prediction_high = 215.0;
        c.impact_model.wave_speed = 155.0;
        const CompareReport r = report_of(c);
        std::string origin;
        for (const auto& q : row(r, "model").inputs)
            if (q.symbol == "Vσ")
                origin = q.origin;
        CHECK(origin == "regression on Dc = 89.1 % of Sand in data/seed_paper_table2.csv; 95 % "
                        "prediction interval "
                        "[94.9, 215.0] m/s");
    }

    TEST_CASE("compare: equations and sources of every method, penetrations deeper than T warned") {
        CompareReport cmp = test::compare_3d();
        cmp.rows[0].equation = "σ = ρ Vσ v";
        cmp.rows[0].source = "seed paper Sect. 5.1";
        const std::string text = format_compare_report(cmp, ReportFormat::Text);
        CHECK(has(text, "Equations and sources"));
        CHECK(has(text, "σ = ρ Vσ v"));
        CHECK(has(text, "seed paper Sect. 5.1"));
        CHECK(penetration_warnings(cmp).empty()); // no thickness: nothing to compare with
        cmp.thickness = 0.1;
        const auto w = penetration_warnings(cmp);
        REQUIRE(w.size() == 1);
        CHECK(w[0] == "seed paper model (3D axisymmetric): penetration 0.154 m exceeds the cushion "
                      "thickness T = 0.100 m: the block reaches the slab, outside what the method "
                      "covers");
        CHECK(has(format_compare_report(cmp, ReportFormat::Text), "! " + w[0]));
        CHECK(
            has(format_compare_report(cmp, ReportFormat::Json), "\"warnings\": [\n    \"" + w[0]));
        cmp.thickness = 0.2;
        CHECK(penetration_warnings(cmp).empty());
    }

    // 10 t of granite, posture envelope, 20 m onto a gravel cushion T thick [m].
    Case natural_block(double thickness) {
        return *read_case_string(fmt::format(R"([block]
mass = 10000.0
dimension = "3d"
posture = "envelope"
rock_density = 2700.0
[impact]
height = 20.0
[cushion]
density = 1700.0
thickness = {}
wave_speed = 350.0
)",
                                             thickness),
                                 {.model = true}, "n.toml")
                    .model;
    }

    TEST_CASE("compare: the postures of a natural block, the governing force and the range") {
        const Case c = natural_block(0.7);
        const auto model = rockshed::core::simulate_impact(c.impact_model, c.solver);
        const CompareReport r = build_compare_report(c, methods(c, model));
        REQUIRE(r.postures.size() == 3);
        // Each posture is the model on its equivalent shape, with its load on the slab by the
        // transmitted-force model and by the finite cushion.
        CHECK(r.postures[0].keyword == "sphere");
        for (const auto& p : r.postures) {
            rockshed::core::ImpactModel m = c.impact_model;
            m.block.profile = rockshed::core::make_profile(p.parameters);
            const auto first = rockshed::core::simulate_impact(m, c.solver);
            CHECK(p.peak_force == first.summary.peak_force);
            const auto t = rockshed::core::slab_load(m, first.summary);
            CHECK(p.reaches_slab == !t->valid);
            if (t->valid)
                CHECK(*p.transmitted_force == t->peak_transmitted_force);
            const auto f = rockshed::core::finite_cushion(m, first.summary);
            REQUIRE(p.finite_transmitted_force.has_value());
            CHECK(*p.finite_transmitted_force == f.peak_transmitted_force);
            CHECK(p.finite_regime == rockshed::core::cushion_regime_entry(f.regime).keyword);
        }
        // A flat face engages its whole area at once: the largest F_f; a corner the smallest,
        // and by the first wave it goes deeper than T = 0.7 m (the transmitted-force model has
        // the block on the slab). The finite cushion, whose F_t the design takes, stops the
        // corner in the layer and loads the slab most under the flat face: that governs. (On
        // 0.5 m its corner, a cone slowed by the subsonic edge's share, reaches the slab too.)
        CHECK(r.postures[1].peak_force > r.postures[0].peak_force);
        CHECK(r.postures[2].peak_force < r.postures[0].peak_force);
        CHECK(r.postures[2].penetration > 0.7);
        CHECK(r.postures[2].reaches_slab);
        CHECK_FALSE(r.postures[2].transmitted_force.has_value());
        CHECK(r.postures[2].finite_regime == "quasi_static");
        CHECK(*r.postures[1].finite_transmitted_force > *r.postures[0].finite_transmitted_force);
        CHECK(*r.postures[1].finite_transmitted_force > *r.postures[2].finite_transmitted_force);
        CHECK(r.postures[1].governing);
        CHECK_FALSE(r.postures[2].governing);
        CHECK(r.posture_rule == "the largest F_t of the finite cushion");
        // The model's row is the governing posture's, the case's own shape.
        CHECK(model.summary.peak_force == r.postures[1].peak_force);
        const std::string text = format_compare_report(r, ReportFormat::Text);
        CHECK(has(text, "Block postures: a natural block of M = 10 t, ρ_rock = 2700 kg/m³"));
        CHECK(has(text, "cone: D = 1.990 m, apex angle 84.57°"));
        const auto line_of = [&](const std::string& label) {
            const auto at = text.find(label);
            REQUIRE(at != std::string::npos);
            const std::string line = text.substr(at, text.find('\n', at) - at);
            return line.substr(line.find("  ") + 2);
        };
        CHECK(line_of("governing posture  ").find("flat face") != std::string::npos);
        CHECK(
            line_of("governing posture chosen by").find("the largest F_t of the finite cushion") !=
            std::string::npos);
        const std::string ratio_line = line_of("ratio largest / smallest F_f");
        CHECK(ratio_line.substr(ratio_line.find_last_of(' ') + 1) ==
              fmt::format("{:.2f}", r.postures[1].peak_force / r.postures[2].peak_force));
        CHECK(has(text, "! seed paper model, posture corner: penetration"));
        CHECK(has(text, "posture envelope: the governing posture (by the largest F_t of the "
                        "finite cushion), flat face"));
        const std::string json = format_compare_report(r, ReportFormat::Json);
        CHECK(has(json, "\"postures\": ["));
        CHECK(has(json, "\"governing_posture\": \"flat face\""));
        CHECK(has(json, "\"governing_posture_rule\": \"the largest F_t of the finite cushion\""));
        CHECK(has(json, "\"governing_transmitted_force_finite_cushion_N\": "));
    }

    TEST_CASE("compare: the warnings of the postures that do not govern reach every format") {
        const Case c = rockshed::test::envelope_case_warned();
        const auto model = rockshed::core::simulate_impact(c.impact_model, c.solver);
        const auto slab = rockshed::core::slab_load(c.impact_model, model.summary);
        const CompareReport r = build_compare_report(
            c, methods(c, model, slab,
                       rockshed::studies::finite_cushion_of(c.impact_model, model.summary)));
        const std::string& w = rockshed::test::sphere_finite_warning;
        CHECK(std::find(r.warnings.begin(), r.warnings.end(), w) != r.warnings.end());
        CHECK(has(format_compare_report(r, ReportFormat::Text), "! " + w + "\n"));
        CHECK(has(format_compare_report(r, ReportFormat::Markdown), w));
        CHECK(has(format_compare_report(r, ReportFormat::Json), "\"" + w + "\""));
        CHECK(has(format_compare_report(r, ReportFormat::Csv), w));
    }

    TEST_CASE("compare: on a thicker cushion the flat face governs by its load on the slab") {
        const Case c = natural_block(1.0);
        const auto model = rockshed::core::simulate_impact(c.impact_model, c.solver);
        const auto slab = rockshed::core::slab_load(c.impact_model, model.summary);
        const CompareReport r = build_compare_report(c, methods(c, model, slab));
        double largest = 0.0;
        for (const auto& p : r.postures) {
            REQUIRE(p.transmitted_force.has_value());
            largest = std::max(largest, *p.transmitted_force);
        }
        // The case's load on the slab (the model-slab row) is the largest of the postures'.
        CHECK(slab->peak_transmitted_force == largest);
        CHECK(r.postures[1].governing);
        CHECK(c.shape.kind == rockshed::core::ShapeKind::Flat);
    }

    TEST_CASE("a model that refused the case has the status refused in every format, no number") {
        Case c = check_case();
        c.solver.integrator = core::Integrator::Paper;
        c.solver.dt = 2.0 * core::paper_scheme_step_limit(c.impact_model);
        const CompareReport r = build_compare_report(
            c, rockshed::studies::run_comparison(c.impact_model, c.solver, design_scenario(c),
                                                 c.codes, std::nullopt));
        const CompareRow& m = row(r, "model");
        CAPTURE(m.refused);
        CHECK_FALSE(m.evaluated);
        CHECK_FALSE(m.peak_force.has_value());
        CHECK(r.rows.size() > 1); // the formulas are still compared
        const std::string csv = format_compare_report(r, ReportFormat::Csv);
        const auto line_start = csv.find("\nseed paper model");
        REQUIRE(line_start != std::string::npos);
        const std::string line =
            csv.substr(line_start + 1, csv.find('\n', line_start + 1) - line_start - 1);
        CHECK(has(line, ",model,false,,,,analytical model,"));
        // core::simulate_impact's own reason (it has commas: a quoted cell).
        CHECK(has(line, ",refused,\"the paper scheme is unstable for this case: dt = "));
        const std::string json = format_compare_report(r, ReportFormat::Json);
        CHECK(has(json, "\"status\": \"refused\""));
        CHECK(has(json, "\"peak_force_N\": null"));
        CHECK(has(format_compare_report(r, ReportFormat::Text),
                  "refused (the paper scheme is unstable for this case: dt = "));
        CHECK(has(format_compare_report(r, ReportFormat::Markdown), "refused"));
    }

} // TEST_SUITE
