#include "rockshed/dem/disc_geometry.hpp"

#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rockshed::dem;
using doctest::Approx;
using rockshed::units::pi;

TEST_SUITE("dem/disc_geometry") {
    TEST_CASE("overlap, normal and contact point of two discs") {
        const PairGeometry g = disc_pair_geometry(0.0, 0.0, 0.01, 0.018, 0.0, 0.01, 0.0, 0.0);
        CHECK(g.overlap == Approx(0.002));
        CHECK(g.nx == Approx(1.0));
        CHECK(g.ny == Approx(0.0));
        CHECK(g.cx == Approx(0.009)); // middle of the overlap
        CHECK_FALSE(g.crossed);
    }

    TEST_CASE("hard case: overlap beyond the smaller radius stays well-defined") {
        // Centres 0.004 m apart, radii 0.01 and 0.02: δ = 0.026 > r_min.
        const PairGeometry g = disc_pair_geometry(0.0, 0.0, 0.01, 0.0, 0.004, 0.02, 0.0, 1.0);
        CHECK(g.overlap == Approx(0.026));
        CHECK(g.ny == Approx(1.0));
        CHECK_FALSE(g.crossed);
    }

    TEST_CASE("crossed centres keep the previous normal, overlap measured along it") {
        // j was above i (previous normal +y); now it is 0.003 m below i.
        const PairGeometry g = disc_pair_geometry(0.0, 0.0, 0.01, 0.0, -0.003, 0.01, 0.0, 1.0);
        CHECK(g.crossed);
        CHECK(g.ny == Approx(1.0));        // no flip
        CHECK(g.overlap == Approx(0.023)); // r_i + r_j + d
    }

    TEST_CASE("coincident centres: previous normal kept, or +x for a new contact") {
        PairGeometry g = disc_pair_geometry(0.5, 0.5, 0.01, 0.5, 0.5, 0.01, 0.6, 0.8);
        CHECK(g.nx == Approx(0.6));
        CHECK(g.ny == Approx(0.8));
        CHECK(g.overlap == Approx(0.02));
        g = disc_pair_geometry(0.5, 0.5, 0.01, 0.5, 0.5, 0.01, 0.0, 0.0);
        CHECK(g.nx == 1.0);
        CHECK(g.ny == 0.0);
        CHECK(std::isfinite(g.cx));
    }

    TEST_CASE("disc ∩ rectangle area: whole, half, quarter, outside") {
        const double r = 0.3;
        CHECK(disc_rectangle_area(0, 0, r, -1, 1, -1, 1) == Approx(pi * r * r));
        CHECK(disc_rectangle_area(0, 0, r, 0, 1, -1, 1) == Approx(0.5 * pi * r * r));
        CHECK(disc_rectangle_area(0, 0, r, -1, 1, 0, 1) == Approx(0.5 * pi * r * r));
        CHECK(disc_rectangle_area(0, 0, r, 0, 1, 0, 1) == Approx(0.25 * pi * r * r));
        CHECK(disc_rectangle_area(0, 0, r, 0.5, 1, -1, 1) == 0.0);
        // Circular segment cut at y = h: r² acos(h/r) − h √(r² − h²).
        const double h = 0.1;
        CHECK(disc_rectangle_area(0, 0, r, -1, 1, h, 1) ==
              Approx(r * r * std::acos(h / r) - h * std::sqrt(r * r - h * h)));
        CHECK(disc_rectangle_area(0, 0, r, -1, 1, -1, -h) ==
              Approx(r * r * std::acos(h / r) - h * std::sqrt(r * r - h * h)));
        // Square inscribed in the disc: its own area.
        const double a = r / std::sqrt(2.0);
        CHECK(disc_rectangle_area(0, 0, r, -a, a, -a, a) == Approx(2 * r * r));
    }

    TEST_CASE("disc ∩ rectangle: the four quadrants of an off-centre cut add up") {
        const double cx = 0.13, cy = -0.07, r = 0.2, px = 0.2, py = 0.0;
        const double sum = disc_rectangle_area(cx, cy, r, -1, px, -1, py) +
                           disc_rectangle_area(cx, cy, r, px, 1, -1, py) +
                           disc_rectangle_area(cx, cy, r, -1, px, py, 1) +
                           disc_rectangle_area(cx, cy, r, px, 1, py, 1);
        CHECK(sum == Approx(pi * r * r));
    }
}
