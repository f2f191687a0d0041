// rockshed dem pack|bench: the embedded 2D DEM's cushion (seed paper Sect. 2,
// Table 1).
#include "commands.hpp"
#include "dem_lammps_command.hpp"

#include "rockshed/dem/benchmark.hpp"
#include "rockshed/dem/packing.hpp"
#include "rockshed/files/packing_cache.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/dem_case.hpp"
#include "rockshed/report/dem_pack_report.hpp"
#include "rockshed/report/json_writer.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

namespace rockshed::cli {

namespace {

const std::vector<std::string>& dem_formats() {
    static const std::vector<std::string> formats{"text", "json"};
    return formats;
}

struct PackOptions {
    std::string case_file;
    report::ReportFormat format = report::ReportFormat::Text;
    std::string output;
    std::string cache_dir; ///< overrides the case and the default
    bool no_cache = false;
    std::string save; ///< also write the packing file here
    bool quiet = false;
    std::string engine = embedded_engine; ///< embedded (2D) | lammps (3D)
    int jobs = 1;                         ///< LAMMPS's MPI ranks
    std::string out_dir;                  ///< LAMMPS: keep the run folder here
};

struct BenchOptions {
    std::string case_file; ///< optional: the scene; default the paper's
    std::string format = "text";
    std::string output;
    long long steps = 5000;
    bool quiet = false;
};

dem::ProgressCallback progress_printer(bool quiet) {
    if (quiet)
        return {};
    return [](const dem::PackingProgress& p) {
        print_stderr("rockshed dem: {:7} t = {:5.2f} s  fastest clump {:7.3f} m/s  ({} clumps)\n",
                     p.phase, p.time, p.max_speed, p.clumps);
    };
}

void warn_packing(const dem::PackingReport& r, const dem::PackingParams& p,
                  double overlap_warning_ratio) {
    if (r.max_overlap_ratio > overlap_warning_ratio)
        print_stderr(
            "rockshed: warning: overlaps reached {:.3g} x the smaller radius during packing "
            "(warning threshold {:g}; docs/dem.md \"the hard case\")\n",
            r.max_overlap_ratio, overlap_warning_ratio);
    if (p.calibrate_deposition_friction && !r.target_reached)
        print_stderr(
            "rockshed: warning: interior void ratio {:.4f} not within {:g} of the target {:g} "
            "after {} packings (closest kept; deposition mu = {:.4g})\n",
            r.interior.void_ratio, p.void_ratio_tolerance, p.target_void_ratio, r.calibration_runs,
            r.deposition_friction_used);
    if (!r.deposition_at_rest)
        print_stderr("rockshed: warning: deposition stopped at max_deposition_time = {:g} s before "
                     "rest (fastest clump {:.3g} m/s)\n",
                     p.max_deposition_time, r.max_speed);
    if (!r.settled_at_rest)
        print_stderr("rockshed: warning: settling stopped at max_settle_time = {:g} s before rest "
                     "(fastest clump {:.3g} m/s > rest_speed {:g} m/s)\n",
                     p.max_settle_time, r.max_speed, p.rest_speed);
}

std::string format_pack(const files::CachedPacking& c, const input::DemCase& dc, double runtime_s,
                        double stable_dt, report::ReportFormat format) {
    return report::render(report::dem_pack_document(c, dc, runtime_s, stable_dt), format);
}

// A 3D case packs in LAMMPS; the 2D LAMMPS scene runs on the embedded packing itself
// (docs/dem.md "LAMMPS engine"), so there is no 2D LAMMPS pour to run.
void run_pack_3d(const PackOptions& opt) {
    if (opt.engine != lammps_engine)
        throw std::invalid_argument("the embedded DEM is 2D (per metre of depth): a 3D case "
                                    "(dimension = \"3d\") is poured with --engine lammps");
    if (!opt.save.empty() || !opt.cache_dir.empty() || opt.no_cache)
        throw std::invalid_argument("--save, --cache-dir and --no-cache are for the embedded "
                                    "2D packing: a 3D cushion is kept with --out DIR");
    run_dem3d_pack({opt.case_file, opt.jobs, opt.format, opt.output, opt.out_dir, opt.quiet});
}

void run_pack(const PackOptions& opt) {
    if (case_is_3d(opt.case_file))
        return run_pack_3d(opt);
    if (opt.engine == lammps_engine || !opt.out_dir.empty())
        throw std::invalid_argument(
            "--engine lammps and --out pour a 3D cushion: the 2D LAMMPS scene runs on the "
            "embedded packing itself (dem pack without --engine, then dem impact --engine lammps)");
    const auto t0 = std::chrono::steady_clock::now();
    const input::DemCase dc =
        *input::read_case_file(opt.case_file, {.dem_cushion = true}).dem_cushion;
    files::check_outputs({{opt.output, "-o"}, {opt.save, "--save"}}); // before the cache
    const files::CachedPacking c = files::load_or_generate_packing(
        dc.packing, input::packing_cache_dir(dc, opt.cache_dir, opt.no_cache),
        progress_printer(opt.quiet));
    warn_packing(c.packing.report, c.packing.params, dc.world.overlap_warning_ratio);
    const dem::World w = dem::make_world(c.packing, dc.world);
    const double runtime =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // The packing file and the report: committed together or none.
    files::OutputSet outputs;
    if (!opt.save.empty())
        outputs.add(opt.save, dem::packing_to_text(c.packing), "--save");
    outputs.add(opt.output, format_pack(c, dc, runtime, w.stable_time_step(), opt.format));
    outputs.commit();
}

std::string format_bench(const dem::BenchmarkResult& r, const dem::BenchmarkSettings& s,
                         const std::string& format) {
    const double total = r.profile.total();
    if (format == "json") {
        report::JsonWriter j;
        j.begin_object();
        j.field("runtime_s", r.runtime_s).field("steps", r.steps).field("discs", r.discs);
        j.field("clumps", r.clumps);
        j.field("disc_steps_per_s", r.disc_steps_per_s);
        j.field("pack_runtime_s", r.pack_runtime_s);
        j.field("contacts_per_step", r.contacts_per_step);
        j.field("neighbour_rebuilds", r.profile.neighbour_rebuilds);
        j.field("neighbour_pairs", r.neighbour_pairs);
        j.field("time_step_s", s.world.time_step);
        j.field("simulated_time_s", static_cast<double>(r.steps) * s.world.time_step);
        j.field("max_overlap_ratio", r.max_overlap_ratio);
        j.field("void_ratio_interior", r.packing.interior.void_ratio);
        j.field("dry_density_interior_kg_m3", r.packing.interior.dry_density);
        j.field("void_ratio_box", r.packing.box.void_ratio);
        j.key("stage_s").begin_object();
        for (int k = 0; k < dem::StepProfile::stage_count; ++k)
            j.field(dem::StepProfile::stage_names[static_cast<std::size_t>(k)],
                    r.profile.seconds[static_cast<std::size_t>(k)]);
        j.end_object();
        j.end_object();
        return j.str();
    }
    std::string out;
    out += fmt::format(
        "DEM benchmark: cushion W = {:g} m x T = {:g} m (default: the seed paper scene, Table 1)\n",
        s.packing.width, s.packing.thickness);
    out += fmt::format("  packing             {:.2f} s ({} clumps, {} discs, e interior {:.4f})\n",
                       r.pack_runtime_s, r.clumps, r.discs, r.packing.interior.void_ratio);
    out += fmt::format("  run                 {} steps of {:g} s: {:.3f} s\n", r.steps,
                       s.world.time_step, r.runtime_s);
    out += fmt::format("  disc-steps/s        {:.4g}\n", r.disc_steps_per_s);
    out += fmt::format("  contacts per step   {:.1f} (of {} listed pairs)\n", r.contacts_per_step,
                       r.neighbour_pairs);
    out += fmt::format("  neighbour rebuilds  {}\n", r.profile.neighbour_rebuilds);
    for (int k = 0; k < dem::StepProfile::stage_count; ++k) {
        const double sec = r.profile.seconds[static_cast<std::size_t>(k)];
        out += fmt::format("  {:22}{:.3f} s ({:.1f} %)\n",
                           dem::StepProfile::stage_names[static_cast<std::size_t>(k)], sec,
                           total > 0 ? 100.0 * sec / total : 0.0);
    }
    return out;
}

void run_bench(const BenchOptions& opt) {
    dem::BenchmarkSettings s;
    if (!opt.case_file.empty()) {
        const input::DemCase dc =
            *input::read_case_file(opt.case_file, {.dem_cushion = true}).dem_cushion;
        s.packing = dc.packing;
        s.world = dc.world;
    }
    files::check_outputs({{opt.output, "-o"}});
    s.steps = opt.steps;
    const dem::BenchmarkResult r = dem::run_cushion_benchmark(s, progress_printer(opt.quiet));
    warn_packing(r.packing, s.packing, s.world.overlap_warning_ratio);
    if (r.max_overlap_ratio > s.world.overlap_warning_ratio)
        print_stderr("rockshed: warning: overlaps reached {:.3g} x the smaller radius in the run\n",
                     r.max_overlap_ratio);
    emit(format_bench(r, s, opt.format), opt.output);
}

} // namespace

void setup_dem(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "dem", "The embedded 2D DEM: the cushion of clumps (seed paper Sect. 2, Table 1)");
    cmd->require_subcommand(1);

    auto pack_opt = std::make_shared<PackOptions>();
    auto* pack = cmd->add_subcommand(
        "pack", "Pack the cushion of a case (or reuse it from the cache) and report "
                "its void ratio and 2D dry density");
    pack->add_option("case", pack_opt->case_file, "Case file with a [dem] table")
        ->required()
        ->check(CLI::ExistingFile);
    add_format_option(*pack, pack_opt->format);
    pack->add_option("-o,--output", pack_opt->output,
                     "Write the report to this file (atomically) instead of stdout")
        ->check(output_path());
    pack->add_option("--cache-dir", pack_opt->cache_dir,
                     "Packing cache directory (default: [dem] cache_dir, $ROCKSHED_CACHE_DIR, "
                     "~/.cache/rockshed)");
    pack->add_flag("--no-cache", pack_opt->no_cache,
                   "Always generate; do not read or write the cache");
    pack->add_option("--save", pack_opt->save, "Also write the packing file (docs/dem.md) here")
        ->check(output_path());
    pack->add_flag("-q,--quiet", pack_opt->quiet, "No progress on stderr");
    pack->add_option("--engine", pack_opt->engine,
                     "embedded (the 2D packing, default) | lammps (a 3D case's pour and settle)")
        ->check(CLI::IsMember({embedded_engine, lammps_engine}));
    pack->add_option("-j,--jobs", pack_opt->jobs, "MPI ranks of the LAMMPS engine (default 1)")
        ->transform(integer_in(1, 4096));
    pack->add_option("--out", pack_opt->out_dir,
                     "LAMMPS: keep the run folder (settled.restart included) here");
    pack->callback([pack_opt] { run_pack(*pack_opt); });

    auto bench_opt = std::make_shared<BenchOptions>();
    auto* bench = cmd->add_subcommand("bench", "Time the packing and 100 ms of the settled cushion "
                                               "(disc-steps/s, contacts per step, time per stage)");
    bench
        ->add_option("--case", bench_opt->case_file,
                     "Case file with a [dem] table (default: the paper's scene)")
        ->check(CLI::ExistingFile);
    bench->add_option("-f,--format", bench_opt->format, "Report format")
        ->check(CLI::IsMember(dem_formats()))
        ->capture_default_str();
    bench
        ->add_option("-o,--output", bench_opt->output,
                     "Write the report to this file (atomically) instead of stdout")
        ->check(output_path());
    bench->add_option("--steps", bench_opt->steps, "Steps of the settled cushion")
        ->transform(integer_in(1LL, 100000000LL))
        ->capture_default_str();
    bench->add_flag("-q,--quiet", bench_opt->quiet, "No progress on stderr");
    bench->callback([bench_opt] { run_bench(*bench_opt); });
}

} // namespace rockshed::cli
