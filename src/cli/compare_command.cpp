// rockshed compare CASE.toml: the seed paper's model and the design formulas side by
// side.
#include "commands.hpp"

#include "rockshed/core/impact_model.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/design_scenario.hpp"
#include "rockshed/report/compare_report.hpp"
#include "rockshed/report/figures.hpp"
#include "rockshed/report/finite_cushion_report.hpp"
#include "rockshed/report/report.hpp"
#include "rockshed/studies/comparison.hpp"

#include <memory>
#include <stdexcept>
#include <string>

namespace rockshed::cli {

namespace {

struct CompareOptions {
    std::string case_file;
    report::ReportFormat format = report::ReportFormat::Text;
    std::string output;
    std::string plot_file; ///< bar chart of the peak forces (.svg, .png, .pdf), optional
};

void run_compare(const CompareOptions& opt) {
    const input::Case c = *input::read_case_file(opt.case_file, {.model = true}).model;
    // A model that refuses the case (an unstable paper scheme) is a row with the status
    // "refused" beside the formulas, not the end of the comparison.
    const report::CompareReport report = report::build_compare_report(
        c, studies::run_comparison(c.impact_model, c.solver, input::design_scenario(c), c.codes,
                                   input::wave_speed_interval(c)));
    // The whole report is formatted (and checked finite) before anything is written.
    const std::string text = report::format_compare_report(report, opt.format);
    files::OutputSet outputs;
    if (!opt.plot_file.empty()) {
        const plot::Figure figure = report::compare_figure(report);
        if (figure.panels[0].bars.empty())
            throw std::runtime_error(
                "--plot: no method gives a 3D peak force for this case (see the report)");
        add_figure(outputs, figure, opt.plot_file);
    }
    outputs.add(opt.output, text);
    outputs.commit();
    // The report is complete (the refused model carries its reason); the exit status
    // says that the model gave no result, as batch does for a failed row.
    if (!report.rows.empty() && !report.rows.front().refused.empty())
        throw std::runtime_error("compare: the model refused this case (see the status column)");
}

} // namespace

void setup_compare(CLI::App& app) {
    auto opt = std::make_shared<CompareOptions>();
    auto* cmd = app.add_subcommand("compare",
                                   "The seed paper's model and every design formula side by side: "
                                   "peak force, penetration, confidence and the inputs each used");
    cmd->add_option("case", opt->case_file, "Case file (TOML); design-formula inputs under [codes]")
        ->required()
        ->check(CLI::ExistingFile);
    add_format_option(*cmd, opt->format);
    cmd->add_option("-o,--output", opt->output,
                    "Write the report to this file (atomically) instead of stdout")
        ->check(output_path());
    cmd->add_option("-p,--plot", opt->plot_file, "Draw the peak forces as bars (.svg, .png, .pdf)")
        ->check(output_path());
    cmd->callback([opt] { run_compare(*opt); });
}

} // namespace rockshed::cli
