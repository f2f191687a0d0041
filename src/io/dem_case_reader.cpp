// The DEM cushion tables of a case file. Defaults are the seed paper's Table 1 (the
// in-class defaults of dem::PackingParams and dem::WorldSettings).
#include "rockshed/io/dem_case.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/io/case_file.hpp"
#include "rockshed/io/toml_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace rockshed::io {

namespace {

double angle_or(TableReader& t, const std::string& key, double fallback_rad) {
    return units::deg_to_rad(t.number_or(key, units::rad_to_deg(fallback_rad)));
}

void read_particles(TableReader& t, dem::PackingParams& p) {
    p.d_min = t.number_or("d_min", p.d_min);
    p.d_max = t.number_or("d_max", p.d_max);
    if (p.d_max < p.d_min)
        throw t.error("d_max",
                      fmt::format("must be >= d_min = {:g} m (got {:g})", p.d_min, p.d_max));
    p.density = t.number_or("density", p.density);
    t.finish();
}

void read_contact(TableReader& t, dem::ContactMaterial& m) {
    m.normal_stiffness = t.number_or("normal_stiffness", m.normal_stiffness);
    m.shear_stiffness = t.number_or("shear_stiffness", m.shear_stiffness);
    m.normal_damping_ratio = t.number_or("normal_damping_ratio", m.normal_damping_ratio);
    m.shear_damping_ratio = t.number_or("shear_damping_ratio", m.shear_damping_ratio);
    // μ = tan φ_μ (seed paper Sect. 2.4: tan 25° = 0.466).
    m.friction_coefficient =
        std::tan(angle_or(t, "friction_angle", std::atan(m.friction_coefficient)));
    if (auto mode = t.optional_one_of("no_tension"))
        m.no_tension =
            *mode == "total_force" ? dem::NoTension::TotalForce : dem::NoTension::SpringOnly;
    t.finish();
}

void read_packing(TableReader& t, dem::PackingParams& p) {
    p.width = t.number_or("width", p.width);
    p.thickness = t.number_or("thickness", p.thickness);
    p.deposition_friction_coefficient = std::tan(
        angle_or(t, "deposition_friction_angle", std::atan(p.deposition_friction_coefficient)));
    p.boundary_disc_diameter = t.number_or("boundary_disc_diameter", p.boundary_disc_diameter);
    p.time_step = t.number_or("time_step", p.time_step);
    p.target_void_ratio = t.number_or("target_void_ratio", p.target_void_ratio);
    p.fill_factor = t.number_or("fill_factor", p.fill_factor);
    p.calibrate_deposition_friction =
        t.boolean_or("calibrate_deposition_friction", p.calibrate_deposition_friction);
    p.void_ratio_tolerance = t.number_or("void_ratio_tolerance", p.void_ratio_tolerance);
    p.max_calibration_runs =
        static_cast<int>(t.integer_or("max_calibration_runs", p.max_calibration_runs));
    p.rest_speed = t.number_or("rest_speed", p.rest_speed);
    p.deposition_rest_speed = t.number_or("deposition_rest_speed", p.deposition_rest_speed);
    p.max_deposition_time = t.number_or("max_deposition_time", p.max_deposition_time);
    p.max_settle_time = t.number_or("max_settle_time", p.max_settle_time);
    p.interior_margin = t.number_or("interior_margin", p.interior_margin);
    t.finish();
}

// Δt against the stability limit of the lightest clump (d_min), where it is read.
// derived in dem after the merge
void check_time_step(TableReader& t, const std::string& key, double dt, const dem::PackingParams& p,
                     const dem::WorldSettings& base) {
    dem::WorldSettings s = base;
    s.time_step = dt;
    dem::World probe(s);
    probe.add_body(dem::make_clump(0.0, 0.0, p.d_min, 0.0, p.density));
    const double limit = probe.stable_time_step();
    if (dt > limit)
        throw t.error(key,
                      fmt::format("{:g} s exceeds the stability limit {:.4g} s of the lightest "
                                  "clump (d_min = {:g} m; docs/dem.md \"Time step\")",
                                  dt, limit, p.d_min));
}

} // namespace

DemCase read_dem_case(const CaseDocument& doc) {
    DemCase c;
    c.file = doc.file();
    c.title = read_case_title(doc);
    TableReader root = doc.root();
    TableReader dem = root.table("dem");
    c.world.time_step = dem.number_or("time_step", c.world.time_step);
    c.packing.seed =
        static_cast<std::uint64_t>(dem.integer_or("seed", static_cast<long long>(c.packing.seed)));
    c.cache = dem.boolean_or("cache", c.cache);
    c.cache_dir = dem.optional_string("cache_dir").value_or("");
    if (!c.cache_dir.empty() && std::filesystem::path(c.cache_dir).is_relative())
        c.cache_dir = (std::filesystem::path(doc.directory()) / c.cache_dir).string();
    c.world.overlap_warning_ratio =
        dem.number_or("overlap_warning_ratio", c.world.overlap_warning_ratio);
    std::optional<TableReader> contact = dem.optional_table("contact");
    if (auto t = dem.optional_table("particles"))
        read_particles(*t, c.packing);
    if (contact)
        read_contact(*contact, c.packing.material);
    in_tables(KeyOrigins(dem).given_in(contact), [&] { dem::validate(c.packing.material); });
    c.world.material = c.packing.material;
    std::optional<TableReader> packing = dem.optional_table("packing");
    if (packing)
        read_packing(*packing, c.packing);
    if (4.0 * dem::clump_circumradius(c.packing.d_max) > c.packing.width) {
        TableReader& t = packing ? *packing : dem;
        throw t.error("width",
                      fmt::format("must hold at least two of the largest clumps (>= {:.4g} m)",
                                  4.0 * dem::clump_circumradius(c.packing.d_max)));
    }
    if (2.0 * c.packing.interior_margin >= std::min(c.packing.width, c.packing.thickness)) {
        TableReader& t = packing ? *packing : dem;
        throw t.error("interior_margin", "leaves no interior window (must be < half of min(W, T))");
    }
    check_time_step(dem, "time_step", c.world.time_step, c.packing, c.world);
    if (packing)
        check_time_step(*packing, "time_step", c.packing.time_step, c.packing, c.world);
    dem.finish();
    return c;
}

DemCase read_dem_case_file(const std::string& path) {
    return read_dem_case(CaseDocument::from_file(path));
}

DemCase read_dem_case_string(std::string_view text, const std::string& name) {
    return read_dem_case(CaseDocument::from_string(text, name));
}

std::string default_dem_cache_dir() {
    if (const char* d = std::getenv("ROCKSHED_CACHE_DIR"); d && *d)
        return d;
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
        return std::string(x) + "/rockshed";
    if (const char* h = std::getenv("HOME"); h && *h)
        return std::string(h) + "/.cache/rockshed";
    return "";
}

} // namespace rockshed::io
