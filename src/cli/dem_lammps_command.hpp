#pragma once
// The engines of `rockshed dem impact`: the embedded DEM or LAMMPS (dem_lammps_command.cpp).
#include "lammps_runs.hpp"
#include "rockshed/dem/scene.hpp"
#include "rockshed/input/dem_run.hpp"
#include "rockshed/lammps/import.hpp"
#include "rockshed/report/report_format.hpp"
#include "rockshed/studies/scene_case.hpp"

#include <functional>

#include <string>
#include <vector>

namespace rockshed::cli {

/// The --engine keywords of `dem impact` and `dem export`.
inline constexpr const char* embedded_engine = "embedded";
inline constexpr const char* lammps_engine = "lammps";

/// The case's choices and warnings on stderr unless `quiet` (dem impact, dem import of a
/// 2D case; dem_runs_command.cpp).
void print_choices(const input::DemRunCase& c, bool quiet);

/// Runs the case's scene on the packing with the engine (`jobs`: LAMMPS's MPI ranks).
dem::DemRunResult run_scene_on_engine(const std::string& engine, int jobs,
                                      const input::DemRunCase& c, const dem::Packing& packing,
                                      const dem::RunCallbacks& callbacks, bool quiet);

/// `dem impact` on a 3D case: the 3D scene through LAMMPS (pour, settle, impact), its
/// report to `output` (stdout if ""), the run folder in `out_dir` if set.
struct Dem3dImpactOptions {
    std::string case_file;
    std::string engine;
    int jobs = 1; ///< MPI ranks
    report::ReportFormat format = report::ReportFormat::Text;
    std::string output;
    std::string out_dir;
    bool quiet = false;
};
void run_dem3d_impact(const Dem3dImpactOptions& options);

/// Whether the case file's block is 3D (its DEM scene is LAMMPS's 3D scene).
bool case_is_3d(const std::string& path);

/// `dem pack --engine lammps` on a 3D case: pour.in only (pour and settle), its report
/// to `output`, the run folder (settled.restart included) in `out_dir` if set.
struct Dem3dPackOptions {
    std::string case_file;
    int jobs = 1; ///< MPI ranks
    report::ReportFormat format = report::ReportFormat::Text;
    std::string output;
    std::string out_dir;
    bool quiet = false;
};
void run_dem3d_pack(const Dem3dPackOptions& options);

/// The LAMMPS engine of the workflows' scenes (studies::SceneCase::engine): export, one
/// rank, import; no progress.
std::function<dem::DemRunResult(const studies::SceneCase&, const dem::Packing&)>
lammps_scene_engine();

} // namespace rockshed::cli
