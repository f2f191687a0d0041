#include "rockshed/core/geometry.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace rockshed::core {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
using units::pi;

std::string num(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

ProfileSegment line(double r_lo, double z_lo, double r_hi, double z_hi) {
    ProfileSegment s;
    s.kind = ProfileSegment::Kind::Line;
    s.r_lo = r_lo;
    s.z_lo = z_lo;
    s.r_hi = r_hi;
    s.z_hi = z_hi;
    return s;
}

ProfileSegment wall(double r, double z_lo) {
    return line(r, z_lo, r, inf);
}

void require_positive_diameter(double diameter) {
    if (!(diameter > 0.0) || !std::isfinite(diameter))
        throw ParameterError("diameter", "must be > 0 m (got " + num(diameter) + ")");
    if (diameter > 2.0 * max_block_extent)
        throw ParameterError("diameter", "must be <= " + num(2.0 * max_block_extent) +
                                             " m, the bound of a block's size (got " +
                                             num(diameter) + ")");
}

// An arc of the circle centred (r_c, z_c) with radius rho, from its lowest point
// (φ = 0) up to φ_hi; on it r = r_c + ρ sin φ, z = z_c − ρ cos φ, slope θ = φ.
ProfileSegment arc_from_bottom(double r_c, double z_c, double rho, double phi_hi) {
    ProfileSegment s;
    s.kind = ProfileSegment::Kind::Arc;
    s.centre_r = r_c;
    s.centre_z = z_c;
    s.arc_radius = rho;
    s.phi_lo = 0.0;
    s.phi_hi = phi_hi;
    s.z_lo = z_c - rho;
    s.z_hi = z_c - rho * std::cos(phi_hi);
    s.r_lo = r_c;
    s.r_hi = r_c + rho * std::sin(phi_hi);
    return s;
}

// sin φ and cos φ on an arc at height z, from the height above the circle's lowest
// point u (stable near the bottom, where acos(1 − u/ρ) would lose digits).
struct ArcPoint {
    double sin_phi, cos_phi, phi;
};
ArcPoint arc_point(const ProfileSegment& s, double z) {
    const double rho = s.arc_radius;
    const double u = std::clamp(z - (s.centre_z - rho), 0.0, rho);
    const double sin_phi = std::sqrt(u * (2.0 * rho - u)) / rho;
    const double cos_phi = (rho - u) / rho;
    return {sin_phi, cos_phi, std::atan2(sin_phi, cos_phi)};
}

/// The contact's radius r and dr/dz at z on segment s (z within its range), without
/// trigonometry; r dr/dz too, which stays finite at the apex of a cap (r_c = 0).
struct RadiusSlope {
    double r, dr_dz, r_dr_dz;
};
RadiusSlope radius_and_slope(const ProfileSegment& s, double z) {
    if (s.kind == ProfileSegment::Kind::Line) {
        const double m = std::isfinite(s.z_hi) ? (s.r_hi - s.r_lo) / (s.z_hi - s.z_lo) : 0.0;
        const double r = s.r_lo + m * (z - s.z_lo);
        return {r, m, r * m};
    }
    // Arc: r = r_c + ρ sin φ, dr/dz = cot φ, with ρ sin φ = √(u (2ρ − u)) and
    // ρ cos φ = ρ − u from the height u above the circle's lowest point.
    const double rho = s.arc_radius, rc = s.centre_r;
    const double u = std::clamp(z - (s.centre_z - rho), 0.0, rho);
    const double root = std::sqrt(u * (2.0 * rho - u));
    const double r = rc + root;
    const double cot = root > 0.0 ? (rho - u) / root : inf;
    return {r, cot, rc == 0.0 ? rho - u : r * cot}; // apex: r cot φ = ρ cos φ → ρ
}

/// A' and dA'/dS at z on segment s: the integrator's dF/dt (seed paper Sect. 5.1) and
/// evaluate() share it.
AreaSlope area_and_slope(const ProfileSegment& s, double z, Dimension dim) {
    const RadiusSlope g = radius_and_slope(s, z);
    if (dim == Dimension::Plane2D)
        return {2.0 * g.r, 2.0 * g.dr_dz};         // A' = 2r per metre
    return {pi * g.r * g.r, 2.0 * pi * g.r_dr_dz}; // A' = π r², dA'/dS = 2π r dr/dz
}

} // namespace

BlockProfile::BlockProfile(std::vector<ProfileSegment> segments) : segments_(std::move(segments)) {
    // Accumulate A and Vd at the foot of each segment, horizontal steps included
    // (a step at height z is a flat annulus of the block surface, wetted at S = z).
    base_.resize(segments_.size());
    Accumulated acc;
    double r_current = 0.0;
    for (std::size_t i = 0; i < segments_.size(); ++i) {
        const ProfileSegment& s = segments_[i];
        acc.contact_area_2d += 2.0 * (s.r_lo - r_current); // two flat strips per metre
        acc.contact_area_3d += pi * (s.r_lo * s.r_lo - r_current * r_current); // flat annulus
        base_[i] = acc;
        if (std::isfinite(s.z_hi)) {
            const ContactGeometry end2 = evaluate(s, acc, s.z_hi, Dimension::Plane2D);
            const ContactGeometry end3 = evaluate(s, acc, s.z_hi, Dimension::Axisymmetric3D);
            acc.contact_area_2d = end2.contact_area;
            acc.displaced_2d = end2.displaced_volume;
            acc.contact_area_3d = end3.contact_area;
            acc.displaced_3d = end3.displaced_volume;
        }
        r_current = s.r_hi;
    }
    // radius_on_segment's terms: the same arithmetic as radius_and_slope, hoisted.
    radius_terms_.resize(segments_.size());
    for (std::size_t i = 0; i < segments_.size(); ++i) {
        const ProfileSegment& s = segments_[i];
        RadiusTerms& k = radius_terms_[i];
        k.z_lo = s.z_lo;
        k.z_hi = s.z_hi;
        k.arc = s.kind == ProfileSegment::Kind::Arc;
        if (k.arc) {
            k.r_lo = s.centre_r;
            k.rho = s.arc_radius;
            k.z_bottom = s.centre_z - s.arc_radius;
        } else {
            k.r_lo = s.r_lo;
            k.slope = std::isfinite(s.z_hi) ? (s.r_hi - s.r_lo) / (s.z_hi - s.z_lo) : 0.0;
        }
    }
}

ContactGeometry BlockProfile::evaluate(const ProfileSegment& s, const Accumulated& base, double z,
                                       Dimension dim) const {
    ContactGeometry g;
    const bool plane = dim == Dimension::Plane2D;
    g.contact_area = plane ? base.contact_area_2d : base.contact_area_3d;
    g.displaced_volume = plane ? base.displaced_2d : base.displaced_3d;
    z = std::max(z, s.z_lo);
    const AreaSlope a = area_and_slope(s, z, dim);
    g.projected_area = a.area;
    g.projected_area_slope = a.slope;
    if (s.kind == ProfileSegment::Kind::Line) {
        const double t = z - s.z_lo;
        const double m =
            std::isfinite(s.z_hi) ? (s.r_hi - s.r_lo) / (s.z_hi - s.z_lo) : 0.0; // dr/dz
        const double r = s.r_lo + m * t;
        const double slant = t * std::sqrt(1.0 + m * m);
        g.contact_angle = std::atan2(1.0, m);            // tan θ = dz/dr (Fig. 11); 90° on a wall
        if (plane) {                                     // A' = 2r per metre
            g.contact_area += 2.0 * slant;               // both flanks
            g.displaced_volume += (s.r_lo + r) * t;      // ∫ 2r dz, r linear
        } else {                                         // A' = π r²
            g.contact_area += pi * (s.r_lo + r) * slant; // frustum lateral area
            g.displaced_volume += pi * t * (s.r_lo * s.r_lo + s.r_lo * r + r * r) / 3.0; // frustum
        }
        return g;
    }
    // Arc: point (r_c + ρ sin φ, z_c − ρ cos φ), ds = ρ dφ, dz = ρ sin φ dφ.
    const double rho = s.arc_radius;
    const double rc = s.centre_r;
    const ArcPoint p = arc_point(s, z);
    const double cos_lo = std::cos(s.phi_lo), sin_lo = std::sin(s.phi_lo);
    const double dphi = p.phi - s.phi_lo;
    const double dcos = cos_lo - p.cos_phi; // cos φ_lo − cos φ
    const double dhalf =
        0.5 * dphi - 0.25 * (2.0 * p.sin_phi * p.cos_phi - 2.0 * sin_lo * cos_lo); // ∫ sin² φ dφ
    g.contact_angle = p.phi; // θ = φ on the arc
    if (plane) {
        g.contact_area += 2.0 * rho * dphi;                          // two arcs of length ρ Δφ
        g.displaced_volume += 2.0 * rho * (rc * dcos + rho * dhalf); // ∫ 2 r ρ sin φ dφ
    } else {
        g.contact_area += 2.0 * pi * rho * (rc * dphi + rho * dcos); // ∫ 2π r ρ dφ
        const double cube = (-p.cos_phi + p.cos_phi * p.cos_phi * p.cos_phi / 3.0) -
                            (-cos_lo + cos_lo * cos_lo * cos_lo / 3.0); // ∫ sin³ φ dφ
        g.displaced_volume +=
            pi * rho * (rc * rc * dcos + 2.0 * rc * rho * dhalf + rho * rho * cube);
    }
    return g;
}

double BlockProfile::displaced_volume(double penetration, Dimension dim) const {
    if (!(penetration >= 0.0))
        return 0.0;
    const std::size_t i = segment_index(penetration);
    const ProfileSegment& s = segments_[i];
    const bool plane = dim == Dimension::Plane2D;
    const double base = plane ? base_[i].displaced_2d : base_[i].displaced_3d;
    const double z = std::max(penetration, s.z_lo);
    if (s.kind == ProfileSegment::Kind::Line) { // as evaluate(): ∫ 2r dz, the frustum
        const double t = z - s.z_lo;
        const double m = std::isfinite(s.z_hi) ? (s.r_hi - s.r_lo) / (s.z_hi - s.z_lo) : 0.0;
        const double r = s.r_lo + m * t;
        return base +
               (plane ? (s.r_lo + r) * t : pi * t * (s.r_lo * s.r_lo + s.r_lo * r + r * r) / 3.0);
    }
    // Arc, as evaluate(): the point at φ, the segment's start at φ_lo from its height (no
    // trigonometry but φ itself)
    const double rho = s.arc_radius, rc = s.centre_r;
    const ArcPoint p = arc_point(s, z);
    const double u_lo = std::clamp(s.z_lo - (s.centre_z - rho), 0.0, rho); // φ_lo's height
    const ArcPoint lo{std::sqrt(u_lo * (2.0 * rho - u_lo)) / rho, (rho - u_lo) / rho, s.phi_lo};
    const double dcos = lo.cos_phi - p.cos_phi;
    const double dhalf = 0.5 * (p.phi - lo.phi) -
                         0.5 * (p.sin_phi * p.cos_phi - lo.sin_phi * lo.cos_phi); // ∫ sin² φ dφ
    if (plane)
        return base + 2.0 * rho * (rc * dcos + rho * dhalf);
    const double cube = (-p.cos_phi + p.cos_phi * p.cos_phi * p.cos_phi / 3.0) -
                        (-lo.cos_phi + lo.cos_phi * lo.cos_phi * lo.cos_phi / 3.0); // ∫ sin³ φ dφ
    return base + pi * rho * (rc * rc * dcos + 2.0 * rc * rho * dhalf + rho * rho * cube);
}

ContactGeometry BlockProfile::at(double penetration, Dimension dim) const {
    if (!(penetration >= 0.0))
        return {}; // above the cushion: no contact
    const std::size_t i = segment_index(penetration);
    ContactGeometry g = evaluate(segments_[i], base_[i], penetration, dim);
    const double r_below = i == 0 ? 0.0 : segments_[i - 1].r_hi;
    if (penetration == segments_[i].z_lo && segments_[i].r_lo > r_below)
        g.contact_angle = 0.0; // exactly on a horizontal step (e.g. a flat base at S = 0)
    return g;
}

ContactGeometry BlockProfile::at_segment(double penetration, std::size_t index,
                                         Dimension dim) const {
    const ProfileSegment& s = segments_[index];
    const double z = std::clamp(penetration, s.z_lo, s.z_hi);
    return evaluate(s, base_[index], z, dim);
}

AreaSlope BlockProfile::projected_area_and_slope_on_segment(double penetration, std::size_t index,
                                                            Dimension dim) const {
    const ProfileSegment& s = segments_[index];
    return area_and_slope(s, std::clamp(penetration, s.z_lo, s.z_hi), dim);
}

std::vector<double> BlockProfile::kinks() const {
    std::vector<double> out;
    for (std::size_t i = 1; i < segments_.size(); ++i)
        out.push_back(segments_[i].z_lo);
    return out;
}

double BlockProfile::profile_height() const {
    return segments_.back().z_lo;
}

double BlockProfile::max_projected_area(Dimension dim) const {
    const double r = max_radius();
    return dim == Dimension::Plane2D ? 2.0 * r : pi * r * r;
}

// ---- shapes -------------------------------------------------------------------

BlockProfile BlockProfile::flat(double diameter, double edge_radius) {
    require_positive_diameter(diameter);
    if (!(edge_radius >= 0.0) || edge_radius > 0.5 * diameter)
        throw ParameterError("edge_radius", "must be in [0, diameter/2] = [0, " +
                                                num(0.5 * diameter) + "] m (got " +
                                                num(edge_radius) + ")");
    std::vector<ProfileSegment> segs;
    const double half = 0.5 * diameter;
    if (edge_radius > 0.0) {
        // Rounded edge: quarter circle centred (D/2 − r, r) from the base to the wall.
        segs.push_back(arc_from_bottom(half - edge_radius, edge_radius, edge_radius, 0.5 * pi));
        segs.back().r_hi = half; // exact: sin(π/2) = 1
        segs.back().z_hi = edge_radius;
        segs.push_back(wall(half, edge_radius));
    } else {
        segs.push_back(wall(half, 0.0));
    }
    return BlockProfile(std::move(segs));
}

BlockProfile BlockProfile::capped_cylinder(double diameter, double cap_radius, double cap_height) {
    require_positive_diameter(diameter);
    if (!(cap_radius > 0.0) || !std::isfinite(cap_radius))
        throw ParameterError("cap_radius", "must be > 0 m (got " + num(cap_radius) + ")");
    if (!(cap_height > 0.0) || cap_height > cap_radius)
        throw ParameterError("cap_height", "must be in (0, cap_radius] = (0, " + num(cap_radius) +
                                               "] m: a cap higher than its radius of curvature "
                                               "would undercut (got " +
                                               num(cap_height) + ")");
    const double base_radius =
        std::sqrt(cap_height * (2.0 * cap_radius - cap_height)); // chord half-width
    const double half = 0.5 * diameter;
    if (base_radius > half * (1.0 + 1e-9))
        throw ParameterError(
            "cap_height", "the cap is wider than the block: its base radius sqrt(2 R h − h²) = " +
                              num(base_radius) + " m exceeds diameter/2 = " + num(half) +
                              " m; lower cap_height or raise cap_radius");
    std::vector<ProfileSegment> segs;
    const double phi_hi = std::atan2(std::min(base_radius, half), cap_radius - cap_height);
    segs.push_back(arc_from_bottom(0.0, cap_radius, cap_radius, phi_hi));
    segs.back().z_hi = cap_height;
    segs.back().r_hi = std::min(base_radius, half);
    segs.push_back(wall(half, cap_height)); // a narrower cap leaves a flat shoulder (a step)
    return BlockProfile(std::move(segs));
}

BlockProfile BlockProfile::hemisphere(double diameter) {
    require_positive_diameter(diameter);
    return capped_cylinder(diameter, 0.5 * diameter, 0.5 * diameter);
}

BlockProfile BlockProfile::cone(double diameter, double apex_angle) {
    require_positive_diameter(diameter);
    if (!(apex_angle > 0.0) || !(apex_angle < pi))
        throw ParameterError("apex_angle", "must be in (0, 180) deg (got " +
                                               num(units::rad_to_deg(apex_angle)) + ")");
    const double half = 0.5 * diameter;
    const double height = half / std::tan(0.5 * apex_angle);
    std::vector<ProfileSegment> segs{line(0.0, 0.0, half, height), wall(half, height)};
    return BlockProfile(std::move(segs));
}

BlockProfile BlockProfile::polyline(std::vector<ProfilePoint> points) {
    if (points.empty())
        throw ParameterError("points", "needs at least one (radius, height) point");
    if (points.size() > max_profile_points)
        throw ParameterError("points", "has " + std::to_string(points.size()) +
                                           " points, more than the bound of " +
                                           std::to_string(max_profile_points) +
                                           " (the run's time grows with the count)");
    if (points.front().height != 0.0)
        throw ParameterError("points",
                             "the first point must be at height 0 (the lowest point of the "
                             "block); got " +
                                 num(points.front().height) + " m");
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto& p = points[i];
        if (!std::isfinite(p.radius) || !std::isfinite(p.height) || p.radius < 0.0)
            throw ParameterError("points", "point " + std::to_string(i + 1) +
                                               ": radius must be finite and >= 0 m");
        if (p.radius > max_block_extent || std::abs(p.height) > max_block_extent)
            throw ParameterError("points", "point " + std::to_string(i + 1) + ": (" +
                                               num(p.radius) + ", " + num(p.height) +
                                               ") m is past the bound of a block's size, " +
                                               num(max_block_extent) + " m");
        if (i > 0 && (p.height < points[i - 1].height || p.radius < points[i - 1].radius))
            throw ParameterError("points", "point " + std::to_string(i + 1) +
                                               ": the profile must be monotone (radius and height "
                                               "non-decreasing upward); got (" +
                                               num(p.radius) + ", " + num(p.height) + ") after (" +
                                               num(points[i - 1].radius) + ", " +
                                               num(points[i - 1].height) + ")");
    }
    if (!(points.back().radius > 0.0))
        throw ParameterError("points", "the largest radius must be > 0 m");
    std::vector<ProfileSegment> segs;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        const auto& a = points[i];
        const auto& b = points[i + 1];
        if (b.height > a.height)
            segs.push_back(line(a.radius, a.height, b.radius, b.height));
        // equal heights: a horizontal step, accounted for at the foot of the next segment
    }
    segs.push_back(wall(points.back().radius, points.back().height));
    return BlockProfile(std::move(segs));
}

// ---- the shape table ------------------------------------------------------------

const std::vector<ShapeEntry>& shape_table() {
    static const std::vector<ShapeEntry> table{
        {ShapeKind::Flat,
         "flat",
         "flat base, optional edge rounding",
         "seed paper Fig. 3 type 1; edge rounding Sect. 5.2.1",
         {"diameter", "edge_radius"}},
        {ShapeKind::Cap,
         "cap",
         "cylinder with a spherical-cap bottom",
         "seed paper Fig. 3 type 2 (D = 1.0, R = 0.8, h = 0.175 m)",
         {"diameter", "cap_radius", "cap_height"}},
        {ShapeKind::Hemisphere,
         "hemisphere",
         "cylinder with a hemispherical bottom",
         "rockshed's choice for the paper's type 3 (shape not given in the paper)",
         {"diameter"}},
        {ShapeKind::Cone,
         "cone",
         "cylinder with a conical bottom",
         "user shape",
         {"diameter", "apex_angle"}},
        {ShapeKind::Profile,
         "profile",
         "monotone polyline (radius, height)",
         "user shape",
         {"points"}},
    };
    return table;
}

const ShapeEntry& shape_entry(ShapeKind kind) {
    for (const auto& e : shape_table())
        if (e.kind == kind)
            return e;
    throw std::logic_error("shape kind missing from shape_table()");
}

BlockProfile make_profile(const ShapeParameters& p) {
    switch (p.kind) {
    case ShapeKind::Flat:
        return BlockProfile::flat(p.diameter, p.edge_radius);
    case ShapeKind::Cap:
        return BlockProfile::capped_cylinder(p.diameter, p.cap_radius, p.cap_height);
    case ShapeKind::Hemisphere:
        return BlockProfile::hemisphere(p.diameter);
    case ShapeKind::Cone:
        return BlockProfile::cone(p.diameter, p.apex_angle);
    case ShapeKind::Profile:
        return BlockProfile::polyline(p.points);
    }
    throw std::logic_error("unknown shape kind");
}

} // namespace rockshed::core
