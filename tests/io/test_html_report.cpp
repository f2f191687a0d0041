// `rockshed report`: the HTML page from a hand-built case, result and comparison. Every
// number carries its SI value and key; every warning and note of the text report is on
// the page.
#include "rockshed/io/html_report.hpp"

#include "report_fixtures.hpp"
#include "rockshed/io/report.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <stdexcept>

using namespace rockshed;

namespace {

using test::has;

std::string page(const io::Case& c, const core::ImpactResult& r,
                 const io::CompareReport* cmp = nullptr, std::vector<io::HtmlFigure> figures = {}) {
    io::HtmlReportInputs in;
    in.case_data = &c;
    in.result = &r;
    in.compare = cmp;
    in.figures = std::move(figures);
    in.version = "9.9";
    in.date = "2026-12-12";
    return io::html_report(in);
}

} // namespace

TEST_SUITE("io/html_report") {

    TEST_CASE("results in display units, each with its SI value and key") {
        const std::string h = page(test::flat_case(), test::model_result());
        CHECK(has(h, "<td class=\"num\" data-key=\"peak_force_N\" "
                     "data-si=\"3707120.94\">3707.1</td><td>kN/m</td>"));
        CHECK(has(h, "data-key=\"time_to_peak_s\" data-si=\"0.0045338\">4.534</td><td>ms</td>"));
        CHECK(has(h, "rockshed 9.9 · 2026-12-12"));
        CHECK(has(h, "<td>cushion</td><td>ρ = 2145 kg/m³, Vσ = 98.3 m/s (given), T = 0.900 m, "
                     "material sand</td>"));
    }

    TEST_CASE("every warning and note of the text report is on the page") {
        core::ImpactResult r = test::model_result();
        r.summary.warnings = {"penetration <beyond> the cushion"};
        const std::string h = page(test::flat_case(), r);
        CHECK(has(h, "<li class=\"warning\">penetration &lt;beyond&gt; the cushion</li>"));
        for (const auto& n : r.summary.notes)
            CHECK(has(h, "<li>" + io::html_escape(n) + "</li>"));
    }

    TEST_CASE("the end of the first wave is described by the criterion the case uses") {
        io::Case c = test::flat_case();
        c.solver.end_criterion = core::EndCriterion::Force;
        CHECK(has(page(c, test::model_result()),
                  "The first wave ends when F − M·g has fallen to 1 % of its peak value"));
        c.solver.end_criterion = core::EndCriterion::Velocity;
        CHECK(has(page(c, test::model_result()),
                  "The first wave ends when v − v_c has fallen to 1 % of v0 − v_c"));
    }

    TEST_CASE("the design formulas: keyed by method, a method not run says what it needs") {
        const io::CompareReport cmp = test::compare_3d();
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

    TEST_CASE("escaping") {
        CHECK(io::html_escape("a<b>&\"c\"") == "a&lt;b&gt;&amp;&quot;c&quot;");
    }

} // TEST_SUITE
