#include "rockshed/report/wave_speed_report.hpp"

#include "rockshed/files/file_name.hpp"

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

// The line's parameters, as the fit report and the table of fits give them.
std::vector<report::Column> fit_columns(report::Show range_shown) {
    return {text_column("points", "n"),
            quantity("intercept", "m/s", "intercept_m_s", 2),
            quantity("slope", "m/s per %", "slope_m_s_per_percent", 4),
            quantity("R²", "", "r2", 4),
            quantity("residual SE", "m/s", "residual_se_m_s", 2),
            text_column("degrees of freedom", "degrees_of_freedom", range_shown),
            quantity("lowest in the data", "%", "predictor_min_percent", 1, nullptr, range_shown),
            quantity("highest in the data", "%", "predictor_max_percent", 1, nullptr, range_shown)};
}

std::vector<Cell> fit_cells(const core::LinearFit& f) {
    return {Cell::integer(static_cast<long long>(f.n)),
            Cell::number(f.intercept),
            Cell::number(f.slope),
            Cell::number(f.r2),
            Cell::number(f.residual_se),
            Cell::integer(static_cast<long long>(f.degrees_of_freedom())),
            Cell::number(f.x_min),
            Cell::number(f.x_max)};
}

report::Table points_table(const WaveSpeedFitReport& r) {
    const std::string p(input::keyword(r.points.predictor));
    report::Table t{
        "points",
        "Points and residuals",
        {text_column("kind", "kind", show::csv), text_column("specimen", "specimen", show::machine),
         text_column("specimen", "", show::human), text_column("line", "line", show::json),
         text_column("material", "material", show::csv),
         text_column("predictor", "predictor", show::csv), quantity(p, "%", "predictor_percent", 1),
         quantity("Vσ measured", "m/s", "wave_speed_m_s", 1),
         quantity("Vσ fitted", "m/s", "fitted_m_s", 1),
         quantity("residual", "m/s", "residual_m_s", 1),
         quantity("prediction low", "m/s", "prediction_low_m_s", 1, nullptr, show::csv),
         quantity("prediction high", "m/s", "prediction_high_m_s", 1, nullptr, show::csv),
         text_column("extrapolated", "extrapolated", show::csv)}};
    const auto& f = r.fit;
    for (std::size_t i = 0; i < f.n; ++i) {
        const std::string& specimen = r.points.specimens[i];
        t.add_row(
            {Cell::text("point"),
             Cell::text(specimen),
             Cell::text(specimen.empty() ? fmt::format("line {}", r.points.lines[i]) : specimen),
             Cell::integer(r.points.lines[i]),
             Cell::text(r.points.material),
             Cell::text(p),
             Cell::number(f.x[i]),
             Cell::number(f.y[i]),
             Cell::number(f.fitted[i]),
             Cell::number(f.residuals[i]),
             {},
             {},
             {}});
    }
    if (r.prediction) { // CSV: a last row "query" carries the prediction
        const auto& q = *r.prediction;
        t.add_row({Cell::text("query"),
                   Cell::text(""),
                   {},
                   {},
                   Cell::text(r.points.material),
                   Cell::text(p),
                   Cell::number(q.x),
                   {},
                   Cell::number(q.value),
                   {},
                   Cell::number(q.low),
                   Cell::number(q.high),
                   Cell::flag(q.extrapolated)},
                  {}, show::csv);
    }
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
    report::Record fit{"Fit", {}, show::all};
    const auto columns = fit_columns(show::all);
    const auto cells = fit_cells(f);
    for (std::size_t k = 0; k < columns.size(); ++k)
        fit.add(columns[k], cells[k]);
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
    report::Table out{"fits",
                      "Lines per material and predictor",
                      {text_column("material", "material"), text_column("predictor", "predictor")},
                      {},
                      {},
                      show::human | show::json};
    for (const auto& c : fit_columns(show::json))
        out.columns.push_back(c);
    out.columns.push_back(quantity("RMS vs Vσmod", "m/s", "rms_error_vs_modified_m_s", 2));
    out.columns.push_back(
        quantity("max abs error vs Vσmod", "m/s", "max_abs_error_vs_modified_m_s", 2));
    for (const auto& s : t.fits) {
        std::vector<Cell> cells{Cell::text(s.material),
                                Cell::text(std::string(keyword(s.predictor)))};
        for (auto& c : fit_cells(s.fit))
            cells.push_back(std::move(c));
        cells.push_back(Cell::number(s.rms_error));
        cells.push_back(Cell::number(s.max_abs_error));
        out.add_row(std::move(cells));
    }
    return out;
}

report::Table tests_table(const PredictorTable& t) {
    report::Table out{"tests",
                      "Tests",
                      {text_column("test", "specimen"), text_column("material", "material"),
                       quantity("Dr", "%", "Dr_percent", 1), quantity("Dc", "%", "Dc_percent", 1),
                       quantity("Vσ measured", "m/s", "wave_speed_m_s", 1),
                       quantity("Vσmod paper", "m/s", "modified_wave_speed_m_s", 1),
                       quantity("fitted by Dr", "m/s", "fitted_by_Dr_m_s", 1),
                       quantity("fitted by Dc", "m/s", "fitted_by_Dc_m_s", 1),
                       quantity("Dr − mod", "m/s", "", 1, nullptr, show::human),
                       quantity("Dc − mod", "m/s", "", 1, nullptr, show::human)}};
    for (const auto& row : t.rows)
        out.add_row({Cell::text(row.specimen), Cell::text(row.material), Cell::number(row.dr),
                     Cell::number(row.dc), Cell::number(row.measured), Cell::number(row.modified),
                     Cell::number(row.fitted_dr), Cell::number(row.fitted_dc),
                     Cell::number(row.fitted_dr - row.modified),
                     Cell::number(row.fitted_dc - row.modified)});
    return out;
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
