// The DEM run part of a case: [dem.scene] and [dem.calibration], on top of the
// analytical case and the DEM cushion read from the same document.
#include "rockshed/input/dem_run.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/dem/scene_fields.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/settings_fields.hpp"
#include "rockshed/input/toml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace rockshed::input {

namespace {

void read_scene(TableReader& t, dem::SceneParams& s) {
    if (auto mode = t.optional_one_of("mode"))
        s.mode =
            *mode == "free_fall" ? dem::LoadingMode::FreeFall : dem::LoadingMode::ConstantVelocity;
    // v0 is [impact]'s unless the scene gives its own: every number defaults to the current.
    for (const dem::SceneField& f : dem::scene_field_table())
        f.set(s, t.number_or(std::string(f.key), f.get(s)));
    t.finish();
}

void read_calibration(TableReader& t, DemCalibrationSettings& c) {
    if (t.has("velocities"))
        c.velocities = t.number_list("velocities");
    if (t.has("velocities") && c.velocities.empty())
        throw t.error("velocities", "needs at least one velocity");
    c.target_wave_speed = t.optional_number("target_wave_speed");
    if (auto d = t.optional_one_of("definition"))
        c.definition = wave_speed_definition(*d);
    read_fields(t, c); // the numbers: input/settings_fields.hpp
    t.finish();
}

// The model's block as the DEM builds it, in discs of diameter 2 r.
void describe_block(DemRunCase& c, double r) {
    if (c.model.shape.kind == core::ShapeKind::Flat && c.model.shape.edge_radius < r)
        c.choices.push_back(fmt::format(
            "flat block: its discs round the edge with r = {:g} m (the case's edge_radius "
            "{:g} m); the model's A'(S) uses r (seed paper Sect. 5.2.1)",
            r, c.model.shape.edge_radius));
    if (c.model.shape.kind == core::ShapeKind::Hemisphere)
        c.choices.push_back(
            "type 3 is taken as a hemisphere (the paper's Fig. 3a gives no dimensions)");
}

// How the run's cushion was sized (read_dem_case derived what [dem.packing] omits).
void describe_cushion(DemRunCase& c, double D) {
    if (c.dem.width_derived)
        c.choices.push_back(fmt::format(
            "cushion width W = {:g} m: 5 m and at least 4 D = {:g} m (seed paper Sect. 2.2: "
            "the side walls do not matter beyond about 4 D)",
            c.dem.packing.width, 4.0 * D));
    else
        c.choices.push_back(fmt::format("cushion width W = {:g} m from [dem.packing] ({:.2f} D)",
                                        c.dem.packing.width, c.dem.packing.width / D));
    if (c.dem.thickness_from_cushion)
        c.choices.push_back(fmt::format("cushion thickness T = {:g} m from [cushion] thickness",
                                        c.dem.packing.thickness));
}

// What the run will do, as the commands print it before they start.
void describe_run(DemRunCase& c, double D, double r) {
    const dem::SceneParams& s = c.scene;
    c.choices.push_back(fmt::format(
        "particles d in [{:g}, {:g}] m: D / d_max = {:.1f} (required >= {:g}; the peak force "
        "converges beyond 10-20, seed paper Sect. 2.4)",
        c.dem.packing.d_min, c.dem.packing.d_max, D / c.dem.packing.d_max, s.min_size_ratio));
    c.choices.push_back(fmt::format(
        "block of discs: surface discs d = {:g} m (edge rounding {:g} m), mass {:g} kg/m by "
        "the disc density, inertia of the solid shape",
        s.block.surface_disc_diameter, r, s.block.mass));
    if (s.duration > 0.0)
        c.choices.push_back(fmt::format("run length {:g} ms (asked)", units::to_ms(s.duration)));
    else if (s.mode == dem::LoadingMode::FreeFall)
        c.choices.push_back(
            fmt::format("run length: until the first wave and the rebound are over (cap {:g} ms)",
                        units::to_ms(s.max_duration)));
    else
        c.choices.push_back(
            fmt::format("run length: until S = {:g} m (cap {:g} ms)",
                        dem::end_penetration(s, c.envelope, c.dem.packing.thickness),
                        units::to_ms(s.max_duration)));
    c.choices.push_back(fmt::format(
        "outputs every {:g} ms (means over the interval), peaks from the {:g} ms moving "
        "average (seed paper Sect. 2.3)",
        units::to_ms(s.output_interval), units::to_ms(s.average_window)));
}

} // namespace

dem::WaveSpeedDefinition wave_speed_definition(std::string_view keyword) {
    for (const auto d : {dem::WaveSpeedDefinition::Arrival, dem::WaveSpeedDefinition::Loading,
                         dem::WaveSpeedDefinition::Waveform})
        if (keyword == dem::definition_keyword(d))
            return d;
    throw std::invalid_argument("unknown Vsigma definition \"" + std::string(keyword) +
                                "\": arrival, loading or waveform");
}

DemRunCase read_dem_run_case(const CaseDocument& doc, Case model, DemCase cushion) {
    DemRunCase c;
    c.model = std::move(model);
    c.dem = std::move(cushion);
    TableReader root = doc.root();
    TableReader block = root.table("block");
    if (c.model.impact_model.block.dimension != core::Dimension::Plane2D)
        throw block.error("dimension",
                          "the embedded DEM is 2D (per metre of depth): dimension must be \"2d\"");
    TableReader dem = root.table("dem");
    std::optional<TableReader> scene = dem.optional_table("scene");
    dem::SceneParams& s = c.scene;
    s.block.profile = c.model.impact_model.block.profile;
    s.block.mass = c.model.impact_model.mass;
    s.velocity = c.model.impact_model.impact_velocity;
    if (scene)
        read_scene(*scene, s);
    std::optional<TableReader> calibration = dem.optional_table("calibration");
    if (calibration)
        read_calibration(*calibration, c.calibration);
    // The run ends by max_duration (or duration), the resettling by its time: bounded.
    require_dem_stage_steps(scene, "duration", s.duration, dem, "time_step", c.dem.world.time_step);
    require_dem_stage_steps(scene, "max_duration", s.max_duration, dem, "time_step",
                            c.dem.world.time_step);
    require_dem_stage_steps(calibration, "resettle_time", c.calibration.search.resettle_time, dem,
                            "time_step", c.dem.world.time_step);

    const double D = 2.0 * s.block.profile.max_radius();
    const double r = 0.5 * s.block.surface_disc_diameter;
    try {
        c.envelope = dem::envelope_profile(c.model.shape, r);
    } catch (const ParameterError& e) {
        // The discs round the block's edge with their radius: the rounding is the disc's.
        const TableReader& where = scene ? *scene : dem;
        throw where.error(
            "surface_disc_diameter",
            fmt::format("discs of radius {:g} m cannot round the block's edge ({} {})", r, e.key(),
                        e.what()));
    }
    describe_block(c, r);
    describe_cushion(c, D);
    describe_run(c, D, r);
    if (c.calibration.velocities.empty())
        c.calibration.velocities = studies::default_loading_velocities(s.velocity);

    // The DEM names the offending value by its key: the table that gave it, or the one
    // it was taken from ([block] mass, [impact] velocity, [cushion] thickness).
    const TableReader impact = root.table("impact");
    const TableReader cushion_table = root.table("cushion");
    const std::optional<TableReader> packing = dem.optional_table("packing");
    const std::optional<TableReader> particles = dem.optional_table("particles");
    KeyOrigins origins(scene ? *scene : dem);
    origins.given_in(scene).given_in(packing).given_in(particles);
    origins.taken_from("mass", block).taken_from("velocity", impact);
    if (c.dem.thickness_from_cushion)
        origins.taken_from("thickness", cushion_table);
    in_tables(origins, [&] { c.warnings = dem::check_scene(s, c.dem.packing, c.dem.world); });
    // The inputs' warnings (implausible values) before the scene's.
    std::vector<std::string> inputs = c.model.warnings; // `model` was moved into c.model
    inputs.insert(inputs.end(), c.dem.warnings.begin(), c.dem.warnings.end());
    c.warnings.insert(c.warnings.begin(), inputs.begin(), inputs.end());
    return c;
}

files::CachedPacking dem_run_packing(const DemRunCase& c, const std::string& cache_dir,
                                     bool no_cache, const dem::ProgressCallback& progress) {
    return files::load_or_generate_packing(c.dem.packing,
                                           packing_cache_dir(c.dem, cache_dir, no_cache), progress);
}

studies::SceneCase scene_case(const DemRunCase& c) {
    studies::SceneCase s;
    s.model = c.model.impact_model;
    s.solver = c.model.solver;
    s.scene = c.scene;
    s.envelope = c.envelope;
    s.packing = c.dem.packing;
    s.world = c.dem.world;
    s.calibration = c.calibration;
    return s;
}

studies::PackingSource packing_source(const DemRunCase& c, const std::string& cache_dir,
                                      bool no_cache, const dem::ProgressCallback& progress,
                                      std::function<void(const files::CachedPacking&)> loaded) {
    return [dir = packing_cache_dir(c.dem, cache_dir, no_cache), progress,
            loaded = std::move(loaded)](const dem::PackingParams& params) {
        files::CachedPacking pk = files::load_or_generate_packing(params, dir, progress);
        if (loaded)
            loaded(pk);
        return std::move(pk.packing);
    };
}

} // namespace rockshed::input
