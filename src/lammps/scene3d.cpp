// The 3D scene's definition, what it resolves to, and the block of spheres
// (docs/lammps-3d.md). The LAMMPS scripts are in scene3d_scripts.cpp, the parser of the
// run's output in scene3d_output.cpp.
#include "rockshed/lammps/scene3d.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/lammps/scene3d_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace rockshed::lammps {

namespace {

using rockshed::units::pi;

/// Throws ParameterError(key, "<key> = <value>: must be <range>") unless `ok`.
void require(bool ok, const char* key, double value, const std::string& range) {
    if (!ok)
        throw ParameterError(key, fmt::format("{} = {}: must be {}", key, value, range));
}

bool positive(double x) {
    return std::isfinite(x) && x > 0.0;
}

double sphere_volume(double d) {
    return pi * d * d * d / 6.0;
} // V = π d³ / 6

/// Largest grain count a definition may pour (about 20 GB of LAMMPS memory at ~1 kB
/// per sphere, docs/lammps-3d.md "Size").
constexpr double max_grains = 2.0e7;

bool is_block_field(const Scene3dField& f) {
    return f.name.rfind("block.", 0) == 0;
}

/// The fields of the block (or all the others) in their own ranges
/// (lammps/scene3d_fields.hpp), in the table's order.
void validate_fields(const Scene3dDefinition& d, bool block_fields) {
    for (const Scene3dField& f : scene3d_field_table()) {
        if (is_block_field(f) != block_fields)
            continue;
        const double v = f.get(d);
        require(scene3d_field_accepts(f, v), std::string(f.name).c_str(), v,
                scene3d_field_requirement(f));
    }
}

/// The block's fields, then its bounds that depend on its profile (the table's `bound`).
void validate_block(const Scene3dBlock& b) {
    Scene3dDefinition only_block;
    only_block.block = b;
    validate_fields(only_block, true);
    const double D = 2.0 * b.profile.max_radius();
    require(b.sphere_diameter <= 0.25 * D, "block.sphere_diameter", b.sphere_diameter,
            fmt::format("in (0, D/4 = {}] m", 0.25 * D));
    const double h_min = b.profile.profile_height() + b.sphere_diameter;
    require(b.height == 0.0 || b.height >= h_min, "block.height", b.height,
            fmt::format("0 (profile height + D) or in [{}, {}] m", h_min, core::max_block_extent));
}

/// The block, every other field, then the bounds that depend on other fields.
void validate_definition(const Scene3dDefinition& d) {
    validate_block(d.block);
    validate_fields(d, false);
    const double D = 2.0 * d.block.profile.max_radius();
    require(d.d_max >= d.d_min, "d_max", d.d_max, fmt::format("in [d_min = {}, 10] m", d.d_min));
    require(d.thickness >= 3.0 * d.d_max, "thickness", d.thickness,
            fmt::format("in [3 d_max = {}, 100] m", 3.0 * d.d_max));
    const double w_min = D + 4.0 * d.d_max;
    require(d.cushion_width >= w_min, "cushion_width", d.cushion_width,
            fmt::format("in [D + 4 d_max = {}, 100] m", w_min));
    require(d.base_sphere_diameter <= 2.0 * d.d_min, "base_sphere_diameter", d.base_sphere_diameter,
            fmt::format("0 (= d_min) or in [1e-4, 2 d_min = {}] m", 2.0 * d.d_min));
    require(d.deposition_friction <= d.friction, "deposition_friction", d.deposition_friction,
            fmt::format("in [0, friction = {}]", d.friction));
    require(d.impact_duration >= d.output_interval, "impact_duration", d.impact_duration,
            fmt::format("in [output_interval = {}, 10] s", d.output_interval));
}

/// Lattice sites per side of width w with a spacing of at least `spacing`.
int sites(double w, double spacing) {
    return std::max(1, static_cast<int>(std::floor(w / spacing)));
}

/// Δt_crit of the lightest pair and the Δt used (docs/lammps-3d.md "Time step").
void derive_time_step(const Scene3dDefinition& def, Scene3dDerived& out) {
    // A pair of the lightest spheres: m_eff = m/2; the tangential spring acts at the rim of
    // spheres that roll: 1/m_t = 1/m + r²/I = 3.5/m (I = 2/5 m r²).
    const double m = out.lightest_mass;
    const double w2 =
        std::max(out.normal_stiffness / (0.5 * m), out.shear_stiffness / (0.5 * m / 3.5));
    // damping mass_velocity gives this pair h_eff = h √(m_eff / m_ref) (see derive()).
    const double h = def.damping_ratio * std::sqrt(0.5 * m / out.reference_mass);
    // Central differences with damping: Δt_crit = (2/ω)(√(1+h²) − h) (Belytschko, Liu &
    // Moran 2000, Sect. 6.2; docs/dem.md "Time step").
    out.critical_time_step = 2.0 / std::sqrt(w2) * (std::sqrt(1.0 + h * h) - h);
    const double allowed = def.time_step_safety * out.critical_time_step;
    if (def.time_step == 0.0) {
        out.steps_per_sample = static_cast<int>(std::ceil(def.output_interval / allowed));
        out.time_step = def.output_interval / out.steps_per_sample;
        return;
    }
    require(def.time_step <= allowed, "time_step", def.time_step,
            fmt::format("<= time_step_safety x critical step = {} x {} = {} s",
                        def.time_step_safety, out.critical_time_step, allowed));
    const double n = def.output_interval / def.time_step;
    require(std::abs(n - std::round(n)) <= 1e-9 * n, "time_step", def.time_step,
            fmt::format("a divisor of output_interval = {} s", def.output_interval));
    out.steps_per_sample = static_cast<int>(std::round(n));
    out.time_step = def.time_step;
}

void derive_geometry(const Scene3dDefinition& def, Scene3dDerived& out) {
    const double W = def.cushion_width;
    const double b = def.base_sphere_diameter > 0.0 ? def.base_sphere_diameter : def.d_min;
    const int nb = std::max(1, static_cast<int>(std::lround(W / b)));
    out.base_spacing = W / nb; // an exact fit to W (periodic images touch)
    const bool walls = def.sides == SideBoundary::FixedSpheres;
    const std::size_t nb_side = static_cast<std::size_t>(nb) + (walls ? 2 : 0);
    out.base_spheres = nb_side * nb_side;
    // The pour: a cubic lattice of spacing >= 1.05 d_max, filled with the grains the target
    // void ratio needs times fill_factor: solid volume W² T / (1 + e).
    out.grain_columns = sites(W, 1.05 * def.d_max);
    out.grain_spacing = W / out.grain_columns;
    double mean_volume = 0.0;
    for (double d : out.class_diameters)
        mean_volume += sphere_volume(d);
    mean_volume /= static_cast<double>(out.class_diameters.size());
    const double needed =
        def.fill_factor * W * W * def.thickness / (1.0 + def.target_void_ratio) / mean_volume;
    const double per_layer = static_cast<double>(out.grain_columns) * out.grain_columns;
    require(needed <= max_grains, "d_min", def.d_min,
            fmt::format("large enough that the pour stays below {} spheres (it needs {})",
                        max_grains, needed));
    out.grain_layers = static_cast<int>(std::ceil(needed / per_layer));
    out.grains_poured =
        static_cast<std::size_t>(out.grain_layers) * static_cast<std::size_t>(per_layer);
    out.fill_height = out.grain_layers * out.grain_spacing;
    const double H = def.block.height > 0.0 ? def.block.height
                                            : def.block.profile.profile_height() +
                                                  2.0 * def.block.profile.max_radius();
    out.box_top = std::max(out.fill_height + out.grain_spacing,
                           def.thickness + 2.0 * def.d_max + def.block.gap + 1.5 * H);
    // Walls: one layer of fixed spheres on each side up to T + d_max after the trim.
    const int wall_layers =
        static_cast<int>(std::ceil((def.thickness + def.d_max) / out.base_spacing - 0.5));
    out.wall_spheres = walls ? static_cast<std::size_t>(wall_layers) * (2 * nb_side + 2 * nb) : 0;
    // Rings about the axis out to the corner of the base: every base sphere is in one.
    const double half = 0.5 * W + (walls ? out.base_spacing : 0.0);
    out.ring_outer_radius = half * std::sqrt(2.0);
    out.ring_width = out.ring_outer_radius / def.rings;
}

} // namespace

double stiffness_for_wave_speed(double wave_speed, double diameter, double density) {
    // c = d √(k/m), m = ρ π d³/6 (a chain of spheres in contact) ⇒ k = π ρ d c² / 6.
    return pi * density * diameter * wave_speed * wave_speed / 6.0;
}

const std::vector<DepositionPoint>& deposition_curve() {
    // docs/lammps-3d.md "Void ratio": the settled interior e of pours with these levers
    // (deposition = "free"), mean of seeds 1 and 2, on a box W = 0.8 m, T = 0.4 m of the
    // default grading D / d_max = 12 (D = 0.5 m), LAMMPS 20220106.
    static const std::vector<DepositionPoint> curve = {
        {{0.06, 0.0}, 0.551},    {{0.2, 0.0}, 0.600},    {{0.466, 0.0}, 0.660},
        {{0.466, 0.025}, 0.671}, {{0.466, 0.05}, 0.688}, {{0.466, 0.1}, 0.708},
    };
    return curve;
}

DepositionLevers aimed_deposition(double target, double friction) {
    const std::vector<DepositionPoint>& c = deposition_curve();
    const double lo = c.front().void_ratio, hi = c.back().void_ratio;
    const double tol = void_ratio_tolerance_3d;
    require(std::isfinite(target) && target >= lo - tol && target <= hi + tol, "target_void_ratio",
            target,
            fmt::format("within {} of the e the aimed pour reaches, {:.3f} to {:.3f} (docs/"
                        "lammps-3d.md \"Void ratio\"): in [{:.3f}, {:.3f}]; deposition = \"free\" "
                        "pours with deposition_friction and deposition_rolling_friction as given",
                        tol, lo, hi, lo - tol, hi + tol));
    DepositionLevers out = target <= lo ? c.front().levers : c.back().levers;
    for (std::size_t i = 0; i + 1 < c.size(); ++i) {
        const DepositionPoint &a = c[i], &b = c[i + 1];
        if (target < a.void_ratio || target > b.void_ratio)
            continue;
        const double u = (target - a.void_ratio) / (b.void_ratio - a.void_ratio); // linear
        out = {a.levers.friction + u * (b.levers.friction - a.levers.friction),
               a.levers.rolling_friction +
                   u * (b.levers.rolling_friction - a.levers.rolling_friction)};
        break;
    }
    out.friction = std::min(out.friction, friction);
    return out;
}

double default_cushion_width_3d(double block_diameter) {
    if (!positive(block_diameter))
        throw ParameterError("diameter",
                             fmt::format("diameter = {}: must be > 0 m", block_diameter));
    return std::ceil(3.0 * block_diameter * 10.0 - 1e-9) / 10.0;
}

void Scene3dDefinition::validate() const {
    validate_definition(*this);
    (void)derive(*this); // the time step and the size bound
}

Scene3dDerived derive(const Scene3dDefinition& def) {
    validate_definition(def);
    Scene3dDerived out;
    const int K = def.size_classes;
    for (int k = 0; k < K;
         ++k) // class k: the middle of the k-th of K equal parts of [d_min, d_max]
        out.class_diameters.push_back(def.d_min + (k + 0.5) * (def.d_max - def.d_min) / K);
    out.d50 = 0.5 * (def.d_min + def.d_max);
    out.normal_stiffness =
        def.normal_stiffness > 0.0
            ? def.normal_stiffness
            : stiffness_for_wave_speed(def.wave_speed, out.d50, def.grain_density);
    out.shear_stiffness = def.stiffness_ratio * out.normal_stiffness;
    double mean_mass = 0.0;
    for (double d : out.class_diameters)
        mean_mass += def.grain_density * sphere_volume(d);
    mean_mass /= K;
    out.lightest_mass = def.grain_density * sphere_volume(out.class_diameters.front());
    out.reference_mass = 0.5 * mean_mass;
    // damping mass_velocity: c_n = η_n0 m_eff. With η_n0 = 2 h √(k_n / m_ref) a pair of
    // m_eff = m_ref gets exactly c = 2 h √(m_eff k_n) (seed paper Table 1 note).
    out.normal_damping =
        2.0 * def.damping_ratio * std::sqrt(out.normal_stiffness / out.reference_mass);
    // c_t = x_γ,t c_n; c_t = 2 h √(m_eff k_s) needs x_γ,t = √(k_s / k_n).
    out.tangential_damping_ratio = std::sqrt(def.stiffness_ratio);
    out.deposition =
        def.deposition == Deposition::Aimed
            ? aimed_deposition(def.target_void_ratio, def.friction)
            : DepositionLevers{def.deposition_friction, def.deposition_rolling_friction};
    // The pour's rolling spring and dashpot: those of the tangential contact of the
    // reference pair, k_R = k_s and γ_R = x_γ,t η_n0 m_ref (pair_style granular, `rolling sds`).
    out.rolling_stiffness = out.shear_stiffness;
    out.rolling_damping = out.tangential_damping_ratio * out.normal_damping * out.reference_mass;
    derive_time_step(def, out);
    derive_geometry(def, out);
    // The top layer of the pour must have landed: free fall from the fill height.
    const double fall = std::sqrt(2.0 * out.fill_height / rockshed::units::standard_gravity);
    require(def.deposition_time >= fall, "deposition_time", def.deposition_time,
            fmt::format(">= the free fall of the pour's top layer from {} m, {} s", out.fill_height,
                        fall));
    out.deposition_steps = static_cast<long long>(std::ceil(def.deposition_time / out.time_step));
    out.settle_steps = static_cast<long long>(std::ceil(def.settle_time / out.time_step));
    out.samples = static_cast<std::size_t>(std::lround(def.impact_duration / def.output_interval));
    out.impact_steps = static_cast<long long>(out.samples) * out.steps_per_sample;
    return out;
}

// --- the block of spheres ------------------------------------------------------------

namespace {

struct OutlinePoint {
    double r = 0.0, z = 0.0;   ///< on the outline [m]
    double nr = 0.0, nz = 0.0; ///< outward unit normal
};

/// A straight piece from (r0, z0) to (r1, z1), points every <= h [m], both ends included.
void add_line(std::vector<OutlinePoint>& out, double r0, double z0, double r1, double z1,
              double h) {
    const double len = std::hypot(r1 - r0, z1 - z0);
    if (len <= 0.0)
        return;
    const double nr = (z1 - z0) / len, nz = -(r1 - r0) / len; // tangent turned clockwise: outward
    const int n = std::max(1, static_cast<int>(std::ceil(len / h)));
    for (int i = 0; i <= n; ++i) {
        const double t = static_cast<double>(i) / n;
        out.push_back({r0 + t * (r1 - r0), z0 + t * (z1 - z0), nr, nz});
    }
}

void add_arc(std::vector<OutlinePoint>& out, const core::ProfileSegment& s, double h) {
    const int n =
        std::max(1, static_cast<int>(std::ceil(s.arc_radius * (s.phi_hi - s.phi_lo) / h)));
    for (int i = 0; i <= n; ++i) {
        const double phi = s.phi_lo + (s.phi_hi - s.phi_lo) * i / n;
        // (r_c + ρ sin φ, z_c − ρ cos φ), outward normal (sin φ, −cos φ) (geometry.hpp)
        out.push_back({s.centre_r + s.arc_radius * std::sin(phi),
                       s.centre_z - s.arc_radius * std::cos(phi), std::sin(phi), -std::cos(phi)});
    }
}

/// The closed meridian of the block from the bottom of the axis to the top of the axis.
std::vector<OutlinePoint> meridian_outline(const core::BlockProfile& p, double H, double h) {
    std::vector<OutlinePoint> out;
    double r = 0.0, z = 0.0;
    const auto& segs = p.segments();
    for (std::size_t i = 0; i < segs.size(); ++i) {
        const core::ProfileSegment& s = segs[i];
        add_line(out, r, z, s.r_lo, s.z_lo, h); // a step (the flat base, a shoulder) if any
        const bool wall = i + 1 == segs.size();
        const double z_hi = wall ? H : s.z_hi;
        if (s.kind == core::ProfileSegment::Kind::Arc)
            add_arc(out, s, h);
        else
            add_line(out, s.r_lo, s.z_lo, s.r_hi, z_hi, h);
        r = s.r_hi;
        z = z_hi;
    }
    add_line(out, r, z, 0.0, H, h); // the top face
    return out;
}

double distance_to_polyline(double r, double z, const std::vector<OutlinePoint>& line,
                            double sign) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const double ar = sign * line[i].r, az = line[i].z;
        const double br = sign * line[i + 1].r, bz = line[i + 1].z;
        const double er = br - ar, ez = bz - az, l2 = er * er + ez * ez;
        const double t =
            l2 > 0.0 ? std::clamp(((r - ar) * er + (z - az) * ez) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, std::hypot(r - ar - t * er, z - az - t * ez));
    }
    return best;
}

/// Centres at distance d_b/2 inside the outline, in outline order: the outline moved
/// inward, less the points that come closer than d_b/2 to another part of it (past a
/// convex corner, or across the axis).
std::vector<OutlinePoint> inner_curve(const std::vector<OutlinePoint>& outline, double rs) {
    std::vector<OutlinePoint> kept;
    for (const OutlinePoint& p : outline) {
        const double r = p.r - rs * p.nr, z = p.z - rs * p.nz;
        if (r < 0.0)
            continue;
        const double d = std::min(distance_to_polyline(r, z, outline, 1.0),
                                  distance_to_polyline(r, z, outline, -1.0));
        // 1e-3 rs: above the chords' sagitta on arcs of radius >= rs (points every rs/40:
        // rs/12800), so a point on an arc is kept, and a point past a corner is dropped
        // less than 1e-3 rs past the crossing.
        if (d >= rs * (1.0 - 1e-3))
            kept.push_back({r, z, p.nr, p.nz});
    }
    return kept;
}

} // namespace

BlockSpheres build_block_spheres(const Scene3dBlock& block) {
    validate_block(block);
    BlockSpheres out;
    const double D = 2.0 * block.profile.max_radius();
    out.diameter = block.sphere_diameter;
    out.height = block.height > 0.0 ? block.height : block.profile.profile_height() + D;
    const double rs = 0.5 * out.diameter, spacing = block.spacing_ratio * rs;
    const std::vector<OutlinePoint> inner =
        inner_curve(meridian_outline(block.profile, out.height, rs / 40.0), rs);
    if (inner.size() < 2)
        throw ParameterError("block.sphere_diameter",
                             "the spheres do not fit inside the block's outline");
    // Arc length along the inner curve, then meridian points every `spacing`, ends included.
    std::vector<double> s{0.0};
    for (std::size_t i = 1; i < inner.size(); ++i)
        s.push_back(s[i - 1] +
                    std::hypot(inner[i].r - inner[i - 1].r, inner[i].z - inner[i - 1].z));
    const double length = s[inner.size() - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(length / spacing)));
    std::size_t j = 0;
    for (int k = 0; k <= n; ++k) {
        const double target = length * k / n;
        while (j + 2 < inner.size() && s[j + 1] < target)
            ++j;
        const double seg = s[j + 1] - s[j];
        const double t = seg > 0.0 ? std::clamp((target - s[j]) / seg, 0.0, 1.0) : 0.0;
        out.meridian.push_back({inner[j].r + t * (inner[j + 1].r - inner[j].r), 0.0,
                                inner[j].z + t * (inner[j + 1].z - inner[j].z)});
    }
    // Revolve: a ring of round(2π ρ / spacing) spheres at each meridian point (one on the
    // axis when ρ < spacing / 2), every other ring turned by half a step.
    for (std::size_t k = 0; k < out.meridian.size(); ++k) {
        const double rho = out.meridian[k].x, z = out.meridian[k].z;
        const int m = rho < 0.5 * spacing
                          ? 1
                          : std::max(3, static_cast<int>(std::lround(2.0 * pi * rho / spacing)));
        for (int i = 0; i < m; ++i) {
            const double a = 2.0 * pi * (i + 0.5 * static_cast<double>(k % 2)) / m;
            out.spheres.push_back(m == 1 ? SpherePosition{0.0, 0.0, z}
                                         : SpherePosition{rho * std::cos(a), rho * std::sin(a), z});
        }
    }
    // Equal spheres of mass M / n: density M / (n π d³/6).
    const double count = static_cast<double>(out.spheres.size());
    out.density = block.mass / (count * sphere_volume(out.diameter));
    for (const SpherePosition& p : out.spheres)
        out.centroid_height += p.z;
    out.centroid_height /= count;
    return out;
}

double ring_area_in_square(double r_in, double r_out, double side) {
    // Disc of radius r centred in a square of half-side a: πr² (r <= a), the square a
    // (r >= a√2), else πr² less four circular segments r² acos(a/r) − a √(r² − a²).
    const double a = 0.5 * side;
    const auto disc = [a](double r) {
        if (r <= a)
            return pi * r * r;
        if (r >= a * std::sqrt(2.0))
            return 4.0 * a * a;
        return pi * r * r - 4.0 * (r * r * std::acos(a / r) - a * std::sqrt(r * r - a * a));
    };
    return disc(r_out) - disc(r_in);
}

} // namespace rockshed::lammps
