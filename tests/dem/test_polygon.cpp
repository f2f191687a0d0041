// Plane polygons of the block builder against closed forms.
#include "dem/polygon.hpp"

#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rockshed::dem::polygon;
using doctest::Approx;
using rockshed::units::pi;

namespace {

Polygon rectangle(double x0, double y0, double x1, double y1) {
    return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; // counter-clockwise
}

} // namespace

TEST_SUITE("dem/polygon") {
    TEST_CASE("cross product: positive for a left turn") {
        CHECK(cross({0, 0}, {1, 0}, {1, 1}) == Approx(1.0));
        CHECK(cross({0, 0}, {1, 0}, {1, -1}) == Approx(-1.0));
        CHECK(cross({0, 0}, {1, 0}, {2, 0}) == 0.0);
    }

    TEST_CASE("moments of a rectangle and of a fine regular polygon (a disc)") {
        // a × b rectangle: A = a b, centroid at its middle, J = A (a² + b²) / 12.
        const Moments r = moments(rectangle(1.0, 2.0, 4.0, 4.0));
        CHECK(r.area == Approx(6.0));
        CHECK(r.cx == Approx(2.5));
        CHECK(r.cy == Approx(3.0));
        CHECK(r.polar == Approx(6.0 * (9.0 + 4.0) / 12.0));
        // A regular n-gon of circumradius R: A = (n/2) R² sin(2π/n); its J tends to
        // the disc's π R⁴ / 2 (relative difference O(1/n²)).
        Polygon ngon;
        const int n = 720;
        const double R = 0.5;
        for (int k = 0; k < n; ++k)
            ngon.push_back({3.0 + R * std::cos(2 * pi * k / n), R * std::sin(2 * pi * k / n)});
        const Moments c = moments(ngon);
        CHECK(c.area == Approx(0.5 * n * R * R * std::sin(2 * pi / n)).epsilon(1e-12));
        CHECK(c.cx == Approx(3.0));
        CHECK(c.polar == Approx(pi * std::pow(R, 4) / 2.0).epsilon(1e-4));
    }

    TEST_CASE("convex hull: the corners, counter-clockwise, without inner or collinear points") {
        const Polygon pts{{1, 1}, {0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {0.5, 1.5}, {2, 1}};
        const Polygon h = convex_hull(pts);
        REQUIRE(h.size() == 4);
        CHECK(moments(h).area == Approx(4.0)); // positive: counter-clockwise
        for (const Point& p : pts)
            CHECK(contains(h, p));
        CHECK_FALSE(contains(h, {2.1, 1.0}));
    }

    TEST_CASE("clipping by a half-plane and eroding a convex polygon") {
        const Polygon sq = rectangle(0.0, 0.0, 2.0, 2.0);
        // Keep x >= 0.5: n = (1, 0) through (0.5, 0).
        CHECK(moments(clip_half_plane(sq, {0.5, 0.0}, 1.0, 0.0, 0.0)).area == Approx(1.5 * 2.0));
        CHECK(clip_half_plane(sq, {5.0, 0.0}, 1.0, 0.0, 0.0).empty());
        // Eroded by 0.25: the square of side 1.5 with the same centre.
        const Polygon e = erode(sq, 0.25);
        REQUIRE(e.size() == 4);
        const Moments m = moments(e);
        CHECK(m.area == Approx(1.5 * 1.5));
        CHECK(m.cx == Approx(1.0));
        CHECK(m.cy == Approx(1.0));
        // A triangle's inner offset is the triangle of its incircle shrunk: an equilateral
        // triangle of side a has inradius a/(2√3); eroded by half of it, the side halves.
        const double a = 1.0, ri = a / (2.0 * std::sqrt(3.0));
        const Polygon tri{{0.0, 0.0}, {a, 0.0}, {0.5 * a, 0.5 * std::sqrt(3.0) * a}};
        CHECK(moments(erode(tri, 0.5 * ri)).area == Approx(0.25 * moments(tri).area));
        CHECK(erode(tri, 1.01 * ri).size() < 3); // nothing left
    }

    TEST_CASE("distance of a point to the edges of a convex polygon") {
        const Polygon sq = rectangle(0.0, 0.0, 1.0, 1.0);
        CHECK(distance_to_edges(sq, {0.5, 0.5}) == Approx(0.5));
        CHECK(distance_to_edges(sq, {0.9, 0.5}) == Approx(0.1));
        CHECK(distance_to_edges(sq, {1.0, 0.3}) == Approx(0.0).scale(1.0));
    }

    TEST_CASE("corners: turns above the threshold only") {
        // A rectangle whose bottom edge bends by 5° in its middle (2.5° down, 2.5° up).
        const double b = 0.5 * std::tan(2.5 * pi / 180.0);
        const Polygon p{{0, 0}, {0.5, -b}, {1, 0}, {1, 1}, {0, 1}};
        CHECK(corners(p, 10.0 * pi / 180.0) == std::vector<std::size_t>{0, 2, 3, 4});
        CHECK(corners(p, 1.0 * pi / 180.0).size() == 5);
    }

    TEST_CASE("chains round the polygon, their length and points evenly along them") {
        const Polygon sq = rectangle(0.0, 0.0, 1.0, 1.0);
        const std::vector<Point> c = chain(sq, 2, 1); // (1,1) → (0,1) → (0,0) → (1,0)
        REQUIRE(c.size() == 4);
        CHECK(c.front().x == 1.0);
        CHECK(c.back().x == 1.0);
        CHECK(c.back().y == 0.0);
        CHECK(length(c) == Approx(3.0));
        CHECK(chain(sq, 1, 1).size() == 5); // once round
        // Six points along the 3 m chain: every 0.5 m from its start, the corners among
        // them, the last one before its end.
        const std::vector<Point> p = points_along(c, 6);
        REQUIRE(p.size() == 6);
        CHECK(p[1].x == Approx(0.5));
        CHECK(p[1].y == Approx(1.0));
        CHECK(p[2].x == Approx(0.0));
        CHECK(p[3].y == Approx(0.5));
        CHECK(p[5].x == Approx(0.5));
        CHECK(p[5].y == Approx(0.0));
    }
}
