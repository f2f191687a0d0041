#pragma once
// The finite cushion in the reports (docs/model.md, "The finite cushion"): the design
// block force F_f and penetration S that know the slab, its F_t and the load's spread, the
// regime and whether the case is in the validated range, beside the paper's first wave.
// Text and Markdown in kN (kN/m), ms, m, kPa; CSV and JSON in SI with unit-suffixed keys.
// And the slab's p(r, t) as CSV for a slab model (`--slab-pressure FILE`).
#include "rockshed/core/finite_cushion.hpp"
#include "rockshed/core/slab_pressure.hpp"
#include "rockshed/core/transmitted_force.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/report/report_table.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rockshed::report {

/// "ok", "extrapolated (...)" or "not run (needs: cushion.thickness)".
std::string finite_cushion_status(const std::optional<core::FiniteCushionResult>& fc);

/// The regime's keyword (first_wave, reflected, quasi_static, reaches_slab), "" if none.
std::string cushion_regime_keyword(const std::optional<core::FiniteCushionResult>& fc);

/// The record of `impact`: cushion_regime, peak_force_finite_cushion_N,
/// time_to_peak_finite_cushion_s, penetration_finite_cushion_m,
/// peak_transmitted_force_finite_cushion_N, time_to_peak_transmitted_finite_cushion_s,
/// transmitted_to_impact_ratio_finite_cushion, slab_pressure_radius_50_m,
/// slab_pressure_radius_90_m, slab_axis_pressure_finite_cushion_Pa, the second wave,
/// finite_cushion_validated and finite_cushion_status. No number where it does not run.
report::Record finite_cushion_results(const std::optional<core::FiniteCushionResult>& fc,
                                      core::Dimension dim);

/// Where the two models of the load on the slab disagree on whether the block reaches the
/// slab (the transmitted-force model's `valid` against the finite cushion's reaches_slab
/// regime), the note that names the design figures (the finite cushion's) and why; "" where
/// they agree or one of them did not run. `first_wave_penetration` [m] is the first wave's
/// penetration at its end, `thickness` T [m].
std::string slab_models_note(const std::optional<core::TransmissionResult>& slab,
                             const std::optional<core::FiniteCushionResult>& fc,
                             double first_wave_penetration, double thickness, core::Dimension dim);

/// p(r, t) as CSV in SI, one line per time and radius: t_s, r_m (2D: x_m from the impact
/// point), p_Pa, transmitted_force_N (2D: N/m) and bound (1 on the reaches_slab bound's
/// time: a bounding force, not a history). Headed by `#` lines naming the case, the model
/// and the spread.
std::string slab_pressure_csv(const input::Case& c, const core::SlabPressureHistory& h,
                              const core::FiniteCushionResult& fc);

} // namespace rockshed::report
