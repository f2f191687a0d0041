// The postures of a natural block: each equivalent shape against the cube (or sphere) of
// the block's volume it stands for, checked on the built profile's areas.
#include "rockshed/core/error.hpp"
#include "rockshed/core/postures.hpp"
#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rockshed::core;
using doctest::Approx;
namespace units = rockshed::units;

TEST_SUITE("postures") {

    TEST_CASE("the sphere has the block's volume") {
        const ShapeParameters s = posture_shape(Posture::Sphere, 5000.0, 2650.0);
        CHECK(s.kind == ShapeKind::Hemisphere);
        CHECK(units::pi * s.diameter * s.diameter * s.diameter / 6.0 ==
              Approx(5000.0 / 2650.0).epsilon(1e-14));
    }

    TEST_CASE("the flat face has the area of a face of the cube of the block's volume") {
        const ShapeParameters s = posture_shape(Posture::FlatFace, 10000.0, 2700.0);
        CHECK(s.kind == ShapeKind::Flat);
        CHECK(s.edge_radius == 0.0);
        const double a = std::cbrt(10000.0 / 2700.0);
        const BlockProfile p = make_profile(s);
        CHECK(p.max_projected_area(Dimension::Axisymmetric3D) == Approx(a * a).epsilon(1e-12));
    }

    TEST_CASE("the corner's section grows as the cube's vertex and ends at its largest section") {
        const double a = std::cbrt(10000.0 / 2700.0);
        const ShapeParameters s = posture_shape(Posture::Corner, 10000.0, 2700.0);
        CHECK(s.kind == ShapeKind::Cone);
        CHECK(std::fabs(units::rad_to_deg(s.apex_angle) - 84.57) <
              0.005); // as docs/model.md prints it
        const BlockProfile p = make_profile(s);
        // The plane x + y + z = t cuts the cube's octant corner in an equilateral triangle
        // of side t√2; at depth h = t/√3 along the diagonal, before the far vertices.
        for (const double h : {0.05 * a, 0.2 * a, 0.5 * a}) {
            const double t = std::sqrt(3.0) * h;
            const double triangle = std::sqrt(3.0) / 4.0 * 2.0 * t * t;
            CHECK(p.at(h, Dimension::Axisymmetric3D).projected_area ==
                  Approx(triangle).epsilon(1e-12));
        }
        // The largest section perpendicular to the diagonal: the hexagon of side a/√2.
        const double hexagon = 3.0 * std::sqrt(3.0) / 2.0 * (a * a / 2.0);
        CHECK(p.max_projected_area(Dimension::Axisymmetric3D) == Approx(hexagon).epsilon(1e-12));
    }

    TEST_CASE("one table, and bad inputs name their key") {
        CHECK(posture_table().size() == 3);
        CHECK(posture_entry(Posture::Corner).keyword == "corner");
        CHECK_THROWS_WITH_AS(posture_shape(Posture::Sphere, 0.0, 2650.0),
                             "a natural block needs a mass > 0 kg", rockshed::ParameterError);
        CHECK_THROWS_WITH_AS(posture_shape(Posture::Sphere, 10.0, -1.0),
                             "a natural block needs a rock density > 0 kg/m³",
                             rockshed::ParameterError);
    }
}
