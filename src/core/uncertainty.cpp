// The Monte Carlo over the analytical model: every sample's run and the statistics of
// its outputs (include/rockshed/core/uncertainty.hpp).
#include "rockshed/core/uncertainty.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/hash.hpp"
#include "rockshed/core/parallel.hpp"
#include "uncertainty_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace rockshed::core {

namespace {

using namespace uncertainty_detail;

/// A sample's finite cushion settings: peaks only (docs/model.md, "The finite cushion").
FiniteCushionSettings sample_finite_settings(const MonteCarloSettings& settings) {
    FiniteCushionSettings fs;
    fs.peak_only = true;
    fs.steps_per_travel = settings.finite_cushion_steps_per_travel;
    fs.edge_share_per_step = settings.edge_share_per_step;
    return fs;
}

FiniteCushionOutput finite_cushion_output(const FiniteCushionResult& f) {
    return {f.peak_block_force, f.penetration, f.peak_transmitted_force, f.regime,
            f.within_validated_range};
}

/// The finite cushion of one sample, peaks only, as core::finite_cushion runs it: `d` holds
/// the sample's model (not copied again); its calibrated constants and the settings are set
/// here.
FiniteCushionOutput finite_cushion_output(FiniteCushionDefinition& d,
                                          const ImpactSummary& first_wave,
                                          const MonteCarloSettings& settings) {
    d.constants = calibrated_finite_cushion_constants(d.model.block.dimension);
    d.settings = sample_finite_settings(settings);
    return finite_cushion_output(simulate_finite_cushion(d, first_wave));
}

/// "mass = 2000 kg, height = 40 m": the drawn values in the case file's units.
std::string describe(const std::vector<ParameterValue>& values) {
    std::string s;
    for (const auto& pv : values) {
        const auto& e = study_parameter_entry(pv.parameter);
        s += (s.empty() ? "" : ", ") + std::string(e.keyword) + " = " +
             num(pv.value / e.si_per_case_unit) + " " + std::string(e.case_unit);
    }
    return s;
}

/// What one sample's model runs give (the governing posture's, with a sizing envelope).
struct SampleModels {
    FiniteCushionDefinition sample; ///< the sample's block and cushion (`model`)
    ImpactSummary first_wave;
    std::optional<TransmissionResult> slab;
    std::optional<FiniteCushionOutput> finite;
};

/// The sample's models on its drawn values (no model or profile built twice).
SampleModels run_sample_models(const ImpactModel& base, const ShapeParameters& shape,
                               const SolverSettings& solver, const UncertaintyModel& inputs,
                               const MonteCarloSettings& settings,
                               const std::vector<ParameterValue>& values) {
    ShapeParameters shape_i = shape; // with_parameters sets the drawn shape parameters here
    // The sample's model built in place (no default model and its flat profile first).
    SampleModels out{
        FiniteCushionDefinition{with_parameters(base, shape_i, values, inputs.sizing), {}, {}},
        {},
        std::nullopt,
        std::nullopt};
    const ImpactModel& model = out.sample.model;
    TransmissionSettings ts;
    ts.keep_waveform = false;
    ts.peak_only = true; // the statistics need the peak only
    ts.steps_per_travel = settings.transmission_steps_per_travel;
    ts.warning_text = false;              // a sample reports its validity, not the text
    SolverSettings summary_only = solver; // a sample is a summary
    summary_only.keep_waveform = false;
    summary_only.notes = false; // no sample reads them
    if (settings.events_to_rtol)
        summary_only.event_tolerance = std::max(solver.event_tolerance, solver.rtol);
    const bool finite = settings.finite_cushion && model.thickness > 0.0;
    if (inputs.sizing.rule == BlockSizing::Rule::Envelope) {
        // Every posture at the sample's mass; the sample is the governing one.
        // With the finite cushion, chosen by its F_t (the sample's finite cushion).
        std::optional<FiniteCushionSettings> fs;
        if (finite)
            fs = sample_finite_settings(settings);
        PostureEnvelope env =
            evaluate_envelope(model, inputs.sizing.rock_density, summary_only, ts, fs);
        out.first_wave = env.governing_posture().first_wave;
        out.slab = env.governing_posture().slab;
        if (finite)
            out.finite = finite_cushion_output(*env.governing_posture().finite);
        return out;
    }
    out.first_wave = simulate_impact(model, summary_only).summary;
    if (settings.transmitted_force)
        out.slab = slab_load(model, out.first_wave, ts);
    if (finite)
        out.finite = finite_cushion_output(out.sample, out.first_wave, settings);
    return out;
}

/// Sample `i`: its own random stream (seed, i), its inputs (draw_sample_inputs), the model.
SampleRun run_sample(const ImpactModel& base, const ShapeParameters& shape,
                     const SolverSettings& solver, const UncertaintyModel& inputs,
                     const Copula* copula, const MonteCarloSettings& settings, std::size_t i) {
    SampleRun run;
    SampleStream rng(settings.seed, i);
    std::vector<ParameterValue> values = draw_sample_inputs(base, inputs, copula, rng, i, run);
    std::optional<SampleModels> ran;
    try {
        ran.emplace(run_sample_models(base, shape, solver, inputs, settings, values));
    } catch (const ParameterError& e) {
        throw ParameterError(e.key(), "Monte Carlo sample " + std::to_string(i) + " (" +
                                          describe(values) + "): " + e.what());
    } catch (const ComputationError& e) {
        throw ComputationError("Monte Carlo sample " + std::to_string(i) + " (" + describe(values) +
                               "): " + e.what());
    }
    const ImpactModel& model = ran->sample.model;
    const ImpactSummary& r = ran->first_wave;
    const std::optional<TransmissionResult>& slab = ran->slab;
    SampleOutput& o = run.output;
    if (settings.transmitted_force && slab) {
        if (slab->valid)
            o.peak_transmitted_force = slab->peak_transmitted_force;
        else
            run.reaches_slab = true;
    }
    o.finite_cushion = ran->finite;
    o.peak_force = r.peak_force;
    o.penetration = r.penetration_at_end;
    o.first_wave_duration = r.first_wave_duration;
    o.wave_speed = model.wave_speed;
    o.impact_velocity = model.impact_velocity;
    o.thickness = model.thickness;
    o.first_wave_complete = r.first_wave_complete;
    o.warned = !r.warnings.empty();
    if (settings.keep_samples)
        for (std::size_t k = 0; k < inputs.inputs.size(); ++k)
            o.inputs.push_back(values[k].value);
    return run;
}

/// The statistics still to compute (each sorts its own values): run side by side at the end.
using Summaries = std::vector<std::function<void()>>;

/// Adds the task that summarizes `values` into `out`.
void add_summary(Summaries& tasks, SampleStatistics& out, std::vector<double> values,
                 const MonteCarloSettings& settings) {
    tasks.emplace_back([&out, &settings, v = std::move(values)]() mutable {
        out = summarize(std::move(v), settings.probabilities, settings.confidence);
    });
}

/// The finite cushion's statistics and fingerprint over the samples that ran it.
void collect_finite_cushion(MonteCarloResult& res, const std::vector<SampleRun>& runs,
                            const MonteCarloSettings& settings, Summaries& tasks) {
    std::vector<double> ff, pen, ft;
    FiniteCushionStatistics st;
    st.regime_counts.assign(cushion_regime_table().size(), 0);
    Fnv1a h;
    for (const SampleRun& run : runs) {
        if (!run.output.finite_cushion)
            continue;
        const FiniteCushionOutput& f = *run.output.finite_cushion;
        ff.push_back(f.peak_block_force), pen.push_back(f.penetration),
            ft.push_back(f.peak_transmitted_force);
        h.add(f.peak_block_force), h.add(f.penetration), h.add(f.peak_transmitted_force);
        ++st.regime_counts[static_cast<std::size_t>(f.regime)];
        st.outside_validated_range += !f.within_validated_range;
    }
    res.finite_cushion_fingerprint = h.value();
    if (ff.size() < 2)
        return;
    const std::size_t n = ff.size();
    st.p_reaches_slab =
        wilson_interval(st.regime_counts[static_cast<std::size_t>(CushionRegime::ReachesSlab)], n,
                        settings.confidence);
    FiniteCushionStatistics& out = res.finite_cushion.emplace(std::move(st));
    add_summary(tasks, out.peak_block_force, std::move(ff), settings);
    add_summary(tasks, out.penetration, std::move(pen), settings);
    add_summary(tasks, out.peak_transmitted_force, std::move(ft), settings);
}

/// The counts, the fingerprint (in index order) and the statistics of the samples.
MonteCarloResult collect(std::vector<SampleRun> runs, const UncertaintyModel& inputs,
                         const MonteCarloSettings& settings) {
    const std::size_t n = runs.size();
    MonteCarloResult res;
    res.samples = n;
    res.seed = settings.seed;
    const auto* reg = inputs.wave_speed_regression ? &*inputs.wave_speed_regression : nullptr;
    res.extrapolation_allowed = reg && reg->allow_extrapolation;
    Fnv1a h;
    std::vector<double> force(n), pen(n), dur(n), transmitted;
    std::size_t over_half = 0, over_full = 0;
    bool thickness_given = n > 0;
    bool slab_run = false; // any sample ran the load on the slab
    for (std::size_t i = 0; i < n; ++i) {
        const SampleOutput& o = runs[i].output;
        force[i] = o.peak_force;
        pen[i] = o.penetration;
        dur[i] = o.first_wave_duration;
        h.add(force[i]);
        h.add(pen[i]);
        h.add(dur[i]);
        if (o.peak_transmitted_force) {
            transmitted.push_back(*o.peak_transmitted_force);
            h.add(*o.peak_transmitted_force);
        }
        res.samples_reaching_slab += runs[i].reaches_slab;
        res.density_above_limit += runs[i].above_limit;
        slab_run = slab_run || o.peak_transmitted_force || runs[i].reaches_slab;
        res.rejected_draws += runs[i].rejected;
        res.wave_speed_below_floor += runs[i].below_floor;
        res.incomplete_waves += !o.first_wave_complete;
        res.samples_with_warnings += o.warned;
        res.extrapolated_predictor += o.extrapolated;
        thickness_given = thickness_given && o.thickness > 0.0;
        over_half += o.penetration > 0.5 * o.thickness;
        over_full += o.penetration > o.thickness;
    }
    if (reg && res.extrapolated_predictor > 0 && !reg->allow_extrapolation)
        throw ParameterError(
            "wave_speed",
            std::to_string(res.extrapolated_predictor) + " of " + std::to_string(n) +
                " Monte Carlo samples draw " + reg->predictor_name + " outside the regression's " +
                "data [" + num(reg->fit.x_min) + ", " + num(reg->fit.x_max) +
                "] %, where the deterministic run refuses to extrapolate the line: narrow the " +
                "predictor's distribution or set allow_extrapolation = true");
    res.fingerprint = h.value();
    if (thickness_given) {
        res.p_penetration_over_half_thickness = wilson_interval(over_half, n, settings.confidence);
        res.p_penetration_over_thickness = wilson_interval(over_full, n, settings.confidence);
    }
    Summaries tasks;
    tasks.reserve(7); // the first wave 3, F_t, the finite cushion 3
    add_summary(tasks, res.peak_force, std::move(force), settings);
    add_summary(tasks, res.penetration, std::move(pen), settings);
    add_summary(tasks, res.first_wave_duration, std::move(dur), settings);
    if (slab_run)
        res.p_reach_slab = wilson_interval(res.samples_reaching_slab, n, settings.confidence);
    // A sample whose block reaches the slab exceeds every F_t: it stays in the tail.
    if (transmitted.size() >= 2)
        tasks.emplace_back([&res, &settings, v = std::move(transmitted)]() mutable {
            res.peak_transmitted_force =
                summarize_with_exceedances(std::move(v), res.samples_reaching_slab,
                                           settings.probabilities, settings.confidence);
        });
    collect_finite_cushion(res, runs, settings, tasks);
    // The sorts side by side (each task writes its own statistics: the same on any jobs).
    parallel_for(tasks.size(), settings.jobs, [&](std::size_t k) { tasks[k](); });
    if (settings.keep_samples) {
        res.outputs.reserve(n);
        for (SampleRun& r : runs)
            res.outputs.push_back(std::move(r.output));
    }
    return res;
}

} // namespace

MonteCarloResult run_monte_carlo(const ImpactModel& base, const ShapeParameters& shape,
                                 const SolverSettings& solver, const UncertaintyModel& inputs,
                                 const MonteCarloSettings& settings) {
    const std::size_t n = settings.samples;
    if (n < 2)
        throw ParameterError("samples", "a Monte Carlo needs at least 2 samples (got " +
                                            std::to_string(n) + ")");
    check_uncertain_inputs(shape, inputs);
    const std::optional<Copula> copula = make_copula(inputs);
    const Copula* c = copula ? &*copula : nullptr;
    std::vector<SampleRun> runs(n);
    parallel_for(
        n, settings.jobs,
        [&](std::size_t i) { runs[i] = run_sample(base, shape, solver, inputs, c, settings, i); },
        64);
    return collect(std::move(runs), inputs, settings);
}

} // namespace rockshed::core
