// A, A', θ and Vd of every shape against closed forms, in 2D and 3D.
#include "rockshed/core/error.hpp"
#include "rockshed/core/geometry.hpp"
#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace rockshed::core;
using doctest::Approx;
using rockshed::ParameterError;
using rockshed::units::pi;

namespace {
constexpr auto P2 = Dimension::Plane2D;
constexpr auto P3 = Dimension::Axisymmetric3D;
} // namespace

TEST_SUITE("core/geometry") {

    TEST_CASE("flat base: full area at touch, walls add contact area only") {
        const double D = 1.2;
        const BlockProfile p = BlockProfile::flat(D);
        for (double S : {0.0, 0.05, 0.3}) {
            const auto g2 = p.at(S, P2);
            CHECK(g2.projected_area == Approx(D));
            CHECK(g2.contact_area == Approx(D + 2.0 * S)); // base + two walls, per metre
            CHECK(g2.displaced_volume == Approx(D * S));
            const auto g3 = p.at(S, P3);
            CHECK(g3.projected_area == Approx(pi * D * D / 4));
            CHECK(g3.contact_area == Approx(pi * D * D / 4 + pi * D * S));
            CHECK(g3.displaced_volume == Approx(pi * D * D / 4 * S));
        }
        CHECK(p.at(0.0, P2).contact_angle == 0.0);            // on the flat base
        CHECK(p.at(0.1, P2).contact_angle == Approx(pi / 2)); // the edge is on the wall
        CHECK(p.at(-0.01, P2).projected_area == 0.0);         // above the cushion
    }

    TEST_CASE("spherical cap (paper type 2) against the circular segment and the spherical cap") {
        const double D = 1.0, R = 0.8, h = 0.175;
        const BlockProfile p = BlockProfile::capped_cylinder(D, R, h);
        for (double S : {1e-9, 1e-4, 0.01, 0.1, 0.17}) {
            const double r = std::sqrt(2 * R * S - S * S);
            const double phi = std::asin(r / R);
            const auto g2 = p.at(S, P2);
            CHECK(g2.projected_area == Approx(2 * r).epsilon(1e-12));
            CHECK(g2.contact_angle == Approx(phi).epsilon(1e-12));
            CHECK(g2.contact_area == Approx(2 * R * phi).epsilon(1e-12));
            // circular segment of height S
            CHECK(g2.displaced_volume ==
                  Approx(R * R * std::acos((R - S) / R) - (R - S) * r).epsilon(1e-9));
            const auto g3 = p.at(S, P3);
            CHECK(g3.projected_area == Approx(pi * (2 * R * S - S * S)).epsilon(1e-12));
            CHECK(g3.contact_area == Approx(2 * pi * R * S).epsilon(1e-12)); // Archimedes
            CHECK(g3.displaced_volume == Approx(pi * S * S * (3 * R - S) / 3).epsilon(1e-12));
            CHECK(g3.projected_area_slope == Approx(2 * pi * (R - S)).epsilon(1e-12));
        }
        // Above the cap: the shoulder step (cap base radius 0.49937 m < D/2) and the wall.
        const double a = std::sqrt(2 * R * h - h * h);
        const double S = 0.3;
        const auto g2 = p.at(S, P2);
        CHECK(g2.projected_area == Approx(D));
        CHECK(g2.contact_area == Approx(2 * R * std::asin(a / R) + (D - 2 * a) + 2 * (S - h)));
        const double seg_h = R * R * std::acos((R - h) / R) - (R - h) * a;
        CHECK(g2.displaced_volume == Approx(seg_h + D * (S - h)));
        const auto g3 = p.at(S, P3);
        CHECK(g3.contact_area ==
              Approx(2 * pi * R * h + pi * (D * D / 4 - a * a) + pi * D * (S - h)));
        CHECK(g3.displaced_volume ==
              Approx(pi * h * h * (3 * R - h) / 3 + pi * D * D / 4 * (S - h)));
        REQUIRE(p.kinks().size() == 1);
        CHECK(p.kinks()[0] == Approx(h));
    }

    TEST_CASE("displaced_volume: at()'s Vd on every segment kind, 2D and 3D") {
        const std::vector<BlockProfile> shapes = {
            BlockProfile::flat(1.0, 0.025), BlockProfile::capped_cylinder(1.0, 0.8, 0.175),
            BlockProfile::capped_cylinder(1.25, 0.8, 0.175), BlockProfile::hemisphere(1.0),
            BlockProfile::cone(1.0, 1.2)};
        for (const BlockProfile& p : shapes)
            for (const Dimension dim : {P2, P3})
                for (const double S : {0.0, 0.001, 0.0125, 0.025, 0.1, 0.175, 0.3, 0.6, 1.5}) {
                    CAPTURE(S);
                    CHECK(p.displaced_volume(S, dim) ==
                          Approx(p.at(S, dim).displaced_volume).epsilon(1e-13));
                }
        CHECK(BlockProfile::flat(1.0).displaced_volume(-0.1, P2) == 0.0);
    }

    TEST_CASE("hemisphere is the cap with R = h = D/2") {
        const BlockProfile p = BlockProfile::hemisphere(1.0);
        const auto g3 = p.at(0.5, P3);
        CHECK(g3.displaced_volume == Approx(2.0 / 3.0 * pi * 0.125));
        CHECK(g3.contact_area == Approx(2 * pi * 0.25));
        CHECK(p.at(0.5, P2).contact_angle == Approx(pi / 2));
        CHECK(p.at(0.25, P2).contact_angle == Approx(pi / 3)); // sin θ = r/R = sqrt(0.1875)/0.5
    }

    TEST_CASE("flat base with edge rounding: contact grows along the rounding up to S = r") {
        const double D = 1.0, re = 0.025;
        const BlockProfile p = BlockProfile::flat(D, re);
        const double S = 0.01;
        const double r = D / 2 - re + std::sqrt(re * re - (re - S) * (re - S));
        const double phi = std::acos((re - S) / re);
        const auto g2 = p.at(S, P2);
        CHECK(g2.projected_area == Approx(2 * r).epsilon(1e-12));
        CHECK(g2.contact_angle == Approx(phi).epsilon(1e-12));
        CHECK(g2.contact_area == Approx(D - 2 * re + 2 * re * phi).epsilon(1e-12));
        // Vd by composite Simpson of A'(s) = 2 r(s) (independent of the closed form)
        const int n = 2000;
        double sum = 0.0;
        for (int i = 0; i <= n; ++i) {
            const double s = S * i / n;
            const double ri = D / 2 - re + std::sqrt(re * re - (re - s) * (re - s));
            const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
            sum += w * 2 * ri;
        }
        CHECK(g2.displaced_volume == Approx(sum * S / n / 3).epsilon(1e-6));
        CHECK(p.at(re, P2).projected_area == Approx(D));
        CHECK(p.at(0.0, P2).projected_area == Approx(D - 2 * re));
        // 3D: torus-section area 2π re (rc φ + re (1 − cos φ)) above the flat disc
        const double rc = D / 2 - re;
        CHECK(p.at(S, P3).contact_area ==
              Approx(pi * rc * rc + 2 * pi * re * (rc * phi + re * (1 - std::cos(phi))))
                  .epsilon(1e-12));
    }

    TEST_CASE("cone") {
        const double D = 1.0, apex = rockshed::units::deg_to_rad(60.0);
        const BlockProfile p = BlockProfile::cone(D, apex);
        const double tb = std::tan(apex / 2), S = 0.4;
        CHECK(p.at(S, P2).projected_area == Approx(2 * S * tb));
        CHECK(p.at(S, P2).contact_area == Approx(2 * S / std::cos(apex / 2)));
        CHECK(p.at(S, P2).displaced_volume == Approx(S * S * tb));
        CHECK(p.at(S, P2).contact_angle == Approx(pi / 2 - apex / 2));
        CHECK(p.at(S, P3).projected_area == Approx(pi * S * S * tb * tb));
        CHECK(p.at(S, P3).contact_area == Approx(pi * S * tb * S / std::cos(apex / 2)));
        CHECK(p.at(S, P3).displaced_volume == Approx(pi * S * S * S * tb * tb / 3));
        CHECK(p.profile_height() == Approx(0.5 / tb));
    }

    TEST_CASE("a polyline past the bounds of points and size is refused with the key") {
        CHECK_THROWS_WITH_AS(BlockProfile::polyline({{0.0, 0.0}, {1e306, 1e306}}),
                             doctest::Contains("past the bound of a block's size, 100 m"),
                             ParameterError);
        std::vector<ProfilePoint> many;
        for (std::size_t i = 0; i <= max_profile_points; ++i)
            many.push_back({0.5 + 1e-6 * static_cast<double>(i), 1e-6 * static_cast<double>(i)});
        CHECK_THROWS_WITH_AS(BlockProfile::polyline(many),
                             doctest::Contains("more than the bound of 10000"), ParameterError);
        many.pop_back(); // at the bound: accepted
        CHECK(BlockProfile::polyline(many).max_radius() > 0.5);
    }

    TEST_CASE("a polyline that samples a cap reproduces the cap") {
        const double D = 1.0, R = 0.8, h = 0.175;
        std::vector<ProfilePoint> pts;
        const int n = 4000;
        for (int i = 0; i <= n; ++i) {
            const double z = h * i / n;
            pts.push_back({std::sqrt(2 * R * z - z * z), z});
        }
        pts.push_back({D / 2, h}); // the shoulder step
        const BlockProfile poly = BlockProfile::polyline(pts);
        const BlockProfile cap = BlockProfile::capped_cylinder(D, R, h);
        for (double S : {0.02, 0.1, 0.174, 0.25}) {
            for (auto dim : {P2, P3}) {
                const auto a = poly.at(S, dim), b = cap.at(S, dim);
                CHECK(a.projected_area == Approx(b.projected_area).epsilon(2e-3));
                CHECK(a.contact_area == Approx(b.contact_area).epsilon(1e-5));
                CHECK(a.displaced_volume == Approx(b.displaced_volume).epsilon(1e-5));
            }
        }
    }

    TEST_CASE("a polyline is exact between its points, steps are flat annuli") {
        // Flat bottom of radius 0.2, a 45° chamfer to 0.5 at height 0.3, then the wall.
        const BlockProfile p = BlockProfile::polyline({{0.2, 0.0}, {0.5, 0.3}});
        const double S = 0.1;
        CHECK(p.at(S, P2).projected_area == Approx(2 * 0.3));
        CHECK(p.at(S, P2).contact_area == Approx(0.4 + 2 * S * std::sqrt(2.0)));
        CHECK(p.at(S, P2).contact_angle == Approx(pi / 4));
        CHECK(p.at(S, P3).displaced_volume == Approx(pi * S * (0.04 + 0.06 + 0.09) / 3));
        CHECK(p.at(0.0, P2).contact_angle == 0.0);
        const BlockProfile step = BlockProfile::polyline({{0.1, 0.0}, {0.1, 0.1}, {0.5, 0.1}});
        CHECK(step.at(0.1, P3).contact_area ==
              Approx(pi * 0.01 + 2 * pi * 0.1 * 0.1 + pi * (0.25 - 0.01)));
        CHECK(step.at(0.1, P2).projected_area == Approx(1.0)); // right limit at the step
    }

    TEST_CASE("inconsistent parameters are errors naming the key") {
        CHECK_THROWS_WITH_AS(BlockProfile::capped_cylinder(0.8, 0.8, 0.3),
                             doctest::Contains("the cap is wider than the block"), ParameterError);
        CHECK_THROWS_WITH_AS(BlockProfile::capped_cylinder(1.0, 0.3, 0.4),
                             doctest::Contains("must be in (0, cap_radius]"), ParameterError);
        CHECK_THROWS_WITH_AS(BlockProfile::polyline({{0.1, 0.0}, {0.05, 0.1}}),
                             doctest::Contains("monotone"), ParameterError);
        CHECK_THROWS_WITH_AS(BlockProfile::polyline({{0.1, 0.1}}), doctest::Contains("height 0"),
                             ParameterError);
        CHECK_THROWS_WITH_AS(BlockProfile::flat(1.0, 0.6), doctest::Contains("[0, diameter/2]"),
                             ParameterError);
        CHECK_THROWS_WITH_AS(BlockProfile::cone(1.0, pi), doctest::Contains("(0, 180) deg"),
                             ParameterError);
        try {
            (void)BlockProfile::capped_cylinder(1.0, 0.3, 0.4);
        } catch (const ParameterError& e) {
            CHECK(e.key() == "cap_height");
        }
    }

    TEST_CASE("the shape table names every shape with its keys") {
        for (const auto& e : shape_table()) {
            CHECK(!e.keyword.empty());
            CHECK(!e.source.empty());
            CHECK(&shape_entry(e.kind) == &e);
        }
    }

    TEST_CASE(
        "A' and dA'/dS without trigonometry: the same numbers as at_segment, and the radius") {
        const std::vector<BlockProfile> profiles = {
            BlockProfile::capped_cylinder(1.0, 0.8, 0.175), BlockProfile::hemisphere(1.0),
            BlockProfile::flat(1.0, 0.025), BlockProfile::cone(1.0, 2.0),
            BlockProfile::polyline({{0.2, 0.0}, {0.2, 0.05}, {0.5, 0.1}})};
        int compared = 0;
        for (const BlockProfile& p : profiles)
            for (const Dimension dim : {Dimension::Plane2D, Dimension::Axisymmetric3D})
                for (int k = 0; k <= 200; ++k) {
                    const double S = 0.6 * k / 200.0;
                    const std::size_t seg = p.segment_index(S);
                    const ContactGeometry g = p.at_segment(S, seg, dim);
                    const AreaSlope a = p.projected_area_and_slope_on_segment(S, seg, dim);
                    CAPTURE(S);
                    CHECK(a.area == g.projected_area);
                    CHECK(a.slope == g.projected_area_slope);
                    const double r = p.radius_on_segment(S, seg);
                    CHECK((dim == Dimension::Plane2D ? 2.0 * r : pi * r * r) ==
                          Approx(g.projected_area).epsilon(1e-13));
                    ++compared;
                }
        CHECK(compared == 2010);
    }

} // TEST_SUITE
