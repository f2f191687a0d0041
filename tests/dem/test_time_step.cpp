#include "rockshed/dem/time_step.hpp"

#include "error_key.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/dem/world.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rockshed::dem;
using doctest::Approx;
using rockshed::units::pi;

TEST_SUITE("dem/time_step") {
    TEST_CASE("a single disc: m_n = m, m_t = m/3, the normal spring sets the limit") {
        // I = m r²/2 about the centre, ρ = 0, rim r: 1/m_t = 1/m + r²/(m r²/2) = 3/m.
        const double r = 0.01, m = 2650.0 * pi * r * r;
        BodyDef disc;
        disc.discs = {{0.3, 0.2, r}};
        const ContactMass cm = contact_mass(disc);
        CHECK(cm.normal == Approx(m).epsilon(1e-12));
        CHECK(cm.shear == Approx(m / 3.0).epsilon(1e-12));
        // ω² = max(k_n/(m/2), k_s/(m/6)) = max(4e7, 3e7)/m; h = 1: (2/ω)(√2 − 1).
        const ContactMaterial table1;
        const double omega = std::sqrt(2.0 * 2e7 / m);
        CHECK(critical_time_step(table1, cm) ==
              Approx(2.0 / omega * (std::sqrt(2.0) - 1.0)).epsilon(1e-12));
        // Undamped: the classical 2/ω.
        ContactMaterial undamped;
        undamped.normal_damping_ratio = undamped.shear_damping_ratio = 0.0;
        CHECK(critical_time_step(undamped, cm) == Approx(2.0 / omega).epsilon(1e-12));
    }

    TEST_CASE("Table 1's lightest clump (d = 0.02 m): m_n = 11 m / 19, 1.575e-4 s") {
        // Three discs of d on a triangle of side d: I = m (r²/2 + d²/3), ρ² = d²/3, so
        // ρ²/I = 8/(11 m) and m_n = m / (1 + 8/11) = 11 m / 19.
        const double d = 0.02, m = 3.0 * 2650.0 * pi * 0.25 * d * d;
        const ContactMass cm = contact_mass(make_clump(0.0, 0.0, d, 0.4, 2650.0));
        CHECK(cm.normal == Approx(11.0 * m / 19.0).epsilon(1e-12));
        const double omega = std::sqrt(2e7 / (0.5 * cm.normal));
        const double critical = 2.0 / omega * (std::sqrt(2.0) - 1.0);
        CHECK(critical_time_step(ContactMaterial{}, cm) == Approx(critical).epsilon(1e-12));
        CHECK(critical == Approx(1.575e-4).epsilon(1e-3)); // docs/dem.md "Time step"
        CHECK(stable_time_step(ContactMaterial{}, cm, 0.5) ==
              Approx(0.5 * critical).epsilon(1e-12));
    }

    TEST_CASE("the world's limit is the free function's for its stiffest body, bit for bit") {
        World w;
        w.add_body(make_clump(0.0, 0.0, 0.03, 0.0, 2650.0));
        w.add_body(make_clump(1.0, 0.0, 0.02, 1.0, 2650.0)); // the lighter one
        BodyDef fixed;
        fixed.discs = {{0.5, -1.0, 0.001}}; // a tiny fixed disc does not count
        fixed.motion = Motion::Fixed;
        w.add_body(fixed);
        const ContactMass light = contact_mass(make_clump(1.0, 0.0, 0.02, 1.0, 2650.0));
        CHECK(w.critical_time_step() == critical_time_step(ContactMaterial{}, light));
        CHECK(w.stable_time_step() == 0.5 * critical_time_step(ContactMaterial{}, light));
        CHECK(std::isinf(World{}.critical_time_step())); // no free body: no limit
    }

    TEST_CASE("the dashpots of a pair of equal bodies: c = 2 h √(m/2 · k)") {
        ContactMaterial mat;
        mat.normal_damping_ratio = 0.5;
        const ContactCoefficients c = pair_coefficients(mat, 2.5);
        CHECK(c.cn == Approx(2.0 * 0.5 * std::sqrt(1.25 * 2e7)).epsilon(1e-12));
        CHECK(c.cs == Approx(2.0 * 1.0 * std::sqrt(1.25 * 5e6)).epsilon(1e-12));
        CHECK(c.kn == 2e7);
        CHECK(c.mu == mat.friction_coefficient);
    }

    TEST_CASE("bad input is refused with the key named") {
        const ContactMass cm = contact_mass(make_clump(0.0, 0.0, 0.02, 0.0, 2650.0));
        CHECK_THROWS_WITH_AS(stable_time_step(ContactMaterial{}, cm, 1.5),
                             "must be in (0, 1], got 1.5", rockshed::ParameterError);
        CHECK(rockshed::test::error_key([&] { stable_time_step(ContactMaterial{}, cm, 1.5); }) ==
              "time_step_safety");
        ContactMaterial bad;
        bad.normal_stiffness = 0.0;
        CHECK_THROWS_WITH_AS(critical_time_step(bad, cm), doctest::Contains("must be > 0 N/m"),
                             rockshed::ParameterError);
        CHECK(rockshed::test::error_key([&] { critical_time_step(bad, cm); }) ==
              "normal_stiffness");
        CHECK_THROWS_WITH_AS(contact_mass(0.0, 1.0, 0.0, 0.01),
                             doctest::Contains("a body needs a mass and an inertia > 0"),
                             rockshed::ParameterError);
        CHECK(rockshed::test::error_key([] { contact_mass(0.0, 1.0, 0.0, 0.01); }) == "mass");
        CHECK_THROWS_AS(pair_coefficients(ContactMaterial{}, -1.0), rockshed::ParameterError);
    }
}
