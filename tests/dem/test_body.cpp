#include "rockshed/dem/body.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rockshed::dem;
using doctest::Approx;
using rockshed::units::pi;

TEST_SUITE("dem/body") {
    TEST_CASE("a disc: m = ρ π r² · 1 m, I = m r²/2") {
        const MassProperties p = mass_properties({{0.3, 0.4, 0.02}}, 2650.0);
        CHECK(p.mass == Approx(2650.0 * pi * 0.0004));
        CHECK(p.inertia == Approx(p.mass * 0.0004 / 2));
        CHECK(p.cx == Approx(0.3));
        CHECK(p.cy == Approx(0.4));
    }

    TEST_CASE("clump of three touching discs against hand computation") {
        const double d = 0.03, r = d / 2;
        const BodyDef b = make_clump(1.0, 2.0, d, 0.3, 2650.0);
        REQUIRE(b.discs.size() == 3);
        // Touching pairwise: centre distances equal d.
        for (int i = 0; i < 3; ++i) {
            const auto& p = b.discs[static_cast<std::size_t>(i)];
            const auto& q = b.discs[static_cast<std::size_t>((i + 1) % 3)];
            CHECK(std::hypot(p.x - q.x, p.y - q.y) == Approx(d));
            CHECK(p.radius == Approx(r));
        }
        const MassProperties p = mass_properties(b.discs, b.density);
        const double md = 2650.0 * pi * r * r; // 1.8732 kg
        CHECK(md == Approx(1.87318568));
        CHECK(p.mass == Approx(3 * md));
        CHECK(p.cx == Approx(1.0));
        CHECK(p.cy == Approx(2.0));
        // Each disc: m r²/2 about its centre + m (d/√3)² (parallel axis).
        CHECK(p.inertia == Approx(3 * md * (r * r / 2 + d * d / 3)));
        CHECK(clump_circumradius(d) == Approx(d / std::sqrt(3.0) + r));
    }

    TEST_CASE("a fixed line has no gap and ends at both points") {
        const auto line = make_fixed_line(0.0, 0.0, 1.0, 0.0, 0.02, 2650.0);
        CHECK(line.size() == 51);
        for (std::size_t k = 1; k < line.size(); ++k)
            CHECK(line[k].discs[0].x - line[k - 1].discs[0].x == Approx(0.02));
        CHECK(line.front().motion == Motion::Fixed);
        const auto odd = make_fixed_line(0.0, 0.0, 0.0, 1.005, 0.02, 2650.0);
        CHECK(odd.size() == 52); // 51 intervals of 1.005/51 < 0.02
        CHECK(odd.back().discs[0].y == Approx(1.005));
        CHECK(odd[1].discs[0].y - odd[0].discs[0].y <= 0.02);
    }

    TEST_CASE("bad bodies are refused with the field named") {
        CHECK_THROWS_WITH_AS(mass_properties({}, 2650.0), "a body needs at least one disc",
                             rockshed::ParameterError);
        CHECK_THROWS_WITH_AS(mass_properties({{0, 0, -0.01}}, 2650.0),
                             doctest::Contains("disc radius must be finite and > 0 m"),
                             rockshed::ParameterError);
        CHECK_THROWS_WITH_AS(mass_properties({{0, 0, 0.01}}, 0.0),
                             doctest::Contains("disc density must be > 0 kg/m^3"),
                             rockshed::ParameterError);
    }
}
