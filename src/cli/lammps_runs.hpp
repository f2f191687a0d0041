#pragma once
// The LAMMPS runs of a workflow (check, dem calibrate, bench/slab_study) in a folder the
// user runs elsewhere
// (docs/dem.md "Runs elsewhere"); library rockshed::lammps_runs, shared by the CLI and the
// slab study program: DIR/<run>/ is the `dem export` folder of one of the
// workflow's scenes. What has finished there is imported; what is missing is exported
// there, to be run (sh DIR/run_all.sh, or each folder's run.sh on a cluster) and copied
// back. The loading runs are sized by the free falls' arrival speeds, so they are
// exported in a second phase, from the first phase's imported results.
#include "rockshed/dem/packing.hpp"
#include "rockshed/dem/scene.hpp"
#include "rockshed/lammps/import.hpp"
#include "rockshed/studies/scene_case.hpp"

#include <functional>
#include <string>
#include <vector>

namespace rockshed::cli {

/// The text of a file the command reads (the case file, a file of a run folder),
/// registered as an input (files::register_input) under `role`.
std::string read_text(const std::string& path, const std::string& role);

/// The files `names` of a run folder that are there, each read as an input. The folder's
/// other files are not read (a report written there, LAMMPS's dumps, settled.restart).
lammps::RunOutputs read_run_folder(const std::string& dir, const std::vector<const char*>& names);

using SceneEngine =
    std::function<dem::DemRunResult(const studies::SceneCase&, const dem::Packing&)>;

/// The folder name of a workflow's scene: "free_fall_seed1", "loading_seed1_v7.5" (the
/// packing seed, the loading velocity in m/s), after `prefix` ("against1_": the check's
/// cross-validation cases).
std::string scene_run_name(const studies::SceneCase& c, const std::string& prefix = "");

/// One scene a workflow needs, under its folder name.
struct PlannedRun {
    std::string name;
    studies::SceneCase scene;
};

/// The runs folder of one command.
class LammpsRuns {
  public:
    /// `command`: the command line that reads the folder again (README and messages).
    LammpsRuns(std::string dir, std::string command);

    /// The engine of the workflow's scenes: imports DIR/<scene_run_name(c, prefix)>, after
    /// checking that the folder was exported from this scene (every key of its manifest,
    /// lammps::check_run_manifest). A folder that is missing or not finished is an error
    /// naming it.
    SceneEngine engine(const std::string& prefix = "") const;
    /// The same for a workflow whose scenes have names of their own (the slab study's
    /// ids): every scene through DIR/`name`.
    SceneEngine engine_named(const std::string& name) const;

    /// The runs of `runs` that have not finished in the folder: those not there yet are
    /// exported into it (with run_all.sh and README.md; all or nothing); those there are
    /// checked against their scene (an error names what differs). Returns how many are
    /// still to run (0: every run of the phase has finished).
    std::size_t export_missing(const std::vector<PlannedRun>& runs,
                               const studies::PackingSource& packings,
                               const std::string& phase) const;

  private:
    std::string dir_;
    std::string command_;
};

/// The runs of the Vσ calibration (studies::run_calibration) of `scene` over `seeds`
/// packing seeds, and the free falls of the cross-validation cases `against` (prefixed
/// "against1_", ...), through the folder: phase 1 the free falls, phase 2 the loading runs
/// sized by the imported free falls. Exports what the current phase misses; true once every
/// run of both phases has finished (the workflow may then run with runs.engine()).
bool calibration_runs_ready(const LammpsRuns& runs, const studies::SceneCase& scene,
                            std::size_t seeds, const std::vector<studies::SceneCase>& against,
                            const studies::PackingSource& packings);

/// The prefix of the k-th (from 0) cross-validation case's folders.
std::string against_prefix(std::size_t k);

} // namespace rockshed::cli
