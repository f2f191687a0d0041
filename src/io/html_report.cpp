#include "rockshed/io/html_report.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/io/output_file.hpp"
#include "rockshed/io/report.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace rockshed::io {

namespace {

constexpr const char* style = R"css(
  body { font-family: "DejaVu Sans", Arial, sans-serif; font-size: 10.5pt; color: #111; margin: 2em auto; max-width: 60em; }
  h1 { font-size: 16pt; margin-bottom: 0.2em; }
  h2 { font-size: 12.5pt; border-bottom: 1px solid #999; margin-top: 1.6em; }
  table { border-collapse: collapse; margin: 0.6em 0; }
  th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; vertical-align: top; }
  th { background: #eee; text-align: left; }
  td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
  .meta { color: #444; }
  .warning { color: #8a1c00; font-weight: bold; }
  figure { margin: 1em 0; page-break-inside: avoid; }
  figure svg { width: 100%; height: auto; }
  figcaption { font-size: 9.5pt; color: #333; }
  @page { size: A4; margin: 15mm; }
  @media print { body { margin: 0; max-width: none; } h2 { page-break-after: avoid; } table { page-break-inside: avoid; } }
)css";

// A tiny self-check the browser runs: every data-si must be a finite number. It marks
// the body data-checked="ok" (or reports on the console), which the browser test reads.
constexpr const char* self_check = R"js(
  (function () {
    var bad = 0;
    document.querySelectorAll('[data-si]').forEach(function (e) {
      if (!isFinite(parseFloat(e.getAttribute('data-si')))) { bad++; console.error('non-finite value: ' + e.getAttribute('data-key')); }
    });
    document.body.setAttribute('data-checked', bad === 0 ? 'ok' : 'failed');
  })();
)js";

std::string svg_body(const std::string& svg) {
    // Drop any XML prolog / doctype: the <svg> element is embedded as is.
    const auto at = svg.find("<svg");
    if (at == std::string::npos) throw std::runtime_error("report: a figure is not SVG");
    return svg.substr(at);
}

} // namespace

std::string html_escape(const std::string& s) {
    std::string out;
    for (char ch : s) {
        switch (ch) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += ch;
        }
    }
    return out;
}

std::string html_report(const HtmlReportInputs& in) {
    if (!in.case_data || !in.result) throw std::logic_error("html_report: case and result are required");
    const Case& c = *in.case_data;
    const core::ImpactSummary& s = in.result->summary;
    const core::Dimension dim = c.model.block.dimension;
    const std::string title = c.title.empty() ? c.file : c.title;
    std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    h += fmt::format("<title>{}</title>\n<style>{}</style>\n</head>\n<body>\n", html_escape("rockshed — " + title), style);
    h += fmt::format("<h1>Impact force on the block: {}</h1>\n", html_escape(title));
    h += fmt::format("<p class=\"meta\">rockshed {} · {} · case file <code>{}</code> · {} · model of the seed paper "
                     "(Sect. 5.1): σ = ρ·Vσ·v, F = σ·A′(S)</p>\n",
                     html_escape(in.version), html_escape(in.date), html_escape(c.file), html_escape(dimension_phrase(dim)));

    h += "<h2>Inputs</h2>\n<table>\n";
    for (const auto& row : input_rows(c))
        h += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", html_escape(row.label), html_escape(row.text));
    h += "</table>\n";

    h += "<h2>Results (first wave)</h2>\n<table>\n<tr><th>quantity</th><th>value</th><th>unit</th></tr>\n";
    for (const auto& row : impact_rows(s, dim))
        h += fmt::format("<tr><td>{}</td><td class=\"num\" data-key=\"{}\" data-si=\"{}\">{:.{}f}</td><td>{}</td></tr>\n",
                         html_escape(row.label), row.key, finite_or_throw(row.si_value, row.key.c_str()),
                         row.eng_value, row.decimals, html_escape(row.eng_unit));
    h += fmt::format("<tr><td>integration steps</td><td class=\"num\" data-key=\"steps\">{}</td><td>–</td></tr>\n", s.steps);
    h += "</table>\n";
    if (!s.warnings.empty()) {
        h += "<h2>Warnings</h2>\n<ul>\n";
        for (const auto& w : s.warnings) h += "<li class=\"warning\">" + html_escape(w) + "</li>\n";
        h += "</ul>\n";
    }

    for (std::size_t i = 0; i < in.figures.size(); ++i)
        h += fmt::format("<figure>{}<figcaption>Figure {}. {}</figcaption></figure>\n", svg_body(in.figures[i].svg),
                         i + 1, html_escape(in.figures[i].caption));

    if (in.compare) {
        h += "<h2>Design formulas side by side</h2>\n";
        if (dim == core::Dimension::Plane2D)
            h += "<p>The model's result is a force per metre of depth (2D); the design formulas give the force on "
                 "a 3D block. They are listed together, not compared.</p>\n";
        h += "<table>\n<tr><th>method</th><th>peak force</th><th>penetration</th><th>confidence</th><th>inputs used / needed</th></tr>\n";
        for (const auto& row : in.compare->rows) {
            std::string force = "–", pen = "–", inputs;
            if (row.peak_force)
                force = fmt::format("<span data-key=\"{}_peak_force_N\" data-si=\"{}\">{:.1f}</span> kN", row.keyword,
                                    finite_or_throw(*row.peak_force, "peak force"), units::to_kN(*row.peak_force));
            else if (row.peak_force_per_m)
                force = fmt::format("<span data-key=\"{}_peak_force_N_per_m\" data-si=\"{}\">{:.1f}</span> kN/m", row.keyword,
                                    finite_or_throw(*row.peak_force_per_m, "peak force"), units::to_kN(*row.peak_force_per_m));
            if (row.penetration) pen = fmt::format("{:.3f} m", *row.penetration);
            for (const auto& q : row.inputs) {
                if (!inputs.empty()) inputs += "; ";
                inputs += q.value ? fmt::format("{} = {:.4g} {} ({})", q.symbol, *q.value, q.unit, q.origin)
                                  : fmt::format("{} missing ({})", q.symbol, q.origin);
            }
            if (!row.evaluated && !row.needs.empty()) {
                std::string needs;
                for (const auto& n : row.needs) needs += (needs.empty() ? "" : ", ") + n;
                inputs = "needs: " + needs;
            }
            h += fmt::format("<tr><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td>{}</td><td>{}</td></tr>\n",
                             html_escape(row.method), force, pen, html_escape(row.confidence), html_escape(inputs));
        }
        h += "</table>\n";
        for (const auto& n : in.compare->notes) h += "<p>" + html_escape(n) + "</p>\n";
    }

    h += "<h2>Assumptions and limits</h2>\n<ul>\n";
    for (const auto& n : s.notes) h += "<li>" + html_escape(n) + "</li>\n";
    h += "<li>The stress under the block is σ = ρ·Vσ·v (one-dimensional stress wave, seed paper Sect. 5.1); only the "
         "normal stress on the contact surface and only its upward component are counted (Figs. 11–12).</li>\n";
    h += "<li>Vσ is an effective property of the cushion under this kind of loading (measured, fitted to density, or "
         "calibrated with the DEM), not a small-strain wave speed.</li>\n";
    h += "<li>The first wave ends when F − M·g has fallen to " + fmt::format("{:g}", 100.0 * c.solver.end_fraction) +
         " % of its peak value; durations depend on that choice, peaks do not.</li>\n";
    if (dim == core::Dimension::Plane2D)
        h += "<li>2D plane strain: mass, force, impulse and areas are per metre of depth.</li>\n";
    h += "</ul>\n";
    h += fmt::format("<script>{}</script>\n</body>\n</html>\n", self_check);
    return h;
}

} // namespace rockshed::io
