#include "rockshed/dem/body.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"

#include <cmath>
#include <string>

namespace rockshed::dem {

MassProperties mass_properties(const std::vector<DiscDef>& discs, double density) {
    if (discs.empty())
        throw ParameterError("discs", "a body needs at least one disc");
    if (!(density > 0.0) || !std::isfinite(density))
        throw ParameterError("density",
                             "disc density must be > 0 kg/m^3, got " + std::to_string(density));
    MassProperties p;
    double sx = 0.0, sy = 0.0;
    for (const DiscDef& d : discs) {
        if (!(d.radius > 0.0) || !std::isfinite(d.radius) || !std::isfinite(d.x) ||
            !std::isfinite(d.y))
            throw ParameterError("radius", "disc radius must be finite and > 0 m, got " +
                                               std::to_string(d.radius));
        const double m = density * units::pi * d.radius * d.radius * disc_thickness; // ρ π r² t
        p.mass += m;
        sx += m * d.x;
        sy += m * d.y;
    }
    p.cx = sx / p.mass;
    p.cy = sy / p.mass;
    for (const DiscDef& d : discs) {
        const double m = density * units::pi * d.radius * d.radius * disc_thickness;
        const double ex = d.x - p.cx, ey = d.y - p.cy;
        p.inertia +=
            m * (0.5 * d.radius * d.radius + ex * ex + ey * ey); // disc m r²/2 + parallel axis
    }
    return p;
}

double clump_circumradius(double disc_diameter) {
    // Centres on an equilateral triangle of side d: circumradius d/√3; plus the disc radius.
    return disc_diameter / std::sqrt(3.0) + 0.5 * disc_diameter;
}

BodyDef make_clump(double cx, double cy, double disc_diameter, double angle, double density) {
    if (!(disc_diameter > 0.0))
        throw ParameterError("d_min", "clump disc diameter must be > 0 m");
    BodyDef b;
    b.density = density;
    const double rho = disc_diameter / std::sqrt(3.0); // centre-to-centroid distance, side d
    for (int k = 0; k < 3; ++k) {
        const double a = angle + 2.0 * units::pi * k / 3.0;
        b.discs.push_back({cx + rho * std::cos(a), cy + rho * std::sin(a), 0.5 * disc_diameter});
    }
    return b;
}

std::vector<BodyDef> make_fixed_line(double x0, double y0, double x1, double y1, double diameter,
                                     double density, BoundaryRole role) {
    if (!(diameter > 0.0) || !std::isfinite(diameter))
        throw ParameterError("boundary_disc_diameter", "boundary disc diameter must be > 0 m");
    const double lx = x1 - x0, ly = y1 - y0;
    const double length = std::hypot(lx, ly);
    // n intervals of length L/n <= d: neighbours touch or overlap slightly, never a gap.
    const auto intervals = static_cast<long>(std::ceil(length / diameter - 1e-9));
    std::vector<BodyDef> out;
    out.reserve(static_cast<std::size_t>(intervals + 1));
    for (long k = 0; k <= intervals; ++k) {
        const double s =
            intervals > 0 ? static_cast<double>(k) / static_cast<double>(intervals) : 0.0;
        BodyDef b;
        b.density = density;
        b.motion = Motion::Fixed;
        b.role = role;
        b.discs.push_back({x0 + s * lx, y0 + s * ly, 0.5 * diameter});
        out.push_back(std::move(b));
    }
    return out;
}

} // namespace rockshed::dem
