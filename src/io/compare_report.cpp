#include "rockshed/io/compare_report.hpp"

#include "report_table.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/io/json_writer.hpp"
#include "rockshed/io/output_file.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace rockshed::io {

using detail::check_format;
using detail::fixed;
using detail::ReportTable;

namespace {

bool is_2d(const Case& c) { return c.model.block.dimension == core::Dimension::Plane2D; }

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
        s.mass = {"m", std::nullopt, "kg", "[codes] block_mass: the case is 2D, its [block] mass is per metre"};
    } else {
        s.mass = {"m", c.model.mass, "kg", "[block] mass"};
    }
    s.impact_velocity = {"v", c.model.impact_velocity, "m/s", velocity_origin(c)};
    const double d = block_diameter(c);
    s.block_diameter = {"D", d, "m", c.shape.diameter > 0.0 ? "[block] diameter" : "[block] profile, widest point"};
    if (c.codes.block_radius)
        s.block_radius = {"R", c.codes.block_radius, "m", "[codes] block_radius"};
    else
        s.block_radius = {"R", 0.5 * d, "m", is_2d(c) ? "[block] half-width (2D case)" : "[block] diameter / 2"};
    if (c.model.thickness > 0.0)
        s.cushion_thickness = {"T", c.model.thickness, "m", "[cushion] thickness"};
    else
        s.cushion_thickness = {"T", std::nullopt, "m", "[cushion] thickness"};
    return s;
}

CompareReport build_compare_report(const Case& c, const core::ImpactResult& model) {
    CompareReport r;
    r.case_file = c.file;
    r.title = c.title;
    r.dimension = c.model.block.dimension;

    CompareRow m;
    m.keyword = "model";
    m.method = is_2d(c) ? "seed paper model (2D, per metre of depth)" : "seed paper model (3D axisymmetric)";
    m.evaluated = true;
    m.confidence = "analytical model";
    if (is_2d(c)) m.peak_force_per_m = model.summary.peak_force;
    else m.peak_force = model.summary.peak_force;
    m.penetration = model.summary.penetration_at_end;
    m.inputs = {{"m", c.model.mass, is_2d(c) ? "kg/m" : "kg", "[block] mass"},
                {"v", c.model.impact_velocity, "m/s", velocity_origin(c)},
                {"ρ", c.model.density, "kg/m³", "[cushion] density"},
                {"Vσ", c.model.wave_speed, "m/s",
                 c.wave_speed.kind == "regression"
                     ? fmt::format("regression on {} = {} % of {} in {}; 95 % prediction interval [{:.1f}, {:.1f}] m/s{}",
                                   c.wave_speed.predictor, c.wave_speed.predictor_value, c.wave_speed.material,
                                   c.wave_speed.data_file, c.wave_speed.prediction_low, c.wave_speed.prediction_high,
                                   c.wave_speed.extrapolated ? ", EXTRAPOLATED beyond the data range" : "")
                     : "[cushion] wave_speed"},
                {"T", c.model.thickness, "m", "[cushion] thickness"}};
    m.notes.push_back("first (main) wave only: no static bearing, no wave reflected from the base");
    m.notes.push_back("penetration: at the end of the first wave");
    if (!model.summary.first_wave_complete) m.notes.push_back("the run stopped before the end of the first wave");
    for (const auto& w : model.summary.warnings) m.notes.push_back(w);
    r.rows.push_back(m);

    for (const core::FormulaOutcome& o : core::evaluate_design_formulas(design_scenario(c), c.codes)) {
        const auto& entry = core::design_formula_entry(o.kind);
        CompareRow row;
        row.keyword = std::string(entry.keyword);
        row.method = std::string(entry.name);
        row.evaluated = o.evaluated;
        if (o.evaluated) row.peak_force = o.peak_force;
        if (o.evaluated) row.penetration = o.penetration;
        row.confidence = std::string(core::confidence_label(o.confidence));
        row.inputs = o.inputs;
        row.needs = o.needs;
        row.notes = o.notes;
        if (o.penetration) row.notes.push_back("penetration: the method's maximum penetration of the block");
        r.rows.push_back(row);
    }

    r.notes.push_back("The design formulas give the maximum impact force on the block, not the force on the slab "
                      "(measured slab/block ratios are about 1 to 2).");
    if (is_2d(c))
        r.notes.push_back("This case is 2D: the model's force is per metre of depth, the formulas' forces act on "
                          "a 3D block; they are listed side by side, not comparable number for number.");
    return r;
}

namespace {

// An input in the units an engineer reads (t, kN/m², kN/m³, °); SI stays in JSON/CSV.
std::string display(const core::DesignQuantity& q) {
    const double v = finite_or_throw(*q.value, "formula input");
    std::string shown;
    if (q.unit == "Pa") shown = fmt::format("{:g} kN/m²", units::to_kPa(v));
    else if (q.unit == "kg") shown = fmt::format("{:g} t", units::to_t(v));
    else if (q.unit == "kg/m") shown = fmt::format("{:g} t/m", units::to_t(v));
    else if (q.unit == "N/m³") shown = fmt::format("{:g} kN/m³", units::to_kN(v));
    else if (q.unit == "rad") shown = fmt::format("{:g}°", units::rad_to_deg(v));
    else if (q.unit == "-") shown = fmt::format("{:.4g}", v);
    else shown = fmt::format("{:.4g} {}", v, q.unit);
    return fmt::format("{} = {} ({})", q.symbol, shown, q.origin);
}

std::string si_input(const core::DesignQuantity& q) {
    return fmt::format("{}={} {} ({})", q.symbol, finite_or_throw(*q.value, "formula input"), q.unit, q.origin);
}

std::string force_cell(const CompareRow& row) {
    if (!row.evaluated) return "needs: " + fmt::format("{}", fmt::join(row.needs, ", "));
    if (row.peak_force_per_m) return fixed(units::to_kN(*row.peak_force_per_m), 1, "peak force") + " kN/m";
    return fixed(units::to_kN(*row.peak_force), 1, "peak force") + " kN";
}

std::string penetration_cell(const CompareRow& row) {
    return row.penetration ? fixed(*row.penetration, 3, "penetration") + " m" : "–";
}

std::string compare_text(const CompareReport& r, bool md) {
    std::string out;
    const std::string title = "Impact force on the block: the seed paper's model and the design formulas";
    out += md ? fmt::format("## {}\n\n", title) : fmt::format("{}\n", title);
    const std::string head = fmt::format("case: {}{}", r.case_file, r.title.empty() ? "" : " — " + r.title);
    out += md ? fmt::format("{}\n\n", head) : fmt::format("  {}\n\n", head);
    ReportTable t;
    t.header = {"method", "peak force", "penetration", "confidence"};
    for (const auto& row : r.rows) t.rows.push_back({row.method, force_cell(row), penetration_cell(row), row.confidence});
    out += md ? t.markdown() : t.text();
    out += md ? "\n### Inputs used\n\n" : "\nInputs used\n";
    for (const auto& row : r.rows) {
        if (!row.evaluated) continue;
        out += md ? fmt::format("- **{}** ({})\n", row.method, row.confidence)
                  : fmt::format("  {} ({})\n", row.method, row.confidence);
        for (const auto& q : row.inputs) out += md ? fmt::format("  - {}\n", display(q)) : fmt::format("    {}\n", display(q));
        for (const auto& n : row.notes) out += md ? fmt::format("  - note: {}\n", n) : fmt::format("    note: {}\n", n);
    }
    out += md ? "\n### Notes\n\n" : "\nNotes\n";
    for (const auto& n : r.notes) out += md ? fmt::format("- {}\n", n) : fmt::format("  - {}\n", n);
    for (const auto& row : r.rows)
        if (!row.evaluated)
            out += md ? fmt::format("- {} not run: needs {}\n", row.method, fmt::join(row.needs, ", "))
                      : fmt::format("  - {} not run: needs {}\n", row.method, fmt::join(row.needs, ", "));
    return out;
}

std::string compare_csv(const CompareReport& r) {
    ReportTable t;
    t.header = {"method", "keyword", "evaluated", "peak_force_N", "peak_force_N_per_m", "penetration_m", "confidence",
                "needs", "inputs"};
    auto num = [](const std::optional<double>& x) {
        return x ? fmt::format("{}", finite_or_throw(*x, "compare value")) : std::string();
    };
    for (const auto& row : r.rows) {
        std::vector<std::string> inputs;
        for (const auto& q : row.inputs) inputs.push_back(si_input(q));
        t.rows.push_back({row.method, row.keyword, row.evaluated ? "true" : "false", num(row.peak_force),
                          num(row.peak_force_per_m), num(row.penetration), row.confidence,
                          fmt::format("{}", fmt::join(row.needs, "; ")), fmt::format("{}", fmt::join(inputs, "; "))});
    }
    return t.csv();
}

std::string compare_json(const CompareReport& r) {
    JsonWriter j;
    j.begin_object()
        .field("case_file", r.case_file)
        .field("title", r.title)
        .field("dimension", r.dimension == core::Dimension::Plane2D ? "2d" : "3d")
        .key("methods")
        .begin_array();
    for (const auto& row : r.rows) {
        j.begin_object().field("method", row.method).field("keyword", row.keyword).field("evaluated", row.evaluated);
        // peak_force_N is a force on a 3D block; a 2D model's force per metre goes to its own key.
        j.key("peak_force_N");
        row.peak_force ? j.value(*row.peak_force) : j.null();
        if (row.peak_force_per_m) j.field("peak_force_N_per_m", *row.peak_force_per_m);
        j.key("penetration_m");
        row.penetration ? j.value(*row.penetration) : j.null();
        j.field("confidence", row.confidence).key("inputs").begin_array();
        for (const auto& q : row.inputs)
            j.begin_object()
                .field("symbol", q.symbol)
                .field("value", *q.value)
                .field("unit", q.unit)
                .field("origin", q.origin)
                .end_object();
        j.end_array().string_array("needs", row.needs).string_array("notes", row.notes).end_object();
    }
    j.end_array().string_array("notes", r.notes).end_object();
    return j.str();
}

} // namespace

std::string format_compare_report(const CompareReport& report, const std::string& format) {
    check_format(format);
    if (format == "json") return compare_json(report);
    if (format == "csv") return compare_csv(report);
    return compare_text(report, format == "markdown");
}

} // namespace rockshed::io
