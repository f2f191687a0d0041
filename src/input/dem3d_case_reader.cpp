// The 3D LAMMPS scene of a case: [dem.scene3d] on top of [block], [impact], [cushion].
#include "rockshed/input/dem3d_case.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/toml_reader.hpp"
#include "rockshed/lammps/scene3d_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>
#include <utility>

namespace rockshed::input {

namespace {

// An integer key into an int: out-of-int values saturate, so validate() names them.
int to_int(long long v) {
    return static_cast<int>(std::clamp<long long>(v, INT_MIN, INT_MAX));
}

// The two ways of giving one length: directly, or as a ratio of D (not both).
std::optional<double> length_or_ratio(TableReader& t, const std::string& key,
                                      const std::string& ratio_key, double D) {
    if (t.has(key) && t.has(ratio_key))
        throw t.error(ratio_key, fmt::format("give {} or {}, not both", key, ratio_key));
    if (auto v = t.optional_number(key))
        return *v;
    if (auto r = t.optional_number(ratio_key)) {
        if (!(*r > 0.0))
            throw t.error(ratio_key, fmt::format("{} = {}: must be > 0", ratio_key, *r));
        return ratio_key == "width_ratio" ? *r * D : D / *r;
    }
    return std::nullopt;
}

// The grains and the box of a D-wide block: those given, else D / d_max = 12, d_min =
// d_max / 2, W = 3 D rounded up to 0.1 m (docs/lammps-3d.md "Grain size", "Box width").
void set_grains_and_box(lammps::Scene3dDefinition& d, double D, std::optional<double> d_max,
                        std::optional<double> d_min, std::optional<double> W,
                        std::vector<std::string>& choices) {
    d.d_max = d_max.value_or(D / 12.0);
    d.d_min = d_min.value_or(0.5 * d.d_max);
    d.cushion_width = W.value_or(lammps::default_cushion_width_3d(D));
    choices.push_back(fmt::format(
        "grains d in [{:g}, {:g}] m (D / d_max = {:.1f}{}), box W = {:g} m (W / D = {:.2f}{})",
        d.d_min, d.d_max, D / d.d_max, d_max ? "" : ", default 12", d.cushion_width,
        d.cushion_width / D, W ? "" : ", default 3 D rounded up to 0.1 m"));
}

void read_grains_and_box(TableReader& t, lammps::Scene3dDefinition& d, double D,
                         std::vector<std::string>& choices) {
    const std::optional<double> d_max = length_or_ratio(t, "d_max", "size_ratio", D);
    const std::optional<double> W = length_or_ratio(t, "cushion_width", "width_ratio", D);
    set_grains_and_box(d, D, d_max, t.optional_number("d_min"), W, choices);
    if (auto s = t.optional_one_of("sides"))
        d.sides =
            *s == "periodic" ? lammps::SideBoundary::Periodic : lammps::SideBoundary::FixedSpheres;
    if (auto s = t.optional_one_of("deposition"))
        d.deposition = *s == "aimed" ? lammps::Deposition::Aimed : lammps::Deposition::Free;
    // The free pour's levers: the aimed pour would leave them unused.
    if (d.deposition == lammps::Deposition::Aimed)
        for (const char* key : {"deposition_friction", "deposition_rolling_friction"})
            if (t.has(key))
                throw t.error(key, "applies to deposition = \"free\" only (the aimed pour, the "
                                   "default, sets the pour's friction and rolling resistance from "
                                   "target_void_ratio)");
}

// The [dem.scene3d] keys of the field table (lammps/scene3d_fields.hpp) that set their
// field as they are; the special ones beside them.
void read_contact_run_probes(TableReader& t, lammps::Scene3dDefinition& d) {
    using lammps::Scene3dFieldKind;
    for (const lammps::Scene3dField& f : lammps::scene3d_field_table()) {
        if (f.table != lammps::Scene3dCaseTable::Scene3d || f.read != lammps::Scene3dRead::Plain)
            continue;
        const std::string key(f.case_key);
        if (f.kind == Scene3dFieldKind::Flag)
            f.set(d, t.boolean_or(key, f.get(d) != 0.0) ? 1.0 : 0.0);
        else if (f.kind == Scene3dFieldKind::Count)
            f.set(d, to_int(t.integer_or(key, static_cast<long long>(f.get(d)))));
        else
            f.set(d, t.number_or(key, f.get(d)));
    }
    if (auto phi = t.optional_number("friction_angle")) // [deg]: μ = tan φ
        d.friction = std::tan(units::deg_to_rad(*phi));
    const long long seed = t.integer_or("seed", d.seed);
    if (seed < 1 || seed > 4294967295LL)
        throw t.error("seed", fmt::format("seed = {}: must be in [1, 4294967295]", seed));
    d.seed = static_cast<std::uint32_t>(seed);
}

const char* table_name(lammps::Scene3dCaseTable t) {
    switch (t) {
    case lammps::Scene3dCaseTable::Block:
        return "block";
    case lammps::Scene3dCaseTable::Impact:
        return "impact";
    case lammps::Scene3dCaseTable::Cushion:
        return "cushion";
    case lammps::Scene3dCaseTable::Scene3d:
        break;
    }
    return "";
}

// validate()'s error at the key's line: its table, or the one the value came from.
void validate_in_case(const lammps::Scene3dDefinition& d, TableReader& root,
                      const std::optional<TableReader>& scene) {
    try {
        d.validate();
    } catch (const ParameterError& e) {
        std::string key = e.key();
        for (const lammps::Scene3dField& f : lammps::scene3d_field_table())
            if (key == f.name) {
                if (f.table != lammps::Scene3dCaseTable::Scene3d)
                    throw root.table(table_name(f.table)).error(std::string(f.case_key), e.what());
                key = f.case_key;
                break;
            }
        if (scene)
            throw scene->error(key, e.what());
        throw root.table("block").error("dimension", "the 3D scene's default " + key + ": " +
                                                         e.what() + " (set it in [dem.scene3d])");
    }
}

} // namespace

bool is_3d_case(const Case& c) {
    return c.impact_model.block.dimension == core::Dimension::Axisymmetric3D;
}

Dem3dCase read_dem3d_case(const CaseDocument& doc, Case model) {
    Dem3dCase c;
    c.model = std::move(model);
    TableReader root = doc.root();
    if (!is_3d_case(c.model))
        throw root.table("block").error(
            "dimension", "the 3D LAMMPS scene needs a block of revolution: dimension = \"3d\"");
    const core::ImpactModel& m = c.model.impact_model;
    if (!(m.thickness > 0.0))
        throw root.table("cushion").error("thickness",
                                          "the 3D scene needs the cushion thickness T");
    lammps::Scene3dDefinition& d = c.scene;
    d.block.profile = m.block.profile;
    d.block.mass = m.mass;
    d.block.velocity = m.impact_velocity;
    d.thickness = m.thickness;
    const double D = 2.0 * d.block.profile.max_radius();
    std::optional<TableReader> scene;
    if (doc.has_table("dem.scene3d"))
        scene = root.table("dem").table("scene3d");
    std::vector<std::string>& why = c.choices;
    if (scene) {
        read_grains_and_box(*scene, d, D, why);
        read_contact_run_probes(*scene, d);
        scene->finish();
    } else {
        set_grains_and_box(d, D, std::nullopt, std::nullopt, std::nullopt, why);
    }
    why.push_back(fmt::format("cushion T = {:g} m from [cushion] thickness, block M = {:g} kg, "
                              "v0 = {:g} m/s from [block] and [impact]",
                              d.thickness, d.block.mass, d.block.velocity));
    validate_in_case(d, root, scene);
    c.warnings = c.model.warnings;
    return c;
}

} // namespace rockshed::input
