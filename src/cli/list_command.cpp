// rockshed list: the selectable things (shapes, integrators), read from their tables.
#include "commands.hpp"

#include "rockshed/core/design_formulas.hpp"
#include "rockshed/core/geometry.hpp"
#include "rockshed/core/impact_model.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace rockshed::cli {

namespace {

std::string list_shapes() {
    std::string out = "Block shapes ([block] shape = ...):\n";
    for (const auto& e : core::shape_table())
        out += fmt::format("  {:<11} {} — keys: {} — {}\n", e.keyword, e.name, fmt::join(e.keys, ", "), e.source);
    return out;
}

std::string list_integrators() {
    std::string out = "Integrators ([solver] integrator = ...):\n";
    for (const auto& e : core::integrator_table())
        out += fmt::format("  {:<9} {} — {}\n", e.keyword, e.name, e.source);
    return out;
}

std::string list_formulas() {
    std::string out = "Design formulas (rockshed compare; inputs under [codes]):\n";
    for (const auto& e : core::design_formula_table())
        out += fmt::format("  {:<14} {} [{}] — {} — keys: {}\n", e.keyword, e.name,
                           core::confidence_label(e.confidence), e.source, fmt::join(e.keys, ", "));
    return out;
}

} // namespace

void setup_list(CLI::App& app) {
    auto what = std::make_shared<std::string>("all");
    CLI::App* sub = app.add_subcommand("list", "List the selectable block shapes, integrators and design formulas");
    sub->add_option("what", *what, "shapes | integrators | formulas | all")
        ->check(CLI::IsMember({"shapes", "integrators", "formulas", "all"}));
    sub->callback([what] {
        std::string out;
        if (*what == "shapes" || *what == "all") out += list_shapes();
        if (*what == "all") out += "\n";
        if (*what == "integrators" || *what == "all") out += list_integrators();
        if (*what == "all") out += "\n";
        if (*what == "formulas" || *what == "all") out += list_formulas();
        emit(out, "");
    });
}

} // namespace rockshed::cli
