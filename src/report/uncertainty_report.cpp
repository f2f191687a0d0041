// The Monte Carlo of the impact force mapped to a report document: the uncertain inputs,
// the statistics of each output with their sampling error, the probabilities, the finite
// cushion's regimes, the sample counts and warnings; and the samples as CSV. Every table
// is a column table over its rows.
#include "rockshed/report/study_report.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/study.hpp"
#include "rockshed/report/column_table.hpp"
#include "rockshed/report/report.hpp"
#include "study_report_parts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace rockshed::report {

namespace {

namespace u = units;
struct Quantity {
    const char* key; ///< SI key
    const char* label;
    const core::SampleStatistics* stats;
    report::Conversion to_display;
    std::string unit;
    int decimals;
};

std::vector<Quantity> quantities(const core::MonteCarloResult& r, core::Dimension dim) {
    std::vector<Quantity> q = {
        {"peak_force_N", "peak force", &r.peak_force, u::to_kN, force_unit(dim), 1},
        {"max_penetration_m", "penetration at the end of the wave", &r.penetration, nullptr, "m",
         4},
        {"first_wave_duration_s", "first-wave duration", &r.first_wave_duration, u::to_ms, "ms",
         3}};
    if (r.peak_transmitted_force) // the load on the slab, over the samples that have one
        q.push_back({"peak_transmitted_force_N", "force on the slab F_t",
                     &*r.peak_transmitted_force, u::to_kN, force_unit(dim), 1});
    if (r.finite_cushion) { // every sample, the reaches_slab bounds included
        const core::FiniteCushionStatistics& f = *r.finite_cushion;
        q.push_back({"peak_force_finite_cushion_N", "F_f, finite cushion", &f.peak_block_force,
                     u::to_kN, force_unit(dim), 1});
        q.push_back(
            {"penetration_finite_cushion_m", "S, finite cushion", &f.penetration, nullptr, "m", 4});
        q.push_back({"peak_transmitted_force_finite_cushion_N", "F_t, finite cushion",
                     &f.peak_transmitted_force, u::to_kN, force_unit(dim), 1});
    }
    return q;
}

// The events whose probability the report gives (one table: add a row here).
struct Event {
    const char* key;
    const char* label;
    std::optional<core::ProbabilityEstimate> estimate;
};

std::vector<Event> events(const core::MonteCarloResult& r) {
    std::vector<Event> all{
        {"p_penetration_over_half_thickness", "penetration S > T/2",
         r.p_penetration_over_half_thickness},
        {"p_penetration_over_thickness", "penetration S > T (the block reaches the slab)",
         r.p_penetration_over_thickness},
        {"p_reach_slab", "the block reaches the slab in the slab-load run (no bounded F_t)",
         r.p_reach_slab},
        {"p_reaches_slab_finite_cushion",
         "the block reaches the slab in the finite cushion (its F_f, F_t: the bound)",
         r.finite_cushion ? std::optional(r.finite_cushion->p_reaches_slab) : std::nullopt},
    };
    std::vector<Event> given;
    for (const auto& e : all)
        if (e.estimate.has_value())
            given.push_back(e);
    return given;
}

std::string percent_text(double p) {
    return format_significant(100.0 * p);
}

std::string method_line(const input::UncertaintyStudy& s) {
    const auto& integ = core::integrator_entry(s.solver.integrator);
    const std::string solver =
        s.solver.integrator == core::Integrator::Adaptive
            ? fmt::format("{} rtol = {}", integ.keyword, format_significant(s.solver.rtol))
            : fmt::format("{} dt = {} ms", integ.keyword,
                          format_significant(u::to_ms(s.solver.dt)));
    const std::string slab =
        s.slab_models == input::MonteCarloSlabModels::Both
            ? ""
            : fmt::format("; the load on the slab by the {} only",
                          s.slab_models == input::MonteCarloSlabModels::FiniteCushion
                              ? "finite cushion"
                              : "transmitted-force model");
    return fmt::format("{} samples, seed {}, {}; quantile intervals at {} % (order statistics){}",
                       s.settings.samples, s.settings.seed, solver,
                       percent_text(s.settings.confidence), slab);
}

report::Table inputs_table(const input::UncertaintyStudy& s) {
    using Input = input::UncertainInputDescription;
    report::Column mean = quantity("mean", "", "mean", 0);
    mean.precision = Precision::significant(6);
    report::Column std = mean;
    std.label = std.key = "std";
    report::ColumnTable<Input> cols;
    cols.add(text_column("input", "parameter"),
             [](const Input& d) { return Cell::text(d.keyword); })
        .add(text_column("distribution", "distribution"),
             [](const Input& d) { return Cell::text(d.distribution); })
        .add(mean, [](const Input& d) { return Cell::number(d.mean); })
        .add(std, [](const Input& d) { return Cell::number(d.stddev); });
    return cols.table(
        {"inputs", "Uncertain inputs (case units)", {}, {}, {}, show::human | show::json},
        s.described);
}

// The statistics of an output in JSON and CSV, by key (one table: add a row here).
using Statistics = core::SampleStatistics;
constexpr std::pair<const char*, double Statistics::*> statistic_fields[] = {
    {"mean", &Statistics::mean},         {"mean_standard_error", &Statistics::mean_standard_error},
    {"std", &Statistics::stddev},        {"std_standard_error", &Statistics::stddev_standard_error},
    {"min", &Statistics::min},           {"max", &Statistics::max},
    {"kurtosis", &Statistics::kurtosis},
};

// A quantile's estimate and the high end of its interval: none where it ranks among the
// samples whose block reaches the slab (above every number).
Cell quantile_value(const core::QuantileEstimate& e) {
    return e.exceeded ? Cell() : Cell::number(e.value);
}
Cell quantile_high(const core::QuantileEstimate& e) {
    return e.high_exceeded ? Cell() : Cell::number(e.high);
}

report::Object results_object(const core::MonteCarloResult& r, core::Dimension dim) {
    using Quantile = core::QuantileEstimate;
    report::Object results{"results", "", {}, show::json};
    for (const auto& q : quantities(r, dim)) {
        const auto& s = *q.stats;
        report::Record stats{"", {}, show::json};
        for (const auto& [key, field] : statistic_fields)
            stats.add(quantity("", "", key, 3), Cell::number(s.*field));
        stats.add(text_column("", "heavy_tailed"), Cell::flag(s.heavy_tailed));
        // A quantile above every number (it ranks among samples whose block reaches the
        // slab) is null, with exceeded = true.
        report::Column value = quantity("", "", "value", 3),
                       high = quantity("", "", "interval_high", 3);
        value.null_if_absent = high.null_if_absent = true;
        report::ColumnTable<Quantile> cols;
        cols.add(quantity("", "", "probability", 3),
                 [](const Quantile& e) { return Cell::number(e.probability); })
            .add(value, quantile_value)
            .add(quantity("", "", "interval_low", 3),
                 [](const Quantile& e) { return Cell::number(e.low); })
            .add(high, quantile_high);
        if (std::any_of(s.quantiles.begin(), s.quantiles.end(),
                        [](const auto& e) { return e.exceeded || e.high_exceeded; }))
            cols.add(text_column("", "exceeded"),
                     [](const Quantile& e) { return Cell::flag(e.exceeded); });
        results.parts.push_back(report::Object{
            q.key, "", {stats, cols.table({"quantiles", "", {}}, s.quantiles)}, show::json});
    }
    return results;
}

// A row of the reader's statistics: its label and its text for each quantity.
struct StatisticLine {
    std::string label;
    std::function<std::string(const Quantity&)> text;
};

// The text of a quantile for a reader: 4 significant figures of the estimate (no exponent;
// whole units at least), its interval to the same decimals.
std::string quantile_text(const Quantity& q, const core::QuantileEstimate& e) {
    auto shown = [&](double si) { return q.to_display ? q.to_display(si) : si; };
    const double lead = e.exceeded ? shown(e.low) : shown(e.value);
    const int decimals =
        lead == 0.0
            ? 3
            : std::clamp(3 - static_cast<int>(std::floor(std::log10(std::fabs(lead)))), 0, 6);
    auto g = [&](double si) { return format_number(shown(si), decimals, q.key); };
    const std::string reaches = "block reaches the slab";
    if (e.exceeded)
        return reaches + " [" + g(e.low) + ", " + reaches + "]";
    return g(e.value) + " [" + g(e.low) + ", " + (e.high_exceeded ? reaches : g(e.high)) + "]";
}

// For a reader: a row per statistic, a column per quantity, with the sampling error.
report::Table statistics_table(const core::MonteCarloResult& r, core::Dimension dim,
                               double confidence) {
    // One decimal more than a single run: the statistics resolve it.
    auto f = [](const Quantity& q, double v) {
        return format_number(q.to_display ? q.to_display(v) : v, q.decimals + 1, q.key);
    };
    // A heavy-tailed output's mean and std are carried by a few samples: quantiles only.
    auto unless_heavy = [f](double Statistics::*value, double Statistics::*error) {
        return [f, value, error](const Quantity& q) {
            return q.stats->heavy_tailed ? std::string("heavy-tailed: quote the quantiles")
                                         : f(q, q.stats->*value) + " ± " + f(q, q.stats->*error);
        };
    };
    std::vector<StatisticLine> lines{
        {"mean ± standard error",
         unless_heavy(&Statistics::mean, &Statistics::mean_standard_error)},
        {"std ± standard error",
         unless_heavy(&Statistics::stddev, &Statistics::stddev_standard_error)}};
    for (std::size_t k = 0; k < r.peak_force.quantiles.size(); ++k)
        lines.push_back(
            {fmt::format("{} % quantile [{} % interval]",
                         percent_text(r.peak_force.quantiles[k].probability),
                         percent_text(confidence)),
             [k](const Quantity& q) { return quantile_text(q, q.stats->quantiles[k]); }});
    lines.push_back({"min", [f](const Quantity& q) { return f(q, q.stats->min); }});
    lines.push_back({"max", [f](const Quantity& q) { return f(q, q.stats->max); }});
    lines.push_back({"kurtosis m4/m2² (normal: 3)", [](const Quantity& q) {
                         return format_significant(q.stats->kurtosis, 3) +
                                (q.stats->heavy_tailed ? " (heavy-tailed)" : "");
                     }});
    const auto qs = quantities(r, dim);
    report::ColumnTable<StatisticLine> cols;
    cols.add(text_column("statistic", ""),
             [](const StatisticLine& l) { return Cell::text(l.label); });
    for (const auto& q : qs)
        cols.add(text_column(fmt::format("{} [{}]", q.label, q.unit), ""),
                 [&q](const StatisticLine& l) { return Cell::text(l.text(q)); });
    return cols.table({"",
                       "Results (first wave, and the force on the slab F_t when T is given)",
                       {},
                       {},
                       {},
                       show::human},
                      lines);
}

// A row of the statistics' CSV: an output (its statistics) or an event (its probability,
// as the mean of its indicator with the standard error and the Wilson interval).
struct CsvLine {
    std::string key;
    std::size_t samples = 0;
    double mean = 0.0, mean_standard_error = 0.0;
    const Statistics* stats = nullptr;                   ///< an output's row
    const core::ProbabilityEstimate* estimate = nullptr; ///< an event's row
};

// CSV: a row per output, then a row per probability.
report::Table statistics_csv(const core::MonteCarloResult& r, core::Dimension dim) {
    const std::vector<Quantity> qs = quantities(r, dim);
    const std::vector<Event> es = events(r);
    std::vector<CsvLine> lines;
    for (const auto& q : qs)
        lines.push_back(
            {q.key, q.stats->count, q.stats->mean, q.stats->mean_standard_error, q.stats, nullptr});
    for (const auto& e : es) {
        const core::ProbabilityEstimate& p = *e.estimate;
        lines.push_back({e.key, p.samples, p.value,
                         std::sqrt(p.value * (1.0 - p.value) / static_cast<double>(p.samples)),
                         nullptr, &p});
    }
    auto count = [](std::size_t n) { return Cell::integer(static_cast<long long>(n)); };
    report::ColumnTable<CsvLine> cols;
    cols.add(text_column("", "quantity"), [](const CsvLine& l) { return Cell::text(l.key); })
        .add(text_column("", "samples"), [count](const CsvLine& l) { return count(l.samples); })
        .add(quantity("", "", statistic_fields[0].first, 3),
             [](const CsvLine& l) { return Cell::number(l.mean); })
        .add(quantity("", "", statistic_fields[1].first, 3),
             [](const CsvLine& l) { return Cell::number(l.mean_standard_error); });
    auto stats = cols.over<Statistics>([](const CsvLine& l) { return l.stats; });
    for (std::size_t i = 2; i < std::size(statistic_fields); ++i) // after the mean and its error
        stats.add(quantity("", "", statistic_fields[i].first, 3),
                  [field = statistic_fields[i].second](const Statistics& s) {
                      return Cell::number(s.*field);
                  });
    stats.add(text_column("", "heavy_tailed"),
              [](const Statistics& s) { return Cell::flag(s.heavy_tailed); });
    for (std::size_t k = 0; k < r.peak_force.quantiles.size(); ++k) {
        const std::string name = "q" + percent_text(r.peak_force.quantiles[k].probability);
        stats
            .add(quantity("", "", name, 3),
                 [k](const Statistics& s) { return quantile_value(s.quantiles.at(k)); })
            .add(quantity("", "", name + "_low", 3),
                 [k](const Statistics& s) { return Cell::number(s.quantiles.at(k).low); })
            .add(quantity("", "", name + "_high", 3),
                 [k](const Statistics& s) { return quantile_high(s.quantiles.at(k)); });
    }
    cols.over<core::ProbabilityEstimate>([](const CsvLine& l) { return l.estimate; })
        .add(quantity("", "", "count", 3),
             [count](const core::ProbabilityEstimate& p) { return count(p.count); })
        .add(quantity("", "", "wilson_low", 3),
             [](const core::ProbabilityEstimate& p) { return Cell::number(p.low); })
        .add(quantity("", "", "wilson_high", 3),
             [](const core::ProbabilityEstimate& p) { return Cell::number(p.high); });
    return cols.table({"", "", {}, {}, {}, show::csv}, lines);
}

// The probabilities for a reader and for JSON: one row per event.
report::Table probabilities_table(const core::MonteCarloResult& r, double confidence) {
    report::ColumnTable<Event> cols;
    cols.add(text_column("event", "event"), [](const Event& e) { return Cell::text(e.label); })
        .add(text_column("", "key", show::json), [](const Event& e) { return Cell::text(e.key); })
        .add(
            text_column("samples", "count"),
            [](const Event& e) { return Cell::integer(static_cast<long long>(e.estimate->count)); })
        .add(quantity("probability", "%", "probability", 2, report::percent),
             [](const Event& e) { return Cell::number(e.estimate->value); })
        .add(quantity("low", "%", "interval_low", 2, report::percent),
             [](const Event& e) { return Cell::number(e.estimate->low); })
        .add(quantity("high", "%", "interval_high", 2, report::percent),
             [](const Event& e) { return Cell::number(e.estimate->high); });
    return cols.table({"probabilities",
                       fmt::format("Probability that the block reaches deep into the cushion "
                                   "({} % Wilson intervals)",
                                   percent_text(confidence)),
                       {},
                       {},
                       {},
                       show::human | show::json},
                      events(r));
}

report::Record sample_counts(const core::MonteCarloResult& r, bool density_limit) {
    const double draws = static_cast<double>(r.samples + r.rejected_draws);
    auto count = [](std::size_t n) { return Cell::integer(static_cast<long long>(n)); };
    report::Record rec{"Samples", {}, show::all};
    rec.add(text_column("draws outside an input's physical range, redrawn", "rejected_draws"),
            count(r.rejected_draws))
        .add(quantity("share of the draws redrawn", "%", "", 3, nullptr, show::human),
             Cell::number(100.0 * static_cast<double>(r.rejected_draws) / draws))
        .add(text_column("Vσ draws at or below the floor max(v0, floor), redrawn",
                         "wave_speed_below_floor"),
             count(r.wave_speed_below_floor))
        .add(text_column("samples whose first wave did not end", "incomplete_waves"),
             count(r.incomplete_waves))
        .add(text_column("samples with a model warning (e.g. penetration beyond the cushion)",
                         "samples_with_warnings"),
             count(r.samples_with_warnings))
        .add(text_column("samples with the density measure outside the regression's data",
                         "extrapolated_predictor"),
             count(r.extrapolated_predictor))
        .add(text_column("samples whose block reaches the slab (no F_t)", "samples_reaching_slab"),
             count(r.samples_reaching_slab));
    if (density_limit)
        rec.add(text_column("density draws above ρ_max (the densest the density measure allows), "
                            "redrawn",
                            "density_above_limit"),
                count(r.density_above_limit));
    rec.add(text_column("fingerprint of all samples (FNV-1a, same for any thread count)",
                        "fingerprint"),
            Cell::text(fmt::format("{:016x}", r.fingerprint)));
    return rec;
}

// What a reader must not miss: heavy tails, extrapolation, samples through the cushion.
std::vector<std::string> uncertainty_warnings(const core::MonteCarloResult& r, core::Dimension dim,
                                              double confidence) {
    std::vector<std::string> out;
    const auto share = [&](std::size_t k) {
        return format_significant(100.0 * static_cast<double>(k) / static_cast<double>(r.samples),
                                  3);
    };
    for (const auto& q : quantities(r, dim))
        if (q.stats->heavy_tailed)
            out.push_back(fmt::format(
                "{} is heavy-tailed (kurtosis {} > {}): its mean and std rest on a few samples; "
                "quote its quantiles",
                q.label, format_significant(q.stats->kurtosis, 3),
                format_significant(core::heavy_tail_kurtosis, 3)));
    if (r.extrapolated_predictor > 0)
        out.push_back(
            fmt::format("{} samples ({} %) used the wave-speed regression outside its data range "
                        "(allow_extrapolation = true): their Vσ assumes the line holds there",
                        r.extrapolated_predictor, share(r.extrapolated_predictor)));
    if (r.p_penetration_over_thickness && r.p_penetration_over_thickness->count > 0)
        out.push_back(fmt::format("{} samples ({} %) penetrate deeper than the cushion (S > T): "
                                  "the block reaches the slab, outside the model",
                                  r.p_penetration_over_thickness->count,
                                  share(r.p_penetration_over_thickness->count)));
    if (r.peak_transmitted_force && r.samples_reaching_slab > 0 && r.p_reach_slab)
        out.push_back(fmt::format(
            "{} samples ({} %, {} % interval [{}, {}] %) have a block that reaches the slab: "
            "no bounded F_t; its quantiles rank them above every F_t (a quantile among them reads "
            "\"block reaches the slab\"), its mean and std are over the {} samples that stay off "
            "it",
            r.samples_reaching_slab, share(r.samples_reaching_slab),
            format_significant(100.0 * confidence, 3),
            format_significant(100.0 * r.p_reach_slab->low, 3),
            format_significant(100.0 * r.p_reach_slab->high, 3), r.peak_transmitted_force->count));
    if (r.density_above_limit > 0)
        out.push_back(fmt::format("{} density draws were above the densest cushion the density "
                                  "measure allows (ρ_max) and were redrawn: the density is "
                                  "truncated there",
                                  r.density_above_limit));
    if (r.incomplete_waves > 0)
        out.push_back(fmt::format("{} samples ({} %) did not end their first wave",
                                  r.incomplete_waves, share(r.incomplete_waves)));
    return out;
}

const char* sampling_note =
    "sampling error: ± is the standard error (s/√n for the mean; delta method with the 4th moment "
    "for the std); "
    "quantile intervals are distribution-free, from the order statistics with exact binomial ranks";

} // namespace

// The finite cushion's regimes over the samples (cushion_regime_table() order) and how
// many are outside its validated range.
report::Table finite_cushion_regimes(const core::FiniteCushionStatistics& f, std::size_t samples) {
    struct Regime {
        std::string name;
        std::size_t count; ///< samples
    };
    std::vector<Regime> rows;
    const auto& table = core::cushion_regime_table();
    for (std::size_t k = 0; k < table.size() && k < f.regime_counts.size(); ++k)
        rows.push_back({std::string(table[k].keyword), f.regime_counts[k]});
    rows.push_back({"outside the validated range", f.outside_validated_range});
    report::ColumnTable<Regime> cols;
    cols.add(text_column("regime", "regime"), [](const Regime& g) { return Cell::text(g.name); })
        .add(text_column("samples", "samples"),
             [](const Regime& g) { return Cell::integer(static_cast<long long>(g.count)); })
        .add(quantity("share", "%", "share", 2, report::percent), [samples](const Regime& g) {
            return Cell::number(
                samples ? static_cast<double>(g.count) / static_cast<double>(samples) : 0.0);
        });
    return cols.table({"finite_cushion_regimes",
                       "Finite cushion: the regime of the samples (docs/model.md)",
                       {},
                       {},
                       {},
                       show::human | show::json}, // CSV: the one statistics table
                      rows);
}

report::Document uncertainty_document(const input::CaseFile& study, const core::MonteCarloResult& r,
                                      const std::string& version) {
    if (!study.model || !study.uncertainty)
        throw std::invalid_argument(study.file + ": the case has no [uncertainty] table");
    const auto& s = *study.uncertainty;
    const input::Case& c = *study.model;
    const core::Dimension dim = c.impact_model.block.dimension;
    report::Document doc;
    doc.title = "Monte Carlo of the impact force (seed paper Sect. 5.1 model)";
    doc.meta = {"rockshed " + version, "case: " + c.file + (c.title.empty() ? "" : " — " + c.title),
                dimension_phrase(dim), method_line(s)};
    report::Record head{"", {}, show::json};
    head.add(text_column("", "rockshed_version"), Cell::text(version))
        .add(text_column("", "model"), Cell::text(study_model_line))
        .add(text_column("", "case"), Cell::text(c.file))
        .add(text_column("", "title"), Cell::text(c.title))
        .add(text_column("", "dimension"), Cell::text(dimension_keyword(dim)))
        .add(text_column("", "per_metre_depth"), Cell::flag(dim == core::Dimension::Plane2D))
        .add(text_column("", "samples"), Cell::integer(static_cast<long long>(r.samples)))
        .add(text_column("", "seed"), Cell::integer(static_cast<long long>(r.seed)))
        .add(quantity("", "", "confidence", 2), Cell::number(s.settings.confidence))
        .add(text_column("", "slab_models"), Cell::text(std::string(input::keyword(s.slab_models))))
        .add(text_column("", "integrator"),
             Cell::text(std::string(core::integrator_entry(s.solver.integrator).keyword)));
    if (s.solver.integrator == core::Integrator::Adaptive)
        head.add(quantity("", "", "rtol", 3), Cell::number(s.solver.rtol));
    else
        head.add(quantity("", "", "dt_s", 3), Cell::number(s.solver.dt));
    doc.add(head);
    doc.add(inputs_table(s));
    doc.add(results_object(r, dim));
    doc.add(statistics_table(r, dim, s.settings.confidence));
    doc.add(statistics_csv(r, dim));
    doc.add(probabilities_table(r, s.settings.confidence));
    if (r.finite_cushion)
        doc.add(finite_cushion_regimes(*r.finite_cushion, r.samples));
    doc.add(sample_counts(r, s.inputs.density_limit.has_value()));
    doc.add(report::warnings_list(uncertainty_warnings(r, dim, s.settings.confidence)));
    if (r.rejected_draws)
        doc.add(report::Paragraph{
            "the inputs are truncated distributions: draws outside an input's physical "
            "range were redrawn"});
    doc.add(report::warnings_list(c.warnings));
    doc.add(report::notes_list(
        {sampling_note, "first (main) wave only: no static bearing, no reflected wave"}));
    return doc;
}

std::string uncertainty_report(const input::CaseFile& study, const core::MonteCarloResult& result,
                               ReportFormat format, const std::string& version) {
    return report::render(uncertainty_document(study, result, version), format);
}

bool report_keeps_samples(std::size_t samples) {
    return samples <= max_report_kept_samples;
}

std::string report_samples_note(std::size_t samples) {
    if (report_keeps_samples(samples))
        return "";
    return fmt::format("no histogram or exceedance curve: the page keeps at most {} samples for "
                       "them, the case has {} (run uncertainty --samples FILE.csv for every "
                       "sample)",
                       max_report_kept_samples, samples);
}

std::string uncertainty_samples_csv(const input::CaseFile& study, const core::MonteCarloResult& r) {
    if (!study.model || !study.uncertainty)
        throw std::invalid_argument(study.file + ": the case has no [uncertainty] table");
    const auto& model = study.uncertainty->inputs;
    if (r.outputs.size() != r.samples)
        throw std::invalid_argument("the Monte Carlo kept no samples (keep_samples)");
    const auto& reg = model.wave_speed_regression;
    using Sample = core::SampleOutput;
    const Sample* first = r.outputs.data();
    report::ColumnTable<Sample> cols;
    cols.add(text_column("", "sample"), [first](const Sample& o) {
        return Cell::integer(static_cast<long long>(&o - first));
    });
    for (std::size_t k = 0; k < model.inputs.size(); ++k)
        cols.add(quantity("", "", input::study_parameter_si_key(model.inputs[k].parameter), 6),
                 [k](const Sample& o) { return Cell::number(o.inputs.at(k)); });
    if (reg)
        cols.add(quantity("", "", reg->predictor_name + "_percent", 6),
                 [](const Sample& o) { return Cell::number(o.predictor); });
    // The model's values of the sample (drawn or the case's), named apart from the drawn
    // inputs' columns (a drawn Vσ or T is an input column of its own), its outputs, its flags.
    cols.number(quantity("", "", "model_wave_speed_m_s", 6),
                [](const Sample& o) { return o.wave_speed; })
        .number(quantity("", "", "model_impact_velocity_m_s", 6),
                [](const Sample& o) { return o.impact_velocity; })
        .number(quantity("", "", "model_thickness_m", 6),
                [](const Sample& o) { return o.thickness; })
        .number(quantity("", "", "peak_force_N", 6), [](const Sample& o) { return o.peak_force; })
        .number(quantity("", "", "max_penetration_m", 6),
                [](const Sample& o) { return o.penetration; })
        .number(quantity("", "", "first_wave_duration_s", 6),
                [](const Sample& o) { return o.first_wave_duration; })
        .number(quantity("", "", "peak_transmitted_force_N", 6), // none: no T, or on the slab
                [](const Sample& o) { return o.peak_transmitted_force; })
        .add(text_column("", "first_wave_complete"),
             [](const Sample& o) { return Cell::flag(o.first_wave_complete); })
        .add(text_column("", "model_warning"), [](const Sample& o) { return Cell::flag(o.warned); })
        .add(text_column("", "extrapolated"),
             [](const Sample& o) { return Cell::flag(o.extrapolated); });
    report::Table t = cols.table({"samples", "", {}, {}, {}, show::csv}, r.outputs);
    report::Document doc;
    doc.add(std::move(t));
    return report::render(doc, ReportFormat::Csv);
}

} // namespace rockshed::report
