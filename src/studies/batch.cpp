// The batch: cases and sweep points expanded into rows, run in parallel, in order.
#include "rockshed/studies/batch.hpp"

#include "rockshed/core/design_scenario.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/parallel.hpp"
#include "rockshed/studies/posture_warnings.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <string>

namespace rockshed::studies {

namespace {

core::ParameterValue si_value(const SweepAxis& a, double case_value) {
    return {a.parameter, case_value * core::study_parameter_entry(a.parameter).si_per_case_unit};
}

void add_case_rows(const std::shared_ptr<const BatchCase>& c, std::vector<BatchRow>& rows) {
    BatchRow row;
    row.source = c;
    row.error = c->read_error;
    if (!c->readable() || !c->sweep || c->sweep->axes.empty()) {
        rows.push_back(std::move(row));
        return;
    }
    const auto& axes = c->sweep->axes;
    for (const double a : axes[0].values) {
        if (axes.size() == 1) {
            rows.push_back(row);
            rows.back().varied = {si_value(axes[0], a)};
            continue;
        }
        for (const double b : axes[1].values) {
            rows.push_back(row);
            rows.back().varied = {si_value(axes[0], a), si_value(axes[1], b)};
        }
    }
}

} // namespace

std::optional<WaveSpeedEnds> wave_speed_ends(const core::ImpactModel& model,
                                             const core::SolverSettings& solver, double low,
                                             double high) {
    if (!(low > model.impact_velocity))
        return std::nullopt;
    core::SolverSettings summary = solver;
    summary.keep_waveform = false;
    core::TransmissionSettings settings;
    settings.keep_waveform = false;
    auto at = [&](double vs) {
        core::ImpactModel m = model;
        m.wave_speed = vs;
        const core::ImpactSummary s = core::simulate_impact(m, summary).summary;
        const std::optional<core::TransmissionResult> t = core::slab_load(m, s, settings);
        WaveSpeedEnd end{vs, s.peak_force, s.penetration_at_end, std::nullopt};
        if (t && t->valid)
            end.transmitted_force = t->peak_transmitted_force;
        return end;
    };
    return WaveSpeedEnds{at(low), at(high)};
}

std::size_t Sweep::size() const {
    std::size_t n = axes.empty() ? 0 : 1;
    for (const auto& a : axes)
        n *= a.values.size();
    return n;
}

std::vector<BatchRow> plan_batch(std::vector<BatchCase> cases) {
    // Counted before any row is made: cases × sweep points within the bound.
    std::size_t total = 0;
    for (const BatchCase& c : cases)
        total += c.readable() && c.sweep && !c.sweep->axes.empty() ? c.sweep->size() : 1;
    if (total > max_batch_rows)
        throw std::invalid_argument("batch: " + std::to_string(total) +
                                    " rows (cases × sweep points), more than the bound of " +
                                    std::to_string(max_batch_rows) + "; split the cases");
    std::vector<BatchRow> rows;
    rows.reserve(total);
    for (BatchCase& c : cases)
        add_case_rows(std::make_shared<const BatchCase>(std::move(c)), rows);
    for (std::size_t i = 0; i < rows.size(); ++i)
        rows[i].index = i + 1;
    return rows;
}

std::vector<BatchRow> slice_rows(std::vector<BatchRow> rows, std::size_t k, std::size_t n) {
    if (n == 0 || k >= n)
        throw std::invalid_argument("slice " + std::to_string(k) + "/" + std::to_string(n) +
                                    ": need 0 <= K < N (K is the 0-based slice index)");
    const std::size_t total = rows.size();
    const std::size_t begin = k * total / n, end = (k + 1) * total / n;
    return {std::make_move_iterator(rows.begin() + static_cast<std::ptrdiff_t>(begin)),
            std::make_move_iterator(rows.begin() + static_cast<std::ptrdiff_t>(end))};
}

void run_batch(std::vector<BatchRow>& rows, unsigned jobs) {
    // Each row writes its own slot and catches its own error: no exception leaves a body.
    core::parallel_for(rows.size(), jobs, [&](std::size_t i) {
        BatchRow& row = rows[i];
        if (!row.source || !row.source->readable())
            return;
        try {
            const core::BlockSizing& sizing = row.source->sizing;
            core::ShapeParameters shape = row.source->shape;
            const core::ImpactModel m =
                core::with_parameters(row.source->model, shape, row.varied, sizing);
            core::SolverSettings solver = row.source->solver;
            solver.keep_waveform = false;        // a row is a summary
            core::TransmissionSettings settings; // the load on the slab, when T is given
            settings.keep_waveform = false;
            if (sizing.rule == core::BlockSizing::Rule::Envelope) {
                // Every posture at the row's mass; the row is the governing one's.
                // With T, chosen by the finite cushion's F_t (the row's finite cushion).
                const core::PostureEnvelope env = core::evaluate_envelope(
                    m, sizing.rock_density, solver, settings, core::FiniteCushionSettings{});
                const core::PostureOutcome& g = env.governing_posture();
                shape = g.shape;
                row.posture = g.posture;
                row.summary = g.first_wave;
                row.slab = g.slab;
                row.finite_cushion = g.finite;
                for (std::string& w : other_posture_warnings(env)) // labelled by posture
                    row.summary->warnings.push_back(std::move(w));
            } else {
                row.summary = core::simulate_impact(m, solver).summary;
                row.slab = core::slab_load(m, *row.summary, settings);
            }
            row.shape = shape;
            core::ImpactModel ran = m; // the block the row ran (the governing posture's)
            ran.block.profile = core::make_profile(shape);
            const bool swept_vs =
                std::any_of(row.varied.begin(), row.varied.end(), [](const auto& pv) {
                    return pv.parameter == core::StudyParameter::WaveSpeed;
                });
            if (const auto& vs = row.source->wave_speed_interval; vs && !swept_vs)
                row.wave_speed_ends = wave_speed_ends(ran, solver, vs->first, vs->second);
            if (row.source->max_dry_density) // Dc = ρ/ρ_max in % (the case reader's definition)
                row.degree_of_compaction = 100.0 * m.density / *row.source->max_dry_density;
            if (m.thickness > 0.0 && !row.finite_cushion) // on the block the row ran
                row.finite_cushion = core::finite_cushion(ran, *row.summary);
            // The design formulas on the block the row ran (the height only names v0's origin).
            core::ShapeParameters formula_shape = shape;
            const core::ImpactModel fm =
                core::with_parameters(row.source->model, formula_shape, row.varied);
            row.formula_forces = core::design_formula_forces(
                core::design_scenario(fm, formula_shape, row.source->codes, "[impact]"),
                row.source->codes);
            // The case's input warnings first: every row of the case shows them.
            auto& w = row.summary->warnings;
            w.insert(w.begin(), row.source->input_warnings.begin(),
                     row.source->input_warnings.end());
        } catch (const ParameterError& e) {
            row.error = e.key() + ": " + e.what();
        } catch (const std::exception& e) {
            row.error = e.what();
        }
    });
}

} // namespace rockshed::studies
