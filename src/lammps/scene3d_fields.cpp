#include "rockshed/lammps/scene3d_fields.hpp"

#include "rockshed/core/geometry.hpp"
#include "rockshed/core/table_row.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace rockshed::lammps {

namespace {

// A field reached through a member of Scene3dDefinition (or of its block), as a double.
#define ROCKSHED_S3(member)                                                                        \
    [](const Scene3dDefinition& p) { return static_cast<double>(p.member); },                      \
        [](Scene3dDefinition& p, double v) { p.member = static_cast<decltype(p.member)>(v); }
#define ROCKSHED_S3_FLAG(member)                                                                   \
    [](const Scene3dDefinition& p) { return p.member ? 1.0 : 0.0; },                               \
        [](Scene3dDefinition& p, double v) { p.member = v != 0.0; }

using K = Scene3dFieldKind;
using T = Scene3dCaseTable;
using R = Scene3dRead;

std::vector<Scene3dField> cushion_rows() {
    const double inf = std::numeric_limits<double>::infinity();
    const core::Range up_to_100{0.0, 100.0, false, true};
    // One field a row (or two), as the table reads:
    // clang-format off
    return {
        {"cushion_width", "cushion_width", T::Scene3d, K::Real, R::Special, "m", up_to_100, "",
         ">= D + 4 d_max", "W of the square box; default 3 D rounded up to 0.1 m",
         ROCKSHED_S3(cushion_width)},
        {"d_max", "d_max", T::Scene3d, K::Real, R::Special, "m", {0.0, 10.0, false, true}, "",
         ">= d_min", "largest grain diameter; default D / 12", ROCKSHED_S3(d_max)},
        {"d_min", "d_min", T::Scene3d, K::Real, R::Special, "m", core::Range::closed(1e-4, 10.0),
         "", "", "smallest grain diameter; default d_max / 2", ROCKSHED_S3(d_min)},
        {"size_classes", "size_classes", T::Scene3d, K::Count, R::Plain, "",
         core::Range::closed(1, 20), "", "",
         "equal-count diameter classes in [d_min, d_max]; default 5", ROCKSHED_S3(size_classes)},
        {"grain_density", "grain_density", T::Scene3d, K::Real, R::Plain, "kg/m^3",
         core::Range::closed(1.0, 1.0e5), "", "", "ρ_s of the grains; default 2650",
         ROCKSHED_S3(grain_density)},
        {"target_void_ratio", "target_void_ratio", T::Scene3d, K::Real, R::Plain, "",
         core::Range::closed(0.2, 3.0), "",
         "aimed: within 0.05 of the e the pour reaches (random sphere packings: about 0.55 to "
         "0.8)",
         "e the pour aims at (deposition = \"aimed\") and sets how many grains are poured; "
         "default 0.65",
         ROCKSHED_S3(target_void_ratio)},
        {"fill_factor", "fill_factor", T::Scene3d, K::Real, R::Plain, "",
         core::Range::closed(1.0, 3.0), "", "",
         "grains poured / grains the target needs; default 1.15", ROCKSHED_S3(fill_factor)},
        {"deposition_friction", "deposition_friction", T::Scene3d, K::Real, R::Plain, "",
         core::Range::closed(0.0, 2.0), "", "<= friction μ",
         "μ while pouring, deposition = \"free\"; default 0.06", ROCKSHED_S3(deposition_friction)},
        {"deposition_rolling_friction", "deposition_rolling_friction", T::Scene3d, K::Real,
         R::Plain, "", core::Range::closed(0.0, 1.0), "", "",
         "rolling resistance μ_R while pouring, deposition = \"free\" (LAMMPS rolling sds); "
         "default 0 = none",
         ROCKSHED_S3(deposition_rolling_friction)},
        {"base_sphere_diameter", "base_sphere_diameter", T::Scene3d, K::Real, R::Plain, "m",
         {1e-4, inf, true, true}, "= d_min", "<= 2 d_min",
         "fixed spheres of base and walls; default 0 = d_min", ROCKSHED_S3(base_sphere_diameter)},
        {"thickness", "thickness", T::Cushion, K::Real, R::Special, "m", up_to_100, "",
         ">= 3 d_max", "T of the cushion, from [cushion] thickness", ROCKSHED_S3(thickness)},
    };
    // clang-format on
}

std::vector<Scene3dField> contact_and_run_rows() {
    // One field a row (or two), as the table reads:
    // clang-format off
    return {
        {"wave_speed", "wave_speed", T::Scene3d, K::Real, R::Plain, "m/s",
         core::Range::closed(1.0, 1.0e4), "", "",
         "c of k_n = π ρ_s d50 c² / 6; default 33 (a measured T/t_p of about 100)",
         ROCKSHED_S3(wave_speed)},
        {"normal_stiffness", "normal_stiffness", T::Scene3d, K::Real, R::Plain, "N/m",
         core::Range::closed(1.0, 1.0e12), "from wave_speed", "",
         "k_n instead of wave_speed; default 0 = from wave_speed", ROCKSHED_S3(normal_stiffness)},
        {"stiffness_ratio", "stiffness_ratio", T::Scene3d, K::Real, R::Plain, "",
         {0.0, 1.0, false, true}, "", "", "k_s / k_n; default 0.25", ROCKSHED_S3(stiffness_ratio)},
        {"damping_ratio", "damping_ratio", T::Scene3d, K::Real, R::Plain, "",
         core::Range::closed(0.0, 5.0), "", "", "h; default 1", ROCKSHED_S3(damping_ratio)},
        // The case file gives the angle φ [deg]: μ = tan φ (seed paper Table 1: 25°).
        {"friction", "friction_angle", T::Scene3d, K::Real, R::Special, "",
         core::Range::closed(0.0, 2.0), "", "",
         "Coulomb slider μ = tan φ, given as φ; default 25 (μ = 0.466)", ROCKSHED_S3(friction)},
        {"time_step", "time_step", T::Scene3d, K::Real, R::Plain, "s", {0.0, 1.0, false, true},
         "automatic", "<= time_step_safety × Δt_crit, divides output_interval",
         "Δt; default 0 = automatic", ROCKSHED_S3(time_step)},
        {"time_step_safety", "time_step_safety", T::Scene3d, K::Real, R::Plain, "",
         {0.0, 1.0, false, true}, "", "", "allowed Δt / Δt_crit; default 0.2",
         ROCKSHED_S3(time_step_safety)},
        {"deposition_time", "deposition_time", T::Scene3d, K::Real, R::Plain, "s",
         core::Range::closed(1e-3, 100.0), "", ">= the free fall of the pour's top layer",
         "pouring; default 1.5", ROCKSHED_S3(deposition_time)},
        {"settle_time", "settle_time", T::Scene3d, K::Real, R::Plain, "s",
         core::Range::closed(1e-3, 100.0), "", "", "settling with μ after the trim; default 1",
         ROCKSHED_S3(settle_time)},
        {"impact_duration", "impact_duration", T::Scene3d, K::Real, R::Plain, "s",
         {0.0, 10.0, false, true}, "", ">= output_interval",
         "the impact run from the release; default 0.08", ROCKSHED_S3(impact_duration)},
        {"ignore_lost_grains", "ignore_lost_grains", T::Scene3d, K::Flag, R::Plain, "",
         core::Range::any(), "", "",
         "grains that leave the box in the impact are dropped (LAMMPS `thermo_modify lost "
         "ignore`) and counted in impact_end.txt instead of stopping the run; default false",
         ROCKSHED_S3_FLAG(ignore_lost_grains)},
        {"output_interval", "output_interval", T::Scene3d, K::Real, R::Plain, "s",
         {0.0, 0.1, false, true}, "", "", "sampling (means over the interval); default 5e-4",
         ROCKSHED_S3(output_interval)},
        {"rings", "rings", T::Scene3d, K::Count, R::Plain, "", core::Range::closed(1, 1000), "",
         "", "radial rings of the base force; default 10", ROCKSHED_S3(rings)},
        // Read as a std::uint32_t: the reader refuses what does not fit.
        {"seed", "seed", T::Scene3d, K::Count, R::Special, "",
         {1.0, std::numeric_limits<double>::infinity(), true, true}, "", "",
         "draws of the size classes; default 1", ROCKSHED_S3(seed)},
    };
    // clang-format on
}

std::vector<Scene3dField> block_rows() {
    // One field a row (or two), as the table reads:
    // clang-format off
    return {
        {"block.mass", "mass", T::Block, K::Real, R::Special, "kg", {0.0, 1.0e7, false, true}, "",
         "", "M of the block, from [block] mass", ROCKSHED_S3(block.mass)},
        {"block.velocity", "velocity", T::Impact, K::Real, R::Special, "m/s",
         {0.0, 200.0, false, true}, "", "", "v0 of the block, from [impact] velocity",
         ROCKSHED_S3(block.velocity)},
        {"block.sphere_diameter", "block_sphere_diameter", T::Scene3d, K::Real, R::Plain, "m",
         core::Range::positive(), "", "<= D/4", "d_b of the block's surface spheres; default 0.05",
         ROCKSHED_S3(block.sphere_diameter)},
        {"block.spacing_ratio", "block_spacing_ratio", T::Scene3d, K::Real, R::Plain, "",
         {0.0, 2.0, false, true}, "", "", "centre spacing / sphere radius; default 1",
         ROCKSHED_S3(block.spacing_ratio)},
        {"block.height", "block_height", T::Scene3d, K::Real, R::Plain, "m",
         {0.0, core::max_block_extent, false, true}, "profile height + D",
         ">= profile height + block_sphere_diameter",
         "H of the block; default 0 = profile height + D", ROCKSHED_S3(block.height)},
        {"block.gap", "gap", T::Scene3d, K::Real, R::Plain, "m", core::Range::closed(0.0, 1.0), "",
         "", "block's lowest point above the grains at the release; default 0.01",
         ROCKSHED_S3(block.gap)},
    };
    // clang-format on
}

#undef ROCKSHED_S3
#undef ROCKSHED_S3_FLAG

std::vector<Scene3dField> make_table() {
    std::vector<Scene3dField> t = cushion_rows();
    for (auto rows : {contact_and_run_rows(), block_rows()})
        t.insert(t.end(), rows.begin(), rows.end());
    return t;
}

} // namespace

const std::vector<Scene3dField>& scene3d_field_table() {
    static const std::vector<Scene3dField> table = make_table();
    return table;
}

const Scene3dField& scene3d_field(std::string_view name) {
    if (const Scene3dField* f = core::find_row(scene3d_field_table(), &Scene3dField::name, name))
        return *f;
    throw std::logic_error("no 3D scene field \"" + std::string(name) + "\"");
}

std::string scene3d_field_requirement(const Scene3dField& f) {
    const std::string range =
        (f.kind == Scene3dFieldKind::Count ? "an integer " : "") + f.range.describe(f.unit);
    if (f.zero_means.empty())
        return range;
    return "0 (" + std::string(f.zero_means) + ") or " + range;
}

bool scene3d_field_accepts(const Scene3dField& f, double v) {
    if (!f.zero_means.empty() && v == 0.0)
        return true;
    return std::isfinite(v) && f.range.contains(v);
}

} // namespace rockshed::lammps
