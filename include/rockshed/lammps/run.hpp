#pragma once
// Runs an exported folder with LAMMPS: the binary from $ROCKSHED_LAMMPS or `lmp` on
// PATH, `ranks` > 1 through `mpirun -np N`, in a temporary folder that is removed
// afterwards whatever happens; progress from LAMMPS's thermo lines as they come.
#include "rockshed/lammps/export.hpp"
#include "rockshed/lammps/import.hpp"

#include <functional>
#include <string>
#include <vector>

namespace rockshed::lammps {

/// One thermo line of the run (in.rockshed's thermo_style: step time F_f S v_y F_t).
struct ThermoLine {
    long long step = 0;
    double time = 0.0;              ///< after the launch [s]
    double impact_force = 0.0;      ///< F_f [N/m]
    double penetration = 0.0;       ///< S [m]
    double velocity = 0.0;          ///< block v_y, up positive [m/s]
    double transmitted_force = 0.0; ///< F_t [N/m]
};

struct RunOptions {
    int ranks = 1;                                   ///< MPI ranks, >= 1
    std::function<void(const ThermoLine&)> progress; ///< every thermo line (in.rockshed's)
    std::function<void(const std::string&)> screen;  ///< every screen line, as it comes
    /// Where the temporary run folder is made; "" = the system's temporary folder.
    std::string temporary_parent;
    /// Files whose name ends so are not read back ("" = read all), e.g. ".restart": the 3D
    /// scene's settled.restart can take GB.
    std::string skip_suffix;
};

/// Parses a thermo line of in.rockshed's thermo_style ("step time ..." six numbers);
/// false for any other line.
bool parse_thermo_line(const std::string& line, ThermoLine& out);

/// The LAMMPS binary: $ROCKSHED_LAMMPS if set (it must be an executable file), else `lmp`
/// on PATH. Throws ComputationError naming the Debian package `lammps` without one.
std::string find_lammps();

/// The command line that runs in.rockshed: `LMP -in in.rockshed -log log.lammps`, behind
/// `mpirun [--allow-run-as-root] --oversubscribe -np N` for N > 1 ranks (as root, Open
/// MPI refuses to start without --allow-run-as-root).
std::vector<std::string> lammps_command(const std::string& lammps, int ranks, bool as_root);
/// The same for another input script and log file.
std::vector<std::string> lammps_command(const std::string& lammps, int ranks, bool as_root,
                                        const std::string& script, const std::string& log);

/// Runs the folder and returns its outputs (every file the folder then holds, the
/// inputs included; `folder` names the temporary folder, which no longer exists). Throws
/// ComputationError with LAMMPS's own "ERROR: ..." line if it fails; the temporary
/// folder is removed in every case.
RunOutputs run_lammps(const ExportedRun& run, const RunOptions& options = {});

/// The scene run by LAMMPS as dem::run_scene runs it with the embedded DEM: exported
/// (export_run, default settings), run (run_lammps) and read back (import_run); the
/// result's runtime is the wall clock of the three.
dem::DemRunResult run_scene_with_lammps(const dem::SceneParams& params,
                                        const core::BlockProfile& envelope,
                                        const dem::Packing& packing,
                                        const dem::WorldSettings& world,
                                        const RunOptions& options = {});

/// One LAMMPS run of an input script, with its log file.
struct LammpsStage {
    std::string script; ///< e.g. "pour.in"
    std::string log;    ///< e.g. "pour.log"
};
/// Writes `files` into one temporary folder and runs the stages there in order (the 3D
/// scene: pour.in, then impact.in from its restart file); the same outputs and errors
/// as run_lammps, the error naming the stage's script.
RunOutputs run_lammps_stages(const std::vector<RunFile>& files,
                             const std::vector<LammpsStage>& stages,
                             const RunOptions& options = {});

} // namespace rockshed::lammps
