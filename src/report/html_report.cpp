#include "rockshed/report/html_report.hpp"

#include "rockshed/report/case_report.hpp"
#include "rockshed/report/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string_view>

namespace rockshed::report {

namespace {

/// From this many columns a table is set in the smaller type of `table.wide`.
constexpr std::size_t wide_table_columns = 10;

constexpr const char* style = R"css(
  body { font-family: "DejaVu Sans", Arial, sans-serif; font-size: 10.5pt; color: #111; margin: 2em auto; max-width: 60em; }
  h1 { font-size: 16pt; margin-bottom: 0.2em; }
  h2 { font-size: 12.5pt; border-bottom: 1px solid #999; margin-top: 1.6em; }
  table { border-collapse: collapse; margin: 0.6em 0; font-size: 8.5pt; }
  th, td { border: 1px solid #bbb; padding: 0.2em 0.25em; vertical-align: top; }
  th { background: #eee; text-align: left; }
  table.wide { font-size: 7.5pt; }
  td { overflow-wrap: anywhere; }
  td.num { overflow-wrap: normal; text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
  .meta { color: #444; }
  .warning { color: #8a1c00; font-weight: bold; }
  figure { margin: 1em 0; page-break-inside: avoid; }
  figure svg { width: 100%; height: auto; }
  figcaption { font-size: 9.5pt; color: #333; }
  @page { size: A4; margin: 15mm; }
  @media print { body { margin: 0; max-width: none; } h2 { page-break-after: avoid; } table { page-break-inside: avoid; } }
)css";

// A tiny self-check the browser runs: every data-si must be a finite number, every
// element id unique on the page, and every text of every figure drawn: its clip path
// (the plotting library clips each label) must be found inside the same figure and
// hold the text's centre. It marks each figure with data-texts (labels and numbers),
// data-texts-shown, data-labels and data-labels-shown (texts that are not numbers), and
// the body data-checked="ok" (or reports on the console), which the browser test reads.
constexpr const char* self_check = R"js(
  (function () {
    var bad = 0;
    document.querySelectorAll('[data-si]').forEach(function (e) {
      if (!isFinite(parseFloat(e.getAttribute('data-si')))) { bad++; console.error('non-finite value: ' + e.getAttribute('data-key')); }
    });
    var seen = {};
    document.querySelectorAll('[id]').forEach(function (e) {
      if (seen[e.id]) { bad++; console.error('duplicate element id: ' + e.id); }
      seen[e.id] = true;
    });
    function clipBox(c) {
      var shape = c.querySelector('polygon, rect');
      if (!shape) return null;
      if (shape.tagName === 'rect')
        return { x0: +shape.getAttribute('x'), y0: +shape.getAttribute('y'),
                 x1: +shape.getAttribute('x') + +shape.getAttribute('width'),
                 y1: +shape.getAttribute('y') + +shape.getAttribute('height') };
      var p = shape.getAttribute('points').trim().split(/[\s,]+/).map(Number), b = { x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity };
      for (var k = 0; k + 1 < p.length; k += 2) {
        b.x0 = Math.min(b.x0, p[k]); b.x1 = Math.max(b.x1, p[k]); b.y0 = Math.min(b.y0, p[k + 1]); b.y1 = Math.max(b.y1, p[k + 1]);
      }
      return b;
    }
    function drawn(t, svg) {
      var r = t.getBBox();
      if (!(r.width > 0 && r.height > 0)) return false;
      for (var e = t; e && e !== svg; e = e.parentNode) {
        var cp = e.getAttribute('clip-path');
        if (!cp) continue;
        var c = document.getElementById(cp.replace(/^url\(#/, '').replace(/\)$/, ''));
        if (!c || !svg.contains(c)) return false;
        var b = clipBox(c);
        if (!b) return false;
        // The text's centre in the user space of the clipped element (clipPathUnits = userSpaceOnUse).
        var m = e.getCTM().inverse().multiply(t.getCTM());
        var pt = svg.createSVGPoint(); pt.x = r.x + r.width / 2; pt.y = r.y + r.height / 2;
        pt = pt.matrixTransform(m);
        if (pt.x < b.x0 || pt.x > b.x1 || pt.y < b.y0 || pt.y > b.y1) return false;
      }
      return true;
    }
    document.querySelectorAll('figure').forEach(function (f) {
      var svg = f.querySelector('svg'), texts = 0, shown = 0, labels = 0, labels_shown = 0;
      svg.querySelectorAll('text').forEach(function (t) {
        var label = !/^[-+\u2212]?[0-9.,eE\u00d7^ ]*$/.test(t.textContent.trim());
        var ok = drawn(t, svg);
        texts++; if (ok) shown++;
        if (label) { labels++; if (ok) labels_shown++; }
      });
      f.setAttribute('data-texts', texts); f.setAttribute('data-texts-shown', shown);
      f.setAttribute('data-labels', labels); f.setAttribute('data-labels-shown', labels_shown);
      if (texts === 0 || labels === 0 || shown !== texts) { bad++; console.error('figure text not drawn: ' + shown + ' of ' + texts); }
    });
    // The page's layout: no text of a figure outside its drawing (a clipped bar label or
    // axis multiplier), no table wider than the page, no heading over nothing.
    var outside = 0, wide = 0, empty = 0, page = document.body.getBoundingClientRect();
    document.querySelectorAll('figure').forEach(function (f) {
      var box = f.querySelector('svg').getBoundingClientRect();
      f.querySelectorAll('svg text').forEach(function (t) {
        var r = t.getBoundingClientRect();
        if (r.width > 0 && (r.left < box.left - 0.5 || r.right > box.right + 0.5 ||
                            r.top < box.top - 0.5 || r.bottom > box.bottom + 0.5)) {
          outside++; console.error('figure text outside its figure: ' + t.textContent);
        }
      });
    });
    document.querySelectorAll('table').forEach(function (t) {
      if (t.getBoundingClientRect().right > page.right + 0.5) {
        wide++; console.error('table wider than the page (' + page.width + ' px): ' +
                              t.getBoundingClientRect().width + ' px, headed ' + t.rows[0].textContent);
      }
    });
    document.querySelectorAll('h2, h3').forEach(function (h) {
      var next = h.nextElementSibling;
      var over = h.tagName === 'H2' ? /^(H2|SCRIPT)$/ : /^(H2|H3|SCRIPT)$/;
      if (!next || over.test(next.tagName)) {
        empty++; console.error('heading over nothing: ' + h.textContent);
      }
    });
    document.body.setAttribute('data-texts-outside', outside);
    document.body.setAttribute('data-tables-wider', wide);
    document.body.setAttribute('data-empty-headings', empty);
    bad += outside + wide + empty;
    document.body.setAttribute('data-checked', bad === 0 ? 'ok' : 'failed');
  })();
)js";

// Replaces every occurrence of `from` in `s` by `to`.
void replace_all(std::string& s, std::string_view from, std::string_view to) {
    for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
        s.replace(at, from.size(), to);
}

// The <svg> element of a figure, its element ids prefixed so that figures on one page
// never share an id: the plotting library names each figure's clip paths
// "text-clipping0", … and a second figure would clip its texts with the first one's.
std::string svg_body(const std::string& svg, const std::string& prefix) {
    // Drop any XML prolog / doctype: the <svg> element is embedded as is.
    const auto at = svg.find("<svg");
    if (at == std::string::npos)
        throw std::runtime_error("report: a figure is not SVG");
    std::string body = svg.substr(at);
    replace_all(body, " id=\"", " id=\"" + prefix);
    replace_all(body, "url(#", "url(#" + prefix);
    replace_all(body, "href=\"#", "href=\"#" + prefix);
    return body;
}

} // namespace

std::string html_escape(const std::string& s) {
    std::string out;
    for (char ch : s) {
        switch (ch) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += ch;
        }
    }
    return out;
}

namespace {

namespace show = report::show;
using report::Cell;

bool for_reader(report::Show s) {
    return (s & show::markdown) != 0;
}

// A number carries its SI value and key, so that a test can hold the page against the
// JSON report.
std::string html_cell(const report::Column& c, const Cell& cell, bool row_ok,
                      const std::string& id) {
    if (cell.kind() == Cell::Kind::Number && row_ok) {
        const double shown = c.to_display ? c.to_display(cell.number()) : cell.number();
        return fmt::format("<td class=\"num\" data-key=\"{}\" data-si=\"{}\">{}</td>",
                           html_escape(id + c.key), format_exact(cell.number(), c.key),
                           format_number(shown, c.precision, c.key));
    }
    switch (cell.kind()) {
    case Cell::Kind::Integer:
        return fmt::format("<td class=\"num\">{}</td>", cell.integer());
    case Cell::Kind::Text:
        return "<td>" + html_escape(cell.text()) + "</td>";
    case Cell::Kind::Flag:
        return cell.flag() ? "<td>yes</td>" : "<td>no</td>";
    default:
        return "<td class=\"num\">–</td>";
    }
}

std::string header_of(const report::Column& c) {
    return html_escape(c.unit.empty() ? c.label : c.label + " [" + c.unit + "]");
}

std::string html_part(const report::Node& n, const std::string& prefix = "");

std::string html_record(const report::Record& r, const std::string& prefix) {
    std::string h = "<table>\n<tr><th>quantity</th><th>value</th><th>unit</th></tr>\n";
    for (const auto& f : r.fields)
        if (for_reader(f.column.show))
            h += "<tr><td>" + html_escape(f.column.label) + "</td>" +
                 html_cell(f.column, f.value, true, prefix) + "<td>" + html_escape(f.column.unit) +
                 "</td></tr>\n";
    return h + "</table>\n";
}

// The machine-only number column with the same label as the reader's text column k
// (e.g. the formula inputs: "value" 1e6 Pa for JSON, "value" "1000 kN/m²" for a reader).
std::optional<std::size_t> si_twin(const report::Table& t, std::size_t k) {
    if (!for_reader(t.columns[k].show))
        return std::nullopt;
    for (std::size_t j = 0; j < t.columns.size(); ++j)
        if (j != k && !for_reader(t.columns[j].show) && t.columns[j].label == t.columns[k].label)
            return j;
    return std::nullopt;
}

// A table for a reader; `id_key` names the column whose text prefixes the data-key of
// the row's numbers ("japan-manual_peak_force_N").
std::string html_table(const report::Table& t, const std::string& id_key,
                       const std::string& prefix) {
    std::vector<std::size_t> cols;
    for (std::size_t k = 0; k < t.columns.size(); ++k) {
        if (!for_reader(t.columns[k].show))
            continue;
        // A column with no value in any row is left out, as in the text and Markdown
        // views (an empty text, e.g. a warnings column of a sweep without warnings, too).
        const bool any = std::any_of(t.rows.begin(), t.rows.end(), [&](const report::Row& r) {
            const Cell& cell = r.cells.at(k);
            return cell.kind() != Cell::Kind::Absent && cell.kind() != Cell::Kind::Nested &&
                   !(cell.kind() == Cell::Kind::Text && cell.text().empty());
        });
        if (any)
            cols.push_back(k);
    }
    // A table of many columns (a sweep's) is set smaller, so that it fits the width of an
    // A4 page (180 mm between the 15 mm margins, 680 px; the browser test checks it).
    const std::size_t shown = cols.size() + (t.status ? 1 : 0);
    std::string h = shown >= wide_table_columns ? "<table class=\"wide\">\n<tr>" : "<table>\n<tr>";
    for (const std::size_t k : cols)
        h += "<th>" + header_of(t.columns[k]) + "</th>";
    if (t.status)
        h += "<th>" + html_escape(t.status->label) + "</th>";
    h += "</tr>\n";
    std::string details;
    for (const report::Row& r : t.rows) {
        if (!for_reader(r.show))
            continue;
        std::string id = prefix, title;
        for (std::size_t k = 0; k < t.columns.size(); ++k) {
            // A row named by its keyword (a method), its key (an input given with a unit) or
            // its end (of Vσ's interval) keys its numbers apart from every other row's.
            if ((t.columns[k].key == id_key || t.columns[k].key == "key" ||
                 t.columns[k].key == "end") &&
                r.cells[k].kind() == Cell::Kind::Text)
                id = prefix + r.cells[k].text() + "_";
            if (title.empty() && for_reader(t.columns[k].show) &&
                r.cells[k].kind() == Cell::Kind::Text)
                title = r.cells[k].text();
            if (for_reader(t.columns[k].show) && r.cells[k].kind() == Cell::Kind::Nested) {
                const std::string part = html_part(r.cells[k].nested());
                if (!part.empty())
                    details +=
                        "<h3>" + html_escape(title + ": " + t.columns[k].label) + "</h3>\n" + part;
            }
        }
        h += "<tr>";
        for (const std::size_t k : cols) {
            const std::optional<std::size_t> si = si_twin(t, k);
            if (si && r.cells[k].kind() == Cell::Kind::Text &&
                r.cells[*si].kind() == Cell::Kind::Number)
                // A value shown as text in its display unit ("1000 kN/m²") keeps its SI value.
                h += fmt::format("<td data-key=\"{}\" data-si=\"{}\">{}</td>",
                                 html_escape(id + "si-" + title), // never a JSON key: "-"
                                 format_exact(r.cells[*si].number(), t.columns[*si].key),
                                 html_escape(r.cells[k].text()));
            else
                h += html_cell(t.columns[k], r.cells[k], r.status.ok(), id);
        }
        if (t.status) {
            const std::string word(report::outcome_word(r.status.outcome));
            h += "<td>" +
                 html_escape(r.status.reason.empty() ? word : word + " (" + r.status.reason + ")") +
                 "</td>";
        }
        h += "</tr>\n";
    }
    return h + "</table>\n" + details;
}

std::string html_list(const report::List& l) {
    if (l.items.empty())
        return "";
    std::string h = "<ul>\n";
    for (const auto& item : l.items)
        h += (l.warnings ? "<li class=\"warning\">" : "<li>") + html_escape(item) + "</li>\n";
    return h + "</ul>\n";
}

// The parts of a report document a reader sees, in order, without their captions
// (the page gives its own headings).
std::string html_part(const report::Node& n, const std::string& prefix) {
    if (const auto* r = std::get_if<report::Record>(&n.part))
        return for_reader(r->show) ? html_record(*r, prefix) : "";
    if (const auto* t = std::get_if<report::Table>(&n.part))
        return for_reader(t->show) ? html_table(*t, "keyword", prefix) : "";
    if (const auto* l = std::get_if<report::List>(&n.part))
        return for_reader(l->show) ? html_list(*l) : "";
    if (const auto* p = std::get_if<report::Paragraph>(&n.part))
        return for_reader(p->show) ? "<p>" + html_escape(p->text) + "</p>\n" : "";
    const auto& o = std::get<report::Object>(n.part);
    std::string h;
    if (for_reader(o.show))
        for (const auto& part : o.parts)
            h += html_part(part, prefix);
    return h;
}

std::string caption_of(const report::Node& n) {
    return std::visit(
        [](const auto& part) -> std::string {
            if constexpr (requires { part.caption; })
                return part.caption;
            else
                return "";
        },
        n.part);
}

// A part of a section with its caption as a sub-heading (none where it repeats the
// section's); an object's parts each so. Empty parts give nothing: no heading stands
// over nothing.
std::string html_captioned(const report::Node& n, const std::string& prefix,
                           const std::string& parent_caption) {
    std::string body;
    if (const auto* o = std::get_if<report::Object>(&n.part)) {
        if (!for_reader(o->show))
            return "";
        for (const auto& part : o->parts)
            body += html_captioned(part, prefix, o->caption);
    } else {
        body = html_part(n, prefix);
    }
    const std::string caption = caption_of(n);
    if (body.empty() || caption.empty() || caption == parent_caption)
        return body;
    return "<h3>" + html_escape(caption) + "</h3>\n" + body;
}

// The numbers of the case's own results carry their JSON keys; those of a section that
// repeats them for other inputs (the ends of Vσ's interval, the postures, the studies)
// are prefixed with the section's key, so that no number is taken for the case's.
std::string section_prefix(const std::string& key) {
    return key == "interval" || key == "posture" || key.rfind("section", 0) == 0 ? key + "-" : "";
}

std::string html_figures(const std::vector<HtmlFigure>& figures) {
    std::string h;
    for (std::size_t i = 0; i < figures.size(); ++i)
        h += fmt::format("<figure>{}<figcaption>Figure {}. {}</figcaption></figure>\n",
                         svg_body(figures[i].svg, fmt::format("fig{}-", i + 1)), i + 1,
                         html_escape(figures[i].caption));
    return h;
}

} // namespace

std::string html_report(const HtmlReportInputs& in) {
    const report::Document doc = case_report_document(in);
    report::check_finite(doc);
    const input::Case& c = *in.case_data;
    const std::string title = c.title.empty() ? c.file : c.title;
    std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    h += fmt::format("<title>{}</title>\n<style>{}</style>\n</head>\n<body>\n",
                     html_escape("rockshed — " + title), style);
    h += "<h1>" + html_escape(doc.title) + "</h1>\n";
    for (const auto& line : doc.meta)
        h += "<p class=\"meta\">" + html_escape(line) + "</p>\n";
    for (const auto& n : doc.body) {
        const auto& o = std::get<report::Object>(n.part);
        std::string body;
        if (o.key == "figures")
            body = html_figures(in.figures);
        else
            for (const auto& part : o.parts)
                body += html_captioned(part, section_prefix(o.key), o.caption);
        if (!body.empty())
            h += "<h2>" + html_escape(o.caption) + "</h2>\n" + body;
    }
    h += fmt::format("<script>{}</script>\n</body>\n</html>\n", self_check);
    return h;
}

} // namespace rockshed::report
