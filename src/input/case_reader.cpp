// The model part of a case file: [block], [impact], [cushion], [solver], [codes].
#include "rockshed/input/case.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/postures.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/files/file_name.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/cushion_sources.hpp"
#include "rockshed/input/plausibility.hpp"
#include "rockshed/input/settings_fields.hpp"
#include "rockshed/input/toml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace rockshed::input {

const std::vector<ChoiceKeyword<WaveSpeedKind>>& wave_speed_kind_table() {
    static const std::vector<ChoiceKeyword<WaveSpeedKind>> table = {
        {WaveSpeedKind::Given, "given"}, {WaveSpeedKind::Regression, "regression"}};
    return table;
}

const std::vector<ChoiceKeyword<PredictorOrigin>>& predictor_origin_table() {
    static const std::vector<ChoiceKeyword<PredictorOrigin>> table = {
        {PredictorOrigin::Given, "given"},
        {PredictorOrigin::MaxDryDensity, "max_dry_density"},
        {PredictorOrigin::VoidRatios, "void_ratios"}};
    return table;
}

const std::vector<ChoiceKeyword<CushionMaterial>>& cushion_material_table() {
    static const std::vector<ChoiceKeyword<CushionMaterial>> table = {
        {CushionMaterial::Sand, "sand"},
        {CushionMaterial::Gravel, "gravel"},
        {CushionMaterial::Other, "other"}};
    return table;
}

std::string_view keyword(WaveSpeedKind k) {
    return keyword_in(wave_speed_kind_table(), k);
}
std::string_view keyword(PredictorOrigin o) {
    return keyword_in(predictor_origin_table(), o);
}
std::string_view keyword(CushionMaterial m) {
    return keyword_in(cushion_material_table(), m);
}

namespace {

// `sized_from_mass`: the diameter is not read (size_from_mass derives it).
core::ShapeParameters read_shape(TableReader& block, bool sized_from_mass = false) {
    const std::string keyword = block.one_of("shape");
    const auto& table = core::shape_table();
    const auto entry = std::find_if(table.begin(), table.end(),
                                    [&](const auto& e) { return e.keyword == keyword; });
    core::ShapeParameters p;
    p.kind = entry->kind;
    auto uses = [&](std::string_view key) {
        return std::find(entry->keys.begin(), entry->keys.end(), key) != entry->keys.end();
    };
    // A key of another shape is an error that says which shape it belongs to.
    for (const auto& other : table) {
        for (const auto key : other.keys) {
            if (!uses(key) && block.has(std::string(key)))
                throw block.error(
                    std::string(key),
                    fmt::format("does not apply to shape \"{}\" (it is a key of shape \"{}\"; "
                                "\"{}\" reads: {})",
                                keyword, other.keyword, keyword, fmt::join(entry->keys, ", ")));
        }
    }
    if (uses("diameter") && !sized_from_mass)
        p.diameter = block.number("diameter");
    if (uses("edge_radius"))
        p.edge_radius = block.number_or("edge_radius", 0.0);
    if (uses("cap_radius"))
        p.cap_radius = block.number("cap_radius");
    if (uses("cap_height"))
        p.cap_height = block.number("cap_height");
    if (uses("apex_angle"))
        p.apex_angle = units::deg_to_rad(block.number("apex_angle"));
    if (uses("points")) {
        for (const auto& row : block.number_rows("points", 2))
            p.points.push_back({row[0], row[1]});
    }
    return p;
}

core::Dimension read_dimension(TableReader& block) {
    return block.one_of("dimension") == "2d" ? core::Dimension::Plane2D
                                             : core::Dimension::Axisymmetric3D;
}

void read_impact(TableReader& impact, Case& c) {
    const bool has_height = impact.has("height");
    const bool has_velocity = impact.has("velocity");
    if (has_height && has_velocity)
        throw impact.error("velocity", "give either height or velocity, not both");
    if (!has_height && !has_velocity)
        throw impact.error("", "missing: give height (m, free fall) or velocity (m/s)");
    if (has_height) {
        c.fall_height = impact.number("height");
        // Free fall without air resistance: v0 = sqrt(2 g H).
        c.impact_model.impact_velocity = std::sqrt(2.0 * units::standard_gravity * *c.fall_height);
    } else {
        c.impact_model.impact_velocity = impact.number("velocity");
    }
    impact.finish();
}

void read_cushion(TableReader& cushion, const std::string& case_dir, Case& c) {
    c.impact_model.density = cushion.number("density");
    c.impact_model.thickness = cushion.number("thickness");
    // The schema's choices are the table's keywords: the keyword read is in the table.
    const std::string material = cushion.optional_one_of("material").value_or("other");
    for (const auto& e : cushion_material_table())
        if (e.keyword == material)
            c.material = e.value;
    c.density_measures = read_density_measures(cushion, c.impact_model.density);
    const DensityMeasures& dm = c.density_measures;
    if (dm.degree_of_compaction && *dm.degree_of_compaction > 100.0)
        c.warnings.push_back(fmt::format(
            "[cushion] density {:g} kg/m³ is above max_dry_density {:g} kg/m³ (Dc = {:.1f} %): "
            "denser than the Proctor maximum; check both densities",
            c.impact_model.density, *dm.max_dry_density, *dm.degree_of_compaction));
    if (dm.relative_density && (*dm.relative_density < 0.0 || *dm.relative_density > 100.0))
        c.warnings.push_back(fmt::format(
            "[cushion] Dr = {:.1f} % from the void ratios is outside [0, 100] % (e = {:.3f}): "
            "the cushion is {} than the limit states of the tests; check density, "
            "grain_density, min_void_ratio and max_void_ratio",
            *dm.relative_density, *dm.void_ratio,
            *dm.relative_density > 100.0 ? "denser" : "looser"));
    if (cushion.has("wave_speed") && cushion.raw().get("wave_speed")->is_table()) {
        TableReader fit = cushion.table("wave_speed");
        c.wave_speed = read_wave_speed_regression(fit, case_dir, c.density_measures, c.warnings);
    } else {
        c.wave_speed.kind = WaveSpeedKind::Given;
        c.wave_speed.value = cushion.number("wave_speed");
    }
    c.impact_model.wave_speed = c.wave_speed.value;
    if (auto cal = cushion.optional_table("dem_calibration")) {
        if (c.wave_speed.kind != WaveSpeedKind::Given)
            throw cal->error("", "applies to a given [cushion] wave_speed (a number), not to a "
                                 "regression");
        const CalibratedCase here{
            c.impact_model.density,
            c.shape.diameter > 0.0 ? c.shape.diameter
                                   : 2.0 * c.impact_model.block.profile.max_radius(),
            c.impact_model.thickness, c.impact_model.block.dimension == core::Dimension::Plane2D};
        for (std::string& w : dem_calibration_mismatches(*cal, here))
            c.warnings.push_back(std::move(w));
    }
    cushion.finish();
}

void read_solver(std::optional<TableReader>& solver, Case& c) {
    core::SolverSettings& s = c.solver;
    if (!solver)
        return;
    const std::string integrator = solver->optional_one_of("integrator").value_or("adaptive");
    for (const auto& e : core::integrator_table())
        if (e.keyword == integrator)
            s.integrator = e.kind;
    read_fields(*solver, s); // the numbers: input/settings_fields.hpp
    if (solver->optional_one_of("end_criterion").value_or("force") == "velocity")
        s.end_criterion = core::EndCriterion::Velocity;
    c.impact_model.gravity = solver->boolean_or("gravity", true);
    if (s.integrator == core::Integrator::Paper && solver->has("rtol"))
        throw solver->error("rtol", "applies to integrator = \"adaptive\" only");
    if (s.integrator == core::Integrator::Adaptive && solver->has("dt"))
        throw solver->error("dt",
                            "applies to integrator = \"paper\" only (the adaptive integrator "
                            "chooses its steps; use output_interval for the waveform spacing)");
    in_table(*solver, [&] { core::validate_settings(s); });
    solver->finish();
}

// v0 = 0 without gravity: no velocity and no weight, nothing would move the block and no
// model has a force to give (core returns an empty run). An error at the key that gave
// v0, naming the gravity setting's line too.
void check_block_moves(const TableReader& impact, const std::optional<TableReader>& solver,
                       const Case& c) {
    if (c.impact_model.impact_velocity != 0.0 || c.impact_model.gravity)
        return;
    const bool height = c.fall_height.has_value();
    throw impact.error(
        height ? "height" : "velocity",
        fmt::format("{} with [solver] gravity = false (line {}): nothing would move the block (no "
                    "impact velocity and no weight), so there is no impact to compute; give {} > "
                    "0{}, or remove gravity = false",
                    height ? "H = 0 m gives v0 = 0 m/s" : "v0 = 0 m/s", solver->line_of("gravity"),
                    height ? "height" : "velocity", height ? " m" : " m/s"));
}

} // namespace

std::optional<std::pair<double, double>> wave_speed_interval(const Case& c) {
    if (c.wave_speed.kind != WaveSpeedKind::Regression)
        return std::nullopt;
    return std::pair{c.wave_speed.prediction_low, c.wave_speed.prediction_high};
}

std::string read_case_title(const CaseDocument& doc) {
    TableReader root = doc.root();
    auto meta = root.optional_table("case");
    if (!meta)
        return "";
    std::string title = meta->optional_string("title").value_or("");
    meta->finish();
    return title;
}

Case read_case(const CaseDocument& doc) {
    Case c;
    c.file = files::printable(doc.file()); // as reports show it
    c.title = read_case_title(doc);
    c.given_with_units = doc.given_with_units(CasePart::Model);
    TableReader root = doc.root();
    TableReader block = root.table("block");
    c.impact_model.mass = block.number("mass");
    c.impact_model.block.dimension = read_dimension(block);
    if (block.optional_one_of("posture").value_or("given") == "envelope") {
        // A natural block of unknown shape: the sphere of its volume until the cushion is
        // read, then the governing posture (below).
        if (block.has("shape"))
            throw block.error("shape", "posture = \"envelope\" derives the block's shapes from "
                                       "its mass and rock_density: remove shape and its keys");
        if (c.impact_model.block.dimension != core::Dimension::Axisymmetric3D)
            throw block.error("posture", "\"envelope\" is for a 3D block (dimension = \"3d\"): a "
                                         "2D block has no corner");
        if (block.has("size_from_mass"))
            throw block.error("size_from_mass", "posture = \"envelope\" sizes every posture from "
                                                "the mass already: remove size_from_mass");
        c.rock_density = block.number("rock_density");
        c.sizing = {core::BlockSizing::Rule::Envelope, *c.rock_density};
        c.shape = in_table(block, [&] {
            return core::posture_shape(core::Posture::Sphere, c.impact_model.mass, *c.rock_density);
        });
    } else if (block.boolean_or("size_from_mass", false)) {
        if (block.has("diameter"))
            throw block.error("diameter", "size_from_mass = true derives D from mass and "
                                          "rock_density: remove diameter");
        c.shape = read_shape(block, true);
        if (!core::sizes_from_mass(c.shape.kind))
            throw block.error("size_from_mass",
                              fmt::format("shape \"{}\" does not take its size from its mass: "
                                          "hemisphere and flat do (docs/model.md)",
                                          core::shape_entry(c.shape.kind).keyword));
        c.rock_density = block.number("rock_density");
        c.sizing = {core::BlockSizing::Rule::FromMass, *c.rock_density};
        c.shape = in_table(block, [&] {
            return core::shape_from_mass(c.shape, c.impact_model.mass, *c.rock_density,
                                         c.impact_model.block.dimension);
        });
    } else {
        if (block.has("rock_density"))
            throw block.error("rock_density",
                              "applies to posture = \"envelope\" or size_from_mass = true only");
        c.shape = read_shape(block);
    }
    c.impact_model.block.profile = in_table(block, [&] {
        try {
            return core::make_profile(c.shape);
        } catch (const ParameterError& e) {
            // A derived diameter (posture envelope, size_from_mass) is rock_density's error:
            // the case has no diameter key to point at.
            if (!c.rock_density || e.key() != "diameter")
                throw;
            throw ParameterError("rock_density",
                                 fmt::format("the block's diameter D = {:.4g} m derived from mass "
                                             "and rock_density {}",
                                             c.shape.diameter, e.what()));
        }
    });
    block.finish();

    TableReader impact = root.table("impact");
    read_impact(impact, c);
    TableReader cushion = root.table("cushion");
    read_cushion(cushion, doc.directory(), c);
    std::optional<TableReader> solver = root.optional_table("solver");
    read_solver(solver, c);
    check_block_moves(impact, solver, c);
    if (auto codes = root.optional_table("codes"))
        c.codes = read_design_inputs(*codes);

    // Cross-checks of the whole model, pointed at the key's own table.
    KeyOrigins origins(cushion);
    origins.given_in(block).given_in(impact).taken_from("velocity", impact);
    in_tables(origins, [&] { c.impact_model.validate(); });
    if (c.sizing.rule == core::BlockSizing::Rule::Envelope) {
        // Every posture on this cushion; every command runs the governing one
        // (docs/model.md, "Block postures").
        // A posture the model refuses (a run past its step bound, a first wave without a
        // peak) is this key's error: the governing posture can be named only when every
        // posture has its numbers, and reading a case ends in an InputError naming file,
        // line and key, never another.
        const auto refused = [&](const std::exception& e) {
            return block.error("posture",
                               fmt::format("\"envelope\" runs every posture on this cushion and "
                                           "names the governing one only when each has its "
                                           "numbers: {}",
                                           e.what()));
        };
        try {
            // With T the finite cushion runs (its F_t is the design's slab load): it chooses.
            c.envelope = core::evaluate_envelope(c.impact_model, *c.rock_density, c.solver, {},
                                                 core::FiniteCushionSettings{});
        } catch (const ComputationError& e) {
            throw refused(e);
        } catch (const ParameterError& e) {
            throw refused(e);
        }
        c.shape = c.envelope->governing_posture().shape;
        c.impact_model.block.profile = core::make_profile(c.shape);
    }
    // After the reads, which checked every value: the plausible ones pass silently.
    std::vector<std::string> implausible = doc.plausibility_warnings(CasePart::Model);
    if (std::string w = velocity_above_wave_speed_warning(c.impact_model.impact_velocity,
                                                          c.impact_model.wave_speed);
        !w.empty())
        implausible.push_back(std::move(w));
    c.warnings.insert(c.warnings.begin(), implausible.begin(), implausible.end());
    return c;
}

} // namespace rockshed::input
