// The tables and keys of a case file, and their Markdown reference. Defaults are not
// repeated here: they are the in-class defaults of the structs the readers fill (core,
// dem), described in the docs. The check of a document is in case_schema_check.cpp.
#include "rockshed/input/case_schema.hpp"

#include "rockshed/dem/packing_fields.hpp"
#include "rockshed/dem/scene_fields.hpp"
#include "rockshed/lammps/scene3d_fields.hpp"

#include "rockshed/core/geometry.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/core/postures.hpp"
#include "rockshed/core/study_parameters.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/input/data_table.hpp"
#include "rockshed/input/plausibility.hpp"
#include "rockshed/input/settings_fields.hpp"
#include "rockshed/input/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace rockshed::input {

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

// The quantity of a field table's SI unit (dem/packing_fields.hpp, dem/scene_fields.hpp;
// "N/m" is a force per metre there, not a stiffness).
Quantity field_quantity(std::string_view unit) {
    if (unit == "m")
        return Quantity::Length;
    if (unit == "s")
        return Quantity::Time;
    if (unit == "m/s")
        return Quantity::Speed;
    if (unit == "kg/m^3")
        return Quantity::Density;
    if (unit == "N/m")
        return Quantity::LineForce;
    return Quantity::Dimensionless;
}

// The keys of [dem.particles] or [dem.packing]: the packing's field table
// (dem/packing_fields.hpp), where each field's unit and range are written once.
std::vector<KeySpec> packing_keys(dem::PackingCaseTable table) {
    const auto quantity_of = [](const dem::PackingField& f) {
        return f.case_angle ? Quantity::Angle : field_quantity(f.unit);
    };
    std::vector<KeySpec> keys;
    for (const dem::PackingField& f : dem::packing_field_table()) {
        if (f.case_table != table)
            continue;
        const std::string key(f.case_key), doc(f.meaning);
        // The case file gives a friction coefficient as its angle φ in degrees, in [0, 90).
        const Range range =
            f.case_angle ? Range{0.0, 90.0, true, false} : f.range.value_or(Range::any());
        if (f.kind == dem::PackingFieldKind::Flag)
            keys.push_back(flag(key, doc));
        else if (f.kind == dem::PackingFieldKind::Count)
            keys.push_back(integer(key, range, doc));
        else
            keys.push_back(number(key, quantity_of(f), range, doc));
    }
    return keys;
}

// The keys of [dem.scene]: the loading mode and the scene's field table
// (dem/scene_fields.hpp), where each number's unit and range are written once.
std::vector<KeySpec> scene_keys() {
    std::vector<KeySpec> keys{
        choice("mode", {"free_fall", "constant_velocity"}, "how the block moves")};
    for (const dem::SceneField& f : dem::scene_field_table())
        keys.push_back(
            number(std::string(f.key), field_quantity(f.unit), f.range, std::string(f.meaning)));
    return keys;
}

// [block] posture: the rules that choose the governing posture, named as the reports name
// them (core::posture_rule_name; docs/model.md, "Block postures").
std::string posture_doc() {
    using core::PostureRule;
    return fmt::format(
        "given: the shape as written (default); envelope: a natural block of mass and "
        "rock_density as a sphere, a flat face and a corner, every command running the "
        "governing one, chosen with T by {} (a posture in its reaches_slab regime before any "
        "other), with T and "
        "the finite cushion off (a Monte Carlo's) by {}, without T by {}; reports name the "
        "rule (JSON governing_posture_rule); a posture a model refuses fails the case "
        "(docs/model.md)",
        core::posture_rule_name(PostureRule::FiniteCushion),
        core::posture_rule_name(PostureRule::TransmittedForce),
        core::posture_rule_name(PostureRule::FirstWave));
}

// [case] and [block]: the block and its shape.
std::vector<TableSpec> case_and_block_tables() {
    using core::StudyParameter;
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
             choice("posture", {"given", "envelope"}, posture_doc()),
             // At most the densest natural solids, osmium and iridium, about 22.6 t/m³ (CRC
             // Handbook of Chemistry and Physics, the elements' densities: Os 22.59, Ir 22.56
             // g/cm³): a denser block is no rock; within it, a value outside rock's range
             // is a warning (plausibility.cpp).
             number("rock_density", Quantity::Density, {0.0, 22600.0, false, true},
                    "density ρ_r of the rock: posture envelope, or size_from_mass (above 22600 "
                    "kg/m³, the densest natural solid, an error)",
                    cond),
             flag("size_from_mass",
                  "the block's diameter from mass and rock_density, re-derived wherever a study "
                  "varies the mass (shapes hemisphere and flat: the sphere or the cube of the "
                  "volume, docs/model.md); default false: D as given"),
             shape_key(StudyParameter::Diameter, "block diameter (2D: width) D", cond),
             shape_key(StudyParameter::EdgeRadius, "rounding of the flat base's edge",
                       Need::Optional),
             shape_key(StudyParameter::CapRadius, "radius of curvature R of the cap", cond),
             shape_key(StudyParameter::CapHeight, "height h of the cap", cond),
             shape_key(StudyParameter::ApexAngle, "apex angle of the cone", cond),
             points,
         }},
    };
}

// [impact] and [cushion]: the impact and the cushion with its Vσ.
std::vector<TableSpec> impact_and_cushion_tables() {
    using core::StudyParameter;
    const Range positive = Range::positive();
    const Need cond = Need::Conditional;
    return {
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
             choice("material", keywords(cushion_material_table()), "cushion material"),
             number("max_dry_density", Quantity::Density, positive,
                    "maximum dry density ρ_max of the Proctor test: Dc = ρ/ρ_max for "
                    "[cushion.wave_speed] without a value"),
             number("min_void_ratio", Quantity::Dimensionless, positive,
                    "e_min of the relative-density tests (with max_void_ratio and "
                    "grain_density: Dr for [cushion.wave_speed] without a value)"),
             number("max_void_ratio", Quantity::Dimensionless, positive,
                    "e_max of the relative-density tests"),
             number("grain_density", Quantity::Density, positive,
                    "grain (particle) density ρ_s: void ratio e = ρ_s/ρ − 1"),
         }},
        {"cushion.wave_speed",
         CasePart::Model,
         "Vσ from a regression on the cushion's density (docs/wave-speed-and-design-formulas.md)",
         {
             text("data",
                  "data file of the tests (data/seed_paper_table2.csv or a site's own table "
                  "with the same columns), relative to the case file's folder",
                  Need::Required),
             text("material", "material of the data file's rows to fit", Need::Required),
             choice("predictor", keywords(density_predictor_table()), "density measure of the fit",
                    Need::Required),
             number("value", Quantity::Percent, Range::any(),
                    "the cushion's Dr or Dc; without it, derived from [cushion] density and "
                    "max_dry_density (Dc) or min_void_ratio, max_void_ratio, grain_density (Dr)",
                    Need::Conditional),
             flag("allow_extrapolation", "use the line outside the data's range"),
         }},
        {"cushion.dem_calibration",
         CasePart::Model,
         "where a given Vσ came from: a DEM calibration (`rockshed dem calibrate`); a case "
         "that differs from it is warned (docs/dem.md)",
         {
             number("density", Quantity::Density, positive,
                    "dry density of the calibration's cushion (2D: its area density × 1 m)",
                    Need::Required),
             number("diameter", Quantity::Length, positive,
                    "diameter (2D: width) of the calibration's block"),
             number("thickness", Quantity::Length, positive,
                    "thickness of the calibration's cushion"),
             choice("dimension", {"2d", "3d"},
                    "dimension of the calibration (default 2d: the embedded DEM is plane)"),
         }},
    };
}

// A number of a settings field table (input/settings_fields.hpp): its quantity, range and
// meaning written once there, the default the struct's own in-class default.
template <class S> KeySpec settings_key(const SettingsField<S>& f) {
    const std::string key(f.key);
    const double fallback = f.get(S{});
    if (f.quantity == Quantity::Count)
        return integer(key, f.range, fmt::format("{}; default {:g}", f.meaning, fallback));
    const std::string_view unit = unit_of(f.quantity);
    return number(
        key, f.quantity, f.range,
        fmt::format("{}; default {:g}{}{}", f.meaning, fallback, unit.empty() ? "" : " ", unit));
}

// [solver]: the integrator, the numbers of its field table, the end criterion and gravity.
std::vector<KeySpec> solver_keys() {
    std::vector<KeySpec> keys{choice("integrator", keywords(core::integrator_table()),
                                     "adaptive (default) or the paper's fixed-step scheme")};
    for (const SolverField& f : solver_field_table())
        keys.push_back(settings_key(f));
    keys.push_back(
        choice("end_criterion", {"force", "velocity"}, "what ends the first wave (default force)"));
    keys.push_back(flag("gravity", "include M g (default true; false with v0 = 0 is an error: "
                                   "nothing would move the block)"));
    return keys;
}

// [solver] and [codes]: the integrator and the design formulas' inputs.
std::vector<TableSpec> solver_and_codes_tables() {
    using core::StudyParameter;
    const Range positive = Range::positive();
    return {
        {"solver", CasePart::Model, "time integration of the model", solver_keys()},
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

std::vector<TableSpec> model_tables() {
    std::vector<TableSpec> t = case_and_block_tables();
    for (auto part : {impact_and_cushion_tables(), solver_and_codes_tables()})
        t.insert(t.end(), part.begin(), part.end());
    return t;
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
             text("cache_dir", "packing cache, relative to the case file's folder; inside that "
                               "folder or the user cache (elsewhere: --cache-dir)"),
             number("overlap_warning_ratio", Quantity::Dimensionless, positive,
                    "warn when an overlap exceeds this fraction of the smaller radius"),
         }},
        {"dem.particles", CasePart::DemCushion, "the grains: clumps of three discs",
         packing_keys(dem::PackingCaseTable::Particles)},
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
        {"dem.packing", CasePart::DemCushion, "the box and how the cushion is packed",
         packing_keys(dem::PackingCaseTable::Packing)},
    };
}

std::vector<TableSpec> dem_run_tables() {
    const Range positive = Range::positive();
    std::vector<TableSpec> tables{
        {"dem.scene", CasePart::DemRun, "a DEM run on the case's block (docs/validation.md)",
         scene_keys()},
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
                    "Vσ definition of the search (default arrival)"),
         }},
    };
    TableSpec& calibration = tables.back();
    for (const CalibrationField& f : calibration_field_table())
        calibration.keys.push_back(settings_key(f));
    return tables;
}

// The schema's range of a 3D scene field: its own, widened to 0 where 0 means a default
// (time_step = 0: automatic); a friction coefficient is given as its angle φ in degrees,
// in [0, 90).
Range scene3d_key_range(const lammps::Scene3dField& f) {
    if (f.case_key == "friction_angle")
        return Range{0.0, 90.0, true, false};
    if (!f.zero_means.empty())
        return Range{0.0, f.range.hi, true, f.range.hi_inclusive};
    return f.range;
}

// One [dem.scene3d] key of the field table (lammps/scene3d_fields.hpp): its unit and range
// written once there; the meaning (which says what 0 means) adds the range of the values
// other than 0 and the bounds on other fields.
KeySpec scene3d_key(const lammps::Scene3dField& f) {
    std::string doc(f.meaning);
    if (!f.zero_means.empty())
        doc += "; otherwise " + f.range.describe(f.unit);
    if (!f.bound.empty())
        doc += "; " + std::string(f.bound);
    const std::string key(f.case_key);
    if (f.kind == lammps::Scene3dFieldKind::Flag)
        return flag(key, doc);
    if (f.kind == lammps::Scene3dFieldKind::Count)
        return integer(key, scene3d_key_range(f), doc);
    // "N/m" is the contact stiffness here (dem's tables: a force per metre).
    const Quantity q = f.case_key == "friction_angle" ? Quantity::Angle
                       : f.unit == "N/m"              ? Quantity::Stiffness
                                                      : field_quantity(f.unit);
    return number(key, q, scene3d_key_range(f), doc);
}

// [dem.scene3d]: the 3D scene through LAMMPS (lammps::Scene3dDefinition): the rows of its
// field table that [dem.scene3d] sets, with the choices and the ratios beside them.
std::vector<TableSpec> dem_scene3d_tables() {
    const auto ratio = [](std::string key, std::string doc) {
        return number(std::move(key), Quantity::Dimensionless, Range::positive(), std::move(doc));
    };
    std::vector<KeySpec> keys;
    for (const lammps::Scene3dField& f : lammps::scene3d_field_table()) {
        if (f.table != lammps::Scene3dCaseTable::Scene3d)
            continue;
        keys.push_back(scene3d_key(f));
        if (f.case_key == "cushion_width")
            keys.push_back(ratio("width_ratio", "W / D instead of cushion_width"));
        else if (f.case_key == "d_max")
            keys.push_back(ratio("size_ratio", "D / d_max instead of d_max (default 12)"));
        else if (f.case_key == "fill_factor")
            keys.push_back(
                choice("deposition", {"aimed", "free"},
                       "the pour's friction and rolling resistance from target_void_ratio (aimed), "
                       "or deposition_friction and deposition_rolling_friction as given (free: the "
                       "recorded 3D studies' pour); default aimed"));
        else if (f.case_key == "base_sphere_diameter")
            keys.push_back(choice("sides", {"periodic", "fixed_spheres"},
                                  "side boundaries; default periodic"));
    }
    return {
        {"dem.scene3d", CasePart::DemScene3d,
         "the 3D scene run by LAMMPS on the case's block of revolution, cushion T from "
         "[cushion] thickness (docs/lammps-3d.md); the ranges are the scene's field table "
         "(lammps/scene3d_fields.hpp), which Scene3dDefinition::validate() checks, and a bound "
         "on another key is given in the meaning",
         keys},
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
             choice("slab_models", keywords(monte_carlo_slab_models_table()),
                    "models of the load on the slab every sample runs (default both)"),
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
    out.push_back(
        {"uncertainty.correlation",
         CasePart::Uncertainty,
         "correlated inputs: a Gaussian copula (docs/studies.md)",
         {text("variables",
               "the correlated inputs, in the matrix's order: names of [uncertainty.NAME] "
               "tables with a distribution, comma-separated (\"density, wave_speed\")",
               Need::Required),
          KeySpec{"matrix",
                  ValueType::NumberRows,
                  Quantity::Dimensionless,
                  Range::closed(-1.0, 1.0),
                  Need::Required,
                  {},
                  "correlation matrix of their normal scores, a row per variable: "
                  "symmetric, unit diagonal, positive definite"}}});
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
    case CasePart::DemScene3d:
        return "dem export, dem import, dem impact (3D cases)";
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
    // The factors are exact SI prefixes and definitions (BIPM, The International System
    // of Units, 9th ed., 2019): 1 t = 1000 kg, 1 km/h = 1/3.6 m/s, 1 rad = 180/π deg.
    constexpr double deg_per_rad = units::rad_to_deg(1.0);
    static const std::vector<QuantityEntry> table{
        {Quantity::Dimensionless, "dimensionless", "", {}},
        {Quantity::Count, "count", "", {}},
        {Quantity::Percent, "density measure", "%", {{"%", 1.0}}},
        {Quantity::Length, "length", "m", {{"m", 1.0}, {"mm", 1e-3}, {"cm", 1e-2}, {"km", 1e3}}},
        {Quantity::Mass, "mass", "kg", {{"kg", 1.0}, {"t", units::kg_per_t}, {"g", 1e-3}}},
        {Quantity::Time,
         "time",
         "s",
         {{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}, {"µs", 1e-6}, {"min", 60.0}}},
        {Quantity::Speed, "speed", "m/s", {{"m/s", 1.0}, {"km/h", 1.0 / 3.6}}},
        {Quantity::Density,
         "density",
         "kg/m³",
         {{"kg/m3", 1.0},
          {"kg/m³", 1.0},
          {"t/m3", 1e3},
          {"t/m³", 1e3},
          {"g/cm3", 1e3},
          {"g/cm³", 1e3}}},
        {Quantity::UnitWeight,
         "unit weight",
         "N/m³",
         {{"N/m3", 1.0}, {"N/m³", 1.0}, {"kN/m3", 1e3}, {"kN/m³", 1e3}}},
        {Quantity::Pressure,
         "pressure",
         "Pa",
         {{"Pa", 1.0},
          {"kPa", 1e3},
          {"MPa", 1e6},
          {"GPa", 1e9},
          {"N/m2", 1.0},
          {"N/m²", 1.0},
          {"kN/m2", 1e3},
          {"kN/m²", 1e3},
          {"MN/m2", 1e6},
          {"MN/m²", 1e6},
          {"N/mm2", 1e6},
          {"N/mm²", 1e6}}},
        {Quantity::Stiffness, "stiffness", "N/m", {{"N/m", 1.0}, {"kN/m", 1e3}, {"MN/m", 1e6}}},
        {Quantity::LineForce,
         "force per metre",
         "N/m",
         {{"N/m", 1.0}, {"kN/m", 1e3}, {"MN/m", 1e6}}},
        {Quantity::Angle, "angle", "deg", {{"deg", 1.0}, {"°", 1.0}, {"rad", deg_per_rad}}},
        {Quantity::OfParameter, "the parameter's", "the parameter's unit", {}},
    };
    return table;
}

const QuantityEntry& quantity_entry(Quantity q) {
    for (const auto& e : quantity_table())
        if (e.quantity == q)
            return e;
    throw std::logic_error("quantity missing from quantity_table()");
}

std::string_view unit_of(Quantity q) {
    return quantity_entry(q).unit;
}

std::optional<Quantity> quantity_with_unit(std::string_view unit) {
    if (unit.empty())
        return std::nullopt;
    for (const auto& e : quantity_table())
        if (e.unit == unit && !e.accepted.empty())
            return e.quantity;
    return std::nullopt;
}

std::string accepted_units(Quantity q) {
    std::vector<std::string> symbols;
    for (const auto& u : quantity_entry(q).accepted)
        symbols.emplace_back(u.symbol);
    return fmt::format("{}", fmt::join(symbols, ", "));
}

double parse_quantity(std::string_view text, Quantity q) {
    const QuantityEntry& e = quantity_entry(q);
    if (e.accepted.empty())
        throw std::invalid_argument(
            fmt::format("\"{}\": a {} number takes no unit; write a plain number", text, e.name));
    auto trim = [](std::string_view v) {
        while (!v.empty() && std::isspace(static_cast<unsigned char>(v.front())))
            v.remove_prefix(1);
        while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back())))
            v.remove_suffix(1);
        return v;
    };
    const std::string_view t = trim(text);
    double x = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
    if (ec != std::errc())
        throw std::invalid_argument(fmt::format("\"{}\": expected a number and a unit of {} ({})",
                                                text, e.name, accepted_units(q)));
    const std::string_view unit = trim(t.substr(static_cast<std::size_t>(end - t.data())));
    if (unit.empty())
        throw std::invalid_argument(fmt::format(
            "\"{}\": a number in a string needs its unit ({}); a plain number {} is in {}", text,
            accepted_units(q), t, e.unit));
    for (const auto& u : e.accepted)
        if (u.symbol == unit) {
            const double value = x * u.factor;
            if (!std::isfinite(value))
                throw std::invalid_argument(fmt::format("\"{}\": must be finite", text));
            return value;
        }
    std::vector<std::string> symbols;
    for (const auto& u : e.accepted)
        symbols.emplace_back(u.symbol);
    std::string hint; // the quantity the unit belongs to, else a near miss ("kn/m2")
    for (const auto& other : quantity_table())
        for (const auto& u : other.accepted)
            if (u.symbol == unit && hint.empty())
                hint = fmt::format("; {} is a unit of {}", unit, other.name);
    if (hint.empty())
        if (auto near = near_miss(std::string(unit), symbols))
            hint = fmt::format("; did you mean \"{}\"?", *near);
    throw std::invalid_argument(fmt::format("\"{}\": {} is not a unit of {} (accepted: {}){}", text,
                                            unit, e.name, accepted_units(q), hint));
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
        "Generated from the schema in `src/input/case_schema.cpp` (a test keeps this file equal to "
        "it). A case file holds only these tables and keys: any other is an error that names its "
        "file, line and key. A plain number is in the unit of the key's column (SI; angles in "
        "degrees); a string carries its unit, one of the units of the key's quantity listed "
        "under [Units](#units): `mass = \"5 t\"`, `density = \"1.6 t/m3\"`, "
        "`friction_angle = \"35 deg\"`. A unit of another quantity is an error naming the key, "
        "the unit given and the units accepted; the reports echo a value given with a unit as "
        "given and in SI. Defaults are "
        "those of the seed paper and are described in docs/model.md, docs/dem.md and "
        "docs/studies.md. A conditional key is needed by some settings: its meaning says which.\n";
    out += "\n## Units\n\nThe units a string may carry, by quantity, with the value of one of "
           "them in the unit of a plain number (generated from `quantity_table()`).\n\n"
           "| quantity | plain number in | accepted units |\n|---|---|---|\n";
    for (const auto& q : quantity_table()) {
        if (q.accepted.empty())
            continue;
        std::vector<std::string> units;
        for (const auto& u : q.accepted)
            units.push_back(u.factor == 1.0
                                ? fmt::format("`{}`", u.symbol)
                                : fmt::format("`{}` (= {:.6g} {})", u.symbol, u.factor, q.unit));
        out += fmt::format("| {} | {} | {} |\n", q.name, q.unit, fmt::join(units, ", "));
    }
    out += "\n## Plausibility warnings\n\nA value outside these bounds (in the key's unit) is "
           "used as given, with a warning in every report that names the likely unit slip "
           "(generated from `plausibility_rules()`, src/input/plausibility.cpp).\n\n"
           "| key | warned below | warned above | |\n|---|---|---|---|\n";
    for (const auto& r : plausibility_rules()) {
        const std::string unit(table(r.table)->key(r.key)->unit());
        auto bound = [&](double x) {
            return std::isfinite(x) && x > 0.0 ? fmt::format("{:g} {}", x, unit) : std::string("–");
        };
        out += fmt::format("| `[{}] {}` | {} | {} | {} |\n", r.table, r.key, bound(r.low),
                           bound(r.high), r.what);
    }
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

std::vector<GivenQuantity> CaseSchema::given_with_units(const toml::table& root,
                                                        CasePart part) const {
    std::vector<std::pair<int, GivenQuantity>> found;
    for (const auto& t : tables_) {
        if (t.part != part)
            continue;
        const toml::table* table = t.path.empty() ? &root : root.at_path(t.path).as_table();
        if (!table)
            continue;
        for (const auto& k : t.keys) {
            const auto unit = quantity_with_unit(k.unit());
            const toml::node* node = table->get(k.key);
            if (!unit || !node)
                continue;
            const auto text = node->value_exact<std::string>();
            if (!text)
                continue;
            GivenQuantity g{fmt::format("[{}] {}", t.path, k.key), *text, 0.0,
                            std::string(k.unit())};
            try {
                g.value = parse_quantity(*text, *unit);
            } catch (const std::invalid_argument&) {
                continue; // the reader of the key reports it
            }
            found.emplace_back(static_cast<int>(node->source().begin.line), std::move(g));
        }
    }
    std::stable_sort(found.begin(), found.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<GivenQuantity> out;
    for (auto& f : found)
        out.push_back(std::move(f.second));
    return out;
}

Range physical_range(const core::StudyParameterEntry& e) {
    return Range{e.lower, e.upper, e.lower_inclusive, e.upper_inclusive};
}

const CaseSchema& case_schema() {
    static const CaseSchema schema = [] {
        std::vector<TableSpec> tables;
        for (auto part : {model_tables(), dem_cushion_tables(), dem_run_tables(),
                          dem_scene3d_tables(), sweep_tables(), uncertainty_tables()})
            for (auto& t : part)
                tables.push_back(std::move(t));
        return CaseSchema(std::move(tables));
    }();
    return schema;
}

} // namespace rockshed::input
