// The [dem.scene] and [dem.calibration] tables of a case (issue 5), on top of the
// analytical case and the [dem] cushion tables.
#include "rockshed/io/dem_run.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/io/toml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace rockshed::io {

namespace {

long max_line(const toml::node& n) {
    long line = static_cast<long>(n.source().end.line);
    if (const toml::table* t = n.as_table())
        for (auto&& [k, v] : *t)
            line = std::max(line, max_line(v));
    if (const toml::array* a = n.as_array())
        for (const toml::node& v : *a)
            line = std::max(line, max_line(v));
    return line;
}

// The [dem] reader of issue 4 knows only its own tables and rejects others; the text
// it reads has the lines of [dem.scene] and [dem.calibration] blanked, so that its
// line numbers stay those of the file.
std::string without_run_tables(const std::string& text, const toml::table& root) {
    std::vector<std::string> lines;
    {
        std::istringstream in(text);
        for (std::string l; std::getline(in, l);)
            lines.push_back(l);
    }
    const toml::table* dem = root["dem"].as_table();
    if (!dem)
        return text;
    for (const char* name : {"scene", "calibration"}) {
        const toml::node* n = dem->get(name);
        if (!n)
            continue;
        long first = static_cast<long>(n->source().begin.line), last = max_line(*n);
        if (const toml::table* t = n->as_table())
            for (auto&& [k, v] : *t)
                first = std::min(first, static_cast<long>(v.source().begin.line));
        for (long l = std::max(1L, first); l <= last && l <= static_cast<long>(lines.size()); ++l)
            lines[static_cast<std::size_t>(l - 1)].clear();
        // The header line "[dem.scene]" itself.
        const long h = static_cast<long>(n->source().begin.line);
        if (h >= 1 && h <= static_cast<long>(lines.size()) &&
            lines[static_cast<std::size_t>(h - 1)].find(std::string("[dem.") + name) !=
                std::string::npos)
            lines[static_cast<std::size_t>(h - 1)].clear();
    }
    std::string out;
    for (const std::string& l : lines)
        out += l + "\n";
    return out;
}

std::string read_text(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

// "key: message" from the DEM library → the message alone (InputError names the key).
std::string strip_key(const std::string& key, const std::string& msg) {
    const std::string prefix = key + ": ";
    return msg.rfind(prefix, 0) == 0 ? msg.substr(prefix.size()) : msg;
}

void read_scene(TableReader& t, dem::SceneParams& s) {
    if (auto mode = t.optional_one_of("mode", {"free_fall", "constant_velocity"}))
        s.mode =
            *mode == "free_fall" ? dem::LoadingMode::FreeFall : dem::LoadingMode::ConstantVelocity;
    if (auto v = t.optional_number("velocity", "m/s", Range::positive()))
        s.velocity = *v;
    s.block.surface_disc_diameter =
        t.number_or("surface_disc_diameter", s.block.surface_disc_diameter, "m", Range::positive());
    s.block.surface_spacing_ratio = t.number_or(
        "surface_spacing_ratio", s.block.surface_spacing_ratio, "", Range{0.0, 2.0, false, true});
    s.block.block_height =
        t.number_or("block_height", s.block.block_height, "m", Range::non_negative());
    s.block.interior_spacing =
        t.number_or("interior_spacing", s.block.interior_spacing, "m", Range::non_negative());
    s.min_size_ratio = t.number_or("min_size_ratio", s.min_size_ratio, "", Range::positive());
    s.min_width_ratio = t.number_or("min_width_ratio", s.min_width_ratio, "", Range::positive());
    s.duration = t.number_or("duration", s.duration, "s", Range::non_negative());
    s.max_duration = t.number_or("max_duration", s.max_duration, "s", Range::positive());
    s.end_penetration =
        t.number_or("end_penetration", s.end_penetration, "m", Range::non_negative());
    s.output_interval = t.number_or("output_interval", s.output_interval, "s", Range::positive());
    s.average_window = t.number_or("average_window", s.average_window, "s", Range::non_negative());
    s.cell_size = t.number_or("cell_size", s.cell_size, "m", Range::positive());
    s.observation_penetration =
        t.number_or("observation_penetration", s.observation_penetration, "m", Range::positive());
    s.gap = t.number_or("gap", s.gap, "m", Range::non_negative());
    s.arrival_threshold =
        t.number_or("arrival_threshold", s.arrival_threshold, "N/m", Range::positive());
    s.snapshot_interval =
        t.number_or("snapshot_interval", s.snapshot_interval, "s", Range::non_negative());
    t.finish();
}

void read_calibration(TableReader& t, DemCalibrationSettings& c) {
    if (t.has("velocities"))
        c.velocities = t.number_list("velocities", "m/s", Range::positive());
    if (t.has("velocities") && c.velocities.empty())
        throw t.error("velocities", "needs at least one velocity");
    c.target_wave_speed = t.optional_number("target_wave_speed", "m/s", Range::positive());
    if (auto d = t.optional_one_of("definition", {"arrival", "loading"}))
        c.definition =
            *d == "arrival" ? dem::WaveSpeedDefinition::Arrival : dem::WaveSpeedDefinition::Loading;
    c.search.tolerance = t.number_or("tolerance", c.search.tolerance, "", Range::open(0.0, 1.0));
    c.search.max_iterations = static_cast<int>(
        t.integer_or("max_iterations", c.search.max_iterations, Range::closed(1, 50)));
    c.search.resettle_time =
        t.number_or("resettle_time", c.search.resettle_time, "s", Range::positive());
    t.finish();
}

} // namespace

DemRunCase read_dem_run_case_file(const std::string& path) {
    DemRunCase c;
    c.model = read_case_file(path);
    const TomlDocument doc = TomlDocument::from_file(path);
    c.dem = read_dem_case_string(without_run_tables(read_text(path), doc.root()), path);
    TableReader root(doc.root(), doc.file(), "");
    TableReader block = root.table("block");
    if (c.model.model.block.dimension != core::Dimension::Plane2D)
        throw block.error("dimension",
                          "the embedded DEM is 2D (per metre of depth): dimension must be \"2d\"");
    TableReader dem = root.table("dem");
    std::optional<TableReader> scene = dem.optional_table("scene");
    dem::SceneParams& s = c.scene;
    s.block.profile = c.model.model.block.profile;
    s.block.mass = c.model.model.mass;
    s.velocity = c.model.model.impact_velocity;
    if (scene)
        read_scene(*scene, s);
    if (auto cal = dem.optional_table("calibration"))
        read_calibration(*cal, c.calibration);
    TableReader& where = scene ? *scene : dem;

    const double D = 2.0 * s.block.profile.max_radius();
    const double r = 0.5 * s.block.surface_disc_diameter;
    c.envelope = dem::envelope_profile(c.model.shape, r);
    if (c.model.shape.kind == core::ShapeKind::Flat && c.model.shape.edge_radius < r)
        c.choices.push_back(fmt::format(
            "flat block: its discs round the edge with r = {:g} m (the case's edge_radius "
            "{:g} m); the model's A'(S) uses r (seed paper Sect. 5.2.1)",
            r, c.model.shape.edge_radius));
    if (c.model.shape.kind == core::ShapeKind::Hemisphere)
        c.choices.push_back(
            "type 3 is taken as a hemisphere (the paper's Fig. 3a gives no dimensions)");

    // Width: 5 m (seed paper Sect. 2.2) and at least 4 D, unless the case says.
    const toml::table* pk = doc.root()["dem"]["packing"].as_table();
    const bool width_given = pk && pk->contains("width");
    const bool thickness_given = pk && pk->contains("thickness");
    if (!width_given) {
        const double w = std::max(5.0, std::ceil(4.0 * D * 10.0 - 1e-9) / 10.0);
        c.dem.packing.width = w;
        c.choices.push_back(fmt::format(
            "cushion width W = {:g} m: 5 m and at least 4 D = {:g} m (seed paper Sect. 2.2: "
            "the side walls do not matter beyond about 4 D)",
            w, 4.0 * D));
    } else {
        c.choices.push_back(fmt::format("cushion width W = {:g} m from [dem.packing] ({:.2f} D)",
                                        c.dem.packing.width, c.dem.packing.width / D));
    }
    if (!thickness_given && c.model.model.thickness > 0.0) {
        c.dem.packing.thickness = c.model.model.thickness;
        c.choices.push_back(fmt::format("cushion thickness T = {:g} m from [cushion] thickness",
                                        c.model.model.thickness));
    }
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
        c.choices.push_back(fmt::format(
            "run length: until S = {:g} m (cap {:g} ms)",
            s.end_penetration > 0.0
                ? s.end_penetration
                : std::min(c.envelope.profile_height() + 0.15, 0.5 * c.dem.packing.thickness),
            units::to_ms(s.max_duration)));
    c.choices.push_back(fmt::format(
        "outputs every {:g} ms (means over the interval), peaks from the {:g} ms moving "
        "average (seed paper Sect. 2.3)",
        units::to_ms(s.output_interval), units::to_ms(s.average_window)));
    if (c.calibration.velocities.empty()) {
        const double v0 = s.velocity;
        c.calibration.velocities = {0.25 * v0, 0.5 * v0, 0.75 * v0, v0};
    }
    try {
        dem::validate(c.dem.packing);
        c.warnings = dem::check_scene(s, c.dem.packing, c.dem.world);
    } catch (const ParameterError& e) {
        const std::string& k = e.key();
        if (scene && scene->has(k))
            throw scene->error(k, strip_key(k, e.what()));
        if (k == "mass")
            throw block.error(k, strip_key(k, e.what()));
        if (k == "velocity")
            throw root.table("impact").error(k, strip_key(k, e.what()));
        if (pk && (k == "width" || k == "thickness")) {
            TableReader pt = dem.table("packing");
            if (pt.has(k))
                throw pt.error(k, strip_key(k, e.what()));
        }
        if (k == "thickness" && !thickness_given && c.model.model.thickness > 0.0)
            throw root.table("cushion").error(k, strip_key(k, e.what()));
        if (k == "d_max") {
            if (auto pt = dem.optional_table("particles"); pt && pt->has(k))
                throw pt->error(k, strip_key(k, e.what()));
        }
        throw where.error(k, strip_key(k, e.what()));
    }
    return c;
}

CachedPacking dem_run_packing(const DemRunCase& c, const std::string& cache_dir, bool no_cache,
                                   const dem::ProgressCallback& progress) {
    std::string dir;
    if (!no_cache && c.dem.cache)
        dir = !cache_dir.empty()         ? cache_dir
              : !c.dem.cache_dir.empty() ? c.dem.cache_dir
                                         : default_dem_cache_dir();
    return load_or_generate_packing(c.dem.packing, dir, progress);
}

dem::CalibrationScenes calibration_scenes(const DemRunCase& c) {
    dem::CalibrationScenes s;
    s.free_fall = c.scene;
    s.free_fall.mode = dem::LoadingMode::FreeFall;
    s.free_fall.velocity = c.model.model.impact_velocity;
    s.free_fall.duration = 0.0;
    s.free_fall_envelope = c.envelope;
    s.loading = c.scene;
    const double D = 2.0 * c.scene.block.profile.max_radius();
    s.loading.block.profile = core::BlockProfile::flat(D);
    s.loading.mode = dem::LoadingMode::ConstantVelocity;
    s.loading.velocity = c.model.model.impact_velocity;
    s.loading_envelope = core::BlockProfile::flat(D, 0.5 * c.scene.block.surface_disc_diameter);
    s.velocities = c.calibration.velocities;
    if (c.model.model.wave_speed > 0.0)
        s.wave_speed_guess = c.model.model.wave_speed;
    return s;
}

} // namespace rockshed::io
