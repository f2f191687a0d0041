#pragma once
// The methods `rockshed compare` sets side by side on one case, run here so that the
// report only maps them: the seed paper's model (its first wave), the transmitted-force
// model's load on the slab and the finite cushion of that first wave, the model at the
// ends of a regression's Vσ interval, and every design formula of the table on the
// case's block (core/design_formulas.hpp).
#include "rockshed/core/design_formulas.hpp"
#include "rockshed/core/finite_cushion.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/core/transmitted_force.hpp"
#include "rockshed/studies/batch.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rockshed::studies {

/// The finite cushion of a first wave (core::finite_cushion with the dimension's
/// calibrated constants): none without a cushion thickness T. With `keep_waveform` the
/// run keeps its samples (for --slab-pressure).
std::optional<core::FiniteCushionResult> finite_cushion_of(const core::ImpactModel& model,
                                                           const core::ImpactSummary& first_wave,
                                                           bool keep_waveform = false);

/// Every method's result on one case.
struct Comparison {
    std::optional<core::ImpactResult> model; ///< the model's first wave; absent: it refused
    std::string refusal; ///< why the model refused the case (a ComputationError's message)
    std::optional<core::TransmissionResult> slab;    ///< its load on the slab (none without T)
    std::optional<core::FiniteCushionResult> finite; ///< its finite cushion (none without T)
    std::optional<WaveSpeedEnds> wave_speed_ends;    ///< the model at the ends of Vσ's interval
    std::vector<core::FormulaOutcome> formulas;      ///< every design formula, in table order
};

/// The comparison of a model already run (a command that shows its first wave elsewhere
/// runs it once): the results given, the design formulas evaluated on `scenario`.
Comparison compare_methods(const core::ImpactResult& model,
                           const std::optional<core::TransmissionResult>& slab,
                           const std::optional<core::FiniteCushionResult>& finite,
                           const std::optional<WaveSpeedEnds>& ends,
                           const core::DesignScenario& scenario, const core::DesignInputs& codes);

/// Runs every method on a model: its first wave (a core::ComputationError, e.g. an
/// unstable paper scheme, is the model's refusal, and the methods that need the first
/// wave are not run), the load on the slab and the finite cushion as summaries, the model
/// at the ends of `wave_speed_interval` (low, high) [m/s] when given, and the formulas.
Comparison run_comparison(const core::ImpactModel& model, const core::SolverSettings& solver,
                          const core::DesignScenario& scenario, const core::DesignInputs& codes,
                          const std::optional<std::pair<double, double>>& wave_speed_interval);

} // namespace rockshed::studies
