// rockshed list: the selectable things (shapes, integrators, design formulas), read from
// their tables, as a report in any format.
#include "commands.hpp"

#include "rockshed/core/design_formulas.hpp"
#include "rockshed/core/geometry.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/report/report_table.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>
#include <stdexcept>

namespace rockshed::cli {

namespace {

using report::Cell;
using report::text_column;

struct ListOptions {
    std::string what = "all";
    report::ReportFormat format = report::ReportFormat::Text;
    std::string output;
};

template <class Keys> std::string joined(const Keys& keys) {
    return fmt::format("{}", fmt::join(keys, ", "));
}

report::Table shapes() {
    report::Table t{"shapes",
                    "Block shapes ([block] shape = ...)",
                    {text_column("keyword", "keyword"), text_column("name", "name"),
                     text_column("keys", "keys"), text_column("source", "source")}};
    for (const auto& e : core::shape_table())
        t.add_row({Cell::text(std::string(e.keyword)), Cell::text(std::string(e.name)),
                   Cell::text(joined(e.keys)), Cell::text(std::string(e.source))});
    return t;
}

report::Table integrators() {
    report::Table t{"integrators",
                    "Integrators ([solver] integrator = ...)",
                    {text_column("keyword", "keyword"), text_column("name", "name"),
                     text_column("source", "source")}};
    for (const auto& e : core::integrator_table())
        t.add_row({Cell::text(std::string(e.keyword)), Cell::text(std::string(e.name)),
                   Cell::text(std::string(e.source))});
    return t;
}

report::Table formulas() {
    report::Table t{"formulas",
                    "Design formulas (rockshed compare; inputs under [codes])",
                    {text_column("keyword", "keyword"), text_column("name", "name"),
                     text_column("confidence", "confidence"), text_column("source", "source"),
                     text_column("keys", "keys")}};
    for (const auto& e : core::design_formula_table())
        t.add_row({Cell::text(std::string(e.keyword)), Cell::text(std::string(e.name)),
                   Cell::text(std::string(core::confidence_label(e.confidence))),
                   Cell::text(std::string(e.source)), Cell::text(joined(e.keys))});
    return t;
}

void run_list(const ListOptions& opt) {
    const bool all = opt.what == "all";
    if (all && opt.format == report::ReportFormat::Csv)
        throw std::runtime_error(
            "list -f csv: a CSV file holds one table; ask for shapes, integrators or formulas");
    report::Document doc;
    doc.title = "rockshed: the selectable block shapes, integrators and design formulas";
    if (all || opt.what == "shapes")
        doc.add(shapes());
    if (all || opt.what == "integrators")
        doc.add(integrators());
    if (all || opt.what == "formulas")
        doc.add(formulas());
    emit(report::render(doc, opt.format), opt.output);
}

} // namespace

void setup_list(CLI::App& app) {
    auto opt = std::make_shared<ListOptions>();
    CLI::App* sub = app.add_subcommand(
        "list", "List the selectable block shapes, integrators and design formulas");
    sub->add_option("what", opt->what, "shapes | integrators | formulas | all")
        ->check(CLI::IsMember({"shapes", "integrators", "formulas", "all"}));
    add_format_option(*sub, opt->format);
    sub->add_option("-o,--output", opt->output, "write the list to this file instead of stdout")
        ->check(output_path());
    sub->callback([opt] { run_list(*opt); });
}

} // namespace rockshed::cli
