#include "rockshed/core/slab_pressure.hpp"

#include "model_fixtures.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace rockshed;
using doctest::Approx;

namespace {

core::FiniteCushionResult run_with_waveform(const core::ImpactModel& m) {
    core::FiniteCushionSettings s;
    s.keep_waveform = true;
    return core::finite_cushion(m, core::simulate_impact(m, test::adaptive()).summary, s);
}

// The force a row carries: 2D ∫ p dx over the whole line (p is even in x), 3D ∫ 2π r p dr,
// by the trapezoidal rule on a fine grid (the test's own, far past the spread).
double resultant(const core::SlabPressureHistory& h, std::size_t row, core::Dimension dim) {
    double sum = 0.0;
    for (std::size_t j = 1; j < h.radii.size(); ++j) {
        const double r0 = h.radii[j - 1], r1 = h.radii[j];
        const double f0 = dim == core::Dimension::Plane2D ? 2.0 * h.at(row, j - 1)
                                                          : 2.0 * units::pi * r0 * h.at(row, j - 1);
        const double f1 = dim == core::Dimension::Plane2D ? 2.0 * h.at(row, j)
                                                          : 2.0 * units::pi * r1 * h.at(row, j);
        sum += 0.5 * (f0 + f1) * (r1 - r0);
    }
    return sum;
}

} // namespace

TEST_SUITE("core/slab_pressure") {
    TEST_CASE("every row of p(r, t) carries that time's F_t (2D cap, 3D flat block)") {
        core::ImpactModel cap2d =
            test::paper_scene(core::BlockProfile::capped_cylinder(1.0, 0.8, 0.175));
        core::ImpactModel flat3d = test::paper_scene(core::BlockProfile::flat(1.25));
        flat3d.block.dimension = core::Dimension::Axisymmetric3D;
        flat3d.mass = 5000.0;
        flat3d.impact_velocity = 20.0;
        flat3d.thickness = 0.7;
        for (const core::ImpactModel& m : {cap2d, flat3d}) {
            const core::Dimension dim = m.block.dimension;
            CAPTURE(static_cast<int>(dim));
            const core::FiniteCushionConstants k = core::calibrated_finite_cushion_constants(dim);
            const core::FiniteCushionResult r = run_with_waveform(m);
            // The test's grid: 6 times the documented one's reach, 2000 points.
            std::vector<double> radii = core::slab_pressure_radii(m, k, 2000);
            for (double& x : radii)
                x *= 6.0;
            const core::SlabPressureHistory h = core::slab_pressure_history(m, k, r, radii, 5e-4);
            REQUIRE(h.times.size() > 10);
            REQUIRE(h.pressure.size() == h.times.size() * radii.size());
            const double peak = *std::max_element(h.force.begin(), h.force.end());
            CHECK(peak == Approx(r.peak_transmitted_force).epsilon(0.05)); // sampled at 0.5 ms
            int checked = 0;
            for (std::size_t i = 0; i < h.times.size(); ++i) {
                CHECK(std::is_sorted(h.times.begin(), h.times.begin() + static_cast<long>(i) + 1));
                if (h.force[i] < 0.01 * peak)
                    continue;
                CAPTURE(h.times[i]);
                CHECK(resultant(h, i, dim) == Approx(h.force[i]).epsilon(2e-3));
                ++checked;
            }
            CHECK(checked > 5);
            CHECK(std::none_of(h.bound.begin(), h.bound.end(), [](bool b) { return b; }));
        }
    }

    TEST_CASE("the pressure at the peak's time matches the run's own spread read-out") {
        core::ImpactModel m = test::paper_scene(core::BlockProfile::flat(1.0));
        const core::FiniteCushionConstants k =
            core::calibrated_finite_cushion_constants(m.block.dimension);
        const core::FiniteCushionResult r = run_with_waveform(m);
        // One time, the peak of F_t: the history's p(0) is the run's axis pressure there.
        const core::SlabPressureHistory h = core::slab_pressure_history(
            m, k, r, {0.0}, r.time_to_peak_transmitted > 0.0 ? r.time_to_peak_transmitted : 1e-4);
        std::size_t at = 0;
        for (std::size_t i = 0; i < h.times.size(); ++i)
            if (std::abs(h.times[i] - r.time_to_peak_transmitted) < 1e-12)
                at = i;
        CHECK(h.force[at] == Approx(r.peak_transmitted_force).epsilon(1e-6));
        CHECK(h.at(at, 0) == Approx(r.axis_pressure).epsilon(1e-6));
    }

    TEST_CASE("reaches_slab: the history ends with the bound, flagged, spread over h_c") {
        core::ImpactModel m =
            test::paper_scene(core::BlockProfile::capped_cylinder(1.0, 0.8, 0.175));
        m.mass = 8000.0;
        m.thickness = 0.1;
        const core::FiniteCushionConstants k =
            core::calibrated_finite_cushion_constants(m.block.dimension);
        const core::FiniteCushionResult r = run_with_waveform(m);
        REQUIRE(r.regime == core::CushionRegime::ReachesSlab);
        const core::SlabPressureHistory h =
            core::slab_pressure_history(m, k, r, core::slab_pressure_radii(m, k), 5e-4);
        REQUIRE(!h.bound.empty());
        CHECK(h.bound.back());
        CHECK(std::count(h.bound.begin(), h.bound.end(), true) == 1);
        CHECK(h.force.back() == r.peak_transmitted_force);
        for (double p : h.pressure)
            CHECK(std::isfinite(p));
    }

    TEST_CASE("refused: no waveform, a bad interval, bad radii") {
        core::ImpactModel m = test::paper_scene(core::BlockProfile::flat(1.0));
        const core::FiniteCushionConstants k =
            core::calibrated_finite_cushion_constants(m.block.dimension);
        const core::FiniteCushionResult without =
            core::finite_cushion(m, core::simulate_impact(m, test::adaptive()).summary);
        CHECK_THROWS_AS(core::slab_pressure_history(m, k, without, {0.0}, 5e-4), ParameterError);
        const core::FiniteCushionResult r = run_with_waveform(m);
        CHECK_THROWS_AS(core::slab_pressure_history(m, k, r, {0.0}, 0.0), ParameterError);
        CHECK_THROWS_AS(core::slab_pressure_history(m, k, r, {0.0}, std::nan("")), ParameterError);
        CHECK_THROWS_AS(core::slab_pressure_history(m, k, r, {0.5, 0.1}, 5e-4), ParameterError);
        CHECK_THROWS_AS(core::slab_pressure_history(m, k, r, {-0.1}, 5e-4), ParameterError);
        CHECK_THROWS_AS(core::slab_pressure_radii(m, k, 1), ParameterError);
    }
}
