// The wave column's shared parts (src/core/wave_column.hpp, private to rockshed::core):
// the travel kernel's recurrence and look-ups, the block's relaxation weight and the
// inline share of the returning wave, each against its reference form.
#include "../../src/core/wave_column.hpp"

#include "rockshed/core/transmitted_force.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <vector>

namespace core = rockshed::core;
namespace wd = rockshed::core::wave_detail;

TEST_SUITE("core/wave_column") {
    TEST_CASE("relaxation weight: (1 - e^-x)/x within a few ulps, series and closed form") {
        for (const double x : {1e-12, 1e-6, 1e-3, 0.01, 0.03, 0.05, 0.0999, 0.1, 0.2, 3.0}) {
            const double exact = -std::expm1(-x) / x; // the closed form
            CHECK(std::abs(wd::relaxation_weight(x) - exact) <= 4e-16 * exact);
        }
    }

    TEST_CASE("travel kernel: the stages follow the first-order-hold recurrence exactly") {
        // Reference: each stage k keeps its own previous input, y_n = e y_{n-1} +
        // (1 - h) u_n + (h - e) u_{n-1}, e = exp(-dt/theta), h = (theta/dt)(1 - e).
        const double delay = 0.0, theta = 1.3e-3, dt = 2.0e-4;
        wd::TravelKernel kernel(delay, theta, dt, 64);
        const double e = std::exp(-dt / theta);
        const double h = -std::expm1(-dt / theta) * theta / dt;
        std::array<double, wd::lag_stages> y{}, u_prev{};
        for (int n = 0; n < 60; ++n) {
            const double input = n < 20 ? 1.0e5 * std::sin(0.3 * n) * std::sin(0.3 * n) : 0.0;
            kernel.push(input);
            double u = input, out = 0.0;
            if (n == 0) {
                u_prev[0] = input; // at rest before the first sample
            } else {
                for (int k = 0; k < wd::lag_stages; ++k) {
                    const double yk = e * y[k] + (1.0 - h) * u + (h - e) * u_prev[k];
                    u_prev[k] = u;
                    y[k] = yk;
                    u = yk;
                }
                out = u;
            }
            CHECK(kernel.delayed(static_cast<double>(n)) == out); // no delay: sample n itself
        }
    }

    TEST_CASE("travel kernel: one tap serves kernels fed in lockstep") {
        const double delay = 3.1e-4, theta = 1.0e-4, dt = 1.0e-4;
        wd::TravelKernel a(delay, theta, dt, 64), b(delay, theta, dt, 64);
        for (int n = 0; n < 40; ++n) {
            a.push(1.0 + n), b.push(50.0 - n);
            for (const double pos : {-1.0, 0.0, 2.5, 3.1, n + 0.5, n + 3.0, n + 7.9}) {
                const wd::TravelKernel::Tap t = a.tap(pos, a.delay_steps());
                CHECK(a.at(t) == a.delayed(pos));
                CHECK(b.at(t) == b.delayed(pos));
            }
        }
        CHECK(a.delayed(0.0) == 0.0); // before the input began (delay 3.1 steps)
    }

    TEST_CASE("step position: the same value as the unsigned index") {
        for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{12345},
                                    std::size_t{2000000}, std::size_t{1} << 52})
            CHECK(wd::step_position(n) == static_cast<double>(n));
    }

    TEST_CASE("return share: the inline look-up is returning_share, bit for bit") {
        for (const core::Dimension dim :
             {core::Dimension::Plane2D, core::Dimension::Axisymmetric3D}) {
            const wd::ReturnShare share(dim);
            for (const double b : {-1.0, 0.0, 0.013, 0.4, 1.7})
                for (const double s : {-1.0, 0.0, 0.05, 0.31, 2.0, 40.0})
                    CHECK(share(b, s) == core::returning_share(b, s, dim));
            CHECK(share.of(30.0) == core::returning_share(30.0, 1.0, dim)); // past the table
        }
    }
}
