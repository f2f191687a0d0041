#include "rockshed/studies/comparison.hpp"

#include "rockshed/core/error.hpp"

namespace rockshed::studies {

std::optional<core::FiniteCushionResult> finite_cushion_of(const core::ImpactModel& model,
                                                           const core::ImpactSummary& first_wave,
                                                           bool keep_waveform) {
    if (!(model.thickness > 0.0))
        return std::nullopt;
    core::FiniteCushionSettings s;
    s.keep_waveform = keep_waveform;
    return core::finite_cushion(model, first_wave, s);
}

Comparison compare_methods(const core::ImpactResult& model,
                           const std::optional<core::TransmissionResult>& slab,
                           const std::optional<core::FiniteCushionResult>& finite,
                           const std::optional<WaveSpeedEnds>& ends,
                           const core::DesignScenario& scenario, const core::DesignInputs& codes) {
    Comparison c;
    c.model = model;
    c.slab = slab;
    c.finite = finite;
    c.wave_speed_ends = ends;
    c.formulas = core::evaluate_design_formulas(scenario, codes);
    return c;
}

Comparison run_comparison(const core::ImpactModel& model, const core::SolverSettings& solver,
                          const core::DesignScenario& scenario, const core::DesignInputs& codes,
                          const std::optional<std::pair<double, double>>& wave_speed_interval) {
    try {
        const core::ImpactResult first_wave = core::simulate_impact(model, solver);
        core::TransmissionSettings summary_only; // the comparison shows the peaks
        summary_only.keep_waveform = false;
        std::optional<WaveSpeedEnds> ends;
        if (wave_speed_interval)
            ends = wave_speed_ends(model, solver, wave_speed_interval->first,
                                   wave_speed_interval->second);
        return compare_methods(first_wave, core::slab_load(model, first_wave.summary, summary_only),
                               finite_cushion_of(model, first_wave.summary), ends, scenario, codes);
    } catch (const ComputationError& e) {
        Comparison c;
        c.refusal = e.what();
        c.formulas = core::evaluate_design_formulas(scenario, codes);
        return c;
    }
}

} // namespace rockshed::studies
