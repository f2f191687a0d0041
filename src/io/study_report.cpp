// The parameter studies (batch, Monte Carlo) mapped to report documents.
#include "rockshed/io/study_report.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/io/report.hpp"
#include "rockshed/io/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace rockshed::io {

namespace {

using studies::BatchRow;
namespace u = units;
namespace show = report::show;
using report::Cell;
using report::quantity;
using report::text_column;

const char* model_line =
    "seed paper Sect. 5.1: sigma = rho*Vsigma*v, F = sigma*A'(S); first (main) wave only";

// ---------------------------------------------------------------- batch

// The result columns of the batch's text and CSV (keys of impact_results), with
// short labels.
struct ShortColumn {
    const char* key;
    const char* label;
};
constexpr ShortColumn batch_columns[] = {
    {"peak_force_N", "peak force"},         {"time_to_peak_s", "time to peak"},
    {"penetration_at_peak_m", "S at peak"}, {"max_penetration_m", "max penetration"},
    {"first_wave_duration_s", "duration"},  {"impulse_Ns", "impulse"},
    {"impact_velocity_m_s", "v0"},
};

std::size_t failures(const std::vector<BatchRow>& rows) {
    return static_cast<std::size_t>(
        std::count_if(rows.begin(), rows.end(), [](const BatchRow& r) { return !r.ok(); }));
}

// The display unit of a result over all rows that ran: one unit, or "kN | kN/m" when
// 2D and 3D rows are mixed.
std::string column_unit(const std::vector<BatchRow>& rows, std::size_t field) {
    std::vector<std::string> seen;
    for (const auto& r : rows) {
        if (!r.ok())
            continue;
        const std::string unit =
            impact_results(*r.summary, r.dimension()).fields[field].column.unit;
        if (std::find(seen.begin(), seen.end(), unit) == seen.end())
            seen.push_back(unit);
    }
    std::string out;
    for (const auto& s : seen)
        out += (out.empty() ? "" : " | ") + s;
    return out;
}

report::Table sweep_table(const BatchRow& r) {
    report::Table t{"",
                    "",
                    {text_column("parameter", "parameter"), quantity("value", "", "value", 3),
                     text_column("unit", "unit")}};
    for (const auto& pv : r.varied) {
        const auto& e = core::study_parameter_entry(pv.parameter);
        t.add_row({Cell::text(std::string(e.keyword)), Cell::number(pv.value / e.si_per_case_unit),
                   Cell::text(std::string(e.case_unit))});
    }
    return t;
}

// JSON: every result of impact_results after the status; text and CSV: the short
// columns, then whether the first wave ended and the count of warnings, then the status.
report::Table batch_table(const std::vector<BatchRow>& rows) {
    const report::Record layout = impact_results(core::ImpactSummary{}, core::Dimension::Plane2D);
    report::Table t{"rows",
                    "",
                    {},
                    {},
                    report::StatusColumn{"status", "status", "error", layout.fields[0].column.key}};
    auto col = [&](report::Column c) { t.columns.push_back(std::move(c)); };
    col(text_column("#", "row"));
    col(text_column("case", "case"));
    col(text_column("title", "title", show::json));
    col(text_column("varied", "", show::human));
    col(text_column("dim", "dimension"));
    col(text_column("per metre of depth", "per_metre_depth", show::json));
    for (int k = 1; k <= 2; ++k)
        for (const char* f : {"parameter", "value", "unit"}) {
            report::Column c = text_column("", fmt::format("sweep_{}_{}", k, f), show::csv);
            col(c);
        }
    col(text_column("sweep", "sweep", show::json));
    for (const report::Field& f : layout.fields) {
        report::Column c = f.column;
        c.show = show::json;
        col(c);
    }
    col(text_column("first wave complete", "first_wave_complete", show::json));
    col(text_column("warnings", "warnings", show::json));
    std::vector<std::size_t> short_fields;
    for (const auto& s : batch_columns) {
        const auto it = std::find_if(layout.fields.begin(), layout.fields.end(),
                                     [&](const report::Field& f) { return f.column.key == s.key; });
        short_fields.push_back(static_cast<std::size_t>(it - layout.fields.begin()));
        report::Column c = it->column;
        c.label = s.label;
        c.unit = column_unit(rows, short_fields.back());
        c.show = show::human | show::csv;
        col(c);
    }
    col(text_column("first wave complete", "first_wave_complete", show::human | show::csv));
    col(text_column("warnings", "warnings", show::human | show::csv));

    for (const auto& r : rows) {
        std::vector<Cell> cells{Cell::integer(static_cast<long long>(r.index)),
                                Cell::text(r.source ? r.source->name : std::string())};
        cells.push_back(r.readable() ? Cell::text(r.source->title) : Cell());
        cells.push_back(Cell::text(describe_point(r.varied)));
        cells.push_back(r.readable() ? Cell::text(dimension_keyword(r.dimension())) : Cell());
        cells.push_back(r.readable() ? Cell::flag(r.dimension() == core::Dimension::Plane2D)
                                     : Cell());
        for (std::size_t k = 0; k < 2; ++k) {
            if (k < r.varied.size()) {
                const auto& e = core::study_parameter_entry(r.varied[k].parameter);
                cells.push_back(Cell::text(std::string(e.keyword)));
                cells.push_back(Cell::number(r.varied[k].value / e.si_per_case_unit));
                cells.push_back(Cell::text(std::string(e.case_unit)));
            } else {
                cells.insert(cells.end(), 3, Cell());
            }
        }
        cells.push_back(Cell::nested(sweep_table(r)));
        const std::size_t results = layout.fields.size() + 2 + short_fields.size() + 2;
        if (!r.ok()) {
            cells.insert(cells.end(), results, Cell());
            t.add_row(std::move(cells), {report::Outcome::Failed, r.error});
            continue;
        }
        const report::Record values = impact_results(*r.summary, r.dimension());
        for (const report::Field& f : values.fields)
            cells.push_back(f.value);
        const Cell complete = Cell::flag(r.summary->first_wave_complete);
        cells.push_back(complete);
        cells.push_back(Cell::nested(report::List{"", "", r.summary->warnings, show::json}));
        for (const std::size_t k : short_fields)
            cells.push_back(values.fields[k].value);
        cells.push_back(complete);
        cells.push_back(Cell::integer(static_cast<long long>(r.summary->warnings.size())));
        t.add_row(std::move(cells));
    }
    return t;
}

// ---------------------------------------------------------------- Monte Carlo

struct Quantity {
    const char* key; ///< SI key
    const char* label;
    const core::SampleStatistics* stats;
    report::Conversion to_display;
    std::string unit;
    int decimals;
};

std::vector<Quantity> quantities(const core::MonteCarloResult& r, core::Dimension dim) {
    return {{"peak_force_N", "peak force", &r.peak_force, u::to_kN, force_unit(dim), 1},
            {"max_penetration_m", "penetration at the end of the wave", &r.penetration, nullptr,
             "m", 4},
            {"first_wave_duration_s", "first-wave duration", &r.first_wave_duration, u::to_ms, "ms",
             3}};
}

std::string percent_text(double p) {
    return format_significant(100.0 * p);
}

std::string method_line(const UncertaintyStudy& s) {
    const auto& integ = core::integrator_entry(s.solver.integrator);
    const std::string solver =
        s.solver.integrator == core::Integrator::Adaptive
            ? fmt::format("{} rtol = {}", integ.keyword, format_significant(s.solver.rtol))
            : fmt::format("{} dt = {} ms", integ.keyword,
                          format_significant(u::to_ms(s.solver.dt)));
    return fmt::format("{} samples, seed {}, {}; quantile intervals at {} % (order statistics)",
                       s.settings.samples, s.settings.seed, solver,
                       percent_text(s.settings.confidence));
}

report::Table inputs_table(const UncertaintyStudy& s) {
    report::Column mean = quantity("mean", "", "mean", 0);
    mean.precision = Precision::significant(6);
    report::Column std = mean;
    std.label = std.key = "std";
    report::Table t{
        "inputs",
        "Uncertain inputs (case units)",
        {text_column("input", "parameter"), text_column("distribution", "distribution"), mean, std},
        {},
        {},
        show::human | show::json};
    for (const auto& d : s.described)
        t.add_row({Cell::text(d.keyword), Cell::text(d.distribution), Cell::number(d.mean),
                   Cell::number(d.stddev)});
    return t;
}

report::Object results_object(const core::MonteCarloResult& r, core::Dimension dim) {
    report::Object results{"results", "", {}, show::json};
    for (const auto& q : quantities(r, dim)) {
        const auto& s = *q.stats;
        report::Record stats{"", {}, show::json};
        for (const auto& [key, v] : {std::pair{"mean", s.mean},
                                     {"mean_standard_error", s.mean_standard_error},
                                     {"std", s.stddev},
                                     {"std_standard_error", s.stddev_standard_error},
                                     {"min", s.min},
                                     {"max", s.max}})
            stats.add(quantity("", "", key, 3), Cell::number(v));
        report::Table quantiles{"quantiles",
                                "",
                                {quantity("", "", "probability", 3), quantity("", "", "value", 3),
                                 quantity("", "", "interval_low", 3),
                                 quantity("", "", "interval_high", 3)}};
        for (const auto& e : s.quantiles)
            quantiles.add_row({Cell::number(e.probability), Cell::number(e.value),
                               Cell::number(e.low), Cell::number(e.high)});
        results.parts.push_back(report::Object{q.key, "", {stats, quantiles}, show::json});
    }
    return results;
}

// For a reader: a row per statistic, a column per quantity, with the sampling error.
report::Table statistics_table(const core::MonteCarloResult& r, core::Dimension dim,
                               double confidence) {
    const auto qs = quantities(r, dim);
    report::Table t{"",         "Results (first wave)", {text_column("statistic", "")}, {}, {},
                    show::human};
    for (const auto& q : qs)
        t.columns.push_back(text_column(fmt::format("{} [{}]", q.label, q.unit), ""));
    auto row = [&](std::string label, auto cell) {
        std::vector<Cell> cells{Cell::text(std::move(label))};
        for (const auto& q : qs)
            cells.push_back(Cell::text(cell(q)));
        t.add_row(std::move(cells));
    };
    // One decimal more than a single run: the statistics resolve it.
    auto f = [](const Quantity& q, double v) {
        return format_number(q.to_display ? q.to_display(v) : v, q.decimals + 1, q.key);
    };
    row("mean ± standard error", [&](const Quantity& q) {
        return f(q, q.stats->mean) + " ± " + f(q, q.stats->mean_standard_error);
    });
    row("std ± standard error", [&](const Quantity& q) {
        return f(q, q.stats->stddev) + " ± " + f(q, q.stats->stddev_standard_error);
    });
    for (std::size_t k = 0; k < r.peak_force.quantiles.size(); ++k)
        row(fmt::format("{} % quantile [{} % interval]",
                        percent_text(r.peak_force.quantiles[k].probability),
                        percent_text(confidence)),
            [&](const Quantity& q) {
                const auto& e = q.stats->quantiles[k];
                return f(q, e.value) + " [" + f(q, e.low) + ", " + f(q, e.high) + "]";
            });
    row("min", [&](const Quantity& q) { return f(q, q.stats->min); });
    row("max", [&](const Quantity& q) { return f(q, q.stats->max); });
    return t;
}

report::Table statistics_csv(const core::MonteCarloResult& r, core::Dimension dim) {
    report::Table t{"", "", {text_column("", "quantity"), text_column("", "samples")},
                    {}, {}, show::csv};
    for (const char* k : {"mean", "mean_standard_error", "std", "std_standard_error", "min", "max"})
        t.columns.push_back(quantity("", "", k, 3));
    for (const auto& q : r.peak_force.quantiles)
        for (const char* suffix : {"", "_low", "_high"})
            t.columns.push_back(quantity("", "", "q" + percent_text(q.probability) + suffix, 3));
    for (const auto& q : quantities(r, dim)) {
        const auto& s = *q.stats;
        std::vector<Cell> cells{Cell::text(q.key), Cell::integer(static_cast<long long>(s.count))};
        for (double v :
             {s.mean, s.mean_standard_error, s.stddev, s.stddev_standard_error, s.min, s.max})
            cells.push_back(Cell::number(v));
        for (const auto& e : s.quantiles)
            for (double v : {e.value, e.low, e.high})
                cells.push_back(Cell::number(v));
        t.add_row(std::move(cells));
    }
    return t;
}

report::Record sample_counts(const core::MonteCarloResult& r) {
    const double draws = static_cast<double>(r.samples + r.rejected_draws);
    auto count = [](std::size_t n) { return Cell::integer(static_cast<long long>(n)); };
    report::Record rec{"Samples", {}, show::all};
    rec.add(text_column("draws outside an input's physical range, redrawn", "rejected_draws"),
            count(r.rejected_draws))
        .add(quantity("share of the draws redrawn", "%", "", 3, nullptr, show::human),
             Cell::number(100.0 * static_cast<double>(r.rejected_draws) / draws))
        .add(text_column("samples whose first wave did not end", "incomplete_waves"),
             count(r.incomplete_waves))
        .add(text_column("samples with a model warning (e.g. penetration beyond the cushion)",
                         "samples_with_warnings"),
             count(r.samples_with_warnings))
        .add(text_column("samples with the density measure outside the regression's data",
                         "extrapolated_predictor"),
             count(r.extrapolated_predictor))
        .add(text_column("fingerprint of all samples (FNV-1a, same for any thread count)",
                         "fingerprint"),
             Cell::text(fmt::format("{:016x}", r.fingerprint)));
    return rec;
}

const char* sampling_note =
    "sampling error: ± is the standard error (s/√n for the mean; delta method with the 4th moment "
    "for the std); "
    "quantile intervals are distribution-free, from the order statistics with exact binomial ranks";

} // namespace

report::Document batch_document(const std::vector<studies::BatchRow>& rows,
                                const std::string& version) {
    report::Document doc;
    doc.title =
        fmt::format("rockshed batch: {} row{}, {} failed (seed paper Sect. 5.1 model, first wave)",
                    rows.size(), rows.size() == 1 ? "" : "s", failures(rows));
    doc.meta = {"rockshed " + version, "2d rows are per metre of depth"};
    report::Record head{"", {}, show::json};
    head.add(text_column("", "rockshed_version"), Cell::text(version))
        .add(text_column("", "model"), Cell::text(model_line))
        .add(text_column("", "rows_total"), Cell::integer(static_cast<long long>(rows.size())))
        .add(text_column("", "rows_failed"), Cell::integer(static_cast<long long>(failures(rows))));
    doc.add(head);
    doc.add(batch_table(rows));
    return doc;
}

std::string batch_report(const std::vector<studies::BatchRow>& rows, ReportFormat format,
                         const std::string& version) {
    return report::render(batch_document(rows, version), format);
}

report::Document uncertainty_document(const Study& study, const core::MonteCarloResult& r,
                                      const std::string& version) {
    if (!study.uncertainty)
        throw std::invalid_argument(study.base.file + ": the case has no [uncertainty] table");
    const auto& s = *study.uncertainty;
    const Case& c = study.base;
    const core::Dimension dim = c.model.block.dimension;
    report::Document doc;
    doc.title = "Monte Carlo of the impact force (seed paper Sect. 5.1 model)";
    doc.meta = {"rockshed " + version, "case: " + c.file + (c.title.empty() ? "" : " — " + c.title),
                dimension_phrase(dim), method_line(s)};
    report::Record head{"", {}, show::json};
    head.add(text_column("", "rockshed_version"), Cell::text(version))
        .add(text_column("", "model"), Cell::text(model_line))
        .add(text_column("", "case"), Cell::text(c.file))
        .add(text_column("", "title"), Cell::text(c.title))
        .add(text_column("", "dimension"), Cell::text(dimension_keyword(dim)))
        .add(text_column("", "per_metre_depth"), Cell::flag(dim == core::Dimension::Plane2D))
        .add(text_column("", "samples"), Cell::integer(static_cast<long long>(r.samples)))
        .add(text_column("", "seed"), Cell::integer(static_cast<long long>(r.seed)))
        .add(quantity("", "", "confidence", 2), Cell::number(s.settings.confidence))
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
    doc.add(sample_counts(r));
    if (r.rejected_draws)
        doc.add(report::Paragraph{
            "the inputs are truncated distributions: draws outside an input's physical "
            "range were redrawn"});
    doc.add(report::warnings_list(c.warnings));
    doc.add(report::notes_list(
        {sampling_note, "first (main) wave only: no static bearing, no reflected wave"}));
    return doc;
}

std::string uncertainty_report(const Study& study, const core::MonteCarloResult& result,
                               ReportFormat format, const std::string& version) {
    return report::render(uncertainty_document(study, result, version), format);
}

} // namespace rockshed::io
