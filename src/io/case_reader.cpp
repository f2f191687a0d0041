#include "rockshed/io/case.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/io/cushion_sources.hpp"
#include "rockshed/io/toml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace rockshed::io {

namespace {

using core::ShapeKind;

// Runs a core constructor or validator; a ParameterError (which names the key)
// becomes an InputError pointing at that key in `table`.
template <class F> auto in_table(const TableReader& table, F&& f) {
    try {
        return f();
    } catch (const ParameterError& e) {
        throw table.error(e.key(), e.what());
    }
}

std::vector<std::string> keywords_of_shapes() {
    std::vector<std::string> out;
    for (const auto& e : core::shape_table()) out.emplace_back(e.keyword);
    return out;
}

core::ShapeParameters read_shape(TableReader& block) {
    const std::string keyword = block.one_of("shape", keywords_of_shapes());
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
                throw block.error(std::string(key),
                                  fmt::format("does not apply to shape \"{}\" (it is a key of shape \"{}\"; "
                                              "\"{}\" reads: {})",
                                              keyword, other.keyword, keyword, fmt::join(entry->keys, ", ")));
        }
    }
    if (uses("diameter")) p.diameter = block.number("diameter", "m", Range::positive());
    if (uses("edge_radius")) p.edge_radius = block.number_or("edge_radius", 0.0, "m", Range::non_negative());
    if (uses("cap_radius")) p.cap_radius = block.number("cap_radius", "m", Range::positive());
    if (uses("cap_height")) p.cap_height = block.number("cap_height", "m", Range::positive());
    if (uses("apex_angle"))
        p.apex_angle = units::deg_to_rad(block.number("apex_angle", "deg", Range::open(0.0, 180.0)));
    if (uses("points")) {
        for (const auto& row : block.number_rows("points", 2, "m"))
            p.points.push_back({row[0], row[1]});
    }
    return p;
}

core::Dimension read_dimension(TableReader& block) {
    return block.one_of("dimension", {"2d", "3d"}) == "2d" ? core::Dimension::Plane2D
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
        c.fall_height = impact.number("height", "m", Range::non_negative());
        // Free fall without air resistance: v0 = sqrt(2 g H).
        c.model.impact_velocity = std::sqrt(2.0 * units::standard_gravity * *c.fall_height);
    } else {
        c.model.impact_velocity = impact.number("velocity", "m/s", Range::non_negative());
    }
    impact.finish();
}

void read_cushion(TableReader& cushion, const std::string& case_dir, Case& c) {
    c.model.density = cushion.number("density", "kg/m³", Range::positive());
    c.model.thickness = cushion.number("thickness", "m", Range::positive());
    c.material = cushion.optional_one_of("material", {"sand", "gravel", "other"}).value_or("other");
    if (cushion.has("wave_speed") && cushion.raw().get("wave_speed")->is_table()) {
        TableReader fit = cushion.table("wave_speed");
        c.wave_speed = read_wave_speed_regression(fit, case_dir);
    } else {
        c.wave_speed.kind = "given";
        c.wave_speed.value = cushion.number("wave_speed", "m/s", Range::positive());
    }
    c.model.wave_speed = c.wave_speed.value;
    cushion.finish();
}

std::vector<std::string> integrator_keywords() {
    std::vector<std::string> out;
    for (const auto& e : core::integrator_table()) out.emplace_back(e.keyword);
    return out;
}

void read_solver(std::optional<TableReader> solver, Case& c) {
    core::SolverSettings& s = c.solver;
    if (!solver) return;
    const std::string integrator = solver->optional_one_of("integrator", integrator_keywords()).value_or("adaptive");
    for (const auto& e : core::integrator_table())
        if (e.keyword == integrator) s.integrator = e.kind;
    s.dt = solver->number_or("dt", s.dt, "s", Range::positive());
    s.duration = solver->number_or("duration", s.duration, "s", Range::non_negative());
    s.rtol = solver->number_or("rtol", s.rtol, "", Range::closed(1e-14, 1e-2));
    s.end_fraction = solver->number_or("end_fraction", s.end_fraction, "", Range::open(0.0, 1.0));
    s.output_interval = solver->number_or("output_interval", s.output_interval, "s", Range::non_negative());
    if (solver->optional_one_of("end_criterion", {"force", "velocity"}).value_or("force") == "velocity")
        s.end_criterion = core::EndCriterion::Velocity;
    c.model.gravity = solver->boolean_or("gravity", true);
    if (s.integrator == core::Integrator::Paper && solver->has("rtol"))
        throw solver->error("rtol", "applies to integrator = \"adaptive\" only");
    if (s.integrator == core::Integrator::Adaptive && solver->has("dt"))
        throw solver->error("dt", "applies to integrator = \"paper\" only (the adaptive integrator "
                                  "chooses its steps; use output_interval for the waveform spacing)");
    solver->finish();
}

Case read_case(const TomlDocument& doc) {
    Case c;
    c.file = doc.file();
    const std::string case_dir = std::filesystem::path(doc.file()).parent_path().string();
    TableReader root(doc.root(), doc.file(), "");
    if (auto meta = root.optional_table("case")) {
        c.title = meta->optional_string("title").value_or("");
        meta->finish();
    }
    TableReader block = root.table("block");
    c.model.mass = block.number("mass", "kg", Range::positive());
    c.model.block.dimension = read_dimension(block);
    c.shape = read_shape(block);
    c.model.block.profile = in_table(block, [&] { return core::make_profile(c.shape); });
    block.finish();

    TableReader impact = root.table("impact");
    read_impact(impact, c);
    TableReader cushion = root.table("cushion");
    read_cushion(cushion, case_dir, c);
    auto solver = root.optional_table("solver");
    read_solver(solver, c);
    if (auto codes = root.optional_table("codes")) {
        c.codes = read_design_inputs(*codes);
    }
    // Sections of other commands, checked by their own readers: [dem] (DEM runs,
    // io/dem_case.hpp), [sweep] and [uncertainty] (parameter studies, io/study.hpp).
    for (const char* section : {"dem", "sweep", "uncertainty"})
        if (root.has(section)) (void)root.table(section);
    root.finish();

    // Cross-checks of the whole model, pointed at the key's own table.
    try {
        c.model.validate();
    } catch (const ParameterError& e) {
        const std::string& k = e.key();
        const TableReader& where = (k == "mass") ? block : (k == "velocity") ? impact : cushion;
        throw where.error(k, e.what());
    }
    return c;
}

} // namespace

Case read_case_file(const std::string& path) {
    if (!std::filesystem::exists(path)) throw InputError(path, 0, "file", "no such case file");
    return read_case(TomlDocument::from_file(path));
}

Case read_case_string(std::string_view text, const std::string& name) {
    return read_case(TomlDocument::from_string(text, name));
}

} // namespace rockshed::io
