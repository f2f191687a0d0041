// The parameters a study may vary: the table, and setting them on a model.
#include "rockshed/core/error.hpp"
#include "rockshed/core/study_parameters.hpp"
#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace rockshed::core;
using doctest::Approx;
using rockshed::ParameterError;

TEST_SUITE("study parameters") {

    TEST_CASE("every parameter has one table entry, and shape parameters follow the shape table") {
        for (const auto& e : study_parameter_table())
            CHECK(&study_parameter_entry(e.kind) == &e);
        CHECK(applies_to(StudyParameter::Mass, ShapeKind::Profile));
        CHECK(applies_to(StudyParameter::Diameter, ShapeKind::Cap));
        CHECK_FALSE(applies_to(StudyParameter::Diameter, ShapeKind::Profile));
        CHECK(applies_to(StudyParameter::EdgeRadius, ShapeKind::Flat));
        CHECK_FALSE(applies_to(StudyParameter::EdgeRadius, ShapeKind::Cap));
        CHECK(applies_to(StudyParameter::ApexAngle, ShapeKind::Cone));
        CHECK(study_parameter_entry(StudyParameter::ApexAngle).si_per_case_unit ==
              Approx(rockshed::units::pi / 180.0));
        CHECK_FALSE(study_parameter_entry(StudyParameter::Mass).contains(0.0));
        CHECK(study_parameter_entry(StudyParameter::Height).contains(0.0));
        CHECK_FALSE(study_parameter_entry(StudyParameter::ApexAngle).contains(180.0));
    }

    TEST_CASE("with_parameters sets the inputs and rebuilds the block once") {
        ImpactModel base;
        base.block.profile = BlockProfile::flat(1.0);
        base.mass = 2000.0;
        base.impact_velocity = 28.0;
        base.density = 2145.0;
        base.wave_speed = 98.3;
        base.thickness = 0.9;
        ShapeParameters shape;
        shape.kind = ShapeKind::Flat;
        shape.diameter = 1.0;
        const std::vector<ParameterValue> values{{StudyParameter::Height, 20.0},
                                                 {StudyParameter::Diameter, 1.5},
                                                 {StudyParameter::Density, 1800.0}};
        const ImpactModel m = with_parameters(base, shape, values);
        CHECK(m.impact_velocity ==
              Approx(std::sqrt(2.0 * rockshed::units::standard_gravity * 20.0)).epsilon(1e-15));
        CHECK(m.density == 1800.0);
        CHECK(m.mass == 2000.0);
        CHECK(shape.diameter == 1.5);
        CHECK(m.block.profile.max_projected_area(Dimension::Plane2D) == Approx(1.5));
        CHECK(base.block.profile.max_projected_area(Dimension::Plane2D) ==
              Approx(1.0)); // base untouched

        const std::vector<ParameterValue> bad{{StudyParameter::EdgeRadius, 0.8}};
        CHECK_THROWS_AS(with_parameters(base, shape, bad), ParameterError);
        const std::vector<ParameterValue> bad_mass{{StudyParameter::Mass, -1.0}};
        try {
            with_parameters(base, shape, bad_mass);
            FAIL("expected an error");
        } catch (const ParameterError& e) {
            CHECK(e.key() == "mass");
        }
    }

    TEST_CASE("a varied mass resizes a block sized from its mass, and keeps a fixed one's D") {
        ImpactModel base;
        base.block.dimension = Dimension::Axisymmetric3D;
        base.mass = 5000.0;
        base.impact_velocity = 20.0;
        base.density = 1600.0;
        base.wave_speed = 150.0;
        base.thickness = 0.9;
        ShapeParameters shape;
        shape.kind = ShapeKind::Hemisphere;
        shape.diameter = 1.5;
        base.block.profile = make_profile(shape);
        const std::vector<ParameterValue> heavier{{StudyParameter::Mass, 40000.0}};
        // Fixed: D as given.
        ShapeParameters fixed = shape;
        with_parameters(base, fixed, heavier);
        CHECK(fixed.diameter == 1.5);
        // From the mass: the sphere of V = M/ρ_r; 8 times the mass is twice the diameter.
        ShapeParameters sized = shape;
        const BlockSizing from_mass{BlockSizing::Rule::FromMass, 2650.0};
        const ImpactModel m = with_parameters(base, sized, heavier, from_mass);
        const double d = std::cbrt(6.0 * 40000.0 / (2650.0 * rockshed::units::pi));
        CHECK(sized.diameter == Approx(d).epsilon(1e-14));
        CHECK(m.block.profile.max_radius() == Approx(0.5 * d).epsilon(1e-14));
        ShapeParameters five = shape;
        with_parameters(base, five, std::vector<ParameterValue>{{StudyParameter::Mass, 5000.0}},
                        from_mass);
        CHECK(sized.diameter / five.diameter == Approx(2.0).epsilon(1e-14));
    }

} // TEST_SUITE
