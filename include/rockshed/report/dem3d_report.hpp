#pragma once
// Report of a finished 3D LAMMPS run (`dem import`, `dem impact --engine lammps` on a 3D
// case; docs/lammps-3d.md): F_f and F_t with their times, the second wave, the base
// force's spread about the axis and p(r) at the peak of F_t, S_max, the rebound, the
// settled cushion. Text and Markdown in kN, ms, kPa; CSV and JSON in SI with
// unit-suffixed keys.
#include "rockshed/input/dem3d_case.hpp"
#include "rockshed/lammps/scene3d.hpp"
#include "rockshed/report/report_format.hpp"
#include "rockshed/report/report_table.hpp"

#include <string>

namespace rockshed::report {

report::Document dem3d_run_document(const input::Dem3dCase& c, const lammps::Scene3dRun& run,
                                    const lammps::Scene3dReadout& r, const std::string& version);
std::string dem3d_run_report(const input::Dem3dCase& c, const lammps::Scene3dRun& run,
                             const lammps::Scene3dReadout& r, ReportFormat format,
                             const std::string& version);

/// Report of `dem pack --engine lammps` on a 3D case: the poured and settled cushion
/// (grains, mass, static base force, surface, ρ and e in the interior window, the fastest
/// grain: warned above `rest_speed` [m/s]) and the LAMMPS wall time [s].
report::Document dem3d_pack_document(const input::Dem3dCase& c, const lammps::SettleReport& s,
                                     double runtime_s, double rest_speed,
                                     const std::string& version);

} // namespace rockshed::report
