// rockshed list: the selectable things (shapes, integrators), read from their tables.
#include "commands.hpp"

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

} // namespace

void setup_list(CLI::App& app) {
    auto what = std::make_shared<std::string>("all");
    CLI::App* sub = app.add_subcommand("list", "List the selectable block shapes and integrators");
    sub->add_option("what", *what, "shapes | integrators | all")->check(CLI::IsMember({"shapes", "integrators", "all"}));
    sub->callback([what] {
        std::string out;
        if (*what == "shapes" || *what == "all") out += list_shapes();
        if (*what == "all") out += "\n";
        if (*what == "integrators" || *what == "all") out += list_integrators();
        emit(out, "");
    });
}

} // namespace rockshed::cli
