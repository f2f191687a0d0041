// The falling block as a rigid body of discs (seed paper Sect. 2.2: "the
// density of the elements that constituted the falling mass was adjusted according to
// the predetermined total mass"; Sect. 5.2.1: the contact of the block of discs grows
// along the disc curvature).
//
// Construction (docs/validation.md "Block of discs"):
//   1. the solid outline in 2D: x = ±r(z) of the BlockProfile for 0 <= z <= profile
//      height, vertical walls up to the block height, a flat top (arcs sampled at 1°);
//   2. the outline eroded by the disc radius ρ (intersection of the edge half-planes
//      shifted inwards by ρ: exact for a convex outline), so that the envelope of the
//      surface discs is the outline with every convex corner rounded by ρ;
//   3. surface discs at every corner of the eroded outline and evenly in between,
//      spacing <= spacing_ratio × ρ;
//   4. interior discs of the same radius on a lattice, scaled about the centroid so that
//      the body's inertia equals that of the solid shape of mass M; the disc density is
//      M / (N π ρ² × 1 m).
#include "rockshed/dem/scene.hpp"

#include "message_text.hpp"
#include "polygon.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"

#include <algorithm>
#include <cmath>

namespace rockshed::dem {

namespace {

using detail::num;
using polygon::Point;
using polygon::Polygon;

// Counter-clockwise outline of the solid block, lowest point at (0, 0).
Polygon solid_outline(const core::BlockProfile& profile, double height) {
    Polygon right{{0.0, 0.0}};
    const auto& segs = profile.segments();
    for (std::size_t k = 0; k + 1 < segs.size(); ++k) {
        const core::ProfileSegment& s = segs[k];
        polygon::push_unique(right, {s.r_lo, s.z_lo});
        if (s.kind == core::ProfileSegment::Kind::Arc) {
            const double step = units::deg_to_rad(1.0);
            const int n = std::max(1, static_cast<int>(std::ceil((s.phi_hi - s.phi_lo) / step)));
            for (int i = 1; i < n; ++i) {
                const double phi = s.phi_lo + (s.phi_hi - s.phi_lo) * i / n;
                polygon::push_unique(right, {s.centre_r + s.arc_radius * std::sin(phi),
                                             s.centre_z - s.arc_radius * std::cos(phi)});
            }
        }
        polygon::push_unique(right, {s.r_hi, s.z_hi});
    }
    const core::ProfileSegment& wall = segs.back();
    polygon::push_unique(right, {wall.r_lo, wall.z_lo});
    polygon::push_unique(right, {wall.r_lo, height});
    Polygon poly = right;
    for (std::size_t k = right.size(); k-- > 1;)
        polygon::push_unique(poly, {-right[k].x, right[k].y});
    return poly;
}

// The spec checked; returns the block height [m].
double checked_height(const BlockSpec& spec) {
    if (!(spec.mass > 0.0) || !std::isfinite(spec.mass))
        throw ParameterError("mass", "block mass must be > 0 kg, got " + num(spec.mass));
    const double rho = 0.5 * spec.surface_disc_diameter;
    const double half = spec.profile.max_radius();
    if (!(rho > 0.0) || !std::isfinite(rho) || rho > 0.25 * half)
        throw ParameterError("surface_disc_diameter",
                             "surface_disc_diameter must be in (0, D/4] = (0, " + num(0.5 * half) +
                                 "] m, got " + num(spec.surface_disc_diameter));
    if (!(spec.surface_spacing_ratio > 0.0) || spec.surface_spacing_ratio > 2.0)
        throw ParameterError("surface_spacing_ratio",
                             "surface_spacing_ratio must be in (0, 2], got " +
                                 num(spec.surface_spacing_ratio));
    const double height =
        spec.block_height > 0.0 ? spec.block_height : spec.profile.profile_height() + 2.0 * half;
    if (!(height >= spec.profile.profile_height() + 2.0 * rho) || !std::isfinite(height))
        throw ParameterError("block_height",
                             "block_height must be >= the profile height + the surface "
                             "disc diameter (" +
                                 num(spec.profile.profile_height() + 2.0 * rho) + " m), got " +
                                 num(height));
    return height;
}

// The disc envelope needs a convex outline. A concave corner smaller than a quarter
// of the disc radius (the cap's shoulder of 0.6 mm on the paper's type 2) is bridged
// by the convex hull; a larger one is an error.
Polygon convex_outline(const core::BlockProfile& profile, double height, double rho) {
    const Polygon raw = solid_outline(profile, height);
    const Polygon outline = polygon::convex_hull(raw);
    for (const Point& p : raw) {
        const double d = polygon::distance_to_edges(outline, p);
        if (d > 0.25 * rho)
            throw ParameterError("points", "the DEM block needs a convex outline (radius a concave "
                                           "function of height); the profile turns inwards by " +
                                               num(d) + " m at height " + num(p.y) + " m");
    }
    return outline;
}

// Surface discs of radius rho centred on the eroded outline: at its corners (turn
// > 10°) and at its lowest vertex (so that the block's lowest point is a disc's),
// evenly in between at a spacing <= `spacing`.
std::vector<DiscDef> surface_discs(const Polygon& core_poly, double rho, double spacing) {
    const std::size_t n = core_poly.size();
    std::vector<std::size_t> corners = polygon::corners(core_poly, units::deg_to_rad(10.0));
    std::size_t low = 0;
    for (std::size_t k = 1; k < n; ++k)
        if (core_poly[k].y < core_poly[low].y - 1e-12 ||
            (std::abs(core_poly[k].y - core_poly[low].y) <= 1e-12 &&
             std::abs(core_poly[k].x) < std::abs(core_poly[low].x)))
            low = k;
    if (std::find(corners.begin(), corners.end(), low) == corners.end()) {
        corners.push_back(low);
        std::sort(corners.begin(), corners.end());
    }
    std::vector<DiscDef> discs;
    for (std::size_t c = 0; c < corners.size(); ++c) {
        const std::vector<Point> edge =
            polygon::chain(core_poly, corners[c], corners[(c + 1) % corners.size()]);
        const int m =
            std::max(1, static_cast<int>(std::ceil(polygon::length(edge) / spacing - 1e-9)));
        for (const Point& p : polygon::points_along(edge, m))
            discs.push_back({p.x, p.y, rho});
    }
    return discs;
}

// The interior lattice of spacing `lattice` inside the eroded outline, on the grid
// through the solid centroid.
std::vector<Point> lattice_points(const Polygon& core_poly, const polygon::Moments& solid,
                                  double lattice) {
    std::vector<Point> grid;
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const Point& p : core_poly)
        xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x), ymin = std::min(ymin, p.y),
        ymax = std::max(ymax, p.y);
    for (double y = solid.cy - std::floor((solid.cy - ymin) / lattice) * lattice; y <= ymax;
         y += lattice)
        for (double x = solid.cx - std::floor((solid.cx - xmin) / lattice) * lattice; x <= xmax;
             x += lattice)
            if (polygon::contains(core_poly, {x, y}))
                grid.push_back({x, y});
    return grid;
}

// Surface discs plus an interior lattice scaled about the solid centroid by λ so that
// the body's inertia I(λ) equals that of the solid shape (bisection on λ); a denser
// lattice when even λ = 0.05 carries too much.
std::vector<DiscDef> with_interior(const std::vector<DiscDef>& surface, const Polygon& core_poly,
                                   const polygon::Moments& solid, double solid_inertia, double mass,
                                   double rho, double lattice) {
    std::vector<DiscDef> best = surface;
    for (int attempt = 0; attempt < 6; ++attempt, lattice /= std::sqrt(2.0)) {
        const std::vector<Point> grid = lattice_points(core_poly, solid, lattice);
        const double density_of = mass / (static_cast<double>(surface.size() + grid.size()) *
                                          units::pi * rho * rho * disc_thickness);
        const auto with = [&](double lambda) {
            std::vector<DiscDef> all = surface;
            for (const Point& g : grid)
                all.push_back({solid.cx + lambda * (g.x - solid.cx),
                               solid.cy + lambda * (g.y - solid.cy), rho});
            return all;
        };
        const auto inertia = [&](double lambda) {
            return mass_properties(with(lambda), density_of).inertia;
        };
        if (grid.empty() || inertia(0.05) > solid_inertia) {
            best = with(0.05);
            continue; // the surface carries too much: a denser lattice
        }
        double lo = 0.05, hi = 1.0;
        if (inertia(hi) < solid_inertia)
            return with(hi); // cannot reach: reported through inertia vs solid_inertia
        for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            (inertia(mid) < solid_inertia ? lo : hi) = mid;
        }
        return with(0.5 * (lo + hi));
    }
    return best;
}

} // namespace

core::BlockProfile envelope_profile(const core::ShapeParameters& shape, double edge_rounding) {
    if (shape.kind == core::ShapeKind::Flat)
        return core::BlockProfile::flat(shape.diameter, std::max(shape.edge_radius, edge_rounding));
    return core::make_profile(shape);
}

BlockBody build_block(const BlockSpec& spec, double x_centre, double y_bottom) {
    const double height = checked_height(spec);
    const double rho = 0.5 * spec.surface_disc_diameter;
    const Polygon outline = convex_outline(spec.profile, height, rho);
    const Polygon core_poly = polygon::erode(outline, rho);
    if (core_poly.size() < 3)
        throw ParameterError("surface_disc_diameter", "surface discs of diameter " +
                                                          num(spec.surface_disc_diameter) +
                                                          " m do not fit in the block");
    const std::vector<DiscDef> surface =
        surface_discs(core_poly, rho, spec.surface_spacing_ratio * rho);
    BlockBody out;
    out.surface_discs = surface.size();
    out.edge_rounding = rho;
    out.width = 2.0 * spec.profile.max_radius();
    out.height = height;

    // The solid shape of mass M: I = (M / A) J_c (J_c polar moment about the centroid).
    const polygon::Moments solid = polygon::moments(outline);
    out.solid_area = solid.area;
    out.solid_inertia = spec.mass / solid.area * solid.polar;

    const double lattice = spec.interior_spacing > 0.0 ? spec.interior_spacing : 4.0 * rho;
    std::vector<DiscDef> discs =
        with_interior(surface, core_poly, solid, out.solid_inertia, spec.mass, rho, lattice);
    out.interior_discs = discs.size() - out.surface_discs;
    out.disc_density =
        spec.mass / (static_cast<double>(discs.size()) * units::pi * rho * rho * disc_thickness);
    for (DiscDef& d : discs) {
        d.x += x_centre;
        d.y += y_bottom;
    }
    const MassProperties mp = mass_properties(discs, out.disc_density);
    out.mass = mp.mass;
    out.inertia = mp.inertia;
    out.def.discs = std::move(discs);
    out.def.density = out.disc_density;
    out.def.motion = Motion::Free;
    return out;
}

} // namespace rockshed::dem
