#include "rockshed/io/compare_report.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/io/report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace rockshed::io {

namespace {

bool is_2d(const Case& c) {
    return c.model.block.dimension == core::Dimension::Plane2D;
}

double block_diameter(const Case& c) {
    // A user profile has no diameter key: its widest point is the wall above it.
    return c.shape.diameter > 0.0 ? c.shape.diameter : 2.0 * c.model.block.profile.max_radius();
}

std::string velocity_origin(const Case& c) {
    return c.fall_height ? "[impact] height, v = √(2 g H)" : "[impact] velocity";
}

} // namespace

core::DesignScenario design_scenario(const Case& c) {
    core::DesignScenario s;
    s.g = c.model.g;
    if (c.codes.block_mass) {
        s.mass = {"m", c.codes.block_mass, "kg", "[codes] block_mass"};
    } else if (is_2d(c)) {
        s.mass = {"m", std::nullopt, "kg",
                  "[codes] block_mass: the case is 2D, its [block] mass is per metre"};
    } else {
        s.mass = {"m", c.model.mass, "kg", "[block] mass"};
    }
    s.impact_velocity = {"v", c.model.impact_velocity, "m/s", velocity_origin(c)};
    const double d = block_diameter(c);
    s.block_diameter = {
        "D", d, "m", c.shape.diameter > 0.0 ? "[block] diameter" : "[block] profile, widest point"};
    if (c.codes.block_radius)
        s.block_radius = {"R", c.codes.block_radius, "m", "[codes] block_radius"};
    else
        s.block_radius = {"R", 0.5 * d, "m",
                          is_2d(c) ? "[block] half-width (2D case)" : "[block] diameter / 2"};
    if (c.model.thickness > 0.0)
        s.cushion_thickness = {"T", c.model.thickness, "m", "[cushion] thickness"};
    else
        s.cushion_thickness = {"T", std::nullopt, "m", "[cushion] thickness"};
    return s;
}

namespace {

/// The comparison with the model's row from its result, or refused (`model` null).
CompareReport build_report(const Case& c, const core::ImpactResult* model,
                           const std::string& refusal) {
    CompareReport r;
    r.case_file = c.file;
    r.title = c.title;
    r.dimension = c.model.block.dimension;

    CompareRow m;
    m.keyword = "model";
    m.method = is_2d(c) ? "seed paper model (2D, per metre of depth)"
                        : "seed paper model (3D axisymmetric)";
    m.evaluated = model != nullptr;
    m.refused = refusal;
    m.confidence = "analytical model";
    if (model != nullptr && is_2d(c))
        m.peak_force_per_m = model->summary.peak_force;
    else if (model != nullptr)
        m.peak_force = model->summary.peak_force;
    if (model != nullptr)
        m.penetration = model->summary.penetration_at_end;
    m.inputs = {
        {"m", c.model.mass, is_2d(c) ? "kg/m" : "kg", "[block] mass"},
        {"v", c.model.impact_velocity, "m/s", velocity_origin(c)},
        {"ρ", c.model.density, "kg/m³", "[cushion] density"},
        {"Vσ", c.model.wave_speed, "m/s",
         c.wave_speed.kind == "regression"
             ? fmt::format(
                   "regression on {} = {} % of {} in {}; 95 % prediction interval [{}, {}] m/s{}",
                   c.wave_speed.predictor, format_exact(c.wave_speed.predictor_value, "predictor"),
                   c.wave_speed.material, c.wave_speed.data_file,
                   format_number(c.wave_speed.prediction_low, 1, "prediction low"),
                   format_number(c.wave_speed.prediction_high, 1, "prediction high"),
                   c.wave_speed.extrapolated ? ", EXTRAPOLATED beyond the data range" : "")
             : "[cushion] wave_speed"},
        {"T", c.model.thickness, "m", "[cushion] thickness"}};
    m.notes.push_back("first (main) wave only: no static bearing, no wave reflected from the base");
    m.notes.push_back("penetration: at the end of the first wave");
    if (model != nullptr && !model->summary.first_wave_complete)
        m.notes.push_back("the run stopped before the end of the first wave");
    if (model != nullptr)
        for (const auto& w : model->summary.warnings)
            m.notes.push_back(w);
    r.rows.push_back(m);

    for (const core::FormulaOutcome& o :
         core::evaluate_design_formulas(design_scenario(c), c.codes)) {
        const auto& entry = core::design_formula_entry(o.kind);
        CompareRow row;
        row.keyword = std::string(entry.keyword);
        row.method = std::string(entry.name);
        row.evaluated = o.evaluated;
        if (o.evaluated)
            row.peak_force = o.peak_force;
        if (o.evaluated)
            row.penetration = o.penetration;
        row.confidence = std::string(core::confidence_label(o.confidence));
        row.inputs = o.inputs;
        row.needs = o.needs;
        row.notes = o.notes;
        if (o.penetration)
            row.notes.push_back("penetration: the method's maximum penetration of the block");
        r.rows.push_back(row);
    }

    r.notes.push_back(
        "The design formulas give the maximum impact force on the block, not the force on the slab "
        "(measured slab/block ratios are about 1 to 2).");
    if (is_2d(c))
        r.notes.push_back(
            "This case is 2D: the model's force is per metre of depth, the formulas' forces act on "
            "a 3D block; they are listed side by side, not comparable number for number.");
    return r;
}

} // namespace

CompareReport build_compare_report(const Case& c, const core::ImpactResult& model) {
    return build_report(c, &model, "");
}

CompareReport build_compare_report_model_refused(const Case& c, const std::string& why) {
    return build_report(c, nullptr, why);
}

namespace {

using report::Cell;
using report::quantity;
using report::text_column;
namespace show = report::show;

// An input in the units an engineer reads (t, kN/m², kN/m³, °); SI stays in JSON/CSV.
std::string display_value(const core::DesignQuantity& q) {
    if (!q.value)
        return "missing";
    const double v = *q.value;
    const std::string what = "formula input " + q.symbol;
    if (q.unit == "Pa")
        return format_number(units::to_kPa(v), Precision::significant(6), what) + " kN/m²";
    if (q.unit == "kg")
        return format_number(units::to_t(v), Precision::significant(6), what) + " t";
    if (q.unit == "kg/m")
        return format_number(units::to_t(v), Precision::significant(6), what) + " t/m";
    if (q.unit == "N/m³")
        return format_number(units::to_kN(v), Precision::significant(6), what) + " kN/m³";
    if (q.unit == "rad")
        return format_number(units::rad_to_deg(v), Precision::significant(6), what) + "°";
    if (q.unit == "-")
        return format_number(v, Precision::significant(4), what);
    return format_number(v, Precision::significant(4), what) + " " + q.unit;
}

std::string si_input(const core::DesignQuantity& q) {
    const std::string v = q.value ? format_exact(*q.value, "formula input " + q.symbol) : "missing";
    return fmt::format("{}={} {} ({})", q.symbol, v, q.unit, q.origin);
}

report::Table inputs_table(const CompareRow& row) {
    report::Table t{"",
                    "",
                    {text_column("symbol", "symbol"),
                     {"value", "", "value", Precision::significant(6), nullptr, show::json, true},
                     text_column("unit", "unit", show::json),
                     text_column("value", "", show::human),
                     text_column("origin", "origin")}};
    for (const auto& q : row.inputs)
        t.add_row({Cell::text(q.symbol), Cell::number(q.value), Cell::text(q.unit),
                   Cell::text(display_value(q)), Cell::text(q.origin)});
    return t;
}

report::Table methods_table(const CompareReport& r) {
    report::Column force = quantity("peak force", "kN", "peak_force_N", 1, units::to_kN);
    force.null_if_absent = true;
    report::Column penetration = quantity("penetration", "m", "penetration_m", 3);
    penetration.null_if_absent = true;
    report::Table t{
        "methods",
        "Methods",
        {text_column("method", "method"), text_column("keyword", "keyword", show::machine),
         text_column("evaluated", "evaluated", show::machine), force,
         // A 2D model's force per metre has its own key: peak_force_N is on a 3D block.
         quantity("peak force", "kN/m", "peak_force_N_per_m", 1, units::to_kN), penetration,
         text_column("confidence", "confidence"), text_column("needs", "needs", show::csv),
         text_column("inputs", "inputs", show::csv),
         text_column("inputs", "inputs", show::human | show::json),
         text_column("needs", "needs", show::json),
         text_column("notes", "notes", show::all & ~show::csv)},
        {},
        report::StatusColumn{"status", "status", "status_reason", ""}};
    for (const auto& row : r.rows) {
        std::vector<std::string> inputs;
        for (const auto& q : row.inputs)
            inputs.push_back(si_input(q));
        report::Status status;
        if (!row.refused.empty())
            status = {report::Outcome::Refused, row.refused};
        else if (!row.evaluated)
            status = {report::Outcome::NotRun,
                      fmt::format("needs: {}", fmt::join(row.needs, ", "))};
        t.add_row({Cell::text(row.method), Cell::text(row.keyword), Cell::flag(row.evaluated),
                   Cell::number(row.peak_force), Cell::number(row.peak_force_per_m),
                   Cell::number(row.penetration), Cell::text(row.confidence),
                   Cell::text(fmt::format("{}", fmt::join(row.needs, "; "))),
                   Cell::text(fmt::format("{}", fmt::join(inputs, "; "))),
                   Cell::nested(inputs_table(row)),
                   Cell::nested(report::List{"", "", row.needs, show::json}),
                   Cell::nested(report::List{"", "", row.notes, show::all})},
                  status);
    }
    return t;
}

} // namespace

report::Document compare_document(const CompareReport& r) {
    report::Document doc;
    doc.title = "Impact force on the block: the seed paper's model and the design formulas";
    doc.meta = {fmt::format("case: {}{}", r.case_file, r.title.empty() ? "" : " — " + r.title)};
    report::Record head{"", {}, show::json};
    head.add(text_column("", "case_file"), Cell::text(r.case_file))
        .add(text_column("", "title"), Cell::text(r.title))
        .add(text_column("", "dimension"), Cell::text(dimension_keyword(r.dimension)));
    doc.add(head);
    doc.add(methods_table(r));
    doc.add(report::notes_list(r.notes));
    return doc;
}

std::string format_compare_report(const CompareReport& report, ReportFormat format) {
    return report::render(compare_document(report), format);
}

} // namespace rockshed::io
