#include "rockshed/dem/calibration.hpp"

#include "rockshed/core/error.hpp"

#include <doctest/doctest.h>

using namespace rockshed;
using namespace rockshed::dem;
using doctest::Approx;

TEST_SUITE("dem/calibration") {
    TEST_CASE("stress-velocity fit: exact line through the origin, and with an intercept") {
        const std::vector<double> v{2.0, 4.0, 8.0};
        std::vector<double> s;
        for (double x : v)
            s.push_back(2145.0 * 98.3 * x);
        const StressVelocityFit f = fit_stress_velocity(v, s);
        CHECK(f.slope_origin == Approx(2145.0 * 98.3));
        CHECK(f.rms_residual_origin == Approx(0.0).scale(1.0));
        CHECK(f.intercept == Approx(0.0).scale(1e3));
        CHECK(f.r_squared == Approx(1.0));
        const StressVelocityFit g = fit_stress_velocity(v, {10.0, 14.0, 22.0}); // 6 + 2 v
        CHECK(g.slope == Approx(2.0));
        CHECK(g.intercept == Approx(6.0));
        CHECK(g.slope_origin == Approx((20.0 + 56.0 + 176.0) / 84.0)); // Σvσ/Σv²
        CHECK_THROWS_AS(fit_stress_velocity({}, {}), ParameterError);
    }
}

#include "scene_fixtures.hpp"

TEST_SUITE("dem/calibration") {
    TEST_CASE("the k_n search recovers the k_n a small cushion's wave speed was measured with") {
        const Packing& pk = test::small_cushion();
        CalibrationScenes sc;
        sc.free_fall = test::small_scene(LoadingMode::FreeFall, 4.0);
        sc.free_fall.duration = 0.008; // the wave crosses T = 0.2 m in under 3 ms
        sc.free_fall_envelope = test::small_envelope();
        sc.loading = test::small_scene(LoadingMode::ConstantVelocity, 4.0);
        sc.loading_envelope = test::small_envelope();
        WorldSettings ws;
        ws.material = pk.params.material;
        const double kn0 = ws.material.normal_stiffness;
        const double resettle = 0.02;
        const double v0 =
            measure_wave_speed(kn0, WaveSpeedDefinition::Arrival, sc, pk, ws, resettle);
        REQUIRE(v0 > 0.0);
        // Start from half the stiffness; the first guess uses Vσ ∝ √k_n.
        WorldSettings start = ws;
        start.material.normal_stiffness = 0.5 * kn0;
        start.material.shear_stiffness = 0.5 * ws.material.shear_stiffness;
        StiffnessSearchSettings set;
        set.tolerance = 0.0025;
        set.resettle_time = resettle;
        set.max_iterations = 8;
        const StiffnessSearch s =
            find_stiffness_for_wave_speed(v0, WaveSpeedDefinition::Arrival, sc, pk, start, set);
        REQUIRE(s.converged);
        // |Δk/k| <= tol / β with the measured exponent β >= 0.3 (β = 1/2 for a lattice):
        // 0.25 % on Vσ is at most 0.83 % on k_n.
        CHECK(s.normal_stiffness == Approx(kn0).epsilon(0.0083));
        CHECK(s.shear_stiffness / s.normal_stiffness ==
              Approx(ws.material.shear_stiffness / kn0)); // fixed ratio
        MESSAGE("Vσ0 = ", v0, " m/s; iterations ", s.iterations.size(),
                ", k_n = ", s.normal_stiffness);
    }
}
