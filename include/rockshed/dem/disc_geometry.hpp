#pragma once
// Geometry of two discs in contact (overlap, normal, contact point), kept apart from
// the contact law and the neighbour search.
//
// The hard case (docs/dem.md "Geometry and the hard case"): at 28 m/s with k_n = 2e7 N/m the
// discs under the block overlap by more than their smaller radius. Centre–centre
// geometry stays well-defined for any distance d > 0, but
//   * at d = 0 (coincident centres) the normal is undefined, and
//   * once the centres have passed each other the centre–centre normal flips, and a
//     linear spring would push the discs *through* each other.
// For a contact that existed at the previous step we therefore keep the normal
// continuous: the new normal is taken on the side of the previous one, and the overlap
// is measured along it (δ = r_i + r_j + d if the centres have crossed). At d = 0 the
// previous normal is kept. A brand-new contact at d = 0 uses a fixed direction.
#include <cmath>

namespace rockshed::dem {

struct PairGeometry {
    double overlap = 0.0; ///< δ [m]; > 0 in contact
    double nx = 1.0;      ///< unit normal from disc i to disc j [-]
    double ny = 0.0;      ///< [-]
    double cx = 0.0;      ///< contact point [m]: middle of the overlap region on the
    double cy = 0.0;      ///< line of centres (x_i + (r_i − δ/2) n)
    bool crossed = false; ///< the centres have passed each other (normal kept)
};

/// Below this centre distance relative to r_i + r_j, the centres count as coincident.
inline constexpr double coincident_centre_fraction = 1.0e-12;

/// Geometry of discs i (xi, yi, ri) and j. `prev_nx, prev_ny` is the normal of the
/// same contact at the previous step, or (0, 0) for a new contact.
inline PairGeometry disc_pair_geometry(double xi, double yi, double ri, double xj, double yj,
                                       double rj, double prev_nx, double prev_ny) {
    PairGeometry g;
    const double dx = xj - xi;
    const double dy = yj - yi;
    const double d2 = dx * dx + dy * dy;
    const double sum_r = ri + rj;
    const double d = std::sqrt(d2);
    const bool has_prev = prev_nx != 0.0 || prev_ny != 0.0;
    if (d <= coincident_centre_fraction * sum_r) {
        // Coincident centres: keep the previous normal, or +x for a new contact.
        if (has_prev) {
            g.nx = prev_nx;
            g.ny = prev_ny;
        }
        g.overlap = sum_r - d;
    } else {
        const double inv_d = 1.0 / d;
        double nx = dx * inv_d;
        double ny = dy * inv_d;
        double signed_d = d;
        if (has_prev && nx * prev_nx + ny * prev_ny < 0.0) {
            // Centres crossed since the last step: stay on the previous side.
            nx = -nx;
            ny = -ny;
            signed_d = -d;
            g.crossed = true;
        }
        g.nx = nx;
        g.ny = ny;
        g.overlap = sum_r - signed_d;
    }
    const double a = ri - 0.5 * g.overlap;
    g.cx = xi + a * g.nx;
    g.cy = yi + a * g.ny;
    return g;
}

/// Area of the intersection of the disc (cx, cy, r) with the rectangle
/// [x0, x1] × [y0, y1] [m²], exact (piecewise closed-form integral of the chord).
double disc_rectangle_area(double cx, double cy, double r, double x0, double x1, double y0,
                           double y1);

} // namespace rockshed::dem
