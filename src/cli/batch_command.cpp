// rockshed batch CASE... | DIR: one table with a row per case (and per point of a
// case's [sweep]), the cases run in parallel. rockshed uncertainty CASE: the Monte
// Carlo of the case's [uncertainty] table. Both are registered here (setup_batch), as
// they share the study readers of input/study.hpp.
#include "commands.hpp"

#include "rockshed/input/case_table.hpp"
#include "rockshed/plot/figure.hpp"
#include "rockshed/report/figures.hpp"

#include "rockshed/core/parallel.hpp"
#include "rockshed/core/uncertainty.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/input_error.hpp"
#include "rockshed/input/study.hpp"
#include "rockshed/report/report.hpp"
#include "rockshed/report/study_report.hpp"
#include "rockshed/studies/batch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string_view>

namespace rockshed::cli {

namespace {

struct BatchOptions {
    std::vector<std::string> inputs; ///< case files or directories of case files
    report::ReportFormat format = report::ReportFormat::Text;
    std::string output_file;
    unsigned jobs = 0;      ///< 0 = all cores
    std::string slice;      ///< "K/N": run only slice K (0-based) of N, for a job array
    std::string plot_file;  ///< sweep curves or bars, optional
    std::string table_file; ///< one case per row applied to the one template input
    bool pivot = false;     ///< a two-parameter sweep as one table of F_f and F_t
};

struct UncertaintyOptions {
    std::string case_file;
    report::ReportFormat format = report::ReportFormat::Text;
    std::string output_file;
    unsigned jobs = 0;
    long long samples = 0;    ///< 0 = the case's [uncertainty] samples
    long long seed = -1;      ///< < 0 = the case's seed
    std::string samples_file; ///< every sample's inputs and outputs as CSV, optional
};

std::pair<std::size_t, std::size_t> parse_slice(const std::string& s) {
    const auto slash = s.find('/');
    std::size_t k = 0, n = 0;
    auto parse = [](std::string_view part, std::size_t& out) {
        const auto r = std::from_chars(part.data(), part.data() + part.size(), out);
        return r.ec == std::errc() && r.ptr == part.data() + part.size() && !part.empty();
    };
    const std::string_view v(s);
    if (slash == std::string::npos || !parse(v.substr(0, slash), k) ||
        !parse(v.substr(slash + 1), n) || n == 0 || k >= n)
        throw std::invalid_argument(
            fmt::format("--slice {}: expected K/N with 0 <= K < N (e.g. --slice 0/4)", s));
    return {k, n};
}

void run_batch_command(const BatchOptions& opt) {
    if (!opt.table_file.empty() &&
        (opt.inputs.size() != 1 || std::filesystem::is_directory(opt.inputs[0])))
        throw std::invalid_argument(
            "--table: give one template case file (TEMPLATE.toml --table cases.csv)");
    std::vector<studies::BatchRow> rows = studies::plan_batch(
        opt.table_file.empty() ? input::read_batch_cases(opt.inputs)
                               : input::read_case_table(opt.inputs[0], opt.table_file));
    if (!opt.slice.empty()) {
        const auto [k, n] = parse_slice(opt.slice);
        rows = studies::slice_rows(std::move(rows), k, n);
    }
    if (!opt.plot_file.empty())
        plot::format_of(opt.plot_file); // refuse a bad name before running
    studies::run_batch(rows, opt.jobs);
    files::OutputSet outputs;
    if (!opt.plot_file.empty())
        add_figure(outputs, report::batch_figure(rows), opt.plot_file);
    outputs.add(
        opt.output_file,
        opt.pivot ? report::render(report::batch_pivot_document(rows, ROCKSHED_VERSION), opt.format)
                  : report::batch_report(rows, opt.format, ROCKSHED_VERSION));
    outputs.commit();
    const auto failed = static_cast<std::size_t>(std::count_if(
        rows.begin(), rows.end(), [](const studies::BatchRow& r) { return !r.ok(); }));
    // The table is complete (failed rows carry their error); the exit status says that
    // some rows failed, and the line names the first failure (its file, line and key).
    const auto first =
        std::find_if(rows.begin(), rows.end(), [](const studies::BatchRow& r) { return !r.ok(); });
    if (failed == 0)
        return;
    const std::string name = first->source ? first->source->name : "";
    const std::string why = first->error.empty() ? "no result" : first->error;
    const std::string where = name.empty() || why.rfind(name, 0) == 0 ? "" : " (" + name + ")";
    throw std::runtime_error(
        fmt::format("batch: {} of {} row{} failed (see the status column); row {}{}: {}", failed,
                    rows.size(), rows.size() == 1 ? "" : "s", first->index, where, why));
}

} // namespace

core::MonteCarloResult run_case_monte_carlo(const input::Case& model,
                                            const input::UncertaintyStudy& mc) {
    // A sample the model refuses (a block of 1e303 kg from a cov of 1e300) is the study's
    // error: its draws come from the [uncertainty] tables.
    try {
        return core::run_monte_carlo(model.impact_model, model.shape, mc.solver, mc.inputs,
                                     mc.settings);
    } catch (const std::exception& e) { // ParameterError, ComputationError
        if (std::string_view(e.what()).rfind("Monte Carlo sample ", 0) != 0)
            throw;
        throw input::InputError(mc.file, mc.line, "[uncertainty]",
                                std::string("the model refuses a sample the distributions drew "
                                            "(their spread: std, cov, low, high): ") +
                                    e.what());
    }
}

namespace {

void run_uncertainty_command(const UncertaintyOptions& opt) {
    input::CaseFile study =
        input::read_case_file(opt.case_file, {.sweep = true, .uncertainty = true});
    if (!study.uncertainty)
        throw std::runtime_error(fmt::format(
            "{}: no [uncertainty] table (docs/studies.md lists its keys)", opt.case_file));
    auto& mc = *study.uncertainty;
    if (opt.samples > 0)
        mc.settings.samples = static_cast<std::size_t>(opt.samples);
    if (opt.seed >= 0)
        mc.settings.seed = static_cast<std::uint64_t>(opt.seed);
    mc.settings.jobs = opt.jobs;
    mc.settings.keep_samples = !opt.samples_file.empty();
    const core::MonteCarloResult result = run_case_monte_carlo(*study.model, mc);
    files::OutputSet outputs;
    if (!opt.samples_file.empty())
        outputs.add(opt.samples_file, report::uncertainty_samples_csv(study, result), "--samples");
    outputs.add(opt.output_file,
                report::uncertainty_report(study, result, opt.format, ROCKSHED_VERSION));
    outputs.commit();
}

void setup_uncertainty(CLI::App& app) {
    auto opt = std::make_shared<UncertaintyOptions>();
    CLI::App* sub = app.add_subcommand(
        "uncertainty",
        "Monte Carlo of a case's [uncertainty] inputs: mean, std and quantiles of the peak force, "
        "penetration and duration, with their sampling error");
    sub->add_option("case", opt->case_file, "case file with an [uncertainty] table")
        ->required()
        ->check(CLI::ExistingFile);
    add_format_option(*sub, opt->format);
    sub->add_option("-o,--output", opt->output_file,
                    "write the report to this file instead of stdout")
        ->check(output_path());
    sub->add_option("-j,--jobs", opt->jobs,
                    "threads (default: all cores); the result does not depend on it")
        ->transform(integer_in(1u, 4096u));
    sub->add_option("-n,--sample-count", opt->samples, "number of samples instead of the case's")
        ->transform(integer_in(1000LL, 10000000LL));
    sub->add_option("--seed", opt->seed, "seed instead of the case's")
        ->transform(integer_in(0LL, std::numeric_limits<long long>::max()));
    sub->add_option("--samples", opt->samples_file,
                    "also write every sample's inputs and outputs (SI) to this .csv file")
        ->check(
            [](const std::string& path) {
                const bool csv = path.size() > 4 && path.compare(path.size() - 4, 4, ".csv") == 0;
                return csv ? std::string()
                           : "--samples takes a .csv file name (the number of samples is -n)";
            },
            "FILE.csv");
    sub->callback([opt] { run_uncertainty_command(*opt); });
}

} // namespace

void setup_batch(CLI::App& app) {
    auto opt = std::make_shared<BatchOptions>();
    CLI::App* sub = app.add_subcommand(
        "batch",
        "Run many cases (and every point of a case's [sweep]) in parallel: one table, a row per "
        "case or "
        "point, in input order. Exit status 1 if any row failed; the table is still written.");
    sub->add_option("inputs", opt->inputs,
                    "case files, or directories of *.toml case files (sorted by name)")
        ->required()
        ->check(CLI::ExistingPath);
    add_format_option(*sub, opt->format);
    sub->add_option("-o,--output", opt->output_file,
                    "write the table to this file instead of stdout")
        ->check(output_path());
    sub->add_option("-j,--jobs", opt->jobs, "threads (default: all cores)")
        ->transform(integer_in(1u, 4096u));
    sub->add_option(
        "--slice", opt->slice,
        "K/N: run only the K-th (0-based) of N equal slices of the rows, e.g. for a Slurm array "
        "job "
        "(--slice $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT); row numbers stay global");
    sub->add_option("--table", opt->table_file,
                    "cases.csv: one case per row on the one template case file; each column a "
                    "case key (block.mass, impact.height, ...), a unit allowed: \"block.mass [t]\"")
        ->check(CLI::ExistingFile);
    sub->add_option("-p,--plot", opt->plot_file,
                    "sweep curves (or the peak force of each case as bars): .svg, .png, .pdf")
        ->check(output_path());
    sub->add_flag("--pivot", opt->pivot,
                  "a two-parameter sweep as one table: a row per value of the first parameter, "
                  "F_f and F_t in a column per value of the second");
    sub->callback([opt] { run_batch_command(*opt); });
    setup_uncertainty(app);
}

} // namespace rockshed::cli
