// rockshed compare CASE.toml: the seed paper's model and the design formulas side by
// side (issue 3).
#include "commands.hpp"

#include "rockshed/core/impact_model.hpp"
#include "rockshed/io/case.hpp"
#include "rockshed/io/compare_report.hpp"

#include <memory>
#include <string>

namespace rockshed::cli {

namespace {

struct CompareOptions {
    std::string case_file;
    std::string format = "text";
    std::string output;
};

void run_compare(const CompareOptions& opt) {
    const io::Case c = io::read_case_file(opt.case_file);
    const core::ImpactResult result = core::simulate_impact(c.model, c.solver);
    // The whole report is formatted (and checked finite) before anything is written.
    emit(io::format_compare_report(io::build_compare_report(c, result), opt.format), opt.output);
}

} // namespace

void setup_compare(CLI::App& app) {
    auto opt = std::make_shared<CompareOptions>();
    auto* cmd = app.add_subcommand("compare", "The seed paper's model and every design formula side by side: "
                                              "peak force, penetration, confidence and the inputs each used");
    cmd->add_option("case", opt->case_file, "Case file (TOML); design-formula inputs under [codes]")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--format", opt->format, "Report format")
        ->check(CLI::IsMember(report_formats()))
        ->capture_default_str();
    cmd->add_option("-o,--output", opt->output, "Write the report to this file (atomically) instead of stdout");
    cmd->callback([opt] { run_compare(*opt); });
}

} // namespace rockshed::cli
