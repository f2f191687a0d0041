// Reports of the parameter studies: the batch table and the Monte Carlo summary.
// Text and Markdown in engineering units (kN, ms); CSV and JSON in SI with
// unit-suffixed keys. Every number passes finite_or_throw: no NaN reaches a report.
#include "report_table.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/io/json_writer.hpp"
#include "rockshed/io/output_file.hpp"
#include "rockshed/io/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace rockshed::io {

namespace {

using detail::fixed;
namespace u = units;

const char* model_line =
    "seed paper Sect. 5.1: sigma = rho*Vsigma*v, F = sigma*A'(S); first (main) wave only";

// The columns of a batch row: impact_rows() keys, with short labels for the table.
struct Column {
    const char* key;
    const char* label;
};
constexpr Column batch_columns[] = {
    {"peak_force_N", "peak force"},         {"time_to_peak_s", "time to peak"},
    {"penetration_at_peak_m", "S at peak"}, {"max_penetration_m", "max penetration"},
    {"first_wave_duration_s", "duration"},  {"impulse_Ns", "impulse"},
    {"impact_velocity_m_s", "v0"},
};

std::map<std::string, ResultRow> rows_by_key(const BatchRow& r) {
    std::map<std::string, ResultRow> out;
    for (auto& row : impact_rows(*r.summary, r.dimension))
        out.emplace(row.key, row);
    return out;
}

std::string dim_keyword(core::Dimension d) {
    return d == core::Dimension::Plane2D ? "2d" : "3d";
}

std::string status(const BatchRow& r) {
    if (!r.ok())
        return "error: " + r.error;
    const std::size_t w = r.summary->warnings.size();
    if (w == 0)
        return r.summary->first_wave_complete ? "ok" : "ok (first wave incomplete)";
    return fmt::format("ok, {} warning{}", w, w == 1 ? "" : "s");
}

// The engineering unit of a column over all rows that ran: one unit, or "kN | kN/m"
// when 2D and 3D rows are mixed.
std::string column_unit(const std::vector<BatchRow>& rows, const char* key) {
    std::vector<std::string> units_seen;
    for (const auto& r : rows) {
        if (!r.ok())
            continue;
        const std::string unit = rows_by_key(r).at(key).eng_unit;
        if (std::find(units_seen.begin(), units_seen.end(), unit) == units_seen.end())
            units_seen.push_back(unit);
    }
    std::string out;
    for (const auto& s : units_seen)
        out += (out.empty() ? "" : " | ") + s;
    return out;
}

detail::ReportTable batch_table(const std::vector<BatchRow>& rows) {
    detail::ReportTable t;
    t.header = {"#", "case", "varied", "dim"};
    for (const auto& c : batch_columns) {
        const std::string unit = column_unit(rows, c.key);
        t.header.push_back(unit.empty() ? c.label : fmt::format("{} [{}]", c.label, unit));
    }
    t.header.push_back("status");
    for (const auto& r : rows) {
        std::vector<std::string> cells{std::to_string(r.index), r.case_file,
                                       describe_point(r.varied),
                                       r.study ? dim_keyword(r.dimension) : ""};
        if (r.ok()) {
            const auto by_key = rows_by_key(r);
            for (const auto& c : batch_columns) {
                const ResultRow& v = by_key.at(c.key);
                cells.push_back(fixed(v.eng_value, v.decimals, c.key));
            }
        } else {
            for (std::size_t i = 0; i < std::size(batch_columns); ++i)
                cells.emplace_back("");
        }
        cells.push_back(status(r));
        t.rows.push_back(std::move(cells));
    }
    return t;
}

std::size_t failures(const std::vector<BatchRow>& rows) {
    return static_cast<std::size_t>(
        std::count_if(rows.begin(), rows.end(), [](const BatchRow& r) { return !r.ok(); }));
}

std::string batch_csv(const std::vector<BatchRow>& rows) {
    detail::ReportTable t;
    t.header = {"row", "case", "dimension"};
    for (int k = 1; k <= 2; ++k)
        for (const char* f : {"parameter", "value", "unit"})
            t.header.push_back(fmt::format("sweep_{}_{}", k, f));
    for (const auto& c : batch_columns)
        t.header.emplace_back(c.key);
    for (const char* h : {"first_wave_complete", "warnings", "status", "error"})
        t.header.emplace_back(h);
    for (const auto& r : rows) {
        std::vector<std::string> cells{std::to_string(r.index), r.case_file,
                                       r.study ? dim_keyword(r.dimension) : ""};
        for (std::size_t k = 0; k < 2; ++k) {
            if (k < r.varied.size()) {
                const auto& e = core::study_parameter_entry(r.varied[k].parameter);
                cells.emplace_back(e.keyword);
                cells.push_back(fmt::format(
                    "{}", finite_or_throw(r.varied[k].value / e.si_per_case_unit, "sweep value")));
                cells.emplace_back(e.case_unit);
            } else {
                cells.insert(cells.end(), {"", "", ""});
            }
        }
        if (r.ok()) {
            const auto by_key = rows_by_key(r);
            for (const auto& c : batch_columns)
                cells.push_back(
                    fmt::format("{}", finite_or_throw(by_key.at(c.key).si_value, c.key)));
            cells.emplace_back(r.summary->first_wave_complete ? "true" : "false");
            cells.push_back(std::to_string(r.summary->warnings.size()));
            cells.emplace_back("ok");
            cells.emplace_back("");
        } else {
            for (std::size_t i = 0; i < std::size(batch_columns) + 2; ++i)
                cells.emplace_back("");
            cells.emplace_back("error");
            cells.push_back(r.error);
        }
        t.rows.push_back(std::move(cells));
    }
    return t.csv();
}

std::string batch_json(const std::vector<BatchRow>& rows, const std::string& version) {
    JsonWriter j;
    j.begin_object();
    j.field("rockshed_version", version);
    j.field("model", model_line);
    j.field("rows_total", rows.size());
    j.field("rows_failed", failures(rows));
    j.key("rows").begin_array();
    for (const auto& r : rows) {
        j.begin_object();
        j.field("row", r.index);
        j.field("case", r.case_file);
        if (r.study) {
            j.field("title", r.study->base.title);
            j.field("dimension", dim_keyword(r.dimension));
            j.field("per_metre_depth", r.dimension == core::Dimension::Plane2D);
        }
        j.key("sweep").begin_array();
        for (const auto& pv : r.varied) {
            const auto& e = core::study_parameter_entry(pv.parameter);
            j.begin_object();
            j.field("parameter", std::string(e.keyword));
            j.field("value", pv.value / e.si_per_case_unit);
            j.field("unit", std::string(e.case_unit));
            j.end_object();
        }
        j.end_array();
        j.field("status", r.ok() ? "ok" : "error");
        if (r.ok()) {
            for (const auto& row : impact_rows(*r.summary, r.dimension))
                j.field(row.key, row.si_value);
            j.field("first_wave_complete", r.summary->first_wave_complete);
            j.string_array("warnings", r.summary->warnings);
        } else {
            j.field("error", r.error);
        }
        j.end_object();
    }
    j.end_array();
    j.end_object();
    return j.str();
}

// ---------------------------------------------------------------- Monte Carlo

struct Quantity {
    const char* key; ///< SI key
    const char* label;
    const core::SampleStatistics* stats;
    double (*eng)(double);
    std::string unit;
    int decimals;
};

double identity(double x) {
    return x;
}
double kn(double x) {
    return u::to_kN(x);
}
double ms(double x) {
    return u::to_ms(x);
}

std::vector<Quantity> quantities(const core::MonteCarloResult& r, core::Dimension dim) {
    return {{"peak_force_N", "peak force", &r.peak_force, &kn, force_unit(dim), 1},
            {"max_penetration_m", "penetration at the end of the wave", &r.penetration, &identity,
             "m", 4},
            {"first_wave_duration_s", "first-wave duration", &r.first_wave_duration, &ms, "ms", 3}};
}

std::string percent(double p) {
    return fmt::format("{:g}", 100.0 * p);
}

std::string method_line(const UncertaintyStudy& s) {
    const auto& integ = core::integrator_entry(s.solver.integrator);
    const std::string solver =
        s.solver.integrator == core::Integrator::Adaptive
            ? fmt::format("{} rtol = {:g}", integ.keyword, s.solver.rtol)
            : fmt::format("{} dt = {:g} ms", integ.keyword, u::to_ms(s.solver.dt));
    return fmt::format("{} samples, seed {}, {}; quantile intervals at {} % (order statistics)",
                       s.settings.samples, s.settings.seed, solver, percent(s.settings.confidence));
}

std::vector<std::string> counts(const core::MonteCarloResult& r) {
    std::vector<std::string> out;
    const double draws = static_cast<double>(r.samples + r.rejected_draws);
    out.push_back(
        fmt::format("draws outside an input's physical range, redrawn: {} ({:.3f} % of draws){}",
                    r.rejected_draws, 100.0 * static_cast<double>(r.rejected_draws) / draws,
                    r.rejected_draws ? " — the inputs are truncated distributions" : ""));
    out.push_back(fmt::format("samples whose first wave did not end: {}", r.incomplete_waves));
    out.push_back(
        fmt::format("samples with a model warning (e.g. penetration beyond the cushion): {}",
                    r.samples_with_warnings));
    out.push_back(fmt::format("samples with the density measure outside the regression's data: {}",
                              r.extrapolated_predictor));
    out.push_back(fmt::format(
        "fingerprint of all samples (FNV-1a, same for any thread count): {:016x}", r.fingerprint));
    return out;
}

detail::ReportTable statistics_table(const core::MonteCarloResult& r, core::Dimension dim,
                                     double confidence) {
    const auto qs = quantities(r, dim);
    detail::ReportTable t;
    t.header = {"statistic"};
    for (const auto& q : qs)
        t.header.push_back(fmt::format("{} [{}]", q.label, q.unit));
    auto row = [&](std::string label, auto cell) {
        std::vector<std::string> cells{std::move(label)};
        for (const auto& q : qs)
            cells.push_back(cell(q));
        t.rows.push_back(std::move(cells));
    };
    auto f = [](const Quantity& q, double v) { return fixed(q.eng(v), q.decimals + 1, q.key); };
    row("mean ± standard error", [&](const Quantity& q) {
        return f(q, q.stats->mean) + " ± " + f(q, q.stats->mean_standard_error);
    });
    row("std ± standard error", [&](const Quantity& q) {
        return f(q, q.stats->stddev) + " ± " + f(q, q.stats->stddev_standard_error);
    });
    for (std::size_t k = 0; k < r.peak_force.quantiles.size(); ++k) {
        row(fmt::format("{} % quantile [{} % interval]",
                        percent(r.peak_force.quantiles[k].probability), percent(confidence)),
            [&](const Quantity& q) {
                const auto& e = q.stats->quantiles[k];
                return f(q, e.value) + " [" + f(q, e.low) + ", " + f(q, e.high) + "]";
            });
    }
    row("min", [&](const Quantity& q) { return f(q, q.stats->min); });
    row("max", [&](const Quantity& q) { return f(q, q.stats->max); });
    return t;
}

detail::ReportTable inputs_table(const UncertaintyStudy& s) {
    detail::ReportTable t;
    t.header = {"input", "distribution", "mean", "std"};
    for (const auto& d : s.described)
        t.rows.push_back({d.keyword, d.distribution,
                          d.mean ? fmt::format("{:g}", finite_or_throw(*d.mean, "mean")) : "",
                          d.stddev ? fmt::format("{:g}", finite_or_throw(*d.stddev, "std")) : ""});
    return t;
}

const char* sampling_note =
    "sampling error: ± is the standard error (s/√n for the mean; delta method with the 4th moment "
    "for the std); "
    "quantile intervals are distribution-free, from the order statistics with exact binomial ranks";

std::string mc_text(const Study& st, const core::MonteCarloResult& r, const std::string& version) {
    const auto& s = *st.uncertainty;
    const Case& c = st.base;
    std::string out = fmt::format(
        "rockshed {} — Monte Carlo of the impact force (seed paper Sect. 5.1 model)\n", version);
    out += fmt::format("case: {}{}\n{}\n", c.file, c.title.empty() ? "" : " — " + c.title,
                       dimension_phrase(c.model.block.dimension));
    out += fmt::format("{}\n\nUncertain inputs (case units)\n", method_line(s));
    out += inputs_table(s).text();
    out += "\nResults (first wave)\n";
    out += statistics_table(r, c.model.block.dimension, s.settings.confidence).text();
    out += "\nSamples\n";
    for (const auto& line : counts(r))
        out += "  " + line + "\n";
    out += fmt::format("\nNotes\n  - {}\n  - first (main) wave only: no static bearing, no "
                       "reflected wave (seed paper "
                       "Sect. 5.2.2)\n",
                       sampling_note);
    return out;
}

std::string mc_markdown(const Study& st, const core::MonteCarloResult& r,
                        const std::string& version) {
    const auto& s = *st.uncertainty;
    const Case& c = st.base;
    std::string out = fmt::format("## Monte Carlo of the impact force — {}\n\n",
                                  c.title.empty() ? c.file : c.title);
    out += fmt::format("rockshed {}, seed paper Sect. 5.1 model; case `{}`; {}; {}.\n\n", version,
                       c.file, dimension_phrase(c.model.block.dimension), method_line(s));
    out += inputs_table(s).markdown();
    out += "\n" + statistics_table(r, c.model.block.dimension, s.settings.confidence).markdown() +
           "\n";
    for (const auto& line : counts(r))
        out += "- " + line + "\n";
    out += fmt::format("- {}\n- first (main) wave only: no static bearing, no reflected wave (seed "
                       "paper Sect. 5.2.2)\n",
                       sampling_note);
    return out;
}

std::string q_key(double p) {
    return "q" + percent(p);
}

std::string mc_csv(const core::MonteCarloResult& r, core::Dimension dim) {
    detail::ReportTable t;
    t.header = {"quantity",           "samples", "mean", "mean_standard_error", "std",
                "std_standard_error", "min",     "max"};
    for (const auto& q : r.peak_force.quantiles)
        for (const char* suffix : {"", "_low", "_high"})
            t.header.push_back(q_key(q.probability) + suffix);
    for (const auto& q : quantities(r, dim)) {
        const auto& s = *q.stats;
        auto v = [&](double x) { return fmt::format("{}", finite_or_throw(x, q.key)); };
        std::vector<std::string> cells{
            q.key,       std::to_string(s.count),    v(s.mean), v(s.mean_standard_error),
            v(s.stddev), v(s.stddev_standard_error), v(s.min),  v(s.max)};
        for (const auto& e : s.quantiles)
            cells.insert(cells.end(), {v(e.value), v(e.low), v(e.high)});
        t.rows.push_back(std::move(cells));
    }
    return t.csv();
}

std::string mc_json(const Study& st, const core::MonteCarloResult& r, const std::string& version) {
    const auto& s = *st.uncertainty;
    const Case& c = st.base;
    const core::Dimension dim = c.model.block.dimension;
    JsonWriter j;
    j.begin_object();
    j.field("rockshed_version", version);
    j.field("model", model_line);
    j.field("case", c.file);
    j.field("title", c.title);
    j.field("dimension", dim_keyword(dim));
    j.field("per_metre_depth", dim == core::Dimension::Plane2D);
    j.field("samples", r.samples);
    j.field("seed", static_cast<long long>(r.seed));
    j.field("confidence", s.settings.confidence);
    j.field("integrator", std::string(core::integrator_entry(s.solver.integrator).keyword));
    if (s.solver.integrator == core::Integrator::Adaptive)
        j.field("rtol", s.solver.rtol);
    else
        j.field("dt_s", s.solver.dt);
    j.key("inputs").begin_array();
    for (const auto& d : s.described) {
        j.begin_object();
        j.field("parameter", d.keyword);
        j.field("distribution", d.distribution);
        if (d.mean)
            j.field("mean", *d.mean);
        if (d.stddev)
            j.field("std", *d.stddev);
        j.end_object();
    }
    j.end_array();
    j.key("results").begin_object();
    for (const auto& q : quantities(r, dim)) {
        const auto& st2 = *q.stats;
        j.key(q.key).begin_object();
        j.field("mean", st2.mean);
        j.field("mean_standard_error", st2.mean_standard_error);
        j.field("std", st2.stddev);
        j.field("std_standard_error", st2.stddev_standard_error);
        j.field("min", st2.min);
        j.field("max", st2.max);
        j.key("quantiles").begin_array();
        for (const auto& e : st2.quantiles) {
            j.begin_object();
            j.field("probability", e.probability);
            j.field("value", e.value);
            j.field("interval_low", e.low);
            j.field("interval_high", e.high);
            j.end_object();
        }
        j.end_array();
        j.end_object();
    }
    j.end_object();
    j.field("rejected_draws", r.rejected_draws);
    j.field("incomplete_waves", r.incomplete_waves);
    j.field("samples_with_warnings", r.samples_with_warnings);
    j.field("extrapolated_predictor", r.extrapolated_predictor);
    j.field("fingerprint", fmt::format("{:016x}", r.fingerprint));
    j.string_array("notes",
                   {sampling_note, "first (main) wave only: no static bearing, no reflected wave"});
    j.end_object();
    return j.str();
}

} // namespace

std::string batch_report(const std::vector<BatchRow>& rows, ReportFormat format,
                         const std::string& version) {
    switch (format) {
    case ReportFormat::Text: {
        std::string out = fmt::format(
            "rockshed {} — batch: {} row{}, {} failed (seed paper Sect. 5.1 model, first wave)\n",
            version, rows.size(), rows.size() == 1 ? "" : "s", failures(rows));
        out += "2d rows are per metre of depth.\n\n";
        return out + batch_table(rows).text();
    }
    case ReportFormat::Markdown: {
        std::string out = fmt::format(
            "## Batch — {} row{}, {} failed\n\nrockshed {}, seed paper Sect. 5.1 model, "
            "first (main) wave; 2d rows are per metre of depth.\n\n",
            rows.size(), rows.size() == 1 ? "" : "s", failures(rows), version);
        return out + batch_table(rows).markdown();
    }
    case ReportFormat::Csv:
        return batch_csv(rows);
    case ReportFormat::Json:
        return batch_json(rows, version);
    }
    throw std::logic_error("unknown report format");
}

std::string uncertainty_report(const Study& study, const core::MonteCarloResult& result,
                               ReportFormat format, const std::string& version) {
    if (!study.uncertainty)
        throw std::invalid_argument(study.base.file + ": the case has no [uncertainty] table");
    switch (format) {
    case ReportFormat::Text:
        return mc_text(study, result, version);
    case ReportFormat::Markdown:
        return mc_markdown(study, result, version);
    case ReportFormat::Csv:
        return mc_csv(result, study.base.model.block.dimension);
    case ReportFormat::Json:
        return mc_json(study, result, version);
    }
    throw std::logic_error("unknown report format");
}

} // namespace rockshed::io
