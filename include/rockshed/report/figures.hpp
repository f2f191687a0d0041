#pragma once
#include <optional>

#include "rockshed/core/transmitted_force.hpp"
// The figures of the reports, as data for rockshed::plot (axes in kN, ms, m).
#include "rockshed/core/impact_model.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/input/dem_run.hpp"
#include "rockshed/input/study.hpp"
#include "rockshed/plot/figure.hpp"
#include "rockshed/report/compare_report.hpp"
#include "rockshed/studies/batch.hpp"
#include "rockshed/studies/check.hpp"
#include "rockshed/studies/sample_distribution.hpp"

namespace rockshed::report {

/// Force, penetration and velocity against time (three panels).
/// With the load on the slab: F_t and the block force with the returning wave beside the
/// first wave, and a panel of the pressure on the slab at the peak of F_t.
plot::Figure impact_figure(const input::Case& c, const core::ImpactResult& r,
                           const std::optional<core::TransmissionResult>& slab = {});

/// Peak forces of the methods that could be evaluated, as horizontal bars [kN]. A 2D
/// model result (per metre) is not drawn beside the 3D formulas.
plot::Figure compare_figure(const CompareReport& report);

/// `rockshed check`: the DEM's impact force (smoothed as the case's scene says) and the
/// model's with each Vσ against time, and the penetrations (seed paper Fig. 14).
plot::Figure check_figure(const input::DemRunCase& c, const studies::CheckResult& r);

/// `rockshed batch`: sweep curves (peak force, penetration, duration against the first
/// varied input; one curve per value of the second) or, without a sweep, the peak force
/// of each case as bars. Failed rows are left out. Throws if no row ran.
plot::Figure batch_figure(const std::vector<studies::BatchRow>& rows);

/// `rockshed report` of a case's [uncertainty]: the histogram of F_f (and F_t) as the share
/// of the samples per bin [%], and their exceedance curves P(X ≥ x) on a log axis, forces
/// in kN (kN/m in 2D) on one axis.
plot::Figure uncertainty_figure(const studies::MonteCarloDistributions& d, core::Dimension dim);

} // namespace rockshed::report
