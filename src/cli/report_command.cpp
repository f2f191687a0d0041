// rockshed report CASE.toml -o report.html: one self-contained page for a report (or
// the same document as text or Markdown, -f text|markdown).
#include "commands.hpp"

#include "rockshed/core/impact_model.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/design_scenario.hpp"
#include "rockshed/input/study.hpp"
#include "rockshed/report/case_report.hpp"
#include "rockshed/report/compare_report.hpp"
#include "rockshed/report/figures.hpp"
#include "rockshed/report/finite_cushion_report.hpp"
#include "rockshed/report/html_report.hpp"
#include "rockshed/report/report.hpp"
#include "rockshed/report/study_report.hpp"
#include "rockshed/studies/batch.hpp"
#include "rockshed/studies/comparison.hpp"
#include "rockshed/studies/sample_distribution.hpp"

#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <stdexcept>

namespace rockshed::cli {

namespace {

/// The most sweep points a page shows (a table row and a curve point each).
constexpr std::size_t max_report_sweep_points = 10000;

struct ReportOptions {
    std::string case_file;
    std::string output_file;
    unsigned jobs = 0; ///< threads of the sweep and the Monte Carlo; 0 = all cores
    std::string format = "html";
};

std::string today() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
    return buf;
}

bool html(const ReportOptions& opt) {
    return opt.format == "html";
}

// A figure of the page, drawn for HTML only (text and Markdown list its caption).
std::string figure_svg(const plot::Figure& f, const ReportOptions& opt) {
    return html(opt) ? plot::render_svg(f) : std::string();
}

// The case's [sweep] (its curves and rows) and [uncertainty] (the Monte Carlo's
// statistics), when it has them, as they would be run by `batch` and `uncertainty`.
void add_studies(input::CaseFile& study, const ReportOptions& opt, report::HtmlReportInputs& in) {
    if (study.sweep && study.sweep->size() > max_report_sweep_points)
        throw std::invalid_argument(fmt::format(
            "{}: the [sweep] has {} points; a report shows at most {} (run batch for more)",
            opt.case_file, study.sweep->size(), max_report_sweep_points));
    if (study.sweep) {
        std::vector<studies::BatchRow> rows =
            studies::plan_batch({input::batch_case_of(study, opt.case_file)});
        studies::run_batch(rows, opt.jobs);
        in.figures.push_back({"The case's [sweep]: peak impact force over the swept input "
                              "(analytical model, first wave).",
                              figure_svg(report::batch_figure(rows), opt)});
        in.sections.push_back(
            {"Parameter sweep ([sweep])", report::sweep_section_document(rows, ROCKSHED_VERSION)});
        if (study.sweep->axes.size() == 2) // a grid: F_f and F_t over both inputs at a glance
            in.sections.push_back({"Parameter sweep: F_f and F_t over both inputs",
                                   report::batch_pivot_document(rows, ROCKSHED_VERSION)});
    }
    if (study.uncertainty) {
        auto& mc = *study.uncertainty;
        mc.settings.jobs = opt.jobs;
        // The figure needs the samples (about 100 bytes each): kept up to a bound.
        mc.settings.keep_samples = report::report_keeps_samples(mc.settings.samples);
        const core::MonteCarloResult r = run_case_monte_carlo(*study.model, mc);
        if (mc.settings.keep_samples)
            in.figures.push_back(
                {fmt::format("The case's [uncertainty]: histogram and exceedance curve P(force ≥ "
                             "x) of the peak force on the block F_f{} over {} samples.",
                             r.peak_transmitted_force ? " and of the force on the slab F_t" : "",
                             r.samples),
                 figure_svg(report::uncertainty_figure(studies::monte_carlo_distributions(r),
                                                       study.model->impact_model.block.dimension),
                            opt)});
        report::Document section = report::uncertainty_document(study, r, ROCKSHED_VERSION);
        if (std::string note = report::report_samples_note(mc.settings.samples); !note.empty())
            section.add(report::Paragraph{std::move(note)});
        in.sections.push_back({"Monte Carlo ([uncertainty])", std::move(section)});
    }
}

void run_report(const ReportOptions& opt) {
    input::CaseFile study =
        input::read_case_file(opt.case_file, {.sweep = true, .uncertainty = true});
    const input::Case& c = *study.model;
    const core::ImpactResult result = core::simulate_impact(c.impact_model, c.solver);
    const std::optional<core::TransmissionResult> slab =
        core::slab_load(c.impact_model, result.summary);
    const std::optional<studies::WaveSpeedEnds> ends = case_wave_speed_ends(c);
    const std::optional<core::FiniteCushionResult> finite =
        studies::finite_cushion_of(c.impact_model, result.summary);
    core::TransmissionSettings summary_only; // the comparison shows the peaks
    summary_only.keep_waveform = false;
    const report::CompareReport cmp = report::build_compare_report(
        c, studies::compare_methods(result,
                                    core::slab_load(c.impact_model, result.summary, summary_only),
                                    finite, ends, input::design_scenario(c), c.codes));
    report::HtmlReportInputs in;
    in.case_data = &c;
    in.result = &result;
    in.slab = &slab;
    in.finite = &finite;
    in.compare = &cmp;
    in.wave_speed_ends = ends;
    in.version = ROCKSHED_VERSION;
    in.date = today();
    in.figures.push_back(
        {slab && slab->valid
             ? "Force on the block (first wave, and with the returning wave) and on the slab, "
               "penetration and velocity against time, and the pressure on the slab at the peak "
               "of F_t (analytical model, docs/model.md)."
             : "Impact force, penetration and velocity of the block against time (analytical "
               "model, first wave).",
         figure_svg(report::impact_figure(c, result, slab), opt)});
    const plot::Figure bars = report::compare_figure(cmp);
    if (!bars.panels[0].bars.empty())
        in.figures.push_back(
            {"Peak impact force of the design formulas that could be evaluated (3D block).",
             figure_svg(bars, opt)});
    add_studies(study, opt, in);
    files::OutputSet outputs;
    outputs.add(opt.output_file, html(opt)
                                     ? report::html_report(in)
                                     : report::render(report::case_report_document(in),
                                                      report::parse_report_format(opt.format)));
    outputs.commit();
}

} // namespace

void setup_report(CLI::App& app) {
    auto opt = std::make_shared<ReportOptions>();
    CLI::App* sub = app.add_subcommand(
        "report", "The report of a case an engineer attaches: one self-contained HTML page "
                  "(prints to PDF from a browser), or the same content as text or Markdown");
    sub->add_option("case", opt->case_file, "case file (TOML, SI units)")
        ->required()
        ->check(CLI::ExistingFile);
    // -f as on every command: HTML, or the same document as text or Markdown (CSV and
    // JSON of the results: impact, compare, batch, uncertainty).
    sub->add_option("-f,--format", opt->format,
                    "report format: html (one self-contained page, the default); text or "
                    "markdown (the same sections, the figures by their captions)")
        ->check(CLI::IsMember({"html", "text", "markdown"}))
        ->default_str("html");
    sub->add_option("-o,--output", opt->output_file, "file to write (- for standard output)")
        ->required()
        ->check(output_path());
    sub->add_option("-j,--jobs", opt->jobs,
                    "threads of the case's [sweep] and [uncertainty] (default: all cores)")
        ->transform(integer_in(1u, 4096u));
    sub->callback([opt] { run_report(*opt); });
}

} // namespace rockshed::cli
