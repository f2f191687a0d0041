#include "rockshed/dem/disc_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace rockshed::dem {

namespace {

// ∫ √(r² − t²) dt = ½ (t √(r² − t²) + r² asin(t/r)) (circular-segment integral).
double chord_primitive(double t, double r) {
    const double u = std::clamp(t / r, -1.0, 1.0);
    return 0.5 * r * r * (u * std::sqrt(std::max(0.0, 1.0 - u * u)) + std::asin(u));
}

// Area of the disc of radius r centred at the origin inside {X <= x, Y <= y}.
double lower_left_area(double x, double y, double r) {
    if (x <= -r || y <= -r)
        return 0.0;
    x = std::min(x, r);
    const auto s_int = [r](double lo, double hi) {
        return hi > lo ? chord_primitive(hi, r) - chord_primitive(lo, r) : 0.0;
    };
    if (y >= r)
        return 2.0 * s_int(-r, x);
    const double a = std::sqrt(r * r - y * y);
    // Chord length below Y = y at abscissa t: y + s(t) for |t| < a; for |t| >= a it is
    // 2 s(t) when y >= 0 (whole chord below) and 0 when y < 0 (whole chord above).
    double area = 0.0;
    const double outer = y >= 0.0 ? 2.0 : 0.0;
    area += outer * s_int(-r, std::min(-a, x));
    const double lo = -a;
    const double hi = std::min(a, x);
    if (hi > lo)
        area += y * (hi - lo) + s_int(lo, hi);
    if (x > a)
        area += outer * s_int(a, x);
    return area;
}

} // namespace

double disc_rectangle_area(double cx, double cy, double r, double x0, double x1, double y0,
                           double y1) {
    if (x1 <= x0 || y1 <= y0 || r <= 0.0)
        return 0.0;
    const double ax = x0 - cx, bx = x1 - cx, ay = y0 - cy, by = y1 - cy;
    const double area = lower_left_area(bx, by, r) - lower_left_area(ax, by, r) -
                        lower_left_area(bx, ay, r) + lower_left_area(ax, ay, r);
    return std::max(area, 0.0);
}

} // namespace rockshed::dem
