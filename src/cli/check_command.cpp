// rockshed check CASE.toml [--against CASE2 ...]: the analytical model against the DEM
// on the same scene (seed paper Sect. 5.2, Fig. 14) with each definition of Vσ over
// packing seeds, and the recommended Vσ of CASE predicting the DEM of other scenes.
#include "commands.hpp"
#include "dem_lammps_command.hpp"
#include "lammps_runs.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/files/output_file.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/dem_run.hpp"
#include "rockshed/plot/figure.hpp"
#include "rockshed/report/dem_run_report.hpp"
#include "rockshed/report/figures.hpp"
#include "rockshed/studies/check.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <vector>

namespace rockshed::cli {

namespace {

struct CheckOptions {
    std::string case_file;
    report::ReportFormat format = report::ReportFormat::Text;
    std::string output;
    std::string cache_dir;
    bool no_cache = false;
    bool quiet = false;
    std::string plot_file;            ///< overlay of the waveforms (.svg, .png, .pdf), optional
    std::size_t seeds = 0;            ///< packing seeds; 0 = the case's ([dem.calibration] seeds)
    unsigned jobs = 0;                ///< threads; 0 = all cores
    std::vector<std::string> against; ///< cases predicted by the recommended Vσ
    std::string engine = embedded_engine; ///< the DEM engine: embedded | lammps
    std::string runs;                     ///< LAMMPS runs folder (lammps_runs.hpp); "" = run here
};

void print_case_notes(const input::DemRunCase& c, bool quiet) {
    if (quiet)
        return;
    for (const std::string& s : c.choices)
        print_stderr("rockshed check: {}\n", s);
    for (const std::string& w : c.warnings)
        print_stderr("rockshed: warning: {}: {}\n", c.model.file, w);
}

// The options that change the check's runs, as the command line gives them again.
std::string check_flags(const CheckOptions& opt) {
    std::string f = opt.seeds > 0 ? fmt::format(" --seeds {}", opt.seeds) : "";
    for (const std::string& a : opt.against)
        f += " --against " + a;
    return f;
}

void run_check(const CheckOptions& opt) {
    if (!opt.plot_file.empty())
        plot::format_of(opt.plot_file); // refuse a bad name before running
    input::DemRunCase c = *input::read_case_file(opt.case_file, {.dem_run = true}).dem_run;
    if (opt.seeds > 0)
        c.calibration.seeds = opt.seeds;
    print_case_notes(c, opt.quiet);
    // Every case is read (and refused) before any run starts.
    std::vector<input::DemRunCase> others;
    for (const std::string& path : opt.against) {
        others.push_back(*input::read_case_file(path, {.dem_run = true}).dem_run);
        print_case_notes(others.back(), opt.quiet);
    }
    files::check_outputs({{opt.output, "-o"}, {opt.plot_file, "--plot"}}); // before the cache
    dem::ProgressCallback pack;
    studies::StudyProgress progress;
    if (!opt.quiet) {
        pack = [](const dem::PackingProgress& p) {
            print_stderr("rockshed check: packing {:7} t = {:5.2f} s\n", p.phase, p.time);
        };
        progress = [](const std::string& s) { print_stderr("rockshed check: {}\n", s); };
    }
    // The packings of every scene come through the first case's cache.
    const studies::PackingSource packings =
        input::packing_source(c, opt.cache_dir, opt.no_cache, pack);
    studies::SceneCase scene = input::scene_case(c);
    std::vector<studies::SceneCase> scenes;
    for (const input::DemRunCase& o : others)
        scenes.push_back(input::scene_case(o));
    if (!opt.runs.empty()) {
        const LammpsRuns runs(opt.runs, fmt::format("rockshed check {} --runs {}{}", opt.case_file,
                                                    opt.runs, check_flags(opt)));
        if (!calibration_runs_ready(runs, scene, c.calibration.seeds, scenes, packings))
            return; // runs exported, to be run elsewhere; no report yet
        scene.engine = runs.engine();
        for (std::size_t k = 0; k < scenes.size(); ++k)
            scenes[k].engine = runs.engine(against_prefix(k));
    } else if (opt.engine == lammps_engine) {
        scene.engine = lammps_scene_engine();
        for (studies::SceneCase& s : scenes)
            s.engine = lammps_scene_engine();
    }
    if (scene.engine)
        scene.engine_name = lammps_engine;
    const studies::CheckResult r = studies::run_check(scene, packings, opt.jobs, progress);
    std::vector<report::NamedPrediction> predicted;
    if (!others.empty()) {
        std::vector<studies::Prediction> p =
            studies::predict_scenes(scenes, r.calibration.recommendation().wave_speed.mean,
                                    c.calibration.seeds, packings, opt.jobs, progress);
        for (std::size_t i = 0; i < p.size(); ++i)
            predicted.push_back({others[i].model.file, std::move(p[i])});
    }
    files::OutputSet outputs;
    if (!opt.plot_file.empty())
        add_figure(outputs, report::check_figure(c, r), opt.plot_file);
    outputs.add(opt.output, report::check_report(c, r, opt.format, ROCKSHED_VERSION, predicted));
    outputs.commit();
}

} // namespace

void setup_check(CLI::App& app) {
    auto opt = std::make_shared<CheckOptions>();
    CLI::App* sub = app.add_subcommand(
        "check", "Analytical model against the DEM on the same scene (Vsigma by three "
                 "definitions over packing seeds; --against: cross-validation)");
    sub->add_option("case", opt->case_file, "case file (TOML, SI units) with [dem] tables")
        ->required()
        ->check(CLI::ExistingFile);
    add_format_option(*sub, opt->format);
    sub->add_option("-o,--output", opt->output, "write the report to this file instead of stdout")
        ->check(output_path());
    sub->add_option("--cache-dir", opt->cache_dir, "packing cache directory");
    sub->add_flag("--no-cache", opt->no_cache,
                  "generate the packing, do not read or write the cache");
    sub->add_flag("-q,--quiet", opt->quiet, "no progress on stderr");
    sub->add_option("-p,--plot", opt->plot_file,
                    "overlay of the DEM's and the model's waveforms (.svg, .png, .pdf)")
        ->check(output_path());
    sub->add_option("--seeds", opt->seeds,
                    "packing seeds from [dem] seed (default: [dem.calibration] seeds, 3)")
        ->transform(integer_in(std::size_t{1}, std::size_t{100}));
    sub->add_option("-j,--jobs", opt->jobs,
                    "threads (default: all cores); any gives the same "
                    "results")
        ->transform(integer_in(0u, 1024u));
    sub->add_option("--against", opt->against,
                    "cross-validation: predict these cases' DEM with the recommended Vsigma")
        ->check(CLI::ExistingFile);
    sub->add_option("--engine", opt->engine,
                    "the DEM engine of the case's runs: embedded (default) | lammps")
        ->check(CLI::IsMember({embedded_engine, lammps_engine}));
    sub->add_option("--runs", opt->runs,
                    "LAMMPS runs folder: import the runs finished there, export the missing "
                    "ones into it to be run elsewhere (implies --engine lammps; docs/dem.md "
                    "\"Runs elsewhere\")");
    sub->callback([opt] { run_check(*opt); });
}

} // namespace rockshed::cli
