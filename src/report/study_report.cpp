// The parameter studies (batch, Monte Carlo) mapped to report documents.
#include "rockshed/report/study_report.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/study.hpp"
#include "rockshed/report/compare_report.hpp"
#include "rockshed/report/finite_cushion_report.hpp"
#include "rockshed/report/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace rockshed::report {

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
    report::Show show = show::human | show::csv;
};
constexpr ShortColumn batch_columns[] = {
    {"peak_force_N", "peak force"},         {"time_to_peak_s", "time to peak"},
    {"penetration_at_peak_m", "S at peak"}, {"max_penetration_m", "max penetration"},
    {"first_wave_duration_s", "duration"},  {"impulse_Ns", "impulse"},
    {"impact_velocity_m_s", "v0"},
};
// The same for the load on the slab (keys of slab_results).
constexpr ShortColumn batch_slab_columns[] = {
    {"peak_transmitted_force_N", "F_t"},
    {"transmitted_to_impact_ratio", "F_t/F_f"},
    {"slab_load_status", "slab load"},
    // The design outputs a spreadsheet keeps (JSON has every field of the load on the slab).
    {"load_spread_half_width_50_m", "F_t 50 % within", show::csv},
    {"load_spread_half_width_m", "F_t 90 % within", show::csv},
    {"slab_axis_pressure_Pa", "pressure under the impact", show::csv},
    {"pulse_ratio", "Π", show::csv},
};

// The results at the ends of Vσ's prediction interval (studies::wave_speed_ends).
struct IntervalColumn {
    const char* label;
    const char* key;
    studies::WaveSpeedEnd studies::WaveSpeedEnds::*end; ///< the low or the high end
    bool transmitted;                                   ///< F_t (else F_f)
};
constexpr IntervalColumn interval_columns[] = {
    {"F_f at Vσ low", "peak_force_at_wave_speed_low_N", &studies::WaveSpeedEnds::low, false},
    {"F_f at Vσ high", "peak_force_at_wave_speed_high_N", &studies::WaveSpeedEnds::high, false},
    {"F_t at Vσ low", "peak_transmitted_force_at_wave_speed_low_N", &studies::WaveSpeedEnds::low,
     true},
    {"F_t at Vσ high", "peak_transmitted_force_at_wave_speed_high_N", &studies::WaveSpeedEnds::high,
     true},
};
// The same for the finite cushion (keys of finite_cushion_results).
constexpr ShortColumn batch_finite_columns[] = {
    {"cushion_regime", "regime", show::csv},
    {"peak_force_finite_cushion_N", "F_f finite"},
    {"penetration_finite_cushion_m", "S finite", show::csv}, // a reader's table stays narrow
    {"peak_transmitted_force_finite_cushion_N", "F_t finite"},
    {"slab_pressure_radius_90_m", "r90 finite", show::csv},
};

std::size_t failures(const std::vector<BatchRow>& rows) {
    return static_cast<std::size_t>(
        std::count_if(rows.begin(), rows.end(), [](const BatchRow& r) { return !r.ok(); }));
}

// The inputs of a batch's rows (a case file given, an entry of a folder, a row of a
// --table): found, run (read, their rows run) and failed (unread or skipped, or a row of
// theirs failed).
struct FileCounts {
    std::size_t found = 0, run = 0, failed = 0;
};

FileCounts file_counts(const std::vector<BatchRow>& rows) {
    FileCounts n;
    const studies::BatchCase* last = nullptr; // the rows of one case are adjacent
    bool last_failed = false;
    for (const BatchRow& r : rows) {
        if (r.source.get() != last || !last) { // a new case (or a row without one)
            last = r.source.get();
            last_failed = false;
            ++n.found;
            n.run += r.readable() ? 1 : 0;
        }
        if (!r.ok() && !last_failed) {
            last_failed = true;
            ++n.failed;
        }
    }
    return n;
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

// ---- the inputs that vary and the design formulas, per row

// The inputs a batch echoes when they differ between rows, in display units (one table:
// add a row here). v0 is a result column already.
struct InputDisplay {
    core::StudyParameter parameter;
    const char* unit;
    report::Conversion to_display;
    int decimals;
};
constexpr InputDisplay batch_inputs[] = {
    {core::StudyParameter::Mass, "t", u::to_t, 3},
    {core::StudyParameter::Height, "m", nullptr, 3},
    {core::StudyParameter::Density, "kg/m³", nullptr, 0},
    {core::StudyParameter::WaveSpeed, "m/s", nullptr, 1},
    {core::StudyParameter::Thickness, "m", nullptr, 3},
    {core::StudyParameter::Diameter, "m", nullptr, 3},
    {core::StudyParameter::EdgeRadius, "m", nullptr, 3},
    {core::StudyParameter::CapRadius, "m", nullptr, 3},
    {core::StudyParameter::CapHeight, "m", nullptr, 3},
    {core::StudyParameter::ApexAngle, "deg", u::rad_to_deg, 1},
};

} // namespace

StudyDisplay study_display(core::StudyParameter p) {
    for (const auto& in : batch_inputs)
        if (in.parameter == p)
            return {in.unit, in.to_display};
    return {std::string(core::study_parameter_entry(p).case_unit), nullptr}; // v0: m/s
}

namespace {

// The value of an input in a row (SI): the sweep point's, else the case's.
std::optional<double> row_input(const BatchRow& r, core::StudyParameter p) {
    using core::StudyParameter;
    if (!r.readable())
        return std::nullopt;
    for (const auto& pv : r.varied)
        if (pv.parameter == p)
            return pv.value;
    const studies::BatchCase& c = *r.source;
    // The block the row ran (resized from its mass, or the governing posture), if it ran.
    const core::ShapeParameters& shape = r.shape ? *r.shape : c.shape;
    if (!core::applies_to(p, shape.kind))
        return std::nullopt;
    switch (p) {
    case StudyParameter::Mass:
        return c.model.mass;
    case StudyParameter::Height:
        for (const auto& pv : r.varied) // a swept v0 replaces the case's height
            if (pv.parameter == StudyParameter::Velocity)
                return std::nullopt;
        return c.fall_height;
    case StudyParameter::Velocity:
        return c.model.impact_velocity;
    case StudyParameter::Density:
        return c.model.density;
    case StudyParameter::WaveSpeed:
        return c.model.wave_speed;
    case StudyParameter::Thickness:
        return c.model.thickness > 0.0 ? std::optional<double>(c.model.thickness) : std::nullopt;
    case StudyParameter::Diameter:
        return shape.diameter;
    case StudyParameter::EdgeRadius:
        return shape.edge_radius;
    case StudyParameter::CapRadius:
        return shape.cap_radius;
    case StudyParameter::CapHeight:
        return shape.cap_height;
    case StudyParameter::ApexAngle:
        return shape.apex_angle;
    }
    return std::nullopt;
}

// Whether an input's value is not the same in every row.
bool varies(const std::vector<BatchRow>& rows, const InputDisplay& in) {
    std::optional<std::optional<double>> first;
    for (const auto& r : rows) {
        if (!r.readable())
            continue;
        const auto v = row_input(r, in.parameter);
        if (!first)
            first = v;
        else if (*first != v)
            return true;
    }
    return false;
}

// The peak force of each design formula of the table on the row's block (absent where a
// formula needs an input the case does not give, or the row did not run).
std::vector<std::optional<double>> formula_forces(const BatchRow& r) {
    if (!r.ok() || r.formula_forces.size() != core::design_formula_table().size())
        return std::vector<std::optional<double>>(core::design_formula_table().size());
    return r.formula_forces;
}

std::string joined(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& s : items)
        out += (out.empty() ? "" : "; ") + s;
    return out;
}

// A row that ran, with its results as the report's records (the first wave's, the slab
// load's, the finite cushion's), its warnings and its formula forces, computed once for
// all its cells.
struct RanRow {
    const BatchRow& row;
    report::Record values, slab, finite;
    std::vector<std::string> warnings;
    std::vector<std::optional<double>> forces; ///< per design formula of the table
};

RanRow ran_row(const BatchRow& r) {
    RanRow out{r,
               impact_results(*r.summary, r.dimension()),
               slab_results(r.slab, r.dimension()),
               finite_cushion_results(r.finite_cushion, r.dimension()),
               r.summary->warnings,
               formula_forces(r)};
    if (r.slab)
        out.warnings.insert(out.warnings.end(), r.slab->warnings.begin(), r.slab->warnings.end());
    if (r.finite_cushion)
        out.warnings.insert(out.warnings.end(), r.finite_cushion->warnings.begin(),
                            r.finite_cushion->warnings.end());
    return out;
}

// A column of the batch table, defined once with its value: `input` for every row (the
// case, the point, the inputs), or `result` for a row that ran. A failed row is never
// asked for a result: it has no value there by construction.
struct BatchColumn {
    report::Column column;
    std::function<Cell(const BatchRow&)> input;
    std::function<Cell(const RanRow&)> result;
};
using BatchColumns = std::vector<BatchColumn>;

void add_input(BatchColumns& cols, report::Column c, std::function<Cell(const BatchRow&)> v) {
    cols.push_back({std::move(c), std::move(v), nullptr});
}
void add_result(BatchColumns& cols, report::Column c, std::function<Cell(const RanRow&)> v) {
    cols.push_back({std::move(c), nullptr, std::move(v)});
}

// The index of the field `key` in a record (the layouts of impact_results, slab_results
// and finite_cushion_results, whose fields a row's records repeat in the same order).
std::size_t field_index(const report::Record& layout, std::string_view key) {
    const auto it = std::find_if(layout.fields.begin(), layout.fields.end(),
                                 [&](const report::Field& f) { return f.column.key == key; });
    return static_cast<std::size_t>(it - layout.fields.begin());
}

// The case, the point of the sweep and every input (CSV and JSON: the same columns for
// every slice of a batch; for a reader, the inputs that vary).
void add_input_columns(BatchColumns& cols, const std::vector<BatchRow>& rows) {
    add_input(cols, text_column("#", "row"),
              [](const BatchRow& r) { return Cell::integer(static_cast<long long>(r.index)); });
    add_input(cols, text_column("case", "case"), [](const BatchRow& r) {
        return Cell::text(r.source ? r.source->name : std::string());
    });
    add_input(cols, text_column("title", "title", show::json), [](const BatchRow& r) {
        return r.readable() ? Cell::text(r.source->title) : Cell();
    });
    add_input(cols, text_column("varied", "", show::human),
              [](const BatchRow& r) { return Cell::text(input::describe_point(r.varied)); });
    add_input(cols, text_column("dim", "dimension"), [](const BatchRow& r) {
        return r.readable() ? Cell::text(dimension_keyword(r.dimension())) : Cell();
    });
    add_input(cols, text_column("per metre of depth", "per_metre_depth", show::json),
              [](const BatchRow& r) {
                  return r.readable() ? Cell::flag(r.dimension() == core::Dimension::Plane2D)
                                      : Cell();
              });
    for (std::size_t k = 0; k < 2; ++k)
        for (const int part : {0, 1, 2}) {
            constexpr const char* names[] = {"parameter", "value", "unit"};
            add_input(cols,
                      text_column("", fmt::format("sweep_{}_{}", k + 1, names[part]), show::csv),
                      [k, part](const BatchRow& r) {
                          if (k >= r.varied.size())
                              return Cell();
                          const auto& e = core::study_parameter_entry(r.varied[k].parameter);
                          return part == 0   ? Cell::text(std::string(e.keyword))
                                 : part == 1 ? Cell::number(r.varied[k].value / e.si_per_case_unit)
                                             : Cell::text(std::string(e.case_unit));
                      });
        }
    add_input(cols, text_column("sweep", "sweep", show::json),
              [](const BatchRow& r) { return Cell::nested(sweep_table(r)); });
    for (const auto& in : batch_inputs) {
        const auto& e = core::study_parameter_entry(in.parameter);
        add_input(cols,
                  quantity(std::string(e.keyword), in.unit,
                           input::study_parameter_si_key(in.parameter), in.decimals, in.to_display,
                           varies(rows, in) ? show::all : show::machine),
                  [p = in.parameter](const BatchRow& r) { return Cell::number(row_input(r, p)); });
    }
}

// JSON: every result of impact_results, slab_results and finite_cushion_results, whether
// the first wave ended and the warnings.
void add_json_result_columns(BatchColumns& cols) {
    const report::Record layout = impact_results(core::ImpactSummary{}, core::Dimension::Plane2D);
    for (std::size_t i = 0; i < layout.fields.size(); ++i) {
        report::Column c = layout.fields[i].column;
        c.show = show::json;
        add_result(cols, c, [i](const RanRow& r) { return r.values.fields[i].value; });
    }
    const report::Record slab = slab_results(std::nullopt, core::Dimension::Plane2D);
    const report::Record finite = finite_cushion_results(std::nullopt, core::Dimension::Plane2D);
    for (const bool of_slab : {true, false}) {
        const report::Record& part = of_slab ? slab : finite;
        for (std::size_t i = 0; i < part.fields.size(); ++i) {
            report::Column c = part.fields[i].column;
            c.show = show::json;
            c.null_if_absent = false; // as the first wave's: a value not computed is left out
            add_result(cols, c, [i, of_slab](const RanRow& r) {
                return (of_slab ? r.slab : r.finite).fields[i].value;
            });
        }
    }
    add_result(cols, text_column("first wave complete", "first_wave_complete", show::json),
               [](const RanRow& r) { return Cell::flag(r.row.summary->first_wave_complete); });
    add_result(cols, text_column("warnings", "warnings", show::json), [](const RanRow& r) {
        return Cell::nested(report::List{"", "", r.warnings, show::json, true});
    });
}

// Text and CSV: the short columns of the first wave, the slab load, Vσ's interval and the
// finite cushion, relabelled; a force in the unit of the peak force over the rows (the
// layouts are built in 2D).
void add_short_result_columns(BatchColumns& cols, const std::vector<BatchRow>& rows) {
    const report::Record layout = impact_results(core::ImpactSummary{}, core::Dimension::Plane2D);
    const std::string force_unit_2d = force_unit(core::Dimension::Plane2D);
    const std::string rows_force_unit = column_unit(rows, field_index(layout, "peak_force_N"));
    for (const ShortColumn& s : batch_columns) {
        const std::size_t k = field_index(layout, s.key);
        report::Column c = layout.fields[k].column;
        c.label = s.label;
        c.unit = column_unit(rows, k);
        c.show = s.show;
        add_result(cols, c, [k](const RanRow& r) { return r.values.fields[k].value; });
    }
    auto short_columns = [&](const report::Record& part, const auto& columns, bool of_slab) {
        for (const ShortColumn& s : columns) {
            const std::size_t k = field_index(part, s.key);
            report::Column c = part.fields[k].column;
            c.label = s.label;
            if (c.unit == force_unit_2d)
                c.unit = rows_force_unit;
            c.show = s.show;
            add_result(cols, c, [k, of_slab](const RanRow& r) {
                return (of_slab ? r.slab : r.finite).fields[k].value;
            });
        }
    };
    short_columns(slab_results(std::nullopt, core::Dimension::Plane2D), batch_slab_columns, true);
    // Vσ from a regression: F_f and F_t at the ends of its interval, beside the central ones.
    const bool ends = std::any_of(rows.begin(), rows.end(), [](const BatchRow& r) {
        return r.ok() && r.wave_speed_ends.has_value();
    });
    for (const IntervalColumn& i : interval_columns)
        add_result(cols,
                   quantity(i.label, rows_force_unit, i.key, 1, u::to_kN,
                            ends ? show::all : show::machine),
                   [&i](const RanRow& r) {
                       const auto& e = r.row.wave_speed_ends;
                       if (!e)
                           return Cell();
                       const studies::WaveSpeedEnd& end = (*e).*(i.end);
                       return i.transmitted ? Cell::number(end.transmitted_force)
                                            : Cell::number(end.peak_force);
                   });
    add_result(cols, text_column("slab regime", "slab_load_regime", show::machine),
               [](const RanRow& r) { return Cell::text(slab_load_regime(r.row.slab)); });
    add_result(cols, quantity("Dc", "%", "degree_of_compaction_percent", 1, nullptr, show::machine),
               [](const RanRow& r) { return Cell::number(r.row.degree_of_compaction); });
    short_columns(finite_cushion_results(std::nullopt, core::Dimension::Plane2D),
                  batch_finite_columns, false);
}

// The design formulas' forces (on a 3D block: a 2D row has them only with [codes]
// block_mass), the governing posture of a posture envelope, whether the first wave ended
// and the warnings.
void add_last_result_columns(BatchColumns& cols, const std::vector<BatchRow>& rows) {
    const auto& formulas = core::design_formula_table();
    for (std::size_t k = 0; k < formulas.size(); ++k) {
        const bool any = std::any_of(rows.begin(), rows.end(), [&](const BatchRow& r) {
            return formula_forces(r)[k].has_value();
        });
        add_result(cols,
                   quantity(std::string(formulas[k].keyword), "kN",
                            std::string(formulas[k].keyword) + "_peak_force_N", 1, u::to_kN,
                            any ? show::all : show::machine),
                   [k](const RanRow& r) { return Cell::number(r.forces[k]); });
    }
    if (std::any_of(rows.begin(), rows.end(),
                    [](const BatchRow& r) { return r.posture.has_value(); }))
        add_result(cols, text_column("governing posture", "posture"), [](const RanRow& r) {
            return r.row.posture ? Cell::text(std::string(core::posture_entry(*r.row.posture).name))
                                 : Cell();
        }); // only then: the other batches keep their columns
    add_result(cols,
               text_column("first wave complete", "first_wave_complete", show::human | show::csv),
               [](const RanRow& r) { return Cell::flag(r.row.summary->first_wave_complete); });
    add_result(cols, text_column("warnings", "warnings", show::human | show::csv),
               [](const RanRow& r) { return Cell::text(joined(r.warnings)); });
}

// JSON: every result after the status; text and CSV: the short columns, then whether the
// first wave ended and the warnings, then the status. Every format: the inputs that vary
// between rows and the design formulas' peak forces.
report::Table batch_table(const std::vector<BatchRow>& rows) {
    BatchColumns cols;
    add_input_columns(cols, rows);
    add_json_result_columns(cols);
    add_short_result_columns(cols, rows);
    add_last_result_columns(cols, rows);
    const std::string first_result =
        impact_results(core::ImpactSummary{}, core::Dimension::Plane2D).fields[0].column.key;
    report::Table t{
        "rows", "", {}, {}, report::StatusColumn{"status", "status", "error", first_result}};
    for (const BatchColumn& c : cols)
        t.columns.push_back(c.column);
    for (const BatchRow& r : rows) {
        std::vector<Cell> cells;
        cells.reserve(cols.size());
        if (!r.ok()) {
            for (const BatchColumn& c : cols)
                cells.push_back(c.input ? c.input(r) : Cell());
            t.add_row(std::move(cells), {report::Outcome::Failed, r.error});
            continue;
        }
        const RanRow ran = ran_row(r);
        for (const BatchColumn& c : cols)
            cells.push_back(c.input ? c.input(r) : c.result(ran));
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
    return fmt::format(
        "{} samples, seed {}, {}; quantile intervals at {} % (order statistics){}",
        s.settings.samples, s.settings.seed, solver, percent_text(s.settings.confidence), slab);
}

report::Table inputs_table(const input::UncertaintyStudy& s) {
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
                                     {"max", s.max},
                                     {"kurtosis", s.kurtosis}})
            stats.add(quantity("", "", key, 3), Cell::number(v));
        stats.add(text_column("", "heavy_tailed"), Cell::flag(s.heavy_tailed));
        // A quantile above every number (it ranks among samples whose block reaches the
        // slab) is null, with exceeded = true.
        report::Column value = quantity("", "", "value", 3),
                       high = quantity("", "", "interval_high", 3);
        value.null_if_absent = high.null_if_absent = true;
        report::Table quantiles{
            "quantiles",
            "",
            {quantity("", "", "probability", 3), value, quantity("", "", "interval_low", 3), high}};
        const bool exceedances =
            std::any_of(s.quantiles.begin(), s.quantiles.end(),
                        [](const auto& e) { return e.exceeded || e.high_exceeded; });
        if (exceedances)
            quantiles.columns.push_back(text_column("", "exceeded"));
        for (const auto& e : s.quantiles) {
            std::vector<Cell> cells{
                Cell::number(e.probability), e.exceeded ? Cell() : Cell::number(e.value),
                Cell::number(e.low), e.high_exceeded ? Cell() : Cell::number(e.high)};
            if (exceedances)
                cells.push_back(Cell::flag(e.exceeded));
            quantiles.add_row(std::move(cells));
        }
        results.parts.push_back(report::Object{q.key, "", {stats, quantiles}, show::json});
    }
    return results;
}

// For a reader: a row per statistic, a column per quantity, with the sampling error.
report::Table statistics_table(const core::MonteCarloResult& r, core::Dimension dim,
                               double confidence) {
    const auto qs = quantities(r, dim);
    report::Table t{"",
                    "Results (first wave, and the force on the slab F_t when T is given)",
                    {text_column("statistic", "")},
                    {},
                    {},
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
    // A heavy-tailed output's mean and std are carried by a few samples: quantiles only.
    const std::string heavy = "heavy-tailed: quote the quantiles";
    row("mean ± standard error", [&](const Quantity& q) {
        return q.stats->heavy_tailed
                   ? heavy
                   : f(q, q.stats->mean) + " ± " + f(q, q.stats->mean_standard_error);
    });
    row("std ± standard error", [&](const Quantity& q) {
        return q.stats->heavy_tailed
                   ? heavy
                   : f(q, q.stats->stddev) + " ± " + f(q, q.stats->stddev_standard_error);
    });
    for (std::size_t k = 0; k < r.peak_force.quantiles.size(); ++k)
        row(fmt::format("{} % quantile [{} % interval]",
                        percent_text(r.peak_force.quantiles[k].probability),
                        percent_text(confidence)),
            [&](const Quantity& q) {
                const auto& e = q.stats->quantiles[k];
                // 4 significant figures of the estimate (no exponent; whole units at
                // least), its interval to the same decimals.
                auto show = [&](double si) { return q.to_display ? q.to_display(si) : si; };
                const double lead = e.exceeded ? show(e.low) : show(e.value);
                const int decimals =
                    lead == 0.0
                        ? 3
                        : std::clamp(3 - static_cast<int>(std::floor(std::log10(std::fabs(lead)))),
                                     0, 6);
                auto g = [&](double si) { return format_number(show(si), decimals, q.key); };
                const std::string reaches = "block reaches the slab";
                if (e.exceeded)
                    return reaches + " [" + g(e.low) + ", " + reaches + "]";
                return g(e.value) + " [" + g(e.low) + ", " +
                       (e.high_exceeded ? reaches : g(e.high)) + "]";
            });
    row("min", [&](const Quantity& q) { return f(q, q.stats->min); });
    row("max", [&](const Quantity& q) { return f(q, q.stats->max); });
    row("kurtosis m4/m2² (normal: 3)", [&](const Quantity& q) {
        return format_significant(q.stats->kurtosis, 3) +
               (q.stats->heavy_tailed ? " (heavy-tailed)" : "");
    });
    return t;
}

// CSV: a row per output, then a row per probability (the mean of the event's indicator,
// with its Wilson interval).
report::Table statistics_csv(const core::MonteCarloResult& r, core::Dimension dim) {
    report::Table t{"", "", {text_column("", "quantity"), text_column("", "samples")},
                    {}, {}, show::csv};
    for (const char* k :
         {"mean", "mean_standard_error", "std", "std_standard_error", "min", "max", "kurtosis"})
        t.columns.push_back(quantity("", "", k, 3));
    t.columns.push_back(text_column("", "heavy_tailed"));
    for (const auto& q : r.peak_force.quantiles)
        for (const char* suffix : {"", "_low", "_high"})
            t.columns.push_back(quantity("", "", "q" + percent_text(q.probability) + suffix, 3));
    for (const char* k : {"count", "wilson_low", "wilson_high"})
        t.columns.push_back(quantity("", "", k, 3));
    const std::size_t quantile_cells = 3 * r.peak_force.quantiles.size();
    for (const auto& q : quantities(r, dim)) {
        const auto& s = *q.stats;
        std::vector<Cell> cells{Cell::text(q.key), Cell::integer(static_cast<long long>(s.count))};
        for (double v : {s.mean, s.mean_standard_error, s.stddev, s.stddev_standard_error, s.min,
                         s.max, s.kurtosis})
            cells.push_back(Cell::number(v));
        cells.push_back(Cell::flag(s.heavy_tailed));
        for (const auto& e : s.quantiles) {
            cells.push_back(e.exceeded ? Cell() : Cell::number(e.value));
            cells.push_back(Cell::number(e.low));
            cells.push_back(e.high_exceeded ? Cell() : Cell::number(e.high));
        }
        cells.insert(cells.end(), 3, Cell());
        t.add_row(std::move(cells));
    }
    for (const auto& e : events(r)) {
        const core::ProbabilityEstimate& p = *e.estimate;
        const double nd = static_cast<double>(p.samples);
        std::vector<Cell> cells{Cell::text(e.key), Cell::integer(static_cast<long long>(p.samples)),
                                Cell::number(p.value),
                                Cell::number(std::sqrt(p.value * (1.0 - p.value) / nd))};
        cells.insert(cells.end(), 5, Cell());
        cells.push_back(Cell());
        cells.insert(cells.end(), quantile_cells, Cell());
        cells.push_back(Cell::integer(static_cast<long long>(p.count)));
        cells.push_back(Cell::number(p.low));
        cells.push_back(Cell::number(p.high));
        t.add_row(std::move(cells));
    }
    return t;
}

// The probabilities for a reader and for JSON: one row per event.
report::Table probabilities_table(const core::MonteCarloResult& r, double confidence) {
    report::Table t{"probabilities",
                    fmt::format("Probability that the block reaches deep into the cushion "
                                "({} % Wilson intervals)",
                                percent_text(confidence)),
                    {text_column("event", "event"), text_column("", "key", show::json),
                     text_column("samples", "count"),
                     quantity("probability", "%", "probability", 2, report::percent),
                     quantity("low", "%", "interval_low", 2, report::percent),
                     quantity("high", "%", "interval_high", 2, report::percent)},
                    {},
                    {},
                    show::human | show::json};
    for (const auto& e : events(r)) {
        const core::ProbabilityEstimate& p = *e.estimate;
        t.add_row({Cell::text(e.label), Cell::text(e.key),
                   Cell::integer(static_cast<long long>(p.count)), Cell::number(p.value),
                   Cell::number(p.low), Cell::number(p.high)});
    }
    return t;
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

// The columns of the samples' CSV after the drawn inputs (one table each: add a row):
// the model's values of the sample (drawn or the case's), its outputs, its flags.
struct SampleNumber {
    const char* key;
    double core::SampleOutput::*field;
};
constexpr SampleNumber sample_numbers[] = {
    {"wave_speed_m_s", &core::SampleOutput::wave_speed},
    {"impact_velocity_m_s", &core::SampleOutput::impact_velocity},
    {"thickness_m", &core::SampleOutput::thickness},
    {"peak_force_N", &core::SampleOutput::peak_force},
    {"max_penetration_m", &core::SampleOutput::penetration},
    {"first_wave_duration_s", &core::SampleOutput::first_wave_duration},
};
struct SampleFlag {
    const char* key;
    bool core::SampleOutput::*field;
};
constexpr SampleFlag sample_flags[] = {
    {"first_wave_complete", &core::SampleOutput::first_wave_complete},
    {"model_warning", &core::SampleOutput::warned},
    {"extrapolated", &core::SampleOutput::extrapolated},
};

// A case whose sweep varies the mass: how the block's size followed it (docs/studies.md).
std::vector<std::string> sizing_notes(const std::vector<BatchRow>& rows) {
    std::vector<std::string> out;
    const studies::BatchCase* last = nullptr;
    for (const auto& r : rows) {
        if (!r.readable() || r.source.get() == last)
            continue;
        const bool mass = std::any_of(r.varied.begin(), r.varied.end(), [](const auto& pv) {
            return pv.parameter == core::StudyParameter::Mass;
        });
        if (!mass)
            continue;
        last = r.source.get();
        using Rule = core::BlockSizing::Rule;
        const Rule rule = r.source->sizing.rule;
        out.push_back(
            rule == Rule::Fixed
                ? fmt::format("{}: the mass is varied with the block's dimensions fixed (a heavier "
                              "block of the same size, i.e. a denser rock); [block] size_from_mass "
                              "= true with rock_density re-derives D from each mass",
                              r.source->name)
            : rule == Rule::FromMass
                ? fmt::format(
                      "{}: the block's diameter is re-derived from each mass (size_from_mass, "
                      "ρ_rock = {} kg/m³)",
                      r.source->name, format_significant(r.source->sizing.rock_density, 4))
                : fmt::format("{}: every posture is re-derived from each mass and the row is the "
                              "governing one (posture envelope, ρ_rock = {} kg/m³)",
                              r.source->name,
                              format_significant(r.source->sizing.rock_density, 4)));
    }
    return out;
}

const char* sampling_note =
    "sampling error: ± is the standard error (s/√n for the mean; delta method with the 4th moment "
    "for the std); "
    "quantile intervals are distribution-free, from the order statistics with exact binomial ranks";

} // namespace

report::Document batch_document(const std::vector<studies::BatchRow>& rows,
                                const std::string& version) {
    report::Document doc;
    const FileCounts files = file_counts(rows);
    doc.title = fmt::format("rockshed batch: {} input{} found, {} run, {} failed; {} row{}, {} "
                            "failed (seed paper Sect. 5.1 model, first wave)",
                            files.found, files.found == 1 ? "" : "s", files.run, files.failed,
                            rows.size(), rows.size() == 1 ? "" : "s", failures(rows));
    doc.meta = {"rockshed " + version, "2d rows are per metre of depth"};
    report::Record head{"", {}, show::json};
    head.add(text_column("", "rockshed_version"), Cell::text(version))
        .add(text_column("", "model"), Cell::text(model_line))
        .add(text_column("", "inputs_found"), Cell::integer(static_cast<long long>(files.found)))
        .add(text_column("", "inputs_run"), Cell::integer(static_cast<long long>(files.run)))
        .add(text_column("", "inputs_failed"), Cell::integer(static_cast<long long>(files.failed)))
        .add(text_column("", "rows_total"), Cell::integer(static_cast<long long>(rows.size())))
        .add(text_column("", "rows_failed"), Cell::integer(static_cast<long long>(failures(rows))));
    doc.add(head);
    doc.add(batch_table(rows));
    if (std::vector<std::string> notes = sizing_notes(rows); !notes.empty())
        doc.add(report::notes_list(std::move(notes)));
    return doc;
}

std::string batch_report(const std::vector<studies::BatchRow>& rows, ReportFormat format,
                         const std::string& version) {
    return report::render(batch_document(rows, version), format);
}

namespace {

bool same_cell(const Cell& a, const Cell& b) {
    if (a.kind() != b.kind())
        return false;
    switch (a.kind()) {
    case Cell::Kind::Number:
        return a.number() == b.number();
    case Cell::Kind::Integer:
        return a.integer() == b.integer();
    case Cell::Kind::Text:
        return a.text() == b.text();
    case Cell::Kind::Flag:
        return a.flag() == b.flag();
    case Cell::Kind::Absent:
        return true;
    case Cell::Kind::Nested:
        return false;
    }
    return false;
}

// For a reader: a column with one value on every row is said once, in a record before the
// table, and left out of the table (a sweep table keeps the columns that vary).
report::Record common_columns(report::Table& t) {
    report::Record common{"Common to every row", {}, show::human};
    if (t.rows.size() < 2)
        return common;
    for (std::size_t k = 0; k < t.columns.size(); ++k) {
        report::Column& c = t.columns[k];
        if (!(c.show & show::human) || c.key == "row")
            continue;
        const Cell& first = t.rows.front().cells[k];
        const bool constant = first.kind() != Cell::Kind::Absent &&
                              std::all_of(t.rows.begin(), t.rows.end(), [&](const report::Row& r) {
                                  return r.status.ok() && same_cell(r.cells[k], first);
                              });
        if (!constant)
            continue;
        report::Column shown = c;
        shown.show = show::human;
        common.add(shown, first);
        c.show &= ~show::human;
    }
    return common;
}

} // namespace

report::Document sweep_section_document(const std::vector<studies::BatchRow>& rows,
                                        const std::string& version) {
    report::Document doc = batch_document(rows, version);
    for (auto it = doc.body.begin(); it != doc.body.end(); ++it)
        if (auto* t = std::get_if<report::Table>(&it->part); t && t->key == "rows") {
            // The varied inputs have their own columns; the first wave's time and penetration
            // at its peak leave the page's table to the design values (CSV and JSON keep them).
            for (report::Column& c : t->columns)
                if (c.label == "varied" || c.key == "time_to_peak_s" ||
                    c.key == "penetration_at_peak_m")
                    c.show &= ~show::human;
            report::Record common = common_columns(*t);
            if (std::all_of(t->rows.begin(), t->rows.end(),
                            [](const report::Row& r) { return r.status.ok(); })) {
                common.add(text_column("status", ""), Cell::text("ok"));
                t->status.reset(); // every row ran: said once
            }
            if (!common.fields.empty())
                doc.body.insert(it, std::move(common));
            break;
        }
    return doc;
}

namespace {

// The quantities of a pivot table: one block of columns each (one table: add a row here).
struct PivotQuantity {
    const char* key;
    const char* label;
    std::optional<double> (*value)(const BatchRow&);
};
constexpr PivotQuantity pivot_quantities[] = {
    {"peak_force_N", "F_f",
     [](const BatchRow& r) { return std::optional<double>(r.summary->peak_force); }},
    {"peak_transmitted_force_N", "F_t",
     [](const BatchRow& r) {
         return r.slab && r.slab->valid ? std::optional<double>(r.slab->peak_transmitted_force)
                                        : std::nullopt;
     }},
};

// The distinct values of axis k over the rows, in their order.
std::vector<double> axis_values(const std::vector<BatchRow>& rows, std::size_t k) {
    std::vector<double> out;
    for (const auto& r : rows)
        if (std::find(out.begin(), out.end(), r.varied[k].value) == out.end())
            out.push_back(r.varied[k].value);
    return out;
}

} // namespace

report::Document batch_pivot_document(const std::vector<studies::BatchRow>& rows,
                                      const std::string& version) {
    const bool grid = !rows.empty() && std::all_of(rows.begin(), rows.end(), [&](const auto& r) {
        return r.source == rows.front().source && r.varied.size() == 2;
    });
    if (!grid)
        throw std::invalid_argument("--pivot: needs one case with a two-parameter sweep "
                                    "([sweep] and [sweep.second])");
    const core::StudyParameter p1 = rows.front().varied[0].parameter,
                               p2 = rows.front().varied[1].parameter;
    const StudyDisplay d1 = study_display(p1), d2 = study_display(p2);
    const auto& e1 = core::study_parameter_entry(p1);
    const auto& e2 = core::study_parameter_entry(p2);
    const std::vector<double> a = axis_values(rows, 0), b = axis_values(rows, 1);
    const std::string fu = force_unit(rows.front().dimension());
    report::Table t{
        "pivot",
        fmt::format("Peak forces over {} (rows) and {} (columns)", e1.keyword, e2.keyword),
        {quantity(std::string(e1.keyword), d1.unit, input::study_parameter_si_key(p1), 3,
                  d1.to_display)}};
    for (const auto& q : pivot_quantities)
        for (const double v : b) {
            const std::string shown = format_significant(d2.shown(v));
            report::Column c =
                quantity(fmt::format("{} at {} = {} {}", q.label, e2.keyword, shown, d2.unit), fu,
                         fmt::format("{}_{}_{}", q.key, e2.keyword, shown), 1, u::to_kN);
            c.null_if_absent = true;
            t.columns.push_back(std::move(c));
        }
    for (const double x : a) {
        std::vector<Cell> cells{Cell::number(x)};
        for (const auto& q : pivot_quantities)
            for (const double y : b) {
                const auto it = std::find_if(rows.begin(), rows.end(), [&](const BatchRow& r) {
                    return r.varied[0].value == x && r.varied[1].value == y;
                });
                cells.push_back(it != rows.end() && it->ok() ? Cell::number(q.value(*it)) : Cell());
            }
        t.add_row(std::move(cells));
    }
    report::Document doc;
    doc.title = fmt::format("rockshed batch --pivot: {} ({} × {} points; a failed point, or an F_t "
                            "that is no result, shows no number)",
                            rows.front().source->name, a.size(), b.size());
    doc.meta = {"rockshed " + version, "F_f: the first wave's peak on the block; F_t: the load on "
                                       "the slab (docs/model.md)"};
    report::Record head{"", {}, show::json};
    head.add(text_column("", "rockshed_version"), Cell::text(version))
        .add(text_column("", "case"), Cell::text(rows.front().source->name))
        .add(text_column("", "rows_parameter"), Cell::text(std::string(e1.keyword)))
        .add(text_column("", "columns_parameter"), Cell::text(std::string(e2.keyword)));
    doc.add(head);
    doc.add(std::move(t));
    return doc;
}

// The finite cushion's regimes over the samples (cushion_regime_table() order) and how
// many are outside its validated range.
report::Table finite_cushion_regimes(const core::FiniteCushionStatistics& f, std::size_t samples) {
    report::Table t{"finite_cushion_regimes",
                    "Finite cushion: the regime of the samples (docs/model.md)",
                    {text_column("regime", "regime"), text_column("samples", "samples"),
                     quantity("share", "%", "share", 2, report::percent)},
                    {},
                    {},
                    show::human | show::json}; // CSV: the one statistics table
    // One row: a name, its samples and their share of all samples.
    auto add = [&](std::string name, std::size_t count) {
        t.add_row({Cell::text(std::move(name)), Cell::integer(static_cast<long long>(count)),
                   Cell::number(samples ? static_cast<double>(count) / static_cast<double>(samples)
                                        : 0.0)});
    };
    const auto& table = core::cushion_regime_table();
    for (std::size_t k = 0; k < table.size() && k < f.regime_counts.size(); ++k)
        add(std::string(table[k].keyword), f.regime_counts[k]);
    add("outside the validated range", f.outside_validated_range);
    return t;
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
        .add(text_column("", "model"), Cell::text(model_line))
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

std::string uncertainty_samples_csv(const input::CaseFile& study, const core::MonteCarloResult& r) {
    if (!study.model || !study.uncertainty)
        throw std::invalid_argument(study.file + ": the case has no [uncertainty] table");
    const auto& model = study.uncertainty->inputs;
    if (r.outputs.size() != r.samples)
        throw std::invalid_argument("the Monte Carlo kept no samples (keep_samples)");
    const auto& reg = model.wave_speed_regression;
    report::Table t{"samples", "", {text_column("", "sample")}, {}, {}, show::csv};
    for (const auto& in : model.inputs)
        t.columns.push_back(quantity("", "", input::study_parameter_si_key(in.parameter), 6));
    if (reg)
        t.columns.push_back(quantity("", "", reg->predictor_name + "_percent", 6));
    for (const auto& c : sample_numbers)
        t.columns.push_back(quantity("", "", c.key, 6));
    t.columns.push_back(quantity("", "", "peak_transmitted_force_N", 6)); // empty: none
    for (const auto& c : sample_flags)
        t.columns.push_back(text_column("", c.key));
    for (std::size_t i = 0; i < r.outputs.size(); ++i) {
        const core::SampleOutput& o = r.outputs[i];
        std::vector<Cell> cells{Cell::integer(static_cast<long long>(i))};
        for (const double x : o.inputs)
            cells.push_back(Cell::number(x));
        if (reg)
            cells.push_back(Cell::number(o.predictor));
        for (const auto& c : sample_numbers)
            cells.push_back(Cell::number(o.*c.field));
        cells.push_back(Cell::number(o.peak_transmitted_force)); // none: no T, or on the slab
        for (const auto& c : sample_flags)
            cells.push_back(Cell::flag(o.*c.field));
        t.add_row(std::move(cells));
    }
    report::Document doc;
    doc.add(std::move(t));
    return report::render(doc, ReportFormat::Csv);
}

} // namespace rockshed::report
