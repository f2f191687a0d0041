// The DEM cushion tables of a case file. Defaults are the seed paper's Table 1 (the
// in-class defaults of dem::PackingParams and dem::WorldSettings).
#include "rockshed/input/dem_case.hpp"

#include "rockshed/dem/packing_fields.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/dem/scene.hpp"
#include "rockshed/files/file_name.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/toml_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

namespace rockshed::input {

namespace {

double angle_or(TableReader& t, const std::string& key, double fallback_rad) {
    return units::deg_to_rad(t.number_or(key, units::rad_to_deg(fallback_rad)));
}

// The keys of [dem.particles] or [dem.packing] into the packing's parameters, as the
// field table (dem/packing_fields.hpp) lists them.
void read_packing_fields(TableReader& t, dem::PackingCaseTable table, dem::PackingParams& p) {
    for (const dem::PackingField& f : dem::packing_field_table()) {
        if (f.case_table != table)
            continue;
        const std::string key(f.case_key);
        switch (f.kind) {
        case dem::PackingFieldKind::Flag:
            f.set(p, t.boolean_or(key, f.get(p) != 0.0) ? 1.0 : 0.0);
            break;
        case dem::PackingFieldKind::Count:
            f.set(p, static_cast<double>(t.integer_or(key, static_cast<long long>(f.get(p)))));
            break;
        default:
            // μ = tan φ_μ (seed paper Sect. 2.4): the case file gives the angle.
            f.set(p, f.case_angle ? std::tan(angle_or(t, key, std::atan(f.get(p))))
                                  : t.number_or(key, f.get(p)));
        }
    }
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

// Δt against the stability limit of the lightest clump (d_min), where it is read.
void check_time_step(TableReader& t, const std::string& key, double dt, const dem::PackingParams& p,
                     const dem::WorldSettings& world) {
    const double limit =
        dem::stable_time_step(world.material, dem::lightest_clump(p), world.time_step_safety);
    if (dt > limit)
        throw t.error(key,
                      fmt::format("{:g} s exceeds the stability limit {:.4g} s of the lightest "
                                  "clump (d_min = {:g} m; docs/dem.md \"Time step\")",
                                  dt, limit, p.d_min));
}

// The packing's two stages end by their time caps: bounded in steps.
void bound_packing_steps(const TableReader& dem, const std::optional<TableReader>& packing,
                         const dem::PackingParams& p) {
    const TableReader& steps = packing && packing->has("time_step") ? *packing : dem;
    require_dem_stage_steps(packing, "max_deposition_time", p.max_deposition_time, steps,
                            "time_step", p.time_step);
    require_dem_stage_steps(packing, "max_settle_time", p.max_settle_time, steps, "time_step",
                            p.time_step);
}

// The size of the cushion a run on the case's block needs, where [dem.packing] does
// not give it: W from the block's width D (dem::default_cushion_width), T from
// [cushion] thickness (when the case gives one).
void size_cushion(DemCase& c, const Case& model, const std::optional<TableReader>& packing) {
    if (!(packing && packing->has("width"))) {
        c.packing.width =
            dem::default_cushion_width(2.0 * model.impact_model.block.profile.max_radius());
        c.width_derived = true;
    }
    if (!(packing && packing->has("thickness")) && model.impact_model.thickness > 0.0) {
        c.packing.thickness = model.impact_model.thickness;
        c.thickness_from_cushion = true;
    }
}

/// Whether `dir` is inside `root` (or is it), after resolving the links of the part that
/// exists and every "..".
bool inside(const std::filesystem::path& dir, const std::filesystem::path& root) {
    std::error_code ec;
    const std::filesystem::path d =
        std::filesystem::weakly_canonical(std::filesystem::absolute(dir), ec);
    const std::filesystem::path r =
        std::filesystem::weakly_canonical(std::filesystem::absolute(root), ec);
    const std::filesystem::path rel = d.lexically_relative(r);
    return !ec && !rel.empty() && *rel.begin() != "..";
}

/// A case file's [dem] cache_dir may point into the case's own folder or the user cache
/// only: a case from elsewhere cannot make rockshed create folders and write anywhere
/// (--cache-dir on the command line may name any folder).
bool allowed_cache_dir(const std::string& dir, const std::string& case_folder) {
    const std::string user_cache = default_dem_cache_dir();
    return inside(dir, case_folder.empty() ? "." : case_folder) ||
           (!user_cache.empty() && inside(dir, user_cache));
}

DemCase read_cushion(const CaseDocument& doc, const Case* model) {
    DemCase c;
    c.file = files::printable(doc.file()); // as reports show it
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
    if (!c.cache_dir.empty() && !allowed_cache_dir(c.cache_dir, doc.directory()))
        throw dem.error("cache_dir",
                        fmt::format("\"{}\" is outside the case's folder and the user cache ({}): "
                                    "a case file may not make rockshed write there; give the "
                                    "folder with --cache-dir",
                                    c.cache_dir, default_dem_cache_dir()));
    c.world.overlap_warning_ratio =
        dem.number_or("overlap_warning_ratio", c.world.overlap_warning_ratio);
    std::optional<TableReader> particles = dem.optional_table("particles");
    if (particles)
        read_packing_fields(*particles, dem::PackingCaseTable::Particles, c.packing);
    std::optional<TableReader> contact = dem.optional_table("contact");
    if (contact)
        read_contact(*contact, c.packing.material);
    c.world.material = c.packing.material;
    std::optional<TableReader> packing = dem.optional_table("packing");
    if (packing)
        read_packing_fields(*packing, dem::PackingCaseTable::Packing, c.packing);
    if (model)
        size_cushion(c, *model, packing);

    // dem validates the cushion; its errors name the table that gave the value.
    KeyOrigins origins(dem);
    origins.given_in(particles).given_in(contact).given_in(packing);
    std::optional<TableReader> cushion;
    if (c.thickness_from_cushion) {
        cushion = root.table("cushion");
        origins.taken_from("thickness", *cushion);
    }
    in_tables(origins, [&] { dem::validate(c.packing); });
    check_time_step(dem, "time_step", c.world.time_step, c.packing, c.world);
    if (packing)
        check_time_step(*packing, "time_step", c.packing.time_step, c.packing, c.world);
    bound_packing_steps(dem, packing, c.packing);
    dem.finish();
    c.warnings = doc.plausibility_warnings(CasePart::DemCushion);
    return c;
}

} // namespace

void require_dem_stage_steps(const std::optional<TableReader>& time_table,
                             const std::string& time_key, double time,
                             const TableReader& step_table, const std::string& step_key,
                             double time_step) {
    const double steps = time / time_step;
    if (steps <= max_dem_stage_steps)
        return;
    const std::string what = fmt::format(
        "{:g} s at a time step of {:g} s is {:.3g} steps, more than the bound of {:g} for one "
        "stage of the DEM (README \"What happens on bad input\"): shorten {} or lengthen {}",
        time, time_step, steps, max_dem_stage_steps, time_key, step_key);
    if (time_table && time_table->has(time_key))
        throw time_table->error(time_key, what);
    throw step_table.error(step_key, what);
}

DemCase read_dem_case(const CaseDocument& doc) {
    if (doc.has_table("block"))
        return read_dem_case(doc, read_case(doc));
    return read_cushion(doc, nullptr);
}

DemCase read_dem_case(const CaseDocument& doc, const Case& model) {
    return read_cushion(doc, &model);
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

std::string packing_cache_dir(const DemCase& c, const std::string& cache_dir, bool no_cache) {
    if (no_cache || !c.cache)
        return "";
    if (!cache_dir.empty())
        return cache_dir;
    return !c.cache_dir.empty() ? c.cache_dir : default_dem_cache_dir();
}

} // namespace rockshed::input
