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
        for (double x : v) s.push_back(2145.0 * 98.3 * x);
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
