// The batch of cases and sweep points mapped to report documents: the batch table (a
// column table over the rows: a failed row has no results by construction), the sweep
// sections of `rockshed report`, the pivot and the sizing notes.
#include "rockshed/report/study_report.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/input/study.hpp"
#include "rockshed/report/column_table.hpp"
#include "rockshed/report/compare_report.hpp"
#include "rockshed/report/finite_cushion_report.hpp"
#include "rockshed/report/report.hpp"
#include "study_report_parts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace rockshed::report {

namespace {

using studies::BatchRow;
namespace u = units;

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

// The row's cushion thickness T [m]: its sweep point's, else its case's.
double row_thickness(const BatchRow& r) {
    for (const core::ParameterValue& pv : r.varied)
        if (pv.parameter == core::StudyParameter::Thickness)
            return pv.value;
    return r.source->model.thickness;
}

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
    // The two slab models disagreeing on the block reaching the slab: which one to use.
    if (std::string n = slab_models_note(r.slab, r.finite_cushion, r.summary->penetration_at_end,
                                         row_thickness(r), r.dimension());
        !n.empty())
        out.warnings.push_back(std::move(n));
    return out;
}

// A line of the batch table: its row and, for a row that ran, its results. The columns
// of the inputs are over the row (every row has them); those of the results over the
// results: a failed row has no value there by construction.
struct BatchLine {
    const BatchRow* row;
    std::optional<RanRow> ran;
};
using BatchColumns = report::ColumnTable<BatchLine>;
using InputColumns = BatchColumns::Over<BatchRow>;
using ResultColumns = BatchColumns::Over<RanRow>;

// The index of the field `key` in a record (the layouts of impact_results, slab_results
// and finite_cushion_results, whose fields a row's records repeat in the same order).
std::size_t field_index(const report::Record& layout, std::string_view key) {
    const auto it = std::find_if(layout.fields.begin(), layout.fields.end(),
                                 [&](const report::Field& f) { return f.column.key == key; });
    return static_cast<std::size_t>(it - layout.fields.begin());
}

// The case, the point of the sweep and every input (CSV and JSON: the same columns for
// every slice of a batch; for a reader, the inputs that vary).
void add_input_columns(InputColumns& cols, const std::vector<BatchRow>& rows) {
    cols.add(text_column("#", "row"),
             [](const BatchRow& r) { return Cell::integer(static_cast<long long>(r.index)); });
    cols.add(text_column("case", "case"), [](const BatchRow& r) {
        return Cell::text(r.source ? r.source->name : std::string());
    });
    cols.add(text_column("title", "title", show::json),
             [](const BatchRow& r) { return r.readable() ? Cell::text(r.source->title) : Cell(); });
    cols.add(text_column("varied", "", show::human),
             [](const BatchRow& r) { return Cell::text(input::describe_point(r.varied)); });
    cols.add(text_column("dim", "dimension"), [](const BatchRow& r) {
        return r.readable() ? Cell::text(dimension_keyword(r.dimension())) : Cell();
    });
    cols.add(
        text_column("per metre of depth", "per_metre_depth", show::json), [](const BatchRow& r) {
            return r.readable() ? Cell::flag(r.dimension() == core::Dimension::Plane2D) : Cell();
        });
    for (std::size_t k = 0; k < 2; ++k)
        for (const int part : {0, 1, 2}) {
            constexpr const char* names[] = {"parameter", "value", "unit"};
            cols.add(text_column("", fmt::format("sweep_{}_{}", k + 1, names[part]), show::csv),
                     [k, part](const BatchRow& r) {
                         if (k >= r.varied.size())
                             return Cell();
                         const auto& e = core::study_parameter_entry(r.varied[k].parameter);
                         return part == 0   ? Cell::text(std::string(e.keyword))
                                : part == 1 ? Cell::number(r.varied[k].value / e.si_per_case_unit)
                                            : Cell::text(std::string(e.case_unit));
                     });
        }
    cols.add(text_column("sweep", "sweep", show::json),
             [](const BatchRow& r) { return Cell::nested(sweep_table(r)); });
    for (const auto& in : batch_inputs) {
        const auto& e = core::study_parameter_entry(in.parameter);
        cols.add(quantity(std::string(e.keyword), in.unit,
                          input::study_parameter_si_key(in.parameter), in.decimals, in.to_display,
                          varies(rows, in) ? show::all : show::machine),
                 [p = in.parameter](const BatchRow& r) { return Cell::number(row_input(r, p)); });
    }
}

// JSON: every result of impact_results, slab_results and finite_cushion_results, whether
// the first wave ended and the warnings.
void add_json_result_columns(ResultColumns& cols) {
    const report::Record layout = impact_results(core::ImpactSummary{}, core::Dimension::Plane2D);
    for (std::size_t i = 0; i < layout.fields.size(); ++i) {
        report::Column c = layout.fields[i].column;
        c.show = show::json;
        cols.add(c, [i](const RanRow& r) { return r.values.fields[i].value; });
    }
    const report::Record slab = slab_results(std::nullopt, core::Dimension::Plane2D);
    const report::Record finite = finite_cushion_results(std::nullopt, core::Dimension::Plane2D);
    for (const bool of_slab : {true, false}) {
        const report::Record& part = of_slab ? slab : finite;
        for (std::size_t i = 0; i < part.fields.size(); ++i) {
            report::Column c = part.fields[i].column;
            c.show = show::json;
            c.null_if_absent = false; // as the first wave's: a value not computed is left out
            cols.add(c, [i, of_slab](const RanRow& r) {
                return (of_slab ? r.slab : r.finite).fields[i].value;
            });
        }
    }
    cols.add(text_column("first wave complete", "first_wave_complete", show::json),
             [](const RanRow& r) { return Cell::flag(r.row.summary->first_wave_complete); });
    cols.add(text_column("warnings", "warnings", show::json), [](const RanRow& r) {
        return Cell::nested(report::List{"", "", r.warnings, show::json, true});
    });
}

// Text and CSV: the short columns of the first wave, the slab load, Vσ's interval and the
// finite cushion, relabelled; a force in the unit of the peak force over the rows (the
// layouts are built in 2D).
void add_short_result_columns(ResultColumns& cols, const std::vector<BatchRow>& rows) {
    const report::Record layout = impact_results(core::ImpactSummary{}, core::Dimension::Plane2D);
    const std::string force_unit_2d = force_unit(core::Dimension::Plane2D);
    const std::string rows_force_unit = column_unit(rows, field_index(layout, "peak_force_N"));
    for (const ShortColumn& s : batch_columns) {
        const std::size_t k = field_index(layout, s.key);
        report::Column c = layout.fields[k].column;
        c.label = s.label;
        c.unit = column_unit(rows, k);
        c.show = s.show;
        cols.add(c, [k](const RanRow& r) { return r.values.fields[k].value; });
    }
    auto short_columns = [&](const report::Record& part, const auto& columns, bool of_slab) {
        for (const ShortColumn& s : columns) {
            const std::size_t k = field_index(part, s.key);
            report::Column c = part.fields[k].column;
            c.label = s.label;
            if (c.unit == force_unit_2d)
                c.unit = rows_force_unit;
            c.show = s.show;
            cols.add(c, [k, of_slab](const RanRow& r) {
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
        cols.add(quantity(i.label, rows_force_unit, i.key, 1, u::to_kN,
                          ends ? show::all : show::machine),
                 [&i](const RanRow& r) {
                     const auto& e = r.row.wave_speed_ends;
                     if (!e)
                         return Cell();
                     const studies::WaveSpeedEnd& end = (*e).*(i.end);
                     return i.transmitted ? Cell::number(end.transmitted_force)
                                          : Cell::number(end.peak_force);
                 });
    cols.add(text_column("slab regime", "slab_load_regime", show::machine),
             [](const RanRow& r) { return Cell::text(slab_load_regime(r.row.slab)); });
    cols.add(quantity("Dc", "%", "degree_of_compaction_percent", 1, nullptr, show::machine),
             [](const RanRow& r) { return Cell::number(r.row.degree_of_compaction); });
    short_columns(finite_cushion_results(std::nullopt, core::Dimension::Plane2D),
                  batch_finite_columns, false);
}

// The design formulas' forces (on a 3D block: a 2D row has them only with [codes]
// block_mass), the governing posture of a posture envelope, whether the first wave ended
// and the warnings.
void add_last_result_columns(ResultColumns& cols, const std::vector<BatchRow>& rows) {
    const auto& formulas = core::design_formula_table();
    for (std::size_t k = 0; k < formulas.size(); ++k) {
        const bool any = std::any_of(rows.begin(), rows.end(), [&](const BatchRow& r) {
            return formula_forces(r)[k].has_value();
        });
        cols.add(quantity(std::string(formulas[k].keyword), "kN",
                          std::string(formulas[k].keyword) + "_peak_force_N", 1, u::to_kN,
                          any ? show::all : show::machine),
                 [k](const RanRow& r) { return Cell::number(r.forces[k]); });
    }
    if (std::any_of(rows.begin(), rows.end(),
                    [](const BatchRow& r) { return r.posture.has_value(); }))
        cols.add(text_column("governing posture", "posture"), [](const RanRow& r) {
            return r.row.posture ? Cell::text(std::string(core::posture_entry(*r.row.posture).name))
                                 : Cell();
        }); // only then: the other batches keep their columns
    cols.add(text_column("first wave complete", "first_wave_complete", show::human | show::csv),
             [](const RanRow& r) { return Cell::flag(r.row.summary->first_wave_complete); });
    cols.add(text_column("warnings", "warnings", show::human | show::csv),
             [](const RanRow& r) { return Cell::text(joined(r.warnings)); });
}

// JSON: every result after the status; text and CSV: the short columns, then whether the
// first wave ended and the warnings, then the status. Every format: the inputs that vary
// between rows and the design formulas' peak forces.
report::Table batch_table(const std::vector<BatchRow>& rows) {
    BatchColumns cols;
    InputColumns inputs = cols.over<BatchRow>(&BatchLine::row);
    ResultColumns results =
        cols.over<RanRow>([](const BatchLine& l) { return l.ran ? &*l.ran : nullptr; });
    add_input_columns(inputs, rows);
    add_json_result_columns(results);
    add_short_result_columns(results, rows);
    add_last_result_columns(results, rows);
    std::vector<BatchLine> lines;
    lines.reserve(rows.size());
    for (const BatchRow& r : rows) {
        lines.push_back({&r, std::nullopt});
        if (r.ok())
            lines.back().ran.emplace(ran_row(r));
    }
    const std::string first_result =
        impact_results(core::ImpactSummary{}, core::Dimension::Plane2D).fields[0].column.key;
    return cols.table(
        {"rows", "", {}, {}, report::StatusColumn{"status", "status", "error", first_result}},
        lines, [](const BatchLine& l) {
            return l.ran ? report::Status{} : report::Status{report::Outcome::Failed, l.row->error};
        });
}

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
                              "governing one (posture envelope, ρ_rock = {} kg/m³; with T, by "
                              "the largest F_t of the finite cushion)",
                              r.source->name,
                              format_significant(r.source->sizing.rock_density, 4)));
    }
    return out;
}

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
        .add(text_column("", "model"), Cell::text(study_model_line))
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
    // The point at (x, y) that ran (none: its cells have no value).
    auto point = [&rows](double x, double y) -> const BatchRow* {
        const auto it = std::find_if(rows.begin(), rows.end(), [&](const BatchRow& r) {
            return r.varied[0].value == x && r.varied[1].value == y;
        });
        return it != rows.end() && it->ok() ? &*it : nullptr;
    };
    report::ColumnTable<double> cols;
    cols.number(quantity(std::string(e1.keyword), d1.unit, input::study_parameter_si_key(p1), 3,
                         d1.to_display),
                [](double x) { return x; });
    for (const auto& q : pivot_quantities)
        for (const double y : b) {
            const std::string shown = format_significant(d2.shown(y));
            report::Column c =
                quantity(fmt::format("{} at {} = {} {}", q.label, e2.keyword, shown, d2.unit), fu,
                         fmt::format("{}_{}_{}", q.key, e2.keyword, shown), 1, u::to_kN);
            c.null_if_absent = true;
            cols.over<BatchRow>([point, y](double x) { return point(x, y); }).number(c, q.value);
        }
    report::Table t = cols.table(
        {"pivot",
         fmt::format("Peak forces over {} (rows) and {} (columns)", e1.keyword, e2.keyword),
         {}},
        a);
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

} // namespace rockshed::report
