// rockshed bench CASE...: speed against error of every method on a set of scenes.
#include "commands.hpp"

#include "rockshed/input/speed_error_scenes.hpp"
#include "rockshed/plot/figure.hpp"
#include "rockshed/report/speed_error.hpp"

#include <fmt/core.h>

namespace rockshed::cli {

namespace {

struct BenchOptions {
    std::vector<std::string> cases;
    report::ReportFormat format = report::ReportFormat::Text;
    std::string output;
    std::string plot_file;
    std::string cache_dir;
    bool no_dem = false;
    bool no_fine_dem = false;
    int repeats = 101;
    bool quiet = false;
};

void run_bench(const BenchOptions& opt) {
    if (!opt.plot_file.empty())
        plot::format_of(opt.plot_file);
    const input::SpeedErrorScenes in =
        input::read_speed_error_scenes(opt.cases, !opt.no_dem, opt.cache_dir);
    files::check_outputs({{opt.output, "-o"}, {opt.plot_file, "--plot"}}); // before the cache
    studies::SpeedErrorSettings settings;
    settings.dem = !opt.no_dem;
    settings.finest_dem = !opt.no_fine_dem;
    settings.repeats = opt.repeats;
    if (!opt.quiet)
        settings.progress = [](const studies::SpeedErrorProgress& p) {
            fmt::print(stderr, "rockshed bench: {}\n", report::speed_error_progress_line(p));
        };
    report::SpeedErrorReport result;
    result.table = studies::run_speed_error(in.scenes, settings);
    result.packings_from_cache = *in.packings_from_cache;
    files::OutputSet outputs;
    if (!opt.plot_file.empty())
        add_figure(outputs, report::speed_error_figure(result.table), opt.plot_file);
    outputs.add(opt.output,
                report::format_speed_error(result, opt.format, input::machine_description()));
    outputs.commit();
}

} // namespace

void setup_bench(CLI::App& app) {
    auto opt = std::make_shared<BenchOptions>();
    CLI::App* sub = app.add_subcommand(
        "bench",
        "Speed against error: runtime and peak-force error of the design formulas, the model's "
        "integrators "
        "and the DEM at two resolutions, against the finest DEM and the model at rtol 1e-13");
    sub->add_option("cases", opt->cases,
                    "scene case files (2D cases with [dem] get DEM rows; cases with [codes] "
                    "get formula rows)")
        ->required()
        ->check(CLI::ExistingFile);
    add_format_option(*sub, opt->format);
    sub->add_option("-o,--output", opt->output, "write the table to this file instead of stdout")
        ->check(output_path());
    sub->add_option("-p,--plot", opt->plot_file,
                    "error against runtime, log–log (.svg, .png, .pdf)")
        ->check(output_path());
    sub->add_option("--cache-dir", opt->cache_dir, "packing cache directory (default: the case's)");
    sub->add_option("--repeats", opt->repeats, "timing repeats of the analytical methods (median)")
        ->transform(integer_in(1, 100000));
    sub->add_flag("--no-dem", opt->no_dem, "skip the DEM rows");
    sub->add_flag("--no-fine-dem", opt->no_fine_dem,
                  "skip the finest DEM (the case's resolution becomes the reference)");
    sub->add_flag("-q,--quiet", opt->quiet, "no progress on stderr");
    sub->callback([opt] { run_bench(*opt); });
}

} // namespace rockshed::cli
