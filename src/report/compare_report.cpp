#include "rockshed/report/compare_report.hpp"

#include "rockshed/core/postures.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/input/design_scenario.hpp"
#include "rockshed/report/column_table.hpp"
#include "rockshed/report/finite_cushion_report.hpp"
#include "rockshed/report/report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <stdexcept>

namespace rockshed::report {

const std::vector<MethodConfidenceEntry>& method_confidence_table() {
    static const std::vector<MethodConfidenceEntry> table = {
        {MethodConfidence::Checked, core::confidence_label(core::Confidence::Checked)},
        {MethodConfidence::SourceNotChecked,
         core::confidence_label(core::Confidence::SourceNotChecked)},
        {MethodConfidence::AnalyticalModel, "analytical model"},
        {MethodConfidence::CalibratedModel, "analytical model, calibrated on the 2D DEM"}};
    return table;
}

std::string_view method_confidence_label(MethodConfidence c) {
    for (const auto& e : method_confidence_table())
        if (e.confidence == c)
            return e.label;
    throw std::logic_error("a method confidence without its label");
}

MethodConfidence method_confidence(core::Confidence c) {
    return c == core::Confidence::Checked ? MethodConfidence::Checked
                                          : MethodConfidence::SourceNotChecked;
}

namespace {

bool is_2d(const input::Case& c) {
    return c.impact_model.block.dimension == core::Dimension::Plane2D;
}

// "hemisphere: D = 1.533 m" — the equivalent shape for a reader.
std::string describe_posture_shape(const core::ShapeParameters& p) {
    const std::string d = format_number(p.diameter, 3, "posture diameter");
    if (p.kind == core::ShapeKind::Cone)
        return fmt::format("cone: D = {} m, apex angle {}°", d,
                           format_number(units::rad_to_deg(p.apex_angle), 2, "apex angle"));
    return fmt::format("{}: D = {} m", core::shape_entry(p.kind).keyword, d);
}

} // namespace

std::vector<PostureRow> posture_rows(const input::Case& c) {
    std::vector<PostureRow> rows;
    for (std::size_t i = 0; i < c.envelope->postures.size(); ++i) {
        const core::PostureOutcome& o = c.envelope->postures[i];
        const auto& e = core::posture_entry(o.posture);
        PostureRow row;
        row.keyword = std::string(e.keyword);
        row.name = std::string(e.name);
        row.equivalence = std::string(e.equivalence);
        row.parameters = o.shape;
        row.shape = describe_posture_shape(row.parameters);
        row.peak_force = o.first_wave.peak_force;
        row.penetration = o.first_wave.penetration_at_end;
        row.reaches_slab = o.reaches_slab();
        if (o.slab && o.slab->valid)
            row.transmitted_force = o.slab->peak_transmitted_force;
        if (o.finite) {
            row.finite_transmitted_force = o.finite->peak_transmitted_force;
            row.finite_regime = std::string(core::cushion_regime_entry(o.finite->regime).keyword);
        }
        row.governing = i == c.envelope->governing;
        rows.push_back(std::move(row));
    }
    return rows;
}

namespace {

// The finite cushion (docs/model.md): its block force, the design's F_f, and its load on
// the slab, two methods beside the paper's first wave and the transmitted-force model.
void add_finite_cushion_rows(CompareReport& r, const input::Case& c,
                             const core::ImpactResult* model,
                             const std::optional<core::FiniteCushionResult>& fc,
                             const std::vector<core::DesignQuantity>& inputs) {
    const bool bound = fc && fc->regime == core::CushionRegime::ReachesSlab;
    const std::string regime =
        fc ? fmt::format("regime {}{}", core::cushion_regime_entry(fc->regime).keyword,
                         bound ? " (a bound: the block reaches the slab)" : "")
           : "";
    for (const core::LoadTarget gives : {core::LoadTarget::Block, core::LoadTarget::Slab}) {
        const bool block = gives == core::LoadTarget::Block;
        CompareRow f;
        f.keyword = block ? "model-finite" : "model-finite-slab";
        f.method = block ? "finite-cushion model (block force)"
                         : "finite-cushion model (load on the slab)";
        f.gives = gives;
        f.confidence = MethodConfidence::AnalyticalModel; // its calibration: docs/model.md
        f.equation = "F_f = Z v + 2 N_u + R_s, Z = ρ Vσ A'(S), R_s = c_s ρ Vσ² ∫ A'/(T − s) ds";
        f.source = "docs/model.md, \"The finite cushion\" (seed paper Sect. 5.1 extended)";
        f.inputs = inputs;
        f.evaluated = fc.has_value();
        if (!model)
            f.needs.push_back("the model's first wave (the model refused the case)");
        else if (!fc)
            f.needs.push_back("T ([cushion] thickness)");
        if (fc) {
            const double force = block ? fc->peak_block_force : fc->peak_transmitted_force;
            if (is_2d(c))
                f.peak_force_per_m = force;
            else
                f.peak_force = force;
            if (block)
                f.penetration = fc->penetration;
            f.notes.push_back(regime);
            if (!block)
                f.notes.push_back(
                    fmt::format("F_t / F_f = {} (both of this model)",
                                format_number(fc->transmitted_to_block_ratio, 2, "ratio")));
            f.notes.insert(f.notes.end(), fc->warnings.begin(), fc->warnings.end());
        }
        r.rows.push_back(std::move(f));
    }
    if (fc)
        r.run_warnings.insert(r.run_warnings.end(), fc->warnings.begin(), fc->warnings.end());
}

// The inputs of the model's rows: the case's values with where each came from.
std::vector<core::DesignQuantity> model_inputs(const input::Case& c) {
    const input::WaveSpeedSource& w = c.wave_speed;
    const std::string regression =
        w.kind != input::WaveSpeedKind::Regression
            ? ""
            : fmt::format(
                  "regression on {} = {} % of {} in {}; 95 % prediction interval [{}, {}] m/s{}",
                  input::keyword(w.predictor),
                  w.predictor_origin == input::PredictorOrigin::Given
                      ? format_exact(w.predictor_value, "predictor")
                      : format_number(w.predictor_value, 1, "predictor") +
                            (w.predictor_origin == input::PredictorOrigin::MaxDryDensity
                                 ? " (ρ/ρ_max)"
                                 : " (from the void ratios)"),
                  w.material, w.data_file, format_number(w.prediction_low, 1, "prediction low"),
                  format_number(w.prediction_high, 1, "prediction high"),
                  w.extrapolated ? ", EXTRAPOLATED beyond the data range" : "");
    return {{"m", c.impact_model.mass, is_2d(c) ? "kg/m" : "kg", "[block] mass"},
            {"v", c.impact_model.impact_velocity, "m/s", input::velocity_origin(c)},
            {"ρ", c.impact_model.density, "kg/m³", "[cushion] density"},
            {"Vσ", c.impact_model.wave_speed, "m/s",
             regression.empty() ? "[cushion] wave_speed" : regression},
            {"T", c.impact_model.thickness, "m", "[cushion] thickness"}};
}

// The seed paper's model: its first wave, or why it refused the case.
CompareRow model_row(CompareReport& r, const input::Case& c, const studies::Comparison& methods) {
    const core::ImpactResult* model = methods.model ? &*methods.model : nullptr;
    CompareRow m;
    m.keyword = "model";
    m.method = is_2d(c) ? "seed paper model (2D, per metre of depth)"
                        : "seed paper model (3D axisymmetric)";
    m.evaluated = model != nullptr;
    m.refused = methods.refusal;
    m.confidence = MethodConfidence::AnalyticalModel;
    m.equation = "σ = ρ Vσ v, F = σ A'(S), M dv/dt = M g − F, dS/dt = v (SI)";
    m.source = "seed paper Sect. 5.1 (Fig. 10)";
    if (model != nullptr && is_2d(c))
        m.peak_force_per_m = model->summary.peak_force;
    else if (model != nullptr)
        m.peak_force = model->summary.peak_force;
    if (model != nullptr)
        m.penetration = model->summary.penetration_at_end;
    m.inputs = model_inputs(c);
    m.notes.push_back("first (main) wave only: no static bearing, no wave reflected from the base");
    m.notes.push_back("penetration: at the end of the first wave");
    if (c.envelope)
        m.notes.push_back(
            fmt::format("posture envelope: the governing posture (by {}), {} ({}); every "
                        "posture below",
                        core::posture_rule_name(c.envelope->rule),
                        core::posture_entry(c.envelope->governing_posture().posture).name,
                        describe_posture_shape(c.shape)));
    if (model != nullptr && !model->summary.first_wave_complete)
        m.notes.push_back("the run stopped before the end of the first wave");
    if (model != nullptr)
        for (const auto& w : model->summary.warnings) {
            m.notes.push_back(w);
            r.run_warnings.push_back(w);
        }
    return m;
}

// The load on the slab: the model's transmitted force (docs/model.md).
CompareRow slab_row(CompareReport& r, const input::Case& c, const studies::Comparison& methods,
                    const std::vector<core::DesignQuantity>& inputs) {
    const std::optional<core::TransmissionResult>& slab = methods.slab;
    CompareRow t;
    t.keyword = "model-slab";
    t.method = "transmitted-force model (load on the slab)";
    t.gives = core::LoadTarget::Slab;
    t.confidence = MethodConfidence::CalibratedModel;
    // core/transmitted_force.hpp: the block drives a wave column standing on a rigid slab.
    t.equation = "F_f = Z v + 2 N_u, N_d = F_f − N_u, F_t = 2 a (K ∗ N_d), N_u = φ(S) a (K ∗ "
                 "F_t/2); Z = ρ Vσ A'(S), K the travel kernel (mean T/(k_c Vσ)), a = exp(−T/λ), "
                 "φ the returning share (spread with depth, sd z tan β) (SI)";
    t.source = "docs/model.md \"The transmitted force\"; calibrated on the 2D DEM thickness "
               "study, docs/slab-load.md";
    t.inputs = inputs;
    t.evaluated = methods.model && slab && slab->valid;
    if (!methods.model)
        t.needs.push_back("the model's first wave (the model refused the case)");
    else if (!slab)
        t.needs.push_back("T ([cushion] thickness)");
    else if (!slab->valid)
        t.needs.push_back("a block that stays off the slab (its penetration reaches T)");
    if (t.evaluated) {
        if (is_2d(c))
            t.peak_force_per_m = slab->peak_transmitted_force;
        else
            t.peak_force = slab->peak_transmitted_force;
        t.notes.push_back(
            fmt::format("F_t / F_f = {} (first-wave peak)",
                        format_number(slab->transmitted_to_impact_ratio, 2, "ratio")));
    }
    if (slab) {
        t.notes.insert(t.notes.end(), slab->warnings.begin(), slab->warnings.end());
        r.run_warnings.insert(r.run_warnings.end(), slab->warnings.begin(), slab->warnings.end());
    }
    return t;
}

// A design formula of the table, as core::evaluate_design_formulas gave it.
CompareRow formula_row(const core::FormulaOutcome& o) {
    const auto& entry = core::design_formula_entry(o.kind);
    CompareRow row;
    row.keyword = std::string(entry.keyword);
    row.method = std::string(entry.name);
    row.evaluated = o.evaluated;
    if (o.evaluated)
        row.peak_force = o.peak_force;
    if (o.evaluated)
        row.penetration = o.penetration;
    row.confidence = method_confidence(o.confidence);
    row.gives = entry.gives;
    row.equation = std::string(entry.formula);
    row.source = std::string(entry.source);
    row.inputs = o.inputs;
    row.needs = o.needs;
    row.notes = o.notes;
    if (o.penetration)
        row.notes.push_back("penetration: the method's maximum penetration of the block");
    return row;
}

} // namespace

CompareReport build_compare_report(const input::Case& c, const studies::Comparison& methods) {
    CompareReport r;
    r.case_file = c.file;
    r.title = c.title;
    r.dimension = c.impact_model.block.dimension;
    r.warnings = c.warnings;
    for (std::string& w : posture_warnings(c)) // the postures that do not govern
        r.warnings.push_back(std::move(w));
    r.rows.push_back(model_row(r, c, methods));
    const std::vector<core::DesignQuantity> inputs = r.rows.front().inputs; // the model's rows'
    r.rows.push_back(slab_row(r, c, methods, inputs));
    add_finite_cushion_rows(r, c, methods.model ? &*methods.model : nullptr, methods.finite,
                            inputs);
    for (const core::FormulaOutcome& o : methods.formulas)
        r.rows.push_back(formula_row(o));
    if (c.impact_model.thickness > 0.0)
        r.thickness = c.impact_model.thickness;
    if (c.rock_density) {
        r.block_mass = c.impact_model.mass;
        r.rock_density = c.rock_density;
    }
    if (c.envelope) { // not size_from_mass, which has a rock density and no postures
        r.postures = posture_rows(c);
        r.posture_rule = std::string(core::posture_rule_name(c.envelope->rule));
    }
    if (methods.model)
        if (std::string n = slab_models_note(
                methods.slab, methods.finite, methods.model->summary.penetration_at_end,
                c.impact_model.thickness, c.impact_model.block.dimension);
            !n.empty())
            r.notes.push_back(std::move(n));
    r.notes.push_back(
        "The design formulas give the maximum impact force on the block, not the force on the slab "
        "(measured slab/block ratios are about 1 to 2); the transmitted-force model gives the load "
        "on the slab (column \"gives\"). ASTRA's static-equivalent slab force is not available "
        "(its rules were not at hand; what would be needed: "
        "docs/wave-speed-and-design-formulas.md, "
        "\"What the sources at hand do not give\").");
    if (is_2d(c))
        r.notes.push_back(
            "This case is 2D: the model's force is per metre of depth, the formulas' forces act on "
            "a 3D block; they are listed side by side, not comparable number for number.");
    // An input the case gave with a unit says so beside its origin: "[block] mass (given "5 t")".
    for (auto& row : r.rows)
        for (auto& q : row.inputs)
            for (const auto& g : c.given_with_units)
                if (q.origin == g.key || q.origin.rfind(g.key + ",", 0) == 0)
                    q.origin += fmt::format(" (given \"{}\")", g.text);
    if (methods.model) {
        r.wave_speed_ends = methods.wave_speed_ends;
        r.wave_speed_central = central_values(c.impact_model, methods.model->summary, methods.slab);
    }
    return r;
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
    using Q = core::DesignQuantity;
    report::ColumnTable<Q> cols;
    cols.text(text_column("symbol", "symbol"), [](const Q& q) { return q.symbol; })
        .number({"value", "", "value", Precision::significant(6), nullptr, show::json, true},
                [](const Q& q) { return q.value; })
        .text(text_column("unit", "unit", show::json), [](const Q& q) { return q.unit; })
        .text(text_column("value", "", show::human), display_value)
        .text(text_column("origin", "origin"), [](const Q& q) { return q.origin; });
    return cols.table({"", "", {}}, row.inputs);
}

// "a; b; c".
std::string joined(const std::vector<std::string>& items) {
    return fmt::format("{}", fmt::join(items, "; "));
}

// What became of a method: refused, not run (its missing inputs), or evaluated.
report::Status method_status(const CompareRow& row) {
    if (!row.refused.empty())
        return {report::Outcome::Refused, row.refused};
    if (!row.evaluated)
        return {report::Outcome::NotRun, fmt::format("needs: {}", fmt::join(row.needs, ", "))};
    return {};
}

report::Table methods_table(const CompareReport& r) {
    using M = CompareRow;
    report::Column force = quantity("peak force", "kN", "peak_force_N", 1, units::to_kN);
    force.null_if_absent = true;
    report::Column penetration = quantity("penetration", "m", "penetration_m", 3);
    penetration.null_if_absent = true;
    std::vector<std::string> case_warnings = r.warnings;
    for (std::string& w : penetration_warnings(r))
        case_warnings.push_back(std::move(w));
    report::ColumnTable<M> cols;
    cols.text(text_column("method", "method"), [](const M& m) { return m.method; })
        .text(text_column("gives", "gives"),
              [](const M& m) { return std::string(core::load_target_label(m.gives)); })
        .text(text_column("keyword", "keyword", show::machine),
              [](const M& m) { return m.keyword; })
        .add(text_column("evaluated", "evaluated", show::machine),
             [](const M& m) { return Cell::flag(m.evaluated); })
        .number(force, [](const M& m) { return m.peak_force; })
        // A 2D model's force per metre has its own key: peak_force_N is on a 3D block.
        .number(quantity("peak force", "kN/m", "peak_force_N_per_m", 1, units::to_kN),
                [](const M& m) { return m.peak_force_per_m; })
        .number(penetration, [](const M& m) { return m.penetration; })
        .text(text_column("confidence", "confidence"),
              [](const M& m) { return std::string(method_confidence_label(m.confidence)); })
        .text(text_column("needs", "needs", show::csv), [](const M& m) { return joined(m.needs); })
        .text(text_column("inputs", "inputs", show::csv),
              [](const M& m) {
                  std::vector<std::string> inputs;
                  for (const auto& q : m.inputs)
                      inputs.push_back(si_input(q));
                  return joined(inputs);
              })
        .add(text_column("inputs", "inputs", show::human | show::json),
             [](const M& m) { return Cell::nested(inputs_table(m)); })
        .add(text_column("needs", "needs", show::json),
             [](const M& m) {
                 return Cell::nested(report::List{"", "", m.needs, show::json});
             })
        .add(text_column("notes", "notes", show::all & ~show::csv),
             [](const M& m) {
                 return Cell::nested(report::List{"", "", m.notes, show::all});
             })
        // A spreadsheet keeps what the report's lists say: the method's notes and warnings,
        // and the case's warnings (the same on every row).
        .text(text_column("notes", "notes", show::csv), [](const M& m) { return joined(m.notes); })
        .text(text_column("case_warnings", "case_warnings", show::csv),
              [w = joined(case_warnings)](const M&) { return w; });
    return cols.table({"methods",
                       "Methods",
                       {},
                       {},
                       report::StatusColumn{"status", "status", "status_reason", ""}},
                      r.rows, method_status);
}

// Each method's equation and source (one row per method of the methods table).
report::Table formulas_table(const CompareReport& r) {
    using M = CompareRow;
    report::ColumnTable<M> cols;
    cols.text(text_column("method", "method"), [](const M& m) { return m.method; })
        .text(text_column("keyword", "keyword", show::json), [](const M& m) { return m.keyword; })
        .text(text_column("equation", "equation"), [](const M& m) { return m.equation; })
        .text(text_column("source", "source"), [](const M& m) { return m.source; });
    return cols.table({"formulas", "Equations and sources", {}, {}, {}, show::human | show::json},
                      r.rows);
}

} // namespace

report::Table postures_table(const std::vector<PostureRow>& postures, double block_mass,
                             double rock_density) {
    using P = PostureRow;
    report::Column ft =
        quantity("load on the slab F_t", "kN", "peak_transmitted_force_N", 1, units::to_kN);
    ft.null_if_absent = true;
    report::ColumnTable<P> cols;
    cols.text(text_column("posture", "posture"), [](const P& p) { return p.name; })
        .text(text_column("equivalent shape", "shape"), [](const P& p) { return p.shape; })
        .text(text_column("", "shape_keyword", show::json),
              [](const P& p) { return std::string(core::shape_entry(p.parameters.kind).keyword); })
        .number(quantity("", "", "diameter_m", 4, nullptr, show::json),
                [](const P& p) { return p.parameters.diameter; })
        .number(quantity("peak force F_f", "kN", "peak_force_N", 1, units::to_kN),
                [](const P& p) { return p.peak_force; })
        .number(ft, [](const P& p) { return p.transmitted_force; })
        .number(quantity("penetration", "m", "penetration_m", 3),
                [](const P& p) { return p.penetration; })
        .add(text_column("reaches slab", "reaches_slab"),
             [](const P& p) { return Cell::flag(p.reaches_slab); });
    if (std::any_of(postures.begin(), postures.end(),
                    [](const P& p) { return p.finite_transmitted_force.has_value(); })) {
        report::Column fft = quantity("finite cushion F_t", "kN",
                                      "peak_transmitted_force_finite_cushion_N", 1, units::to_kN);
        fft.null_if_absent = true;
        cols.number(fft, [](const P& p) { return p.finite_transmitted_force; })
            .text(text_column("finite cushion regime", "regime_finite_cushion"),
                  [](const P& p) { return p.finite_regime; });
    }
    cols.add(text_column("governing", "governing"),
             [](const P& p) { return Cell::flag(p.governing); });
    return cols.table({"postures",
                       fmt::format("Block postures: a natural block of M = {} t, ρ_rock = {} kg/m³ "
                                   "(the model on each equivalent shape, docs/model.md)",
                                   format_significant(units::to_t(block_mass), 4),
                                   format_significant(rock_density, 4)),
                       {},
                       {},
                       {},
                       show::human | show::json},
                      postures);
}

namespace {

// "governing: flat face, 21 000 kN; range 5 900 – 21 000 kN (× 3.5 between postures)".
report::Record posture_range(const CompareReport& r) {
    const auto [lo, hi] =
        std::minmax_element(r.postures.begin(), r.postures.end(), [](const auto& a, const auto& b) {
            return a.peak_force < b.peak_force;
        });
    const auto gov = std::find_if(r.postures.begin(), r.postures.end(),
                                  [](const auto& p) { return p.governing; });
    report::Column ft = quantity("governing load on the slab F_t, transmitted-force model", "kN",
                                 "governing_transmitted_force_N", 1, units::to_kN);
    ft.null_if_absent = true;
    report::Record rec{"Range over the postures", {}, show::human | show::json};
    rec.add(text_column("governing posture", "governing_posture"), Cell::text(gov->name))
        .add(text_column("governing posture chosen by", "governing_posture_rule"),
             Cell::text(r.posture_rule))
        .add(ft, gov->transmitted_force ? Cell::number(*gov->transmitted_force) : Cell());
    if (gov->finite_transmitted_force)
        rec.add(quantity("governing load on the slab F_t, finite cushion", "kN",
                         "governing_transmitted_force_finite_cushion_N", 1, units::to_kN),
                Cell::number(*gov->finite_transmitted_force));
    rec.add(quantity("governing peak force F_f", "kN", "governing_peak_force_N", 1, units::to_kN),
            Cell::number(gov->peak_force))
        .add(quantity("largest peak force F_f", "kN", "largest_peak_force_N", 1, units::to_kN),
             Cell::number(hi->peak_force))
        .add(quantity("smallest peak force F_f", "kN", "smallest_peak_force_N", 1, units::to_kN),
             Cell::number(lo->peak_force))
        .add(quantity("ratio largest / smallest F_f", "", "posture_force_ratio", 2),
             Cell::number(hi->peak_force / lo->peak_force));
    return rec;
}

} // namespace

std::vector<std::string> penetration_warnings(const CompareReport& r) {
    std::vector<std::string> out;
    if (!r.thickness)
        return out;
    for (const auto& row : r.rows)
        if (row.evaluated && row.penetration && *row.penetration > *r.thickness)
            out.push_back(fmt::format(
                "{}: penetration {} m exceeds the cushion thickness T = {} m: the block reaches "
                "the slab, outside what the method covers",
                row.method, format_number(*row.penetration, 3, "penetration"),
                format_number(*r.thickness, 3, "thickness")));
    for (const auto& p : r.postures)
        if (p.penetration > *r.thickness)
            out.push_back(fmt::format(
                "seed paper model, posture {}: penetration {} m exceeds the cushion thickness T = "
                "{} m: the block reaches the slab, outside what the model covers",
                p.name, format_number(p.penetration, 3, "penetration"),
                format_number(*r.thickness, 3, "thickness")));
    return out;
}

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
    doc.add(formulas_table(r));
    if (!r.postures.empty()) {
        doc.add(
            postures_table(r.postures, r.block_mass.value_or(0.0), r.rock_density.value_or(0.0)));
        doc.add(posture_range(r));
    }
    if (r.wave_speed_ends)
        doc.add(wave_speed_interval_table(r.dimension, r.wave_speed_central, *r.wave_speed_ends));
    std::vector<std::string> warnings = r.warnings; // the case's inputs, then the penetrations
    for (std::string& w : penetration_warnings(r))
        warnings.push_back(std::move(w));
    doc.add(report::warnings_list(warnings));
    // The rows' run warnings, shown as their notes: in no format, for --strict.
    doc.add(report::List{"run_warnings", "", r.run_warnings, 0, true});
    doc.add(report::notes_list(r.notes));
    return doc;
}

std::string format_compare_report(const CompareReport& report, ReportFormat format) {
    return report::render(compare_document(report), format);
}

} // namespace rockshed::report
