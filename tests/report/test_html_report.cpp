// `rockshed report`: the HTML page from a hand-built case, result and comparison. Every
// number carries its SI value and key; every warning and note of the text report is on
// the page.
#include "rockshed/report/html_report.hpp"

#include "report_fixtures.hpp"
#include "rockshed/report/report.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace rockshed;

namespace {

using test::has;

std::string page(const input::Case& c, const core::ImpactResult& r,
                 const report::CompareReport* cmp = nullptr,
                 std::vector<report::HtmlFigure> figures = {}) {
    report::HtmlReportInputs in;
    in.case_data = &c;
    in.result = &r;
    in.compare = cmp;
    in.figures = std::move(figures);
    in.version = "9.9";
    in.date = "2026-12-12";
    return report::html_report(in);
}

} // namespace

TEST_SUITE("report/html_report") {

    TEST_CASE("results in display units, each with its SI value and key") {
        const std::string h = page(test::flat_case(), test::model_result());
        CHECK(has(h, "<td class=\"num\" data-key=\"peak_force_N\" "
                     "data-si=\"3707120.94\">3707.1</td><td>kN/m</td>"));
        CHECK(has(h, "data-key=\"time_to_peak_s\" data-si=\"0.0045338\">4.534</td><td>ms</td>"));
        CHECK(has(h, "rockshed 9.9 · 2026-12-12"));
        CHECK(has(h, "<td>cushion</td><td>ρ = 2145 kg/m³, Vσ = 98.3 m/s (given), T = 0.900 m, "
                     "material sand</td>"));
    }

    TEST_CASE("the load on the slab: its section, each number with its SI value and key") {
        const input::Case c = test::flat_case();
        const core::ImpactResult r = core::simulate_impact(c.impact_model, c.solver);
        const std::optional<core::TransmissionResult> slab =
            core::slab_load(c.impact_model, r.summary);
        REQUIRE(slab.has_value());
        report::HtmlReportInputs in;
        in.case_data = &c;
        in.result = &r;
        in.slab = &slab;
        in.version = "9.9";
        in.date = "2026-12-12";
        const std::string h = report::html_report(in);
        CHECK(has(h, "<h2>Results (load on the slab)</h2>"));
        CHECK(has(h, "data-key=\"peak_transmitted_force_N\" data-si=\"" +
                         report::format_exact(slab->peak_transmitted_force, "F_t") + "\""));
        CHECK(has(h, "data-key=\"load_spread_half_width_m\""));
        // Without it, the section says what it needs.
        CHECK(has(page(c, r), "not run (needs: cushion.thickness)"));
    }

    TEST_CASE("every warning and note of the text report is on the page") {
        core::ImpactResult r = test::model_result();
        r.summary.warnings = {"penetration <beyond> the cushion"};
        const std::string h = page(test::flat_case(), r);
        CHECK(has(h, "<li class=\"warning\">penetration &lt;beyond&gt; the cushion</li>"));
        for (const auto& n : r.summary.notes)
            CHECK(has(h, "<li>" + report::html_escape(n) + "</li>"));
    }

    TEST_CASE("the end of the first wave is described by the criterion the case uses") {
        input::Case c = test::flat_case();
        c.solver.end_criterion = core::EndCriterion::Force;
        CHECK(has(page(c, test::model_result()),
                  "The first wave ends when F − M·g has fallen to 1 % of its peak value"));
        c.solver.end_criterion = core::EndCriterion::Velocity;
        CHECK(has(page(c, test::model_result()),
                  "The first wave ends when v − v_c has fallen to 1 % of v0 − v_c"));
    }

    TEST_CASE("the design formulas: keyed by method, a method not run says what it needs") {
        const report::CompareReport cmp = test::compare_3d();
        const std::string h =
            page(test::flat_case(core::Dimension::Axisymmetric3D), test::model_result(), &cmp);
        CHECK(has(h, "data-key=\"labiouse-1996_peak_force_N\" data-si=\"938000\">938.0</td>"));
        CHECK(has(h, "not run (needs: E* ([codes] contact_modulus))"));
        CHECK(has(h, "10000 kN/m²"));
        CHECK(has(h, "<li>the formulas give the force on the block</li>"));
    }

    TEST_CASE("figures inline, a non-SVG figure and a non-finite number are refused") {
        const std::string svg =
            "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"></svg>";
        const std::string h =
            page(test::flat_case(), test::model_result(), nullptr, {{"Force & time", svg}});
        CHECK(has(h, "<figure><svg xmlns="));
        CHECK(has(h, "<figcaption>Figure 1. Force &amp; time</figcaption>"));
        CHECK_FALSE(has(h, "<?xml"));
        CHECK_THROWS_AS(page(test::flat_case(), test::model_result(), nullptr, {{"x", "<png/>"}}),
                        std::runtime_error);
        core::ImpactResult bad = test::model_result();
        bad.summary.impulse = std::numeric_limits<double>::infinity();
        CHECK_THROWS_WITH_AS(page(test::flat_case(), bad), doctest::Contains("impulse_Ns"),
                             std::runtime_error);
    }

    TEST_CASE("figures never share an element id: each figure's ids are prefixed") {
        // Two figures of the plotting library both name a clip path "text-clipping0".
        const std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\"><clipPath\n      "
                                "id=\"text-clipping0\"><polygon points=\"0,0 1,1\"/></clipPath>"
                                "<g clip-path=\"url(#text-clipping0)\"><use href=\"#mark\"/>"
                                "<text>x</text></g></svg>";
        const std::string h =
            page(test::flat_case(), test::model_result(), nullptr, {{"one", svg}, {"two", svg}});
        CHECK(has(h, "id=\"fig1-text-clipping0\""));
        CHECK(has(h, "id=\"fig2-text-clipping0\""));
        CHECK(has(h, "clip-path=\"url(#fig2-text-clipping0)\""));
        CHECK(has(h, "href=\"#fig2-mark\""));
        CHECK_FALSE(has(h, "\"text-clipping0\""));
        CHECK_FALSE(has(h, "url(#text-clipping0)"));
        // The page checks itself in the browser: unique ids and every figure text drawn.
        CHECK(has(h, "duplicate element id"));
        CHECK(has(h, "data-labels-shown"));
    }

    TEST_CASE("the design formulas: each equation and source, inputs keep their SI value") {
        report::CompareReport cmp = test::compare_3d();
        cmp.rows[1].equation = "P = 2.108 (m g)^(2/3) λ^(2/5) H^(3/5) α";
        cmp.rows[1].source = "Japan Road Association (2000)";
        const std::string h =
            page(test::flat_case(core::Dimension::Axisymmetric3D), test::model_result(), &cmp);
        CHECK(has(h, "<h3>Equations and sources</h3>"));
        CHECK(has(h, "<td>Japan Road Association manual</td><td>P = 2.108 (m g)^(2/3) λ^(2/5) "
                     "H^(3/5) α</td><td>Japan Road Association (2000)</td>"));
        // "1000 kN/m²" for the reader, 1e6 Pa in data-si.
        CHECK(has(h, "data-key=\"si-λ\" data-si=\"1000000\">1000 kN/m²</td>"));
        CHECK(has(h, "data-key=\"si-m\" data-si=\"2000\">2 t</td>"));
    }

    TEST_CASE("a penetration deeper than the cushion is flagged for every method") {
        report::CompareReport cmp = test::compare_3d();
        cmp.thickness = 0.1;
        cmp.rows[2].penetration = 0.05; // within T: no warning
        const std::string h =
            page(test::flat_case(core::Dimension::Axisymmetric3D), test::model_result(), &cmp);
        CHECK(has(h,
                  "<li class=\"warning\">seed paper model (3D axisymmetric): penetration 0.154 m "
                  "exceeds the cushion thickness T = 0.100 m"));
        CHECK_FALSE(has(h, "Labiouse: penetration"));
        CHECK(h.find("<h3>Warnings</h3>") <
              h.find("seed paper model (3D axisymmetric): penetration"));
    }

    TEST_CASE("further sections: every part a reader sees, numbers keyed apart from the case's") {
        report::HtmlReportInputs in;
        const input::Case c = test::flat_case();
        const core::ImpactResult r = test::model_result();
        in.case_data = &c;
        in.result = &r;
        report::Document d;
        report::Record rec{"Results of the study", {}, report::show::all};
        rec.add(report::quantity("peak force", "kN", "peak_force_N", 1, units::to_kN),
                report::Cell::number(2.5e6));
        d.add(rec);
        d.add(report::warnings_list({"a warning of the study"}));
        d.add(report::Paragraph{"a sentence for the reader"});
        in.sections.push_back({"Monte Carlo ([uncertainty])", d});
        const std::string h = report::html_report(in);
        CHECK(has(h, "<h2>Monte Carlo ([uncertainty])</h2>\n<h3>Results of the study</h3>"));
        CHECK(has(h, "data-key=\"section1-peak_force_N\" data-si=\"2500000\">2500.0</td>"));
        CHECK(has(h, "<li class=\"warning\">a warning of the study</li>"));
        CHECK(has(h, "<p>a sentence for the reader</p>"));
        d.add(report::Record{
            "", {{report::quantity("x", "", "x", 1), report::Cell::number(std::nan(""))}}});
        in.sections[0].document = d;
        CHECK_THROWS_AS(report::html_report(in), std::runtime_error);
    }

    TEST_CASE("escaping") {
        CHECK(report::html_escape("a<b>&\"c\"") == "a&lt;b&gt;&amp;&quot;c&quot;");
    }

} // TEST_SUITE
