// rockshed check CASE.toml: the analytical model against the DEM on the same scene
// (seed paper Sect. 5.2, Fig. 14): speed against error.
#include "commands.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/io/dem_run.hpp"
#include "rockshed/io/figures.hpp"
#include "rockshed/io/output_file.hpp"
#include "rockshed/plot/figure.hpp"
#include "rockshed/studies/check.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <memory>

namespace rockshed::cli {

namespace {

struct CheckOptions {
    std::string case_file;
    io::ReportFormat format = io::ReportFormat::Text;
    std::string output;
    std::string cache_dir;
    bool no_cache = false;
    bool quiet = false;
    std::string plot_file; ///< overlay of the waveforms (.svg, .png, .pdf), optional
};

void run_check(const CheckOptions& opt) {
    if (!opt.plot_file.empty()) plot::format_of(opt.plot_file); // refuse a bad name before running
    const io::DemRunCase c = io::read_dem_run_case_file(opt.case_file);
    if (!opt.quiet) {
        for (const std::string& s : c.choices)
            fmt::print(stderr, "rockshed check: {}\n", s);
        for (const std::string& w : c.warnings)
            fmt::print(stderr, "rockshed: warning: {}\n", w);
    }
    dem::ProgressCallback pack;
    if (!opt.quiet)
        pack = [](const dem::PackingProgress& p) {
            fmt::print(stderr, "rockshed check: packing {:7} t = {:5.2f} s\n", p.phase, p.time);
        };
    dem::RunCallbacks cb;
    if (!opt.quiet)
        cb.progress = [](const dem::RunProgress& p) {
            fmt::print(stderr,
                       "rockshed check: DEM t = {:6.1f} ms  S = {:6.3f} m  v = {:7.2f} m/s\n",
                       units::to_ms(p.time), p.penetration, p.velocity);
        };
    const studies::CheckResult r = studies::run_check(
        io::scene_case(c), io::packing_source(c, opt.cache_dir, opt.no_cache, pack), cb);
    io::OutputSet outputs;
    if (!opt.plot_file.empty())
        add_figure(outputs, io::check_figure(c, r), opt.plot_file);
    outputs.add(opt.output, io::check_report(c, r, opt.format, ROCKSHED_VERSION));
    outputs.commit();
}

} // namespace

void setup_check(CLI::App& app) {
    auto opt = std::make_shared<CheckOptions>();
    CLI::App* sub = app.add_subcommand(
        "check", "Analytical model against the DEM on the same scene (Vsigma both ways)");
    sub->add_option("case", opt->case_file, "case file (TOML, SI units) with [dem] tables")
        ->required()
        ->check(CLI::ExistingFile);
    add_format_option(*sub, opt->format);
    sub->add_option("-o,--output", opt->output, "write the report to this file instead of stdout");
    sub->add_option("--cache-dir", opt->cache_dir, "packing cache directory");
    sub->add_flag("--no-cache", opt->no_cache,
                  "generate the packing, do not read or write the cache");
    sub->add_flag("-q,--quiet", opt->quiet, "no progress on stderr");
    sub->add_option("-p,--plot", opt->plot_file, "overlay of the DEM's and the model's waveforms (.svg, .png, .pdf)");
    sub->callback([opt] { run_check(*opt); });
}

} // namespace rockshed::cli
