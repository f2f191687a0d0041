// rockshed dem export|import and `dem impact --engine lammps`: the DEM scene run by
// LAMMPS (rockshed::lammps; docs/dem.md "LAMMPS engine").
#include "dem_lammps_command.hpp"
#include "commands.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/dem/packing.hpp"
#include "rockshed/files/output_file.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/dem3d_case.hpp"
#include "rockshed/input/dem_run.hpp"
#include "rockshed/lammps/export.hpp"
#include "rockshed/lammps/import.hpp"
#include "rockshed/lammps/run.hpp"
#include "rockshed/lammps/scene3d.hpp"
#include "rockshed/lammps/slab3d_study.hpp"
#include "rockshed/report/dem3d_report.hpp"
#include "rockshed/report/dem_run_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace rockshed::cli {

namespace {

// The case file copied into the folder, so that `dem import DIR` reads the same case.
constexpr const char* case_copy = "case.toml";

struct DemExportOptions {
    std::string case_file;
    std::string engine = "lammps";
    std::string out_dir;
    std::string cache_dir;
    bool no_cache = false;
    double end_ms = 0.0; ///< run length after the launch [ms]; 0 = the case's
    double settle_ms = lammps::ExportSettings{}.settle_time * units::ms_per_s;
    int mass_classes = lammps::ExportSettings{}.mass_classes;
    bool quiet = false;
};

// --- the 3D scene (docs/lammps-3d.md) ------------------------------------------------

// The files the 3D run writes, in the order of lammps::RunOutputTexts.
constexpr const char* scene3d_outputs[] = {"samples.txt", "rings.txt", "forces_step.txt",
                                           "complete.txt", "settle_report.txt"};
// The two LAMMPS runs of the folder (its run.sh).
const std::vector<lammps::LammpsStage> scene3d_stages{{"pour.in", "pour.log"},
                                                      {"impact.in", "impact.log"}};

// The run's output texts from a folder's files; a missing one is an error naming it.
lammps::RunOutputTexts scene3d_texts(const lammps::RunOutputs& out) {
    std::vector<lammps::OutputText> t;
    for (const char* name : scene3d_outputs) {
        const std::string path = out.folder + "/" + name;
        const auto it = out.files.find(name);
        if (it == out.files.end())
            throw std::runtime_error(path + ": missing: the 3D run did not finish (run `sh "
                                            "run.sh` in the folder, docs/lammps-3d.md)");
        t.push_back({path, it->second});
    }
    lammps::RunOutputTexts texts{t[0], t[1], t[2], t[3], t[4], {}};
    // guards.txt: written by the impact since the 3D physics guards; a folder of an older
    // rockshed has none (its report says that the guards were not applied).
    if (const auto it = out.files.find(lammps::scene3d_guards_file); it != out.files.end())
        texts.guards = {out.folder + "/" + lammps::scene3d_guards_file, it->second};
    return texts;
}

std::string scene3d_report(const input::Dem3dCase& c, const lammps::RunOutputs& out,
                           report::ReportFormat format) {
    lammps::Scene3dRun run = lammps::parse_run_output(scene3d_texts(out), c.scene);
    if (c.scene.ignore_lost_grains) { // impact_end.txt: the grains left (docs/lammps-3d.md)
        const auto left = static_cast<long long>(lammps::slab3d_grains_at_end(out));
        run.grains_lost = std::max(0LL, static_cast<long long>(run.settle.sand_spheres) - left);
    }
    return report::dem3d_run_report(c, run, lammps::read_run(run, c.scene), format,
                                    ROCKSHED_VERSION);
}

void print_scene3d(const input::Dem3dCase& c, const std::string& what) {
    const lammps::Scene3dDerived dv = lammps::derive(c.scene);
    fmt::print(stderr,
               "rockshed dem (lammps 3D): {}: {} grains poured, {} base spheres, k_n = {:.4g} "
               "N/m, dt = {:.3g} s, {} + {} + {} steps\n",
               what, dv.grains_poured, dv.base_spheres, dv.normal_stiffness, dv.time_step,
               dv.deposition_steps, dv.settle_steps, dv.impact_steps);
    for (const std::string& l : c.choices)
        fmt::print(stderr, "rockshed dem (lammps 3D): {}\n", l);
}

// A thermo line of the 3D scripts (a header "Step Time ..." or a row of numbers), for
// the progress of `dem impact`.
bool thermo_text(const std::string& line) {
    std::istringstream in(line);
    std::string word;
    int n = 0;
    if (!(in >> word))
        return false;
    if (word == "Step")
        return true;
    do {
        char* end = nullptr;
        std::strtod(word.c_str(), &end);
        if (end == word.c_str() || *end != '\0')
            return false;
        ++n;
    } while (in >> word);
    return n >= 4;
}

// A finished run's outputs in the folder would be read by `dem import` as the new scene's:
// the export refuses such a folder before it writes anything.
void refuse_run_outputs(const std::string& folder, const std::vector<std::string>& names) {
    for (const std::string& name : names)
        if (std::filesystem::exists(folder + "/" + name))
            throw std::invalid_argument(fmt::format(
                "--out {}: holds {}, an output of a LAMMPS run: `dem import` would read that "
                "run's outputs as this scene's; export into a new or empty folder, or remove "
                "the old run's outputs first",
                folder, name));
}

void export_scene3d(const DemExportOptions& opt) {
    if (opt.end_ms != 0.0 || opt.settle_ms != DemExportOptions{}.settle_ms ||
        opt.mass_classes != DemExportOptions{}.mass_classes)
        throw std::invalid_argument(
            "--end-ms, --settle-ms and --mass-classes are for 2D cases: a "
            "3D case sets impact_duration and settle_time in [dem.scene3d]");
    const input::Dem3dCase c = *input::read_case_file(opt.case_file, {.dem3d = true}).dem3d;
    files::check_outputs({{opt.out_dir, "--out"}, {opt.out_dir + "/" + case_copy, "--out"}});
    std::vector<std::string> outputs_3d(std::begin(scene3d_outputs), std::end(scene3d_outputs));
    outputs_3d.push_back(lammps::scene3d_guards_file);
    for (const auto& stage : scene3d_stages)
        outputs_3d.push_back(stage.log);
    refuse_run_outputs(opt.out_dir, outputs_3d);
    files::OutputSet outputs;
    outputs.add_folder(opt.out_dir);
    for (const lammps::RunFile& f : lammps::run_folder(c.scene))
        outputs.add(opt.out_dir + "/" + f.name, f.text, "--out");
    outputs.add(opt.out_dir + "/" + case_copy, read_text(opt.case_file, "the case file"), "--out");
    outputs.commit();
    if (!opt.quiet)
        print_scene3d(c, "exported to " + opt.out_dir + " (run: sh run.sh, then dem import)");
}

void run_dem_export(const DemExportOptions& opt) {
    if (case_is_3d(opt.case_file))
        return export_scene3d(opt);
    const input::DemRunCase c = *input::read_case_file(opt.case_file, {.dem_run = true}).dem_run;
    // Before the packing cache is written: the folder's case copy may be the case itself.
    files::check_outputs({{opt.out_dir, "--out"}, {opt.out_dir + "/" + case_copy, "--out"}});
    refuse_run_outputs(opt.out_dir, {lammps::steps_output, lammps::bins_output, lammps::done_output,
                                     lammps::log_output});
    const files::CachedPacking pk = input::dem_run_packing(c, opt.cache_dir, opt.no_cache);
    lammps::ExportSettings es;
    es.end_time = opt.end_ms / units::ms_per_s;
    es.settle_time = opt.settle_ms / units::ms_per_s;
    es.mass_classes = opt.mass_classes;
    const lammps::ExportedRun run =
        lammps::export_run(c.scene, c.envelope, pk.packing, c.dem.world, es);
    files::OutputSet outputs;
    outputs.add_folder(opt.out_dir);
    for (const lammps::RunFile& f : run.files)
        outputs.add(opt.out_dir + "/" + f.name, f.text, "--out");
    outputs.add(opt.out_dir + "/" + case_copy, read_text(opt.case_file, "the case file"), "--out");
    outputs.commit();
    if (!opt.quiet)
        fmt::print(stderr,
                   "rockshed dem export: {} atoms ({} clumps, {} block discs), {} steps, {} "
                   "atom types (dashpot error of the mass classes <= {:.1f} %) in {}\n",
                   run.info.atoms, run.info.clumps, run.info.block_atoms, run.info.steps,
                   run.info.atom_types, 100.0 * run.info.max_dashpot_error, opt.out_dir);
}

struct DemImportOptions {
    std::string dir;
    report::ReportFormat format = report::ReportFormat::Text;
    std::string output;
    bool quiet = false; ///< no account of the case on stderr
};

void run_dem_import(const DemImportOptions& opt) {
    const std::string case_path = opt.dir + "/" + case_copy;
    if (!std::filesystem::is_regular_file(case_path))
        throw std::runtime_error(case_path +
                                 ": missing: not a run folder of `rockshed dem export`");
    if (case_is_3d(case_path)) {
        const input::Dem3dCase c = *input::read_case_file(case_path, {.dem3d = true}).dem3d;
        std::vector<const char*> names(std::begin(scene3d_outputs), std::end(scene3d_outputs));
        names.push_back(lammps::scene3d_guards_file);
        names.push_back("impact_end.txt"); // ignore_lost_grains only
        const lammps::RunOutputs out = read_run_folder(opt.dir, names);
        emit(scene3d_report(c, out, opt.format), opt.output);
        if (!opt.quiet) // as dem impact says it (the run's own progress is long past)
            print_scene3d(c, "imported from " + files::printable(opt.dir));
        return;
    }
    const input::DemRunCase c = *input::read_case_file(case_path, {.dem_run = true}).dem_run;
    const std::string packing_path = opt.dir + "/" + lammps::packing_file;
    files::CachedPacking pk;
    pk.packing =
        dem::packing_from_text(read_text(packing_path, "a file of the run folder"), packing_path);
    pk.path = packing_path;
    const dem::DemRunResult r = lammps::import_run(
        read_run_folder(opt.dir, {lammps::manifest_file, lammps::steps_output, lammps::bins_output,
                                  lammps::done_output, lammps::log_output}),
        c.scene, c.envelope, pk.packing, c.dem.world);
    emit(report::dem_run_report(c, r, pk, opt.format, ROCKSHED_VERSION), opt.output);
    print_choices(c, opt.quiet); // once the report is written, as for the 3D folder
}

// A 3D run's thermo lines as progress.
void print_thermo_3d(const std::string& line) {
    if (thermo_text(line))
        fmt::print(stderr, "rockshed dem (lammps 3D): {}\n", line);
}

// The run folder as `dem export` and run.sh leave it (the case copied in), so that `dem
// import` (or the impact stage, from settled.restart) reads it again; with the report,
// all or nothing.
void commit_3d_run(const lammps::RunOutputs& out, const std::string& out_dir,
                   const std::string& case_file, const std::string& output,
                   const std::string& report) {
    files::OutputSet outputs;
    if (!out_dir.empty()) {
        outputs.add_folder(out_dir);
        for (const auto& [name, text] : out.files)
            outputs.add(out_dir + "/" + name, text, "--out");
        outputs.add(out_dir + "/" + case_copy, read_text(case_file, "the case file"), "--out");
    }
    outputs.add(output, report);
    outputs.commit();
}

// Before LAMMPS runs: no output of a 3D run may replace an input (files::check_outputs).
void check_3d_outputs(const std::string& output, const std::string& out_dir) {
    files::check_outputs({{output, "-o"},
                          {out_dir, "--out"},
                          {out_dir.empty() ? "" : out_dir + "/" + case_copy, "--out"}});
}

// A 3D LAMMPS run on `jobs` ranks: thermo lines as progress unless quiet, the restart
// files not read back (a pour's is kept only in a --out folder).
lammps::RunOptions run_options_3d(int jobs, bool quiet) {
    lammps::RunOptions ro;
    ro.ranks = std::max(1, jobs);
    ro.skip_suffix = ".restart";
    if (!quiet)
        ro.screen = print_thermo_3d;
    return ro;
}

} // namespace

bool case_is_3d(const std::string& path) {
    // A DEM-only case (no [block]: a cushion to pack) is 2D.
    const input::CaseDocument doc = input::CaseDocument::from_file(path);
    return doc.has_table("block") && input::is_3d_case(input::read_case(doc));
}

void run_dem3d_pack(const Dem3dPackOptions& opt) {
    const input::Dem3dCase c = *input::read_case_file(opt.case_file, {.dem3d = true}).dem3d;
    check_3d_outputs(opt.output, opt.out_dir);
    if (!opt.quiet)
        print_scene3d(c, "pour and settle in LAMMPS");
    const auto wall0 = std::chrono::steady_clock::now();
    lammps::RunOptions ro = run_options_3d(opt.jobs, opt.quiet);
    if (!opt.out_dir.empty())
        ro.skip_suffix.clear(); // the restart is kept in a --out folder, for the impact
    const lammps::RunOutputs out =
        lammps::run_lammps_stages(lammps::run_folder(c.scene), {scene3d_stages[0]}, ro);
    const char* settle_name = scene3d_outputs[4];
    const auto it = out.files.find(settle_name);
    if (it == out.files.end())
        throw std::runtime_error(std::string("the LAMMPS pour wrote no ") + settle_name);
    const lammps::SettleReport settle =
        lammps::parse_settle_report({std::string("LAMMPS run/") + settle_name, it->second});
    const double runtime =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const std::string report =
        report::render(report::dem3d_pack_document(
                           c, settle, runtime, dem::PackingParams{}.rest_speed, ROCKSHED_VERSION),
                       opt.format);
    commit_3d_run(out, opt.out_dir, opt.case_file, opt.output, report);
}

void run_dem3d_impact(const Dem3dImpactOptions& opt) {
    if (opt.engine != lammps_engine)
        throw std::invalid_argument("the embedded DEM is 2D (per metre of depth): a 3D case "
                                    "(dimension = \"3d\") runs with --engine lammps");
    const input::Dem3dCase c = *input::read_case_file(opt.case_file, {.dem3d = true}).dem3d;
    check_3d_outputs(opt.output, opt.out_dir);
    if (!opt.quiet)
        print_scene3d(c, "pour, settle and impact in LAMMPS");
    const auto wall0 = std::chrono::steady_clock::now();
    const lammps::RunOptions ro = run_options_3d(opt.jobs, opt.quiet);
    const std::vector<lammps::RunFile> inputs = lammps::run_folder(c.scene);
    lammps::RunOutputs out = lammps::run_lammps_stages(inputs, scene3d_stages, ro);
    out.folder = opt.out_dir.empty() ? "LAMMPS run" : opt.out_dir;
    const std::string report = scene3d_report(c, out, opt.format);
    if (!opt.quiet)
        fmt::print(stderr, "rockshed dem (lammps 3D): {:.1f} s wall clock\n",
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
    commit_3d_run(out, opt.out_dir, opt.case_file, opt.output, report);
}

std::function<dem::DemRunResult(const studies::SceneCase&, const dem::Packing&)>
lammps_scene_engine() {
    return [](const studies::SceneCase& c, const dem::Packing& packing) {
        return lammps::run_scene_with_lammps(c.scene, c.envelope, packing, c.world);
    };
}

dem::DemRunResult run_scene_on_engine(const std::string& engine, int jobs,
                                      const input::DemRunCase& c, const dem::Packing& packing,
                                      const dem::RunCallbacks& cb, bool quiet) {
    if (engine != lammps_engine)
        return dem::run_scene(c.scene, c.envelope, packing, c.dem.world, cb);
    if (cb.snapshot && c.scene.snapshot_interval > 0.0)
        throw std::invalid_argument("VTK snapshots (--snapshot-ms, [dem.scene] "
                                    "snapshot_interval) need --engine embedded");
    lammps::RunOptions ro;
    ro.ranks = std::max(1, jobs);
    if (!quiet)
        ro.progress = [](const lammps::ThermoLine& t) {
            fmt::print(stderr,
                       "rockshed dem (lammps): t = {:6.1f} ms  S = {:6.3f} m  v = {:7.2f} m/s  "
                       "F = {:8.1f} kN/m\n",
                       units::to_ms(t.time), t.penetration, -t.velocity,
                       units::to_kN(t.impact_force));
        };
    return lammps::run_scene_with_lammps(c.scene, c.envelope, packing, c.dem.world, ro);
}

void setup_dem_lammps(CLI::App& app) {
    CLI::App* dem = app.get_subcommand("dem");
    auto opt = std::make_shared<DemExportOptions>();
    CLI::App* sub = dem->add_subcommand(
        "export", "Write the case's DEM impact scene as a run folder of another engine (LAMMPS)");
    sub->add_option("case", opt->case_file, "case file (TOML, SI units) with [dem] tables")
        ->required()
        ->check(CLI::ExistingFile);
    sub->add_option("--engine", opt->engine, "the engine the folder is for: lammps")
        ->check(CLI::IsMember({"lammps"}));
    sub->add_option("--out", opt->out_dir, "the run folder to write (whole or nothing)")
        ->required();
    sub->add_option("--end-ms", opt->end_ms,
                    "run length after the launch, ms (default: [dem.scene] duration, else "
                    "max_duration)")
        ->check(number_in(0.0, 1.0e6, false, "ms"));
    sub->add_option("--settle-ms", opt->settle_ms,
                    "the cushion settles in LAMMPS this long before the launch, ms (default 20)")
        ->check(number_in(0.0, 1.0e6, true, "ms"));
    sub->add_option("--mass-classes", opt->mass_classes,
                    "atom types of the clumps by mass, for the dashpots (default 16)")
        ->check(integer_in(1, 200));
    sub->add_option("--cache-dir", opt->cache_dir, "packing cache directory");
    sub->add_flag("--no-cache", opt->no_cache, "generate the packing, do not use the cache");
    sub->add_flag("-q,--quiet", opt->quiet, "no progress on stderr");
    sub->callback([opt] { run_dem_export(*opt); });

    auto iopt = std::make_shared<DemImportOptions>();
    CLI::App* imp = dem->add_subcommand(
        "import", "Read a finished LAMMPS run folder (dem export, then run.sh) into the report "
                  "of `dem impact`");
    imp->add_option("dir", iopt->dir, "the run folder")->required()->check(CLI::ExistingDirectory);
    add_format_option(*imp, iopt->format);
    imp->add_option("-o,--output", iopt->output, "write the report to this file instead of stdout")
        ->check(output_path());
    imp->add_flag("-q,--quiet", iopt->quiet, "no account of the case on stderr");
    imp->callback([iopt] { run_dem_import(*iopt); });
}

} // namespace rockshed::cli
