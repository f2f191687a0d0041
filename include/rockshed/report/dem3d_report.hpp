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

} // namespace rockshed::report
