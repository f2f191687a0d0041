#include "rockshed/dem/probes.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/dem/disc_geometry.hpp"

namespace rockshed::dem {

ParticleStresses particle_stresses(const World& w) {
    const std::size_t nb = w.body_count();
    ParticleStresses s;
    s.sxx.assign(nb, 0.0);
    s.syy.assign(nb, 0.0);
    s.sxy.assign(nb, 0.0);
    s.syx.assign(nb, 0.0);
    s.area.assign(nb, 0.0);
    for (std::uint32_t d = 0; d < w.disc_count(); ++d) {
        const double r = w.disc_radius(d);
        s.area[w.disc_body(d)] += units::pi * r * r; // V^(p) = Σ π r² × 1 m
    }
    // Σ_c x_i F_j with x relative to the body's centre of mass; the force on disc i is
    // (fx, fy), on disc j its opposite.
    w.for_each_contact([&](const ContactView& c) {
        const double fx = c.force_x(), fy = c.force_y();
        const BodyState bi = w.body_state(c.body_i);
        const BodyState bj = w.body_state(c.body_j);
        const double xi = c.point_x - bi.x, yi = c.point_y - bi.y;
        const double xj = c.point_x - bj.x, yj = c.point_y - bj.y;
        s.sxx[c.body_i] += xi * fx, s.syy[c.body_i] += yi * fy;
        s.sxy[c.body_i] += xi * fy, s.syx[c.body_i] += yi * fx;
        s.sxx[c.body_j] -= xj * fx, s.syy[c.body_j] -= yj * fy;
        s.sxy[c.body_j] -= xj * fy, s.syx[c.body_j] -= yj * fx;
    });
    for (std::size_t b = 0; b < nb; ++b) {
        const double k = -1.0 / s.area[b]; // σ = −(1/V) Σ x F (seed paper Sect. 2.3)
        s.sxx[b] *= k, s.syy[b] *= k, s.sxy[b] *= k, s.syx[b] *= k;
    }
    return s;
}

CellStress cell_stress(const World& w, const ParticleStresses& s, double x0, double x1, double y0,
                       double y1, long long exclude_body) {
    CellStress c{x0, x1, y0, y1, 0.0, 0.0, 0.0, 0.0};
    for (std::uint32_t d = 0; d < w.disc_count(); ++d) {
        const std::uint32_t b = w.disc_body(d);
        if (w.body_motion(b) != Motion::Free || static_cast<long long>(b) == exclude_body)
            continue;
        const double x = w.disc_x(d), y = w.disc_y(d), r = w.disc_radius(d);
        if (x + r <= x0 || x - r >= x1 || y + r <= y0 || y - r >= y1)
            continue;
        const double a = disc_rectangle_area(x, y, r, x0, x1, y0, y1); // V^(p ∩ r)
        c.solid_area += a;
        c.sxx += s.sxx[b] * a;
        c.syy += s.syy[b] * a;
        c.sxy += 0.5 * (s.sxy[b] + s.syx[b]) * a; // symmetric part
    }
    const double cell_area = (x1 - x0) * (y1 - y0); // V^(r) (seed paper Sect. 2.3)
    c.sxx /= cell_area, c.syy /= cell_area, c.sxy /= cell_area;
    return c;
}

} // namespace rockshed::dem
