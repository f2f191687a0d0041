#include "rockshed/report/wave_speed_report.hpp"

#include "rockshed/files/file_name.hpp"
#include "rockshed/report/column_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace rockshed::report {

namespace {

using report::Cell;
using report::quantity;
using report::text_column;
namespace show = report::show;

std::string pct(double x) {
    return format_number(x, 1, "density measure");
}
std::string speed(double x) {
    return format_number(x, 1, "wave speed");
}

// The line's parameters, as the fit report and the table of fits give them, over a
// column table (or its part) whose rows are fits.
template <class Columns> void add_fit_columns(Columns& cols, report::Show range_shown) {
    using F = core::LinearFit;
    auto integer = [](std::size_t n) { return Cell::integer(static_cast<long long>(n)); };
    cols.add(text_column("points", "n"), [integer](const F& f) { return integer(f.n); })
        .number(quantity("intercept", "m/s", "intercept_m_s", 2),
                [](const F& f) { return f.intercept; })
        .number(quantity("slope", "m/s per %", "slope_m_s_per_percent", 4),
                [](const F& f) { return f.slope; })
        .number(quantity("R²", "", "r2", 4), [](const F& f) { return f.r2; })
        .number(quantity("residual SE", "m/s", "residual_se_m_s", 2),
                [](const F& f) { return f.residual_se; })
        .add(text_column("degrees of freedom", "degrees_of_freedom", range_shown),
             [integer](const F& f) { return integer(f.degrees_of_freedom()); })
        .number(
            quantity("lowest in the data", "%", "predictor_min_percent", 1, nullptr, range_shown),
            [](const F& f) { return f.x_min; })
        .number(
            quantity("highest in the data", "%", "predictor_max_percent", 1, nullptr, range_shown),
            [](const F& f) { return f.x_max; });
}

// A row of the points' table: a point of the fit (its index) or the query (--at).
struct PointLine {
    std::size_t index = 0;
    const core::LinePrediction* query = nullptr;
};

report::Table points_table(const WaveSpeedFitReport& r) {
    using L = PointLine;
    using Q = core::LinePrediction;
    const std::string p(input::keyword(r.points.predictor));
    const auto& f = r.fit;
    const auto& points = r.points;
    report::ColumnTable<L> cols;
    auto point = cols.over<std::size_t>([](const L& l) { return l.query ? nullptr : &l.index; });
    auto query = cols.over<Q>([](const L& l) { return l.query; });
    cols.text(text_column("kind", "kind", show::csv),
              [](const L& l) { return l.query ? "query" : "point"; })
        .text(text_column("specimen", "specimen", show::machine),
              [&points](const L& l) { return l.query ? "" : points.specimens[l.index]; });
    point
        .add(text_column("specimen", "", show::human),
             [&points](std::size_t i) {
                 const std::string& specimen = points.specimens[i];
                 return Cell::text(specimen.empty() ? fmt::format("line {}", points.lines[i])
                                                    : specimen);
             })
        .add(text_column("line", "line", show::json),
             [&points](std::size_t i) { return Cell::integer(points.lines[i]); });
    cols.text(text_column("material", "material", show::csv),
              [&points](const L&) { return points.material; })
        .text(text_column("predictor", "predictor", show::csv), [p](const L&) { return p; })
        .number(quantity(p, "%", "predictor_percent", 1),
                [&f](const L& l) { return l.query ? l.query->x : f.x[l.index]; });
    point.number(quantity("Vσ measured", "m/s", "wave_speed_m_s", 1),
                 [&f](std::size_t i) { return f.y[i]; });
    cols.number(quantity("Vσ fitted", "m/s", "fitted_m_s", 1),
                [&f](const L& l) { return l.query ? l.query->value : f.fitted[l.index]; });
    point.number(quantity("residual", "m/s", "residual_m_s", 1),
                 [&f](std::size_t i) { return f.residuals[i]; });
    query
        .number(quantity("prediction low", "m/s", "prediction_low_m_s", 1, nullptr, show::csv),
                [](const Q& q) { return q.low; })
        .number(quantity("prediction high", "m/s", "prediction_high_m_s", 1, nullptr, show::csv),
                [](const Q& q) { return q.high; })
        .add(text_column("extrapolated", "extrapolated", show::csv),
             [](const Q& q) { return Cell::flag(q.extrapolated); });
    std::vector<L> lines(f.n);
    for (std::size_t i = 0; i < f.n; ++i)
        lines[i].index = i;
    report::Table t = cols.table({"points", "Points and residuals", {}}, lines);
    if (r.prediction) // CSV: a last row "query" carries the prediction
        t.add_row(cols.cells(L{0, &*r.prediction}), {}, show::csv);
    return t;
}

void add_prediction(report::Document& doc, const WaveSpeedFitReport& r,
                    std::vector<std::string>& warnings) {
    const auto& q = *r.prediction;
    const std::string p(input::keyword(r.points.predictor));
    report::Record fields{"", {}, show::json};
    fields.add(quantity("", "", "query_percent", 1), Cell::number(q.x))
        .add(quantity("", "", "wave_speed_m_s", 1), Cell::number(q.value))
        .add(quantity("", "", "prediction_low_m_s", 1), Cell::number(q.low))
        .add(quantity("", "", "prediction_high_m_s", 1), Cell::number(q.high))
        .add(quantity("", "", "confidence", 2), Cell::number(q.confidence))
        .add(quantity("", "", "t_quantile", 3), Cell::number(q.t_quantile))
        .add(text_column("", "extrapolated"), Cell::flag(q.extrapolated));
    doc.add(fields);
    doc.add(report::Paragraph{fmt::format(
        "At {} = {} %: Vσ = {} m/s, {} % prediction interval [{}, {}] m/s (Student t = {}, {} "
        "degrees "
        "of freedom)",
        p, pct(q.x), speed(q.value), format_number(100.0 * q.confidence, 0, "confidence"),
        speed(q.low), speed(q.high), format_number(q.t_quantile, 3, "t quantile"),
        r.fit.degrees_of_freedom())});
    const std::string range = fmt::format("[{}, {}] %", pct(r.fit.x_min), pct(r.fit.x_max));
    if (q.extrapolated)
        warnings.push_back(fmt::format(
            "{} = {} % is outside the data range {}: the line is EXTRAPOLATED (allowed by "
            "--allow-extrapolation); the interval assumes the line holds there",
            p, pct(q.x), range));
    else
        doc.add(report::Paragraph{fmt::format("{} is within the data range {}", p, range)});
}

} // namespace

report::Document wave_speed_fit_document(const WaveSpeedFitReport& r) {
    const std::string p(input::keyword(r.points.predictor));
    const auto& f = r.fit;
    report::Document doc;
    doc.title = "Wave-speed regression of Vσ on " +
                std::string(input::describe(r.points.predictor)) +
                " (seed paper Sect. 5.3, Fig. 17)";
    doc.meta = {"data: " + r.points.file,
                fmt::format("material: {} ({} points)", r.points.material, f.n)};
    report::Record head{"", {}, show::json};
    head.add(text_column("", "data_file"), Cell::text(r.points.file))
        .add(text_column("", "material"), Cell::text(r.points.material))
        .add(text_column("", "predictor"), Cell::text(p));
    doc.add(head);
    doc.add(report::Paragraph{fmt::format("line: Vσ = {} + {} · {}  [m/s, {} in %]",
                                          format_number(f.intercept, 2, "intercept"),
                                          format_number(f.slope, 4, "slope"), p, p)});
    report::ColumnTable<core::LinearFit> fit_table;
    add_fit_columns(fit_table, show::all);
    report::Record fit = fit_table.record("Fit", f);
    fit.fields[6].column.label = p + " " + fit.fields[6].column.label;
    fit.fields[7].column.label = p + " " + fit.fields[7].column.label;
    doc.add(fit);
    doc.add(points_table(r));
    std::vector<std::string> warnings;
    if (const auto why = input::weak_fit_reason(f, r.points.predictor))
        warnings.push_back(fmt::format(
            "the fit is weak: {}; a prediction's 95 % interval is then about the scatter of the "
            "data, and a case using this line should be checked at both ends of it",
            *why));
    if (r.prediction)
        add_prediction(doc, r, warnings);
    if (!warnings.empty())
        doc.add(report::warnings_list(std::move(warnings)));
    return doc;
}

std::string format_wave_speed_fit(const WaveSpeedFitReport& report, ReportFormat format) {
    return report::render(wave_speed_fit_document(report), format);
}

PredictorTable build_predictor_table(const input::DataTable& table) {
    PredictorTable out;
    out.file = files::printable(table.file());
    const std::size_t mat = table.column(std::string(input::material_column));
    const std::size_t dr = table.column(std::string(column_name(input::DensityPredictor::Dr)));
    const std::size_t dc = table.column(std::string(column_name(input::DensityPredictor::Dc)));
    const std::size_t v = table.column(std::string(input::wave_speed_column));
    const std::size_t vmod = table.column(std::string(input::modified_wave_speed_column));
    const bool has_specimen = table.has_column(std::string(input::specimen_column));
    for (std::size_t r = 0; r < table.size(); ++r) {
        PredictorTableRow row;
        row.specimen = has_specimen
                           ? table.text(r, table.column(std::string(input::specimen_column)))
                           : fmt::format("line {}", table.line(r));
        row.material = table.text(r, mat);
        row.dr = table.number(r, dr);
        row.dc = table.number(r, dc);
        row.measured = table.number(r, v);
        row.modified = table.number(r, vmod);
        out.rows.push_back(row);
    }
    for (const std::string& m : materials(table)) {
        for (input::DensityPredictor p :
             {input::DensityPredictor::Dr, input::DensityPredictor::Dc}) {
            PredictorFitSummary s;
            const input::WaveSpeedPoints pts = select_points(table, m, p);
            s.material = pts.material;
            s.predictor = p;
            s.fit = input::fit_points(pts);
            double sum2 = 0.0;
            std::size_t count = 0;
            for (auto& row : out.rows) {
                if (row.material != pts.material)
                    continue;
                const double fitted = s.fit.at(p == input::DensityPredictor::Dr ? row.dr : row.dc);
                (p == input::DensityPredictor::Dr ? row.fitted_dr : row.fitted_dc) = fitted;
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

report::Table fits_table(const PredictorTable& t) {
    using S = PredictorFitSummary;
    report::ColumnTable<S> cols;
    cols.text(text_column("material", "material"), [](const S& s) { return s.material; })
        .text(text_column("predictor", "predictor"),
              [](const S& s) { return std::string(keyword(s.predictor)); });
    auto fit = cols.over<core::LinearFit>([](const S& s) { return &s.fit; });
    add_fit_columns(fit, show::json);
    cols.number(quantity("RMS vs Vσmod", "m/s", "rms_error_vs_modified_m_s", 2),
                [](const S& s) { return s.rms_error; })
        .number(quantity("max abs error vs Vσmod", "m/s", "max_abs_error_vs_modified_m_s", 2),
                [](const S& s) { return s.max_abs_error; });
    return cols.table(
        {"fits", "Lines per material and predictor", {}, {}, {}, show::human | show::json}, t.fits);
}

report::Table tests_table(const PredictorTable& t) {
    using R = PredictorTableRow;
    report::ColumnTable<R> cols;
    cols.text(text_column("test", "specimen"), [](const R& r) { return r.specimen; })
        .text(text_column("material", "material"), [](const R& r) { return r.material; })
        .number(quantity("Dr", "%", "Dr_percent", 1), [](const R& r) { return r.dr; })
        .number(quantity("Dc", "%", "Dc_percent", 1), [](const R& r) { return r.dc; })
        .number(quantity("Vσ measured", "m/s", "wave_speed_m_s", 1),
                [](const R& r) { return r.measured; })
        .number(quantity("Vσmod paper", "m/s", "modified_wave_speed_m_s", 1),
                [](const R& r) { return r.modified; })
        .number(quantity("fitted by Dr", "m/s", "fitted_by_Dr_m_s", 1),
                [](const R& r) { return r.fitted_dr; })
        .number(quantity("fitted by Dc", "m/s", "fitted_by_Dc_m_s", 1),
                [](const R& r) { return r.fitted_dc; })
        .number(quantity("Dr − mod", "m/s", "", 1, nullptr, show::human),
                [](const R& r) { return r.fitted_dr - r.modified; })
        .number(quantity("Dc − mod", "m/s", "", 1, nullptr, show::human),
                [](const R& r) { return r.fitted_dc - r.modified; });
    return cols.table({"tests", "Tests", {}}, t.rows);
}

} // namespace

report::Document predictor_table_document(const PredictorTable& t) {
    report::Document doc;
    doc.title = "How each density measure reproduces the paper's modified Vσ (seed paper Table 2)";
    doc.meta = {"data: " + t.file + "; lines fitted per material to the measured Vσ"};
    doc.add(report::Record{"", {{text_column("", "data_file"), Cell::text(t.file)}}, show::json});
    doc.add(fits_table(t));
    doc.add(tests_table(t));
    doc.add(report::Paragraph{
        "Vσmod is printed in whole m/s (±0.5 m/s of rounding); Dr and Dc to 0.1 %."});
    return doc;
}

std::string format_predictor_table(const PredictorTable& table, ReportFormat format) {
    return report::render(predictor_table_document(table), format);
}

} // namespace rockshed::report
