// `rockshed report` as one document: the design values first (each with its regime and
// validity, and every warning), and the same sections in HTML, text and Markdown.
#include "rockshed/report/case_report.hpp"

#include "report_fixtures.hpp"
#include "rockshed/input/design_scenario.hpp"
#include "rockshed/report/compare_report.hpp"
#include "rockshed/report/report.hpp"

#include <doctest/doctest.h>

#include <regex>

using namespace rockshed;

namespace {

using test::has;

struct Page {
    input::Case c;
    core::ImpactResult r;
    std::optional<core::TransmissionResult> slab;
    report::HtmlReportInputs in() const {
        report::HtmlReportInputs x;
        x.case_data = &c;
        x.result = &r;
        x.slab = &slab;
        x.version = "9.9";
        x.date = "2026-12-12";
        return x;
    }
};

// The flat case run through the model and the load on the slab (T = 0.9 m).
Page run_flat(double thickness = 0.9) {
    Page p{test::flat_case(), {}, {}};
    p.c.impact_model.thickness = thickness;
    p.r = core::simulate_impact(p.c.impact_model, p.c.solver);
    p.slab = core::slab_load(p.c.impact_model, p.r.summary);
    return p;
}

// The cells of the regime table's row for `value` ("F_f", "F_t", "S").
std::pair<std::string, std::string> regime(const report::Object& design, const std::string& value) {
    for (const auto& n : design.parts)
        if (const auto* t = std::get_if<report::Table>(&n.part); t && t->key == "regimes")
            for (const auto& row : t->rows)
                if (row.cells[0].text() == value)
                    return {row.cells[1].text(), row.cells[2].text()};
    return {};
}

} // namespace

TEST_SUITE("report/case_report") {

    TEST_CASE("the first section holds the design values F_f, F_t and S, keyed as the JSON") {
        const Page p = run_flat();
        REQUIRE(p.slab.has_value());
        const report::Document doc = report::case_report_document(p.in());
        const auto& first = std::get<report::Object>(doc.body.front().part);
        CHECK(first.key == "design");
        CHECK(first.caption == "Design values");
        const std::string h = report::html_report(p.in());
        // First on the page, before the inputs; the numbers are the results' own.
        CHECK(h.find("<h2>Design values</h2>") < h.find("<h2>Inputs</h2>"));
        const auto at = h.find("<h2>Design values</h2>");
        CHECK(h.find("data-key=\"peak_force_N\" data-si=\"" +
                         report::format_exact(p.r.summary.peak_force, "F_f") + "\"",
                     at) < h.find("<h2>Inputs</h2>"));
        CHECK(h.find("data-key=\"peak_transmitted_force_N\" data-si=\"" +
                         report::format_exact(p.slab->peak_transmitted_force, "F_t") + "\"",
                     at) < h.find("<h2>Inputs</h2>"));
        CHECK(h.find("data-key=\"max_penetration_m\" data-si=\"" +
                         report::format_exact(p.r.summary.penetration_at_end, "S") + "\"",
                     at) < h.find("<h2>Inputs</h2>"));
    }

    TEST_CASE("each design value's regime follows the result it maps") {
        Page p = run_flat();
        REQUIRE(p.slab.has_value());
        auto design = [&] { return report::design_values(p.c, p.r, p.slab); };
        CHECK(regime(design(), "F_f").first == "first wave, complete");
        CHECK(regime(design(), "F_t").first == (p.slab->extrapolated
                                                    ? "extrapolated (outside the calibrated range)"
                                                    : "within the calibrated range"));
        CHECK(has(regime(design(), "F_t").second, "Π = "));
        p.slab->extrapolated = !p.slab->extrapolated; // the flag alone decides
        CHECK(has(regime(design(), "F_t").first, p.slab->extrapolated ? "extrapolated" : "within"));
        p.slab->valid = false;
        CHECK(regime(design(), "F_t").first == "invalid (the block reaches the slab)");
        p.slab.reset();
        CHECK(regime(design(), "F_t").first == "not computed (needs: cushion.thickness)");
        // S against T: the upper half, deep, through.
        p.r.summary.penetration_at_end = 0.3;
        CHECK(has(regime(design(), "S").first, "S ≤ T/2"));
        CHECK(has(regime(design(), "S").second, "S/T = 0.33"));
        p.r.summary.penetration_at_end = 0.6;
        CHECK(has(regime(design(), "S").first, "S > T/2"));
        p.r.summary.penetration_at_end = 0.95;
        CHECK(has(regime(design(), "S").first, "S ≥ T"));
        p.r.summary.first_wave_complete = false;
        CHECK(has(regime(design(), "F_f").first, "cut short"));
    }

    TEST_CASE("every warning of the case, its run and its slab load is in the first section") {
        Page p = run_flat();
        p.c.warnings = {"[block] mass 5 kg is unusually small"};
        p.r.summary.warnings = {"penetration beyond half the cushion"};
        p.slab->warnings = {"transmitted force extrapolated: test"};
        const std::string text =
            report::render(report::case_report_document(p.in()), report::ReportFormat::Text);
        const auto inputs = text.find("\nInputs\n");
        REQUIRE(inputs != std::string::npos);
        for (const char* w :
             {"[block] mass 5 kg is unusually small", "penetration beyond half the cushion",
              "transmitted force extrapolated: test"})
            CHECK(text.find(std::string("! ") + w) < inputs);
    }

    TEST_CASE("a posture envelope: the postures that do not govern warn in the first section") {
        Page p{test::envelope_case_warned(), {}, {}};
        p.r = core::simulate_impact(p.c.impact_model, p.c.solver);
        p.slab = core::slab_load(p.c.impact_model, p.r.summary);
        for (const auto format : {report::ReportFormat::Text, report::ReportFormat::Markdown}) {
            const std::string text = report::render(report::case_report_document(p.in()), format);
            const auto inputs = text.find("Inputs\n");
            REQUIRE(inputs != std::string::npos);
            CHECK(text.find(test::sphere_finite_warning) < inputs);
        }
        CHECK(has(report::html_report(p.in()), "not governing, the finite cushion"));
    }

    TEST_CASE("HTML, text and Markdown carry the same sections in the same order") {
        const Page p = run_flat();
        report::HtmlReportInputs in = p.in();
        const report::CompareReport cmp = report::build_compare_report(
            p.c, studies::compare_methods(p.r, p.slab, std::nullopt, std::nullopt,
                                          input::design_scenario(p.c), p.c.codes));
        in.compare = &cmp;
        in.figures.push_back({"Force against time.", "<svg></svg>"});
        const report::Document doc = report::case_report_document(in);
        const std::string h = report::html_report(in);
        const std::string text = report::render(doc, report::ReportFormat::Text);
        const std::string md = report::render(doc, report::ReportFormat::Markdown);
        std::size_t at_h = 0, at_t = 0, at_m = 0, sections = 0;
        for (const auto& n : doc.body) {
            const auto& o = std::get<report::Object>(n.part);
            CAPTURE(o.caption);
            const auto h2 = h.find("<h2>" + report::html_escape(o.caption) + "</h2>", at_h);
            const auto t = text.find("\n" + o.caption + "\n", at_t);
            const auto m = md.find("## " + o.caption + "\n", at_m);
            REQUIRE(h2 != std::string::npos);
            REQUIRE(t != std::string::npos);
            REQUIRE(m != std::string::npos);
            at_h = h2, at_t = t, at_m = m;
            ++sections;
        }
        CHECK(sections >= 7); // design, inputs, results, slab, figures, formulas, assumptions
        CHECK(has(text, "Figure 1. Force against time."));
        CHECK(has(md, "Equations and sources"));
        // The load on the slab's equation and source are filled in, in every format.
        CHECK(has(text, "F_t = 2 a (K ∗ N_d)"));
        CHECK(has(h, "docs/model.md &quot;The transmitted force&quot;"));
    }

    TEST_CASE("no heading stands over nothing") {
        Page p = run_flat(0.0); // no T: no slab load, no regime of S
        p.slab.reset();
        const std::string h = report::html_report(p.in());
        CHECK_FALSE(std::regex_search(h, std::regex("</h2>\\s*<h2>")));
        CHECK_FALSE(std::regex_search(h, std::regex("</h3>\\s*<h[23]>")));
        CHECK_FALSE(std::regex_search(h, std::regex("</h[23]>\\s*<script>")));
        CHECK_FALSE(has(h, "<h2>Figures</h2>")); // no figure given
    }

} // TEST_SUITE
