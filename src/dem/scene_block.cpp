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
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rockshed::dem {

namespace {

struct P {
    double x, y;
};

using detail::num;

double cross(P a, P b, P c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

void push_unique(std::vector<P>& v, P p) {
    if (v.empty() || std::hypot(p.x - v.back().x, p.y - v.back().y) > 1e-12)
        v.push_back(p);
}

// Counter-clockwise outline of the solid block, lowest point at (0, 0).
std::vector<P> solid_outline(const core::BlockProfile& profile, double height) {
    std::vector<P> right{{0.0, 0.0}};
    const auto& segs = profile.segments();
    for (std::size_t k = 0; k + 1 < segs.size(); ++k) {
        const core::ProfileSegment& s = segs[k];
        push_unique(right, {s.r_lo, s.z_lo});
        if (s.kind == core::ProfileSegment::Kind::Arc) {
            const double step = units::deg_to_rad(1.0);
            const int n = std::max(1, static_cast<int>(std::ceil((s.phi_hi - s.phi_lo) / step)));
            for (int i = 1; i < n; ++i) {
                const double phi = s.phi_lo + (s.phi_hi - s.phi_lo) * i / n;
                push_unique(right, {s.centre_r + s.arc_radius * std::sin(phi),
                                    s.centre_z - s.arc_radius * std::cos(phi)});
            }
        }
        push_unique(right, {s.r_hi, s.z_hi});
    }
    const core::ProfileSegment& wall = segs.back();
    push_unique(right, {wall.r_lo, wall.z_lo});
    push_unique(right, {wall.r_lo, height});
    std::vector<P> poly = right;
    for (std::size_t k = right.size(); k-- > 1;)
        push_unique(poly, {-right[k].x, right[k].y});
    return poly;
}

// Keeps the part of `poly` with n·(p − a) >= d (Sutherland–Hodgman, one half-plane).
std::vector<P> clip(const std::vector<P>& poly, P a, double nx, double ny, double d) {
    std::vector<P> out;
    const std::size_t n = poly.size();
    for (std::size_t k = 0; k < n; ++k) {
        const P p = poly[k], q = poly[(k + 1) % n];
        const double sp = nx * (p.x - a.x) + ny * (p.y - a.y) - d;
        const double sq = nx * (q.x - a.x) + ny * (q.y - a.y) - d;
        if (sp >= 0.0)
            out.push_back(p);
        if ((sp >= 0.0) != (sq >= 0.0)) {
            const double t = sp / (sp - sq);
            out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
        }
    }
    return out;
}

std::vector<P> erode(const std::vector<P>& poly, double rho) {
    std::vector<P> out = poly;
    const std::size_t n = poly.size();
    for (std::size_t k = 0; k < n && out.size() >= 3; ++k) {
        const P a = poly[k], b = poly[(k + 1) % n];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        out =
            clip(out, a, -(b.y - a.y) / len, (b.x - a.x) / len, rho); // inward = left normal (CCW)
    }
    std::vector<P> clean;
    for (const P& p : out)
        push_unique(clean, p);
    if (clean.size() > 1 &&
        std::hypot(clean.front().x - clean.back().x, clean.front().y - clean.back().y) < 1e-12)
        clean.pop_back();
    return clean;
}

struct Moments {
    double area = 0.0, cx = 0.0, cy = 0.0, polar = 0.0; // polar moment about the centroid [m⁴]
};

// Area, centroid and polar second moment of a simple polygon (Green's theorem).
Moments polygon_moments(const std::vector<P>& v) {
    Moments m;
    double a2 = 0.0, sx = 0.0, sy = 0.0, j = 0.0;
    for (std::size_t k = 0; k < v.size(); ++k) {
        const P p = v[k], q = v[(k + 1) % v.size()];
        const double c = p.x * q.y - q.x * p.y;
        a2 += c;
        sx += (p.x + q.x) * c;
        sy += (p.y + q.y) * c;
        j += c * (p.x * p.x + p.x * q.x + q.x * q.x + p.y * p.y + p.y * q.y + q.y * q.y);
    }
    m.area = 0.5 * a2;
    m.cx = sx / (3.0 * a2);
    m.cy = sy / (3.0 * a2);
    m.polar = j / 12.0 - m.area * (m.cx * m.cx + m.cy * m.cy); // parallel axes to the centroid
    return m;
}

// Andrew's monotone chain, counter-clockwise, collinear points dropped.
std::vector<P> convex_hull(std::vector<P> pts) {
    std::sort(pts.begin(), pts.end(),
              [](P a, P b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    std::vector<P> h(2 * pts.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0.0)
            --k;
        h[k++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
        while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0.0)
            --k;
        h[k++] = pts[i];
    }
    h.resize(k - 1);
    return h;
}

bool inside(const std::vector<P>& convex, P p) {
    for (std::size_t k = 0; k < convex.size(); ++k)
        if (cross(convex[k], convex[(k + 1) % convex.size()], p) < 0.0)
            return false;
    return true;
}

} // namespace

core::BlockProfile envelope_profile(const core::ShapeParameters& shape, double edge_rounding) {
    if (shape.kind == core::ShapeKind::Flat)
        return core::BlockProfile::flat(shape.diameter, std::max(shape.edge_radius, edge_rounding));
    return core::make_profile(shape);
}

BlockBody build_block(const BlockSpec& spec, double x_centre, double y_bottom) {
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
    const std::vector<P> raw = solid_outline(spec.profile, height);
    // The disc envelope needs a convex outline. A concave corner smaller than a quarter
    // of the disc radius (the cap's shoulder of 0.6 mm on the paper's type 2) is
    // bridged by the convex hull; a larger one is an error.
    const std::vector<P> outline = convex_hull(raw);
    for (const P& p : raw) {
        double d = 1e300;
        for (std::size_t k = 0; k < outline.size(); ++k) {
            const P a = outline[k], b = outline[(k + 1) % outline.size()];
            const double len = std::hypot(b.x - a.x, b.y - a.y);
            d = std::min(d, std::abs(cross(a, b, p)) / len);
        }
        if (d > 0.25 * rho)
            throw ParameterError("points", "the DEM block needs a convex outline (radius a concave "
                                           "function of height); the profile turns inwards by " +
                                               num(d) + " m at height " + num(p.y) + " m");
    }
    const std::vector<P> core_poly = erode(outline, rho);
    if (core_poly.size() < 3)
        throw ParameterError("surface_disc_diameter", "surface discs of diameter " +
                                                          num(spec.surface_disc_diameter) +
                                                          " m do not fit in the block");

    // Surface discs: corners of the eroded outline (turn > 10°), evenly in between.
    const std::size_t n = core_poly.size();
    std::vector<std::size_t> corners;
    for (std::size_t k = 0; k < n; ++k) {
        const P a = core_poly[(k + n - 1) % n], b = core_poly[k], c = core_poly[(k + 1) % n];
        const double t1 = std::atan2(b.y - a.y, b.x - a.x), t2 = std::atan2(c.y - b.y, c.x - b.x);
        double turn = std::abs(std::remainder(t2 - t1, 2.0 * units::pi));
        if (turn > units::deg_to_rad(10.0))
            corners.push_back(k);
    }
    // The lowest vertex anchors a disc too, so that the block's lowest point is a disc's.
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
    const double spacing = spec.surface_spacing_ratio * rho;
    std::vector<DiscDef> discs;
    for (std::size_t c = 0; c < corners.size(); ++c) {
        const std::size_t k0 = corners[c], k1 = corners[(c + 1) % corners.size()];
        std::vector<P> chain{core_poly[k0]};
        for (std::size_t k = (k0 + 1) % n;; k = (k + 1) % n) {
            chain.push_back(core_poly[k]);
            if (k == k1)
                break;
        }
        double length = 0.0;
        for (std::size_t i = 0; i + 1 < chain.size(); ++i)
            length += std::hypot(chain[i + 1].x - chain[i].x, chain[i + 1].y - chain[i].y);
        const int m = std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9)));
        std::size_t i = 0;
        double walked = 0.0;
        for (int j = 0; j < m; ++j) {
            const double s = length * j / m;
            while (i + 2 < chain.size() &&
                   walked + std::hypot(chain[i + 1].x - chain[i].x, chain[i + 1].y - chain[i].y) <
                       s) {
                walked += std::hypot(chain[i + 1].x - chain[i].x, chain[i + 1].y - chain[i].y);
                ++i;
            }
            const double seg = std::hypot(chain[i + 1].x - chain[i].x, chain[i + 1].y - chain[i].y);
            const double t = seg > 0.0 ? std::clamp((s - walked) / seg, 0.0, 1.0) : 0.0;
            discs.push_back({chain[i].x + t * (chain[i + 1].x - chain[i].x),
                             chain[i].y + t * (chain[i + 1].y - chain[i].y), rho});
        }
    }
    BlockBody out;
    out.surface_discs = discs.size();
    out.edge_rounding = rho;
    out.width = 2.0 * half;
    out.height = height;

    // The solid shape of mass M: I = (M / A) J_c (J_c polar moment about the centroid).
    const Moments solid = polygon_moments(outline);
    out.solid_area = solid.area;
    out.solid_inertia = spec.mass / solid.area * solid.polar;

    // Interior lattice, scaled about the solid centroid by λ so that I(λ) = I_solid.
    double lattice = spec.interior_spacing > 0.0 ? spec.interior_spacing : 4.0 * rho;
    std::vector<DiscDef> best = discs;
    for (int attempt = 0; attempt < 6; ++attempt, lattice /= std::sqrt(2.0)) {
        std::vector<P> grid;
        double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
        for (const P& p : core_poly)
            xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x), ymin = std::min(ymin, p.y),
            ymax = std::max(ymax, p.y);
        for (double y = solid.cy - std::floor((solid.cy - ymin) / lattice) * lattice; y <= ymax;
             y += lattice)
            for (double x = solid.cx - std::floor((solid.cx - xmin) / lattice) * lattice; x <= xmax;
                 x += lattice)
                if (inside(core_poly, {x, y}))
                    grid.push_back({x, y});
        const double density_of = spec.mass / (static_cast<double>(discs.size() + grid.size()) *
                                               units::pi * rho * rho * disc_thickness);
        const auto with = [&](double lambda) {
            std::vector<DiscDef> all = discs;
            for (const P& g : grid)
                all.push_back({solid.cx + lambda * (g.x - solid.cx),
                               solid.cy + lambda * (g.y - solid.cy), rho});
            return all;
        };
        const auto inertia = [&](double lambda) {
            return mass_properties(with(lambda), density_of).inertia;
        };
        if (grid.empty() || inertia(0.05) > out.solid_inertia) {
            best = with(0.05);
            continue; // the surface carries too much: a denser lattice
        }
        double lo = 0.05, hi = 1.0;
        if (inertia(hi) < out.solid_inertia) {
            best = with(hi);
            break; // cannot reach: reported through inertia vs solid_inertia
        }
        for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            (inertia(mid) < out.solid_inertia ? lo : hi) = mid;
        }
        best = with(0.5 * (lo + hi));
        break;
    }
    out.interior_discs = best.size() - out.surface_discs;
    out.disc_density =
        spec.mass / (static_cast<double>(best.size()) * units::pi * rho * rho * disc_thickness);
    for (DiscDef& d : best) {
        d.x += x_centre;
        d.y += y_bottom;
    }
    const MassProperties mp = mass_properties(best, out.disc_density);
    out.mass = mp.mass;
    out.inertia = mp.inertia;
    out.def.discs = std::move(best);
    out.def.density = out.disc_density;
    out.def.motion = Motion::Free;
    return out;
}

} // namespace rockshed::dem
