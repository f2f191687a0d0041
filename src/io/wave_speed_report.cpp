#include "rockshed/io/wave_speed_report.hpp"

#include "report_table.hpp"
#include "rockshed/io/json_writer.hpp"
#include "rockshed/io/output_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rockshed::io {

using detail::check_format;
using detail::fixed;
using detail::ReportTable;

namespace {

std::string pct(double x) { return fixed(x, 1, "density"); }
std::string speed(double x) { return fixed(x, 1, "wave speed"); }
// CSV cells in SI: shortest round-trip representation, finite only.
std::string si(double x) { return fmt::format("{}", finite_or_throw(x, "CSV value")); }

ReportTable residual_table(const WaveSpeedFitReport& r) {
    const std::string p(keyword(r.points.predictor));
    ReportTable t;
    t.header = {"specimen", p + " [%]", "Vσ measured [m/s]", "Vσ fitted [m/s]", "residual [m/s]"};
    for (std::size_t i = 0; i < r.fit.n; ++i)
        t.rows.push_back({r.points.specimens[i].empty() ? fmt::format("line {}", r.points.lines[i]) : r.points.specimens[i],
                          pct(r.fit.x[i]), speed(r.fit.y[i]), speed(r.fit.fitted[i]), speed(r.fit.residuals[i])});
    return t;
}

std::string prediction_sentence(const WaveSpeedFitReport& r, bool markdown) {
    const auto& q = *r.prediction;
    const std::string p(keyword(r.points.predictor));
    std::string s = fmt::format("At {} = {} %: Vσ = {} m/s, {:.0f} % prediction interval [{}, {}] m/s "
                                "(Student t = {}, {} degrees of freedom)\n",
                                p, pct(q.x), speed(q.value), 100.0 * q.confidence, speed(q.low), speed(q.high),
                                fixed(q.t_quantile, 3, "t quantile"), r.fit.degrees_of_freedom());
    if (q.extrapolated)
        s += fmt::format("WARNING: {} = {} % is outside the data range [{}, {}] %: the line is EXTRAPOLATED "
                         "(allowed by --allow-extrapolation); the interval assumes the line holds there\n",
                         p, pct(q.x), pct(r.fit.x_min), pct(r.fit.x_max));
    else
        s += fmt::format("{} is within the data range [{}, {}] %\n", p, pct(r.fit.x_min), pct(r.fit.x_max));
    if (markdown) s.insert(s.find('\n'), "\n"); // two paragraphs, not one
    return s;
}

std::string fit_text(const WaveSpeedFitReport& r, bool markdown) {
    const std::string p(keyword(r.points.predictor));
    const auto& f = r.fit;
    std::string out;
    const std::string title = "Wave-speed regression of Vσ on " + std::string(describe(r.points.predictor)) +
                              " (seed paper Sect. 5.3, Fig. 17)";
    out += markdown ? fmt::format("## {}\n\n", title) : fmt::format("{}\n", title);
    const std::vector<std::pair<std::string, std::string>> lines{
        {"data", r.points.file},
        {"material", fmt::format("{} ({} points)", r.points.material, f.n)},
        {"line", fmt::format("Vσ = {} + {} · {}  [m/s, {} in %]", fixed(f.intercept, 2, "intercept"),
                             fixed(f.slope, 4, "slope"), p, p)},
        {"R²", fixed(f.r2, 4, "R2")},
        {"residual SE", fmt::format("{} m/s ({} degrees of freedom)", fixed(f.residual_se, 2, "residual SE"),
                                    f.degrees_of_freedom())},
        {"data range", fmt::format("{} = {} to {} %", p, pct(f.x_min), pct(f.x_max))},
    };
    for (const auto& [k, v] : lines) out += markdown ? fmt::format("- {}: {}\n", k, v) : fmt::format("  {:<12} {}\n", k, v);
    out += "\n";
    const ReportTable t = residual_table(r);
    out += markdown ? t.markdown() : t.text();
    if (r.prediction) {
        out += "\n";
        out += prediction_sentence(r, markdown);
    }
    return out;
}

std::string fit_csv(const WaveSpeedFitReport& r) {
    // One row per point; with --at a last row "query" carries the prediction.
    ReportTable t;
    t.header = {"kind", "specimen", "material", "predictor", "predictor_percent", "wave_speed_m_s",
                "fitted_m_s", "residual_m_s", "prediction_low_m_s", "prediction_high_m_s", "extrapolated"};
    const std::string p(keyword(r.points.predictor));
    for (std::size_t i = 0; i < r.fit.n; ++i)
        t.rows.push_back({"point", r.points.specimens[i], r.points.material, p, si(r.fit.x[i]), si(r.fit.y[i]),
                          si(r.fit.fitted[i]), si(r.fit.residuals[i]), "", "", ""});
    if (r.prediction) {
        const auto& q = *r.prediction;
        t.rows.push_back({"query", "", r.points.material, p, si(q.x), "", si(q.value), "", si(q.low), si(q.high),
                          q.extrapolated ? "true" : "false"});
    }
    return t.csv();
}

void fit_json_body(JsonWriter& j, const PredictorFitSummary* summary, const core::LinearFit& f) {
    j.field("n", f.n)
        .field("intercept_m_s", f.intercept)
        .field("slope_m_s_per_percent", f.slope)
        .field("r2", f.r2)
        .field("residual_se_m_s", f.residual_se)
        .field("degrees_of_freedom", f.degrees_of_freedom())
        .field("predictor_min_percent", f.x_min)
        .field("predictor_max_percent", f.x_max);
    if (summary)
        j.field("rms_error_vs_modified_m_s", summary->rms_error)
            .field("max_abs_error_vs_modified_m_s", summary->max_abs_error);
}

std::string fit_json(const WaveSpeedFitReport& r) {
    JsonWriter j;
    j.begin_object()
        .field("data_file", r.points.file)
        .field("material", r.points.material)
        .field("predictor", std::string(keyword(r.points.predictor)));
    fit_json_body(j, nullptr, r.fit);
    j.key("points").begin_array();
    for (std::size_t i = 0; i < r.fit.n; ++i)
        j.begin_object()
            .field("specimen", r.points.specimens[i])
            .field("line", r.points.lines[i])
            .field("predictor_percent", r.fit.x[i])
            .field("wave_speed_m_s", r.fit.y[i])
            .field("fitted_m_s", r.fit.fitted[i])
            .field("residual_m_s", r.fit.residuals[i])
            .end_object();
    j.end_array();
    if (r.prediction) {
        const auto& q = *r.prediction;
        j.field("query_percent", q.x)
            .field("wave_speed_m_s", q.value)
            .field("prediction_low_m_s", q.low)
            .field("prediction_high_m_s", q.high)
            .field("confidence", q.confidence)
            .field("t_quantile", q.t_quantile)
            .field("extrapolated", q.extrapolated);
    }
    j.end_object();
    return j.str();
}

} // namespace

std::string format_wave_speed_fit(const WaveSpeedFitReport& report, const std::string& format) {
    check_format(format);
    if (format == "json") return fit_json(report);
    if (format == "csv") return fit_csv(report);
    return fit_text(report, format == "markdown");
}

PredictorTable build_predictor_table(const DataTable& table) {
    PredictorTable out;
    out.file = table.file();
    const std::size_t mat = table.column(std::string(material_column));
    const std::size_t dr = table.column(std::string(column_name(DensityPredictor::Dr)));
    const std::size_t dc = table.column(std::string(column_name(DensityPredictor::Dc)));
    const std::size_t v = table.column(std::string(wave_speed_column));
    const std::size_t vmod = table.column(std::string(modified_wave_speed_column));
    const bool has_specimen = table.has_column(std::string(specimen_column));
    for (std::size_t r = 0; r < table.size(); ++r) {
        PredictorTableRow row;
        row.specimen = has_specimen ? table.text(r, table.column(std::string(specimen_column)))
                                    : fmt::format("line {}", table.line(r));
        row.material = table.text(r, mat);
        row.dr = table.number(r, dr);
        row.dc = table.number(r, dc);
        row.measured = table.number(r, v);
        row.modified = table.number(r, vmod);
        out.rows.push_back(row);
    }
    for (const std::string& m : materials(table)) {
        for (DensityPredictor p : {DensityPredictor::Dr, DensityPredictor::Dc}) {
            PredictorFitSummary s;
            const WaveSpeedPoints pts = select_points(table, m, p);
            s.material = pts.material;
            s.predictor = p;
            s.fit = fit_points(pts);
            double sum2 = 0.0;
            std::size_t count = 0;
            for (auto& row : out.rows) {
                if (row.material != pts.material) continue;
                const double fitted = s.fit.at(p == DensityPredictor::Dr ? row.dr : row.dc);
                (p == DensityPredictor::Dr ? row.fitted_dr : row.fitted_dc) = fitted;
                const double err = fitted - row.modified;
                sum2 += err * err;
                s.max_abs_error = std::max(s.max_abs_error, std::fabs(err));
                ++count;
            }
            s.rms_error = std::sqrt(sum2 / static_cast<double>(count));
            out.fits.push_back(s);
        }
    }
    return out;
}

namespace {

ReportTable predictor_rows(const PredictorTable& t) {
    ReportTable r;
    r.header = {"test", "material", "Dr [%]", "Dc [%]", "Vσ measured [m/s]", "Vσmod paper [m/s]",
                "fitted by Dr [m/s]", "fitted by Dc [m/s]", "Dr − mod [m/s]", "Dc − mod [m/s]"};
    for (const auto& row : t.rows)
        r.rows.push_back({row.specimen, row.material, pct(row.dr), pct(row.dc), speed(row.measured),
                          speed(row.modified), speed(row.fitted_dr), speed(row.fitted_dc),
                          speed(row.fitted_dr - row.modified), speed(row.fitted_dc - row.modified)});
    return r;
}

ReportTable summary_rows(const PredictorTable& t) {
    ReportTable r;
    r.header = {"material", "predictor", "n", "intercept [m/s]", "slope [m/s per %]", "R²", "residual SE [m/s]",
                "RMS vs Vσmod [m/s]", "max abs error vs Vσmod [m/s]"};
    for (const auto& s : t.fits)
        r.rows.push_back({s.material, std::string(keyword(s.predictor)), fmt::format("{}", s.fit.n),
                          fixed(s.fit.intercept, 2, "intercept"), fixed(s.fit.slope, 4, "slope"),
                          fixed(s.fit.r2, 4, "R2"), fixed(s.fit.residual_se, 2, "residual SE"),
                          fixed(s.rms_error, 2, "RMS error"), fixed(s.max_abs_error, 2, "max error")});
    return r;
}

std::string predictor_text(const PredictorTable& t, bool markdown) {
    std::string out;
    const std::string title = "How each density measure reproduces the paper's modified Vσ (seed paper Table 2)";
    out += markdown ? fmt::format("## {}\n\n", title) : fmt::format("{}\n", title);
    out += markdown ? fmt::format("Data: `{}`. Lines fitted per material to the measured Vσ.\n\n", t.file)
                    : fmt::format("  data: {}; lines fitted per material to the measured Vσ\n\n", t.file);
    const ReportTable rows = predictor_rows(t), summary = summary_rows(t);
    out += markdown ? rows.markdown() : rows.text();
    out += "\n";
    out += markdown ? summary.markdown() : summary.text();
    const std::string note = "Vσmod is printed in whole m/s (±0.5 m/s of rounding); Dr and Dc to 0.1 %.";
    out += "\n" + (markdown ? note : "  " + note) + "\n";
    return out;
}

std::string predictor_csv(const PredictorTable& t) {
    ReportTable r;
    r.header = {"specimen", "material", "Dr_percent", "Dc_percent", "wave_speed_m_s", "modified_wave_speed_m_s",
                "fitted_by_Dr_m_s", "fitted_by_Dc_m_s"};
    for (const auto& row : t.rows)
        r.rows.push_back({row.specimen, row.material, si(row.dr), si(row.dc), si(row.measured), si(row.modified),
                          si(row.fitted_dr), si(row.fitted_dc)});
    return r.csv();
}

std::string predictor_json(const PredictorTable& t) {
    JsonWriter j;
    j.begin_object().field("data_file", t.file).key("fits").begin_array();
    for (const auto& s : t.fits) {
        j.begin_object().field("material", s.material).field("predictor", std::string(keyword(s.predictor)));
        fit_json_body(j, &s, s.fit);
        j.end_object();
    }
    j.end_array().key("tests").begin_array();
    for (const auto& row : t.rows)
        j.begin_object()
            .field("specimen", row.specimen)
            .field("material", row.material)
            .field("Dr_percent", row.dr)
            .field("Dc_percent", row.dc)
            .field("wave_speed_m_s", row.measured)
            .field("modified_wave_speed_m_s", row.modified)
            .field("fitted_by_Dr_m_s", row.fitted_dr)
            .field("fitted_by_Dc_m_s", row.fitted_dc)
            .end_object();
    j.end_array().end_object();
    return j.str();
}

} // namespace

std::string format_predictor_table(const PredictorTable& table, const std::string& format) {
    check_format(format);
    if (format == "json") return predictor_json(table);
    if (format == "csv") return predictor_csv(table);
    return predictor_text(table, format == "markdown");
}

} // namespace rockshed::io
