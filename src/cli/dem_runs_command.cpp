// rockshed dem impact|calibrate: DEM impact and loading runs and the calibration of
// the stress-wave velocity (seed paper Sects. 2–4).
#include "commands.hpp"
#include "dem_lammps_command.hpp"
#include "lammps_runs.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/dem/calibration.hpp"
#include "rockshed/files/output_file.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/dem3d_case.hpp"
#include "rockshed/input/dem_run.hpp"
#include "rockshed/report/dem_run_report.hpp"
#include "rockshed/report/vtk_writer.hpp"
#include "rockshed/studies/calibration.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

namespace rockshed::cli {

void print_choices(const input::DemRunCase& c, bool quiet) {
    if (quiet)
        return;
    for (const std::string& s : c.choices)
        print_stderr("rockshed dem: {}\n", s);
    for (const std::string& w : c.warnings)
        print_stderr("rockshed: warning: {}\n", w);
}

namespace {

struct DemImpactOptions {
    std::string case_file;
    std::string out_dir; ///< waveform.csv, report, snapshots
    report::ReportFormat format = report::ReportFormat::Text;
    std::string output; ///< report file instead of stdout
    std::string cache_dir;
    bool no_cache = false;
    double snapshot_ms = 0;              ///< overrides [dem.scene] snapshot_interval
    std::string base_profile;            ///< CSV of the base's p(x, t)
    std::vector<double> base_profile_ms; ///< its times [ms]; empty: the default times
    bool quiet = false;
    std::string engine = embedded_engine; ///< embedded | lammps
    int jobs = 1;                         ///< LAMMPS's MPI ranks
};

struct DemCalibrateOptions {
    std::string case_file;
    report::ReportFormat format = report::ReportFormat::Text;
    std::string output;
    std::string cache_dir;
    bool no_cache = false;
    double target = 0.0;    ///< [m/s]; 0 = none (or the case's)
    std::string definition; ///< arrival | loading | waveform (overrides the case)
    std::size_t seeds = 0;  ///< packing seeds; 0 = the case's ([dem.calibration] seeds)
    unsigned jobs = 0;      ///< threads; 0 = all cores
    std::string emit_toml;  ///< the [cushion] wave_speed line to this file
    bool quiet = false;
    std::string engine = embedded_engine; ///< embedded | lammps
    std::string runs;                     ///< LAMMPS runs folder (lammps_runs.hpp); "" = run here
};

dem::ProgressCallback pack_progress(bool quiet) {
    if (quiet)
        return {};
    return [](const dem::PackingProgress& p) {
        print_stderr("rockshed dem: packing {:7} t = {:5.2f} s  fastest clump {:7.3f} m/s\n",
                     p.phase, p.time, p.max_speed);
    };
}

// The longest time an option may name [ms]: 1000 s, past any DEM run's length.
constexpr double max_time_ms = 1.0e6;

// The base profile at the given times [ms], or the default ones.
std::string base_profile_csv(const dem::DemRunResult& r, const std::vector<double>& ms) {
    if (ms.empty())
        return report::dem_base_profile_csv(r, report::default_base_profile_times(r));
    std::vector<double> seconds;
    for (double t : ms)
        seconds.push_back(t / units::ms_per_s);
    try {
        return report::dem_base_profile_csv(r, seconds);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("--base-profile-ms: ") + e.what());
    }
}

// `dem impact` on a 3D case: only the LAMMPS engine has a 3D scene, with its own
// options (dem_lammps_command.cpp).
void run_dem3d(const DemImpactOptions& opt) {
    if (opt.snapshot_ms > 0.0 || !opt.base_profile.empty() || !opt.base_profile_ms.empty())
        throw std::invalid_argument("--snapshot-ms and --base-profile are for 2D cases: the "
                                    "3D report holds p(r) at the peak of F_t");
    Dem3dImpactOptions o;
    o.case_file = opt.case_file;
    o.engine = opt.engine;
    o.jobs = opt.jobs;
    o.format = opt.format;
    o.output = opt.output;
    o.out_dir = opt.out_dir;
    o.quiet = opt.quiet;
    run_dem3d_impact(o);
}

void run_dem_impact(const DemImpactOptions& opt) {
    if (case_is_3d(opt.case_file))
        return run_dem3d(opt);
    input::DemRunCase c = *input::read_case_file(opt.case_file, {.dem_run = true}).dem_run;
    if (opt.snapshot_ms > 0.0)
        c.scene.snapshot_interval = opt.snapshot_ms / units::ms_per_s;
    print_choices(c, opt.quiet);
    files::check_outputs({{opt.output, "-o"},
                          {opt.out_dir, "--out"},
                          {opt.base_profile, "--base-profile"}}); // before the cache
    const files::CachedPacking pk =
        input::dem_run_packing(c, opt.cache_dir, opt.no_cache, pack_progress(opt.quiet));
    if (!opt.quiet)
        print_stderr("rockshed dem: packing {} ({} clumps, e = {:.3f})\n",
                     pk.from_cache ? "from the cache " + pk.path : "generated",
                     pk.packing.report.clumps, pk.packing.report.interior.void_ratio);
    dem::RunCallbacks cb;
    if (!opt.quiet)
        cb.progress = [](const dem::RunProgress& p) {
            print_stderr(
                "rockshed dem: t = {:6.1f} ms  S = {:6.3f} m  v = {:7.2f} m/s  F = {:8.1f} "
                "kN/m  overlap/r {:.2f}\n",
                units::to_ms(p.time), p.penetration, p.velocity, units::to_kN(p.impact_force),
                p.max_overlap_ratio);
        };
    std::vector<std::pair<std::string, std::string>> snapshots;
    if (c.scene.snapshot_interval > 0.0) {
        if (opt.out_dir.empty())
            throw std::runtime_error("--out DIR is needed for VTK snapshots");
        cb.snapshot = [&](const dem::ParticleSnapshot& s) {
            snapshots.push_back({fmt::format("snapshot_{:07.2f}ms.vtu", units::to_ms(s.time)),
                                 report::vtk_unstructured_grid(s)});
        };
    }
    const dem::DemRunResult r =
        run_scene_on_engine(opt.engine, opt.jobs, c, pk.packing, cb, opt.quiet);
    const std::string report = report::dem_run_report(c, r, pk, opt.format, ROCKSHED_VERSION);
    // Every file's text is made before any is written (a refused time writes nothing);
    // the folder, its files, the base profile and the report: committed together or none.
    std::string base_profile;
    if (!opt.base_profile.empty() || !opt.out_dir.empty())
        base_profile = base_profile_csv(r, opt.base_profile_ms);
    files::OutputSet outputs;
    if (!opt.base_profile.empty())
        outputs.add(opt.base_profile, base_profile, "--base-profile");
    if (!opt.out_dir.empty()) {
        outputs.add_folder(opt.out_dir);
        outputs.add(opt.out_dir + "/waveform.csv", report::dem_waveform_csv(r), "--out");
        outputs.add(opt.out_dir + "/base_profile.csv", base_profile, "--out");
        outputs.add(opt.out_dir + "/summary." +
                        std::string(report::report_format_entry(opt.format).extension),
                    report, "--out");
        for (auto& [name, text] : snapshots)
            outputs.add(opt.out_dir + "/" + name, std::move(text), "--out");
    }
    outputs.add(opt.output, report);
    outputs.commit();
}

void run_dem_calibrate(const DemCalibrateOptions& opt) {
    input::DemRunCase c = *input::read_case_file(opt.case_file, {.dem_run = true}).dem_run;
    if (opt.target > 0.0)
        c.calibration.target_wave_speed = opt.target;
    if (!opt.definition.empty())
        c.calibration.definition = input::wave_speed_definition(opt.definition);
    if (opt.seeds > 0)
        c.calibration.seeds = opt.seeds;
    print_choices(c, opt.quiet);
    files::check_outputs({{opt.output, "-o"}, {opt.emit_toml, "--emit-toml"}}); // before the cache
    studies::SceneCase scene = input::scene_case(c);
    const studies::PackingSource packings =
        input::packing_source(c, opt.cache_dir, opt.no_cache, pack_progress(opt.quiet));
    if (opt.engine == lammps_engine || !opt.runs.empty()) {
        // The k_n search repacks and reruns the scene many times with the embedded DEM.
        if (c.calibration.target_wave_speed)
            throw std::invalid_argument(
                "--target-wave-speed (or [dem.calibration] target_wave_speed) searches k_n with "
                "the embedded engine: calibrate with LAMMPS without a target");
        scene.engine_name = lammps_engine;
        scene.engine = lammps_scene_engine();
    }
    if (!opt.runs.empty()) {
        const LammpsRuns runs(
            opt.runs, fmt::format("rockshed dem calibrate {} --runs {}{}", opt.case_file, opt.runs,
                                  opt.seeds > 0 ? fmt::format(" --seeds {}", opt.seeds) : ""));
        if (!calibration_runs_ready(runs, scene, c.calibration.seeds, {}, packings))
            return; // runs exported, to be run elsewhere; no report yet
        scene.engine = runs.engine();
    }
    dem::CalibrationCallbacks cb;
    studies::StudyProgress progress;
    if (!opt.quiet) {
        cb.stage = [](const std::string& s) {
            print_stderr("rockshed dem calibrate: k_n search: {}\n", s);
        };
        progress = [](const std::string& s) { print_stderr("rockshed dem calibrate: {}\n", s); };
    }
    const studies::CalibrationResult r =
        studies::run_calibration(scene, packings, opt.jobs, progress, cb);
    files::OutputSet outputs;
    if (!opt.emit_toml.empty())
        outputs.add(opt.emit_toml, report::calibration_toml(c, r, ROCKSHED_VERSION), "--emit-toml");
    outputs.add(opt.output, report::dem_calibration_report(c, r, opt.format, ROCKSHED_VERSION));
    outputs.commit();
}

} // namespace

void setup_dem_runs(CLI::App& app) {
    CLI::App* dem = app.get_subcommand("dem");
    {
        auto opt = std::make_shared<DemImpactOptions>();
        CLI::App* sub = dem->add_subcommand(
            "impact", "DEM impact (free fall) or constant-velocity loading run of a case");
        sub->add_option("case", opt->case_file, "case file (TOML, SI units) with [dem] tables")
            ->required()
            ->check(CLI::ExistingFile);
        sub->add_option("--out", opt->out_dir,
                        "write waveform.csv, the summary and VTK snapshots into this directory")
            ->check(output_path());
        add_format_option(*sub, opt->format);
        sub->add_option("-o,--output", opt->output,
                        "write the report to this file instead of stdout")
            ->check(output_path());
        sub->add_option("--cache-dir", opt->cache_dir,
                        "packing cache directory (default: the case's, else ~/.cache/rockshed)");
        sub->add_flag("--no-cache", opt->no_cache,
                      "generate the packing, do not read or write the cache");
        sub->add_option("--snapshot-ms", opt->snapshot_ms,
                        "VTK snapshots (.vtu) every N ms into --out")
            ->check(number_in(0.0, max_time_ms, false, "ms"));
        sub->add_option("--base-profile", opt->base_profile,
                        "write the base's line pressure p(x, t) as CSV in SI to this file "
                        "(t_s, x_m, p_Pa with static, p_dynamic_Pa over static)")
            ->check(output_path());
        sub->add_option("--base-profile-ms", opt->base_profile_ms,
                        "times of the base profile, ms from the first contact, comma-separated "
                        "(default: the peak transmitted force and every 2 ms to the end)")
            ->delimiter(',')
            ->check(number_in(0.0, max_time_ms, true, "ms from the first contact"));
        sub->add_flag("-q,--quiet", opt->quiet, "no progress on stderr");
        sub->add_option("--engine", opt->engine, "the DEM engine: embedded (default) | lammps")
            ->check(CLI::IsMember({embedded_engine, lammps_engine}));
        sub->add_option("-j,--jobs", opt->jobs, "MPI ranks of the LAMMPS engine (default 1)")
            ->check(integer_in(1, 1024));
        sub->callback([opt] {
            if (!opt->base_profile_ms.empty() && opt->base_profile.empty() && opt->out_dir.empty())
                throw CLI::ValidationError("--base-profile-ms",
                                           "needs --base-profile FILE or --out DIR");
            run_dem_impact(*opt);
        });
    }
    {
        auto opt = std::make_shared<DemCalibrateOptions>();
        CLI::App* sub = dem->add_subcommand(
            "calibrate", "Stress-wave velocity of the case's DEM cushion by three definitions "
                         "over packing seeds, and the one recommended for the model; with "
                         "--target-wave-speed, the k_n that gives it");
        sub->add_option("case", opt->case_file, "case file (TOML, SI units) with [dem] tables")
            ->required()
            ->check(CLI::ExistingFile);
        sub->add_option("--target-wave-speed", opt->target,
                        "target Vsigma [m/s]: iterate k_n (k_s at a fixed ratio)")
            ->check(number_in(0.0, 1.0e4, false, "m/s"));
        sub->add_option("--definition", opt->definition,
                        "which Vsigma the target means: arrival | loading | waveform")
            ->check(CLI::IsMember({"arrival", "loading", "waveform"}));
        sub->add_option("--seeds", opt->seeds,
                        "packing seeds from [dem] seed (default: [dem.calibration] seeds, 3)")
            ->transform(integer_in(std::size_t{1}, std::size_t{100}));
        sub->add_option("-j,--jobs", opt->jobs,
                        "threads (default: all cores); any gives the same results")
            ->transform(integer_in(0u, 1024u));
        sub->add_option("--emit-toml", opt->emit_toml,
                        "write the recommended [cushion] wave_speed line, with its provenance, "
                        "to this file")
            ->check(output_path());
        add_format_option(*sub, opt->format);
        sub->add_option("-o,--output", opt->output,
                        "write the report to this file instead of stdout")
            ->check(output_path());
        sub->add_option("--cache-dir", opt->cache_dir, "packing cache directory");
        sub->add_flag("--no-cache", opt->no_cache,
                      "generate the packing, do not read or write the cache");
        sub->add_flag("-q,--quiet", opt->quiet, "no progress on stderr");
        sub->add_option("--engine", opt->engine,
                        "the DEM engine of the runs: embedded (default) | lammps (one rank per "
                        "run, the runs on -j threads)")
            ->check(CLI::IsMember({embedded_engine, lammps_engine}));
        sub->add_option("--runs", opt->runs,
                        "LAMMPS runs folder: import the runs finished there, export the missing "
                        "ones into it to be run elsewhere (implies --engine lammps; docs/dem.md "
                        "\"Runs elsewhere\")");
        sub->callback([opt] { run_dem_calibrate(*opt); });
    }
}

} // namespace rockshed::cli
