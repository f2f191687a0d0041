// The LAMMPS runs of a workflow in a folder run elsewhere (lammps_runs.hpp).
#include "lammps_runs.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/files/output_file.hpp"
#include "rockshed/lammps/export.hpp"
#include "rockshed/lammps/import.hpp"
#include "rockshed/studies/calibration.hpp"
#include "rockshed/studies/ensemble.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rockshed::cli {

// A file of the command's input (the case file, a file of a run folder), registered so
// that no output replaces it.
std::string read_text(const std::string& path, const std::string& role) {
    files::register_input(path, role);
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw std::runtime_error(path + ": cannot read");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The files of a run folder that the import reads, those of them that are there, each an
// input of the command. The folder's other files are not read: a report written there
// before (dem import DIR -o DIR/report.txt, again), LAMMPS's dumps, settled.restart (GB
// for a large 3D scene).
lammps::RunOutputs read_run_folder(const std::string& dir, const std::vector<const char*>& names) {
    lammps::RunOutputs out;
    out.folder = dir;
    for (const char* name : names)
        if (std::filesystem::is_regular_file(dir + "/" + name))
            out.files[name] = read_text(dir + "/" + name, "a file of the run folder");
    return out;
}

namespace {

// The files of a 2D run folder the import reads.
const std::vector<const char*> run_outputs{lammps::manifest_file, lammps::steps_output,
                                           lammps::bins_output, lammps::done_output,
                                           lammps::log_output};

// The folder's run script: every run folder in it that has not finished, one after the
// other, N ranks each (N=2 sh run_all.sh).
constexpr const char* run_all_script = R"sh(#!/bin/sh
# Runs every run folder here that has not finished (no "run complete" in done.txt), one
# after the other, with N MPI ranks each (N=1 by default; ROCKSHED_LAMMPS=/path/lmp).
# On a cluster, run each folder's run.sh as its own job instead (README.md).
cd "$(dirname "$0")" || exit 1
for d in */; do
  d=${d%/}
  [ -f "$d/in.rockshed" ] || continue
  grep -qs "run complete" "$d/done.txt" && continue
  echo "rockshed runs: $d"
  sh "$d/run.sh" > "$d/screen.txt" 2>&1 || { echo "rockshed runs: $d failed (see $d/log.lammps)"; exit 1; }
done
echo "rockshed runs: all finished"
)sh";

std::string readme(const std::string& command, const std::string& phase) {
    return fmt::format(
        "# LAMMPS runs of a rockshed workflow\n\n"
        "Written by `{0}`. Each folder here is one scene of that command, exported as by "
        "`rockshed dem export` (its README.md says what LAMMPS needs and writes).\n\n"
        "Exported so far: {1}.\n\n"
        "## Run\n\n"
        "    sh run_all.sh          # every folder not finished, one after the other\n"
        "    N=4 sh run_all.sh      # 4 MPI ranks each\n\n"
        "On a cluster: copy this folder there, run each folder's `run.sh` as a job (a Slurm "
        "array, one task per folder:\n\n"
        "    #SBATCH --array=0-K    # K = the number of folders - 1\n"
        "    d=$(ls -d */ | sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\")\n"
        "    cd \"$d\" && srun lmp -in in.rockshed -log log.lammps\n\n"
        "), copy it back, and run `{0}` again: it imports what has finished and exports the "
        "next phase (the loading runs are sized by the free falls' arrival speeds, so they "
        "come after the free falls), or writes the report once every run is there.\n",
        command, phase);
}

bool finished(const std::string& folder) {
    const std::string done = folder + "/" + lammps::done_output;
    if (!std::filesystem::is_regular_file(done))
        return false;
    return read_text(done, "a file of the run folder").find("rockshed: run complete") !=
           std::string::npos;
}

// The manifest the scene exports to (default settings, as export_missing writes it).
std::string expected_manifest(const lammps::ExportedRun& run) {
    for (const lammps::RunFile& f : run.files)
        if (f.name == lammps::manifest_file)
            return f.text;
    throw ComputationError("the export wrote no manifest");
}

lammps::ExportedRun export_scene(const studies::SceneCase& c, const dem::Packing& packing) {
    return lammps::export_run(c.scene, c.envelope, packing, c.world);
}

// DIR/name read back after checking that it was exported from the scene `c`.
dem::DemRunResult import_folder(const std::string& dir, const std::string& name,
                                const std::string& command, const studies::SceneCase& c,
                                const dem::Packing& packing) {
    const std::string folder = dir + "/" + name;
    if (!finished(folder))
        throw std::runtime_error(folder + ": the run has not finished (no \"run complete\" in " +
                                 lammps::done_output + "); run it (sh " + dir +
                                 "/run_all.sh) and `" + command + "` again");
    const lammps::RunOutputs out = read_run_folder(folder, run_outputs);
    lammps::check_run_manifest(out, expected_manifest(export_scene(c, packing)));
    return lammps::import_run(out, c.scene, c.envelope, packing, c.world);
}

} // namespace

std::string scene_run_name(const studies::SceneCase& c, const std::string& prefix) {
    if (c.scene.mode == dem::LoadingMode::FreeFall)
        return fmt::format("{}free_fall_seed{}", prefix, c.packing.seed);
    return fmt::format("{}loading_seed{}_v{:g}", prefix, c.packing.seed, c.scene.velocity);
}

LammpsRuns::LammpsRuns(std::string dir, std::string command)
    : dir_(std::move(dir)), command_(std::move(command)) {}

SceneEngine LammpsRuns::engine(const std::string& prefix) const {
    const std::string dir = dir_;
    const std::string command = command_;
    return [dir, prefix, command](const studies::SceneCase& c, const dem::Packing& packing) {
        return import_folder(dir, scene_run_name(c, prefix), command, c, packing);
    };
}

SceneEngine LammpsRuns::engine_named(const std::string& name) const {
    const std::string dir = dir_;
    const std::string command = command_;
    return [dir, name, command](const studies::SceneCase& c, const dem::Packing& packing) {
        return import_folder(dir, name, command, c, packing);
    };
}

std::size_t LammpsRuns::export_missing(const std::vector<PlannedRun>& runs,
                                       const studies::PackingSource& packings,
                                       const std::string& phase) const {
    files::OutputSet outputs;
    std::size_t to_run = 0, exported = 0;
    for (const PlannedRun& r : runs) {
        const std::string folder = dir_ + "/" + r.name;
        const bool there = std::filesystem::exists(folder);
        if (there && finished(folder))
            continue;
        ++to_run;
        const lammps::ExportedRun run = export_scene(r.scene, packings(r.scene.packing));
        if (there) { // exported before, not run yet: still this scene's?
            const std::string manifest = folder + "/" + lammps::manifest_file;
            lammps::RunOutputs out;
            out.folder = folder;
            out.files[lammps::manifest_file] = read_text(manifest, "a file of the run folder");
            lammps::check_run_manifest(out, expected_manifest(run));
            continue;
        }
        ++exported;
        outputs.add_folder(folder);
        for (const lammps::RunFile& f : run.files)
            outputs.add(folder + "/" + f.name, f.text, "--runs");
    }
    if (exported > 0) {
        outputs.add(dir_ + "/run_all.sh", run_all_script, "--runs");
        outputs.add(dir_ + "/README.md", readme(command_, phase), "--runs");
        outputs.commit();
    }
    if (to_run > 0) // the command's answer: printed even with -q
        fmt::print(stderr,
                   "rockshed: {}: {} of {} LAMMPS runs to run ({} exported now, {}): run them "
                   "(sh {}/run_all.sh, or on a cluster: {}/README.md), then `{}` again\n",
                   dir_, to_run, runs.size(), exported, phase, dir_, dir_, command_);
    return to_run;
}

std::string against_prefix(std::size_t k) {
    return fmt::format("against{}_", k + 1);
}

bool calibration_runs_ready(const LammpsRuns& runs, const studies::SceneCase& scene,
                            std::size_t seeds, const std::vector<studies::SceneCase>& against,
                            const studies::PackingSource& packings) {
    std::vector<PlannedRun> falls;
    const std::vector<std::uint64_t> mine = studies::packing_seeds(scene.packing.seed, seeds);
    for (const std::uint64_t seed : mine) {
        studies::SceneCase f = studies::with_packing_seed(studies::free_fall_case(scene), seed);
        falls.push_back({scene_run_name(f), std::move(f)});
    }
    for (std::size_t k = 0; k < against.size(); ++k)
        for (const std::uint64_t seed : studies::packing_seeds(against[k].packing.seed, seeds)) {
            studies::SceneCase f =
                studies::with_packing_seed(studies::free_fall_case(against[k]), seed);
            falls.push_back({scene_run_name(f, against_prefix(k)), std::move(f)});
        }
    if (runs.export_missing(falls, packings, "phase 1 of 2, the free falls") > 0)
        return false;
    std::vector<PlannedRun> loading;
    const SceneEngine import = runs.engine();
    for (std::size_t k = 0; k < mine.size(); ++k) {
        const studies::SceneCase& f = falls[k].scene;
        const double arrival = import(f, packings(f.packing)).summary.wave_speed_arrival;
        for (studies::SceneCase& l : studies::loading_cases(scene, mine[k], arrival)) {
            std::string name = scene_run_name(l);
            loading.push_back({std::move(name), std::move(l)});
        }
    }
    return runs.export_missing(loading, packings,
                               "phase 2 of 2, the constant-velocity loading runs sized by the "
                               "free falls' arrival speeds") == 0;
}

} // namespace rockshed::cli
