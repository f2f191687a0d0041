// The tables and keys of a case file, and their Markdown reference. Defaults are not
// repeated here: they are the in-class defaults of the structs the readers fill (core,
// dem), described in the docs. The check of a document is in case_schema_check.cpp.
#include "rockshed/io/case_schema.hpp"

#include "rockshed/core/geometry.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/core/study_parameters.hpp"
#include "rockshed/io/data_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <limits>
#include <optional>
#include <stdexcept>

namespace rockshed::io {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------- key builders

KeySpec number(std::string key, Quantity q, Range range, std::string doc,
               Need need = Need::Optional) {
    return {std::move(key), ValueType::Number, q, range, need, {}, std::move(doc)};
}

KeySpec integer(std::string key, Range range, std::string doc, Need need = Need::Optional) {
    return {std::move(key), ValueType::Integer, Quantity::Count, range, need, {}, std::move(doc)};
}

KeySpec flag(std::string key, std::string doc) {
    return {std::move(key), ValueType::Boolean, Quantity::Dimensionless, {}, Need::Optional, {},
            std::move(doc)};
}

KeySpec text(std::string key, std::string doc, Need need = Need::Optional) {
    return {std::move(key), ValueType::String, Quantity::Dimensionless, {}, need, {},
            std::move(doc)};
}

KeySpec choice(std::string key, std::vector<std::string> choices, std::string doc,
               Need need = Need::Optional) {
    return {std::move(key), ValueType::Choice,  Quantity::Dimensionless, {},
            need,           std::move(choices), std::move(doc)};
}

template <class Table> std::vector<std::string> keywords(const Table& table) {
    std::vector<std::string> out;
    for (const auto& e : table)
        out.emplace_back(e.keyword);
    return out;
}

Quantity quantity_of_unit(std::string_view unit) {
    for (const auto& e : quantity_table())
        if (e.unit == unit && e.quantity != Quantity::Count)
            return e.quantity;
    throw std::logic_error(fmt::format("no quantity has the unit \"{}\"", unit));
}

// A key of [block], [impact] or [cushion] that parameter studies vary: its unit and
// range are those of core::study_parameter_table(), so that a study and a case agree.
KeySpec study_key(core::StudyParameter p, std::string doc, Need need = Need::Optional,
                  ValueType type = ValueType::Number) {
    const auto& e = core::study_parameter_entry(p);
    return {std::string(e.keyword), type, quantity_of_unit(e.case_unit),
            physical_range(e),      need, {},
            std::move(doc)};
}

// "diameter" -> "shapes flat, cap, hemisphere, cone" (from core::shape_table()).
std::string shapes_reading(std::string_view key) {
    std::vector<std::string> shapes;
    for (const auto& s : core::shape_table())
        if (std::find(s.keys.begin(), s.keys.end(), key) != s.keys.end())
            shapes.emplace_back(s.keyword);
    return fmt::format("shape{} {}", shapes.size() == 1 ? "" : "s", fmt::join(shapes, ", "));
}

KeySpec shape_key(core::StudyParameter p, std::string doc, Need need) {
    KeySpec k = study_key(p, std::move(doc), need);
    k.doc += fmt::format(" ({})", shapes_reading(k.key));
    return k;
}

// ---------------------------------------------------------------- the tables

std::vector<TableSpec> model_tables() {
    using core::StudyParameter;
    const Range positive = Range::positive(), non_negative = Range::non_negative();
    const Need cond = Need::Conditional;
    KeySpec points{"points",
                   ValueType::NumberRows,
                   Quantity::Length,
                   {},
                   cond,
                   {},
                   "outline as [radius, height] rows from the lowest point, monotone"};
    points.doc += fmt::format(" ({})", shapes_reading("points"));
    return {
        {"case", CasePart::Title, "what the case is", {text("title", "title of the reports")}},
        {"block",
         CasePart::Model,
         "the falling block",
         {
             study_key(StudyParameter::Mass, "block mass (2D: per metre of depth)", Need::Required),
             choice("dimension", {"2d", "3d"},
                    "2d: plane strain, per metre of depth; 3d: axisymmetric", Need::Required),
             choice("shape", keywords(core::shape_table()),
                    "shape of the lower surface (`rockshed list shapes`); required unless "
                    "posture = \"envelope\"",
                    cond),
             choice("posture", {"given", "envelope"},
                    "given: the shape as written (default); envelope: a natural block of "
                    "mass and rock_density as a sphere, a flat face and a corner (docs/model.md)"),
             number("rock_density", Quantity::Density, Range::positive(),
                    "posture envelope: density of the rock", cond),
             shape_key(StudyParameter::Diameter, "block diameter (2D: width) D", cond),
             shape_key(StudyParameter::EdgeRadius, "rounding of the flat base's edge",
                       Need::Optional),
             shape_key(StudyParameter::CapRadius, "radius of curvature R of the cap", cond),
             shape_key(StudyParameter::CapHeight, "height h of the cap", cond),
             shape_key(StudyParameter::ApexAngle, "apex angle of the cone", cond),
             points,
         }},
        {"impact",
         CasePart::Model,
         "how the block arrives: height or velocity, one of them",
         {
             study_key(StudyParameter::Height, "free-fall height H: v0 = √(2 g H)", cond),
             study_key(StudyParameter::Velocity, "impact velocity v0", cond),
         }},
        {"cushion",
         CasePart::Model,
         "the sand or gravel cushion",
         {
             study_key(StudyParameter::Density, "dry density ρ (2D DEM: area density × 1 m)",
                       Need::Required),
             study_key(StudyParameter::Thickness, "cushion thickness T", Need::Required),
             study_key(StudyParameter::WaveSpeed,
                       "stress-wave velocity Vσ, or a regression table [cushion.wave_speed]",
                       Need::Required, ValueType::NumberOrTable),
             choice("material", {"sand", "gravel", "other"}, "cushion material"),
         }},
        {"cushion.wave_speed",
         CasePart::Model,
         "Vσ from a regression on the cushion's density (docs/wave-speed-and-design-formulas.md)",
         {
             text("data", "data file of the tests, relative to the case file's folder",
                  Need::Required),
             text("material", "material of the data file's rows to fit", Need::Required),
             choice("predictor", density_predictor_keywords(), "density measure of the fit",
                    Need::Required),
             number("value", Quantity::Percent, Range::any(), "the cushion's Dr or Dc",
                    Need::Required),
             flag("allow_extrapolation", "use the line outside the data's range"),
         }},
        {"solver",
         CasePart::Model,
         "time integration of the model",
         {
             choice("integrator", keywords(core::integrator_table()),
                    "adaptive (default) or the paper's fixed-step scheme"),
             number("dt", Quantity::Time, positive, "step of integrator = \"paper\""),
             number("duration", Quantity::Time, non_negative, "simulated time (0: default)"),
             number("rtol", Quantity::Dimensionless, Range::closed(1e-14, 1e-2),
                    "relative tolerance of integrator = \"adaptive\""),
             number("end_fraction", Quantity::Dimensionless, Range::open(0.0, 1.0),
                    "the first wave ends when F falls below this fraction of the peak"),
             number("output_interval", Quantity::Time, non_negative,
                    "waveform spacing (0: the integrator's steps)"),
             choice("end_criterion", {"force", "velocity"}, "what ends the first wave"),
             flag("gravity", "include M g"),
         }},
        {"codes",
         CasePart::Model,
         "inputs of the design formulas (`rockshed compare`)",
         {
             number("lame_constant", Quantity::Pressure, positive, "Lamé constant λ"),
             number("plate_load_modulus", Quantity::Pressure, positive,
                    "modulus from a plate load test"),
             number("friction_angle", Quantity::Angle, Range::open(0.0, 90.0),
                    "internal friction angle of the cushion"),
             number("unit_weight", Quantity::UnitWeight, positive, "unit weight of the cushion"),
             number("contact_modulus", Quantity::Pressure, positive, "contact modulus"),
             number("block_radius", Quantity::Length, positive, "block radius (3D formulas)"),
             number("block_mass", Quantity::Mass, positive, "block mass (3D formulas)"),
             number("alpha", Quantity::Dimensionless, Range::closed(1.0, inf),
                    "cushion thickness factor α, given"),
             choice("alpha_form", {"D_over_T_pow_0.5", "T_over_D_pow_-0.58"},
                    "rule for α instead of a value"),
         }},
    };
}

std::vector<TableSpec> dem_cushion_tables() {
    const Range positive = Range::positive(), non_negative = Range::non_negative();
    const Range friction{0.0, 90.0, true, false};
    return {
        {"dem",
         CasePart::DemCushion,
         "the embedded 2D DEM (docs/dem.md); defaults: seed paper Table 1",
         {
             number("time_step", Quantity::Time, positive, "time step of the runs"),
             integer("seed", non_negative, "seed of the packing"),
             flag("cache", "reuse packings from the cache"),
             text("cache_dir", "packing cache, relative to the case file's folder"),
             number("overlap_warning_ratio", Quantity::Dimensionless, positive,
                    "warn when an overlap exceeds this fraction of the smaller radius"),
         }},
        {"dem.particles",
         CasePart::DemCushion,
         "the grains: clumps of three discs",
         {
             number("d_min", Quantity::Length, positive, "smallest disc diameter"),
             number("d_max", Quantity::Length, positive, "largest disc diameter (>= d_min)"),
             number("density", Quantity::Density, positive, "grain density"),
         }},
        {"dem.contact",
         CasePart::DemCushion,
         "the linear contact law",
         {
             number("normal_stiffness", Quantity::Stiffness, positive, "k_n"),
             number("shear_stiffness", Quantity::Stiffness, non_negative, "k_s"),
             number("normal_damping_ratio", Quantity::Dimensionless, non_negative, "h_n"),
             number("shear_damping_ratio", Quantity::Dimensionless, non_negative, "h_s"),
             number("friction_angle", Quantity::Angle, friction, "Coulomb slider: μ = tan φ"),
             choice("no_tension", {"total_force", "spring_only"}, "what may not pull"),
         }},
        {"dem.packing",
         CasePart::DemCushion,
         "the box and how the cushion is packed",
         {
             number("width", Quantity::Length, positive, "box width W"),
             number("thickness", Quantity::Length, positive, "cushion thickness T"),
             number("deposition_friction_angle", Quantity::Angle, friction,
                    "friction during deposition (densifies the packing)"),
             number("boundary_disc_diameter", Quantity::Length, positive,
                    "discs of the base and the walls"),
             number("time_step", Quantity::Time, positive, "time step of the packing"),
             number("target_void_ratio", Quantity::Dimensionless, Range::open(0.0, 10.0),
                    "void ratio the deposition friction is calibrated to"),
             number("fill_factor", Quantity::Dimensionless, Range::closed(1.0, 3.0),
                    "grains generated per grain that fits"),
             flag("calibrate_deposition_friction", "search the friction for target_void_ratio"),
             number("void_ratio_tolerance", Quantity::Dimensionless, positive,
                    "tolerance of that search"),
             integer("max_calibration_runs", Range::closed(1, 50), "packings the search may make"),
             number("rest_speed", Quantity::Speed, positive, "at rest below this speed"),
             number("deposition_rest_speed", Quantity::Speed, positive,
                    "deposition over below this speed"),
             number("max_deposition_time", Quantity::Time, positive, "deposition time cap"),
             number("max_settle_time", Quantity::Time, positive, "settling time cap"),
             number("interior_margin", Quantity::Length, non_negative,
                    "margin of the window the void ratio is measured in"),
         }},
    };
}

std::vector<TableSpec> dem_run_tables() {
    const Range positive = Range::positive(), non_negative = Range::non_negative();
    return {
        {"dem.scene",
         CasePart::DemRun,
         "a DEM run on the case's block (docs/validation.md)",
         {
             choice("mode", {"free_fall", "constant_velocity"}, "how the block moves"),
             number("velocity", Quantity::Speed, positive, "impact or loading velocity"),
             number("surface_disc_diameter", Quantity::Length, positive,
                    "discs of the block's outline (round its edges)"),
             number("surface_spacing_ratio", Quantity::Dimensionless, Range{0.0, 2.0, false, true},
                    "spacing of the outline discs over their diameter"),
             number("block_height", Quantity::Length, non_negative, "height of the block of discs"),
             number("interior_spacing", Quantity::Length, non_negative,
                    "spacing of the block's inner discs"),
             number("min_size_ratio", Quantity::Dimensionless, positive, "least D / d_max"),
             number("min_width_ratio", Quantity::Dimensionless, positive,
                    "warn when W / D is smaller"),
             number("duration", Quantity::Time, non_negative, "run length (0: automatic)"),
             number("max_duration", Quantity::Time, positive, "cap of an automatic run length"),
             number("end_penetration", Quantity::Length, non_negative,
                    "constant velocity: stop at this S (0: automatic)"),
             number("output_interval", Quantity::Time, positive, "sample interval"),
             number("average_window", Quantity::Time, non_negative,
                    "moving average the peaks are read from"),
             number("cell_size", Quantity::Length, positive, "stress cells"),
             number("observation_penetration", Quantity::Length, positive,
                    "S at which stresses are read"),
             number("gap", Quantity::Length, non_negative, "initial gap above the grains"),
             number("arrival_threshold", Quantity::LineForce, positive,
                    "base force rise that marks the wave's arrival"),
             number("snapshot_interval", Quantity::Time, non_negative, "VTK snapshots (0: none)"),
         }},
        {"dem.calibration",
         CasePart::DemRun,
         "the Vσ calibration (`rockshed dem calibrate`, `check`)",
         {
             {"velocities",
              ValueType::NumberList,
              Quantity::Speed,
              positive,
              Need::Optional,
              {},
              "loading velocities (default: 1/4 to 1 of v0)"},
             number("target_wave_speed", Quantity::Speed, positive, "search k_n for this Vσ"),
             choice("definition", {"arrival", "loading", "waveform"},
                    "Vσ definition of the search"),
             integer("seeds", Range::closed(1, 100),
                     "packing seeds of the calibration and the check, from [dem] seed (default 3)"),
             number("tolerance", Quantity::Dimensionless, Range::open(0.0, 1.0),
                    "relative tolerance of the search"),
             integer("max_iterations", Range::closed(1, 50), "runs the search may make"),
             number("resettle_time", Quantity::Time, positive, "settling after a stiffness change"),
         }},
    };
}

std::vector<TableSpec> sweep_tables() {
    const Range steps = Range::closed(2, static_cast<double>(max_sweep_axis_points));
    auto axis = [&](std::string path, std::string doc) {
        const Need cond = Need::Conditional;
        return TableSpec{std::move(path),
                         CasePart::Sweep,
                         std::move(doc),
                         {
                             choice("parameter", keywords(core::study_parameter_table()),
                                    "the swept input", Need::Required),
                             {"values",
                              ValueType::NumberList,
                              Quantity::OfParameter,
                              {},
                              cond,
                              {},
                              "the values (or from, to, steps)"},
                             number("from", Quantity::OfParameter, {}, "first value", cond),
                             number("to", Quantity::OfParameter, {}, "last value", cond),
                             integer("steps", steps, "number of values, both ends included", cond),
                             choice("spacing", {"linear", "log"}, "spacing from `from` to `to`"),
                         }};
    };
    return {axis("sweep", "one input over a list or a range (docs/studies.md)"),
            axis("sweep.second", "a second input: the sweep becomes a grid")};
}

// [uncertainty.NAME]: one distribution per study parameter, in the parameter's unit.
TableSpec distribution_table(std::string path, Quantity q, Range range, bool regression) {
    std::vector<std::string> kinds{"normal", "lognormal", "uniform"};
    if (regression)
        kinds.emplace_back("regression");
    const Need cond = Need::Conditional;
    TableSpec t{std::move(path),
                CasePart::Uncertainty,
                "",
                {
                    choice("distribution", kinds, "distribution of the input", Need::Required),
                    number("mean", q, range, "normal, lognormal: mean (default: the case's value)"),
                    number("std", q, Range::positive(), "normal, lognormal: std (or cov)", cond),
                    number("cov", Quantity::Dimensionless, Range::positive(),
                           "normal, lognormal: std / mean (or std)", cond),
                    number("low", q, range, "uniform: lower end", cond),
                    number("high", q, range, "uniform: upper end", cond),
                }};
    if (regression) {
        t.keys.push_back(choice("scatter", {"student_t", "normal", "none"},
                                "regression: scatter of Vσ about the line"));
        t.keys.push_back(number("floor", q, Range::non_negative(),
                                "Vσ samples at or below max(v0, floor) are redrawn (default 0: "
                                "the sample's v0)"));
    }
    return t;
}

std::vector<TableSpec> uncertainty_tables() {
    std::vector<TableSpec> out{
        {"uncertainty",
         CasePart::Uncertainty,
         "Monte Carlo of the case: one sub-table per uncertain input (docs/studies.md)",
         {
             integer("samples",
                     Range::closed(static_cast<double>(min_monte_carlo_samples),
                                   static_cast<double>(max_monte_carlo_samples)),
                     "number of samples", Need::Required),
             integer("seed", Range::non_negative(), "seed of the samples"),
             number("confidence", Quantity::Dimensionless, Range::closed(0.5, 0.999),
                    "confidence of the intervals"),
             number("rtol", Quantity::Dimensionless, Range::closed(1e-14, 1e-2),
                    "relative tolerance of the adaptive integrator"),
         }}};
    for (const auto& e : core::study_parameter_table()) {
        const bool wave_speed = e.kind == core::StudyParameter::WaveSpeed;
        TableSpec t =
            distribution_table("uncertainty." + std::string(e.keyword),
                               quantity_of_unit(e.case_unit), physical_range(e), wave_speed);
        t.doc = fmt::format("{} as a distribution", e.name);
        out.push_back(std::move(t));
        if (wave_speed) {
            TableSpec x = distribution_table("uncertainty.wave_speed.predictor", Quantity::Percent,
                                             Range::any(), false);
            x.doc = "regression: the density measure as a distribution";
            out.push_back(std::move(x));
        }
    }
    return out;
}

std::string parent_of(std::string_view path) {
    const auto dot = path.rfind('.');
    return dot == std::string_view::npos ? "" : std::string(path.substr(0, dot));
}

// ---------------------------------------------------------------- markdown

std::string_view type_name(ValueType t) {
    switch (t) {
    case ValueType::Number:
        return "number";
    case ValueType::Integer:
        return "integer";
    case ValueType::Boolean:
        return "true/false";
    case ValueType::String:
        return "string";
    case ValueType::Choice:
        return "choice";
    case ValueType::NumberList:
        return "list of numbers";
    case ValueType::NumberRows:
        return "rows of numbers";
    case ValueType::NumberOrTable:
        return "number or table";
    }
    return "";
}

std::string_view need_name(Need n) {
    switch (n) {
    case Need::Optional:
        return "optional";
    case Need::Required:
        return "required";
    case Need::Conditional:
        return "conditional";
    }
    return "";
}

std::string valid_values(const KeySpec& k) {
    if (k.type == ValueType::Choice) {
        std::vector<std::string> quoted;
        for (const auto& c : k.choices)
            quoted.push_back("`" + c + "`");
        return fmt::format("{}", fmt::join(quoted, ", "));
    }
    const bool numeric = k.type == ValueType::Number || k.type == ValueType::Integer ||
                         k.type == ValueType::NumberList || k.type == ValueType::NumberOrTable;
    if (!numeric)
        return "";
    if (k.quantity == Quantity::OfParameter)
        return "the parameter's range";
    const std::string d = k.range.describe("");
    return d == "a finite number" ? "any" : d;
}

std::string_view read_by(CasePart p) {
    switch (p) {
    case CasePart::Title:
        return "every command";
    case CasePart::Model:
        return "impact, compare, report, batch, uncertainty, bench, dem impact, dem calibrate, "
               "check";
    case CasePart::DemCushion:
        return "dem pack, dem bench, dem impact, dem calibrate, check";
    case CasePart::DemRun:
        return "dem impact, dem calibrate, check";
    case CasePart::Sweep:
        return "batch";
    case CasePart::Uncertainty:
        return "uncertainty";
    }
    return "";
}

} // namespace

// ---------------------------------------------------------------- public

const std::vector<QuantityEntry>& quantity_table() {
    static const std::vector<QuantityEntry> table{
        {Quantity::Dimensionless, "dimensionless", ""},
        {Quantity::Count, "count", ""},
        {Quantity::Percent, "density measure", "%"},
        {Quantity::Length, "length", "m"},
        {Quantity::Mass, "mass", "kg"},
        {Quantity::Time, "time", "s"},
        {Quantity::Speed, "speed", "m/s"},
        {Quantity::Density, "density", "kg/m³"},
        {Quantity::UnitWeight, "unit weight", "N/m³"},
        {Quantity::Pressure, "pressure", "Pa"},
        {Quantity::Stiffness, "stiffness", "N/m"},
        {Quantity::LineForce, "force per metre", "N/m"},
        {Quantity::Angle, "angle", "deg"},
        {Quantity::OfParameter, "the parameter's", "the parameter's unit"},
    };
    return table;
}

std::string_view unit_of(Quantity q) {
    for (const auto& e : quantity_table())
        if (e.quantity == q)
            return e.unit;
    throw std::logic_error("quantity missing from quantity_table()");
}

const KeySpec* TableSpec::key(std::string_view name) const {
    for (const auto& k : keys)
        if (k.key == name)
            return &k;
    return nullptr;
}

bool TableSpec::has_required_key(std::string_view name) const {
    const KeySpec* k = key(name);
    return k && k->need == Need::Required;
}

CaseSchema::CaseSchema(std::vector<TableSpec> tables) : tables_(std::move(tables)) {
    if (!table(""))
        tables_.insert(tables_.begin(), TableSpec{"", CasePart::Title, "the case file", {}});
    for (const auto& t : tables_)
        if (!t.path.empty() && !table(parent_of(t.path)))
            throw std::logic_error("schema table [" + t.path + "] has no parent table");
}

const TableSpec* CaseSchema::table(std::string_view path) const {
    for (const auto& t : tables_)
        if (t.path == path)
            return &t;
    return nullptr;
}

std::vector<const TableSpec*> CaseSchema::children(std::string_view path) const {
    std::vector<const TableSpec*> out;
    for (const auto& t : tables_)
        if (!t.path.empty() && parent_of(t.path) == path)
            out.push_back(&t);
    return out;
}

std::string CaseSchema::markdown() const {
    std::string out =
        "# Case-file tables and keys\n\n"
        "Generated from the schema in `src/io/case_schema.cpp` (a test keeps this file equal to "
        "it). A case file holds only these tables and keys: any other is an error that names its "
        "file, line and key. Numbers are in the unit given (SI; angles in degrees); defaults are "
        "those of the seed paper and are described in docs/model.md, docs/dem.md and "
        "docs/studies.md. A conditional key is needed by some settings: its meaning says which.\n";
    for (const auto& t : tables_) {
        if (t.path.empty())
            continue;
        std::string doc = t.doc;
        doc[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(doc[0])));
        out += fmt::format("\n## [{}]\n\n{}. Read by: {}.\n\n", t.path, doc, read_by(t.part));
        if (t.keys.empty())
            continue;
        out += "| key | value | unit | valid | needed | meaning |\n|---|---|---|---|---|---|\n";
        for (const auto& k : t.keys) {
            const bool numeric = k.type != ValueType::Boolean && k.type != ValueType::String &&
                                 k.type != ValueType::Choice;
            out += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", k.key, type_name(k.type),
                               numeric ? k.unit() : "", valid_values(k), need_name(k.need), k.doc);
        }
    }
    return out;
}

Range physical_range(const core::StudyParameterEntry& e) {
    return Range{e.lower, e.upper, e.lower_inclusive, e.upper_inclusive};
}

const CaseSchema& case_schema() {
    static const CaseSchema schema = [] {
        std::vector<TableSpec> tables;
        for (auto part : {model_tables(), dem_cushion_tables(), dem_run_tables(), sweep_tables(),
                          uncertainty_tables()})
            for (auto& t : part)
                tables.push_back(std::move(t));
        return CaseSchema(std::move(tables));
    }();
    return schema;
}

} // namespace rockshed::io
