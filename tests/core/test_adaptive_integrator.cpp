// The adaptive integrator of the analytical model: its tolerance, the closed form on
// constant-area segments, the uniform resampling (seed paper Sect. 5.1; docs/model.md).
#include "rockshed/core/error.hpp"
#include "rockshed/core/impact_model.hpp"

#include "model_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <utility>
#include <vector>

using namespace rockshed::core;
using doctest::Approx;
using rockshed::test::adaptive;
using rockshed::test::paper_scene;

TEST_SUITE("core/adaptive_integrator") {

    TEST_CASE("the adaptive integrator converges with its tolerance") {
        const ImpactModel m = paper_scene(BlockProfile::capped_cylinder(1.0, 0.8, 0.175), true);
        const auto fine = simulate_impact(m, adaptive(1e-13)).summary;
        const auto loose = simulate_impact(m, adaptive(1e-6)).summary;
        CHECK(loose.peak_force == Approx(fine.peak_force).epsilon(1e-5));
        CHECK(loose.first_wave_duration == Approx(fine.first_wave_duration).epsilon(1e-5));
        CHECK(loose.steps < fine.steps);
    }

    TEST_CASE("events located to a tolerance: within it of round-off, the notes optional") {
        // The cap crosses its kink into the wall (a heavy block), the flat rounded edge too.
        for (const BlockProfile& profile :
             {BlockProfile::capped_cylinder(1.0, 0.8, 0.175), BlockProfile::flat(1.0, 0.025)}) {
            ImpactModel m = paper_scene(profile, true);
            m.mass = 8000.0;
            SolverSettings exact = adaptive(1e-6), loose = adaptive(1e-6);
            loose.event_tolerance = 1e-6;
            loose.notes = false;
            const ImpactSummary x = simulate_impact(m, exact).summary;
            const ImpactSummary y = simulate_impact(m, loose).summary;
            CHECK(y.notes.empty());
            CHECK_FALSE(x.notes.empty());
            CHECK(y.warnings == x.warnings);
            CHECK(y.peak_force == Approx(x.peak_force).epsilon(1e-9));
            CHECK(y.time_to_peak == Approx(x.time_to_peak).epsilon(1e-6));
            CHECK(y.first_wave_duration == Approx(x.first_wave_duration).epsilon(1e-6));
            CHECK(y.penetration_at_end == Approx(x.penetration_at_end).epsilon(1e-6));
        }
        SolverSettings bad = adaptive();
        bad.event_tolerance = 0.1;
        CHECK_THROWS_AS(validate_settings(bad), rockshed::ParameterError);
    }

    TEST_CASE("a vertical part of a user profile is crossed in closed form") {
        // Flat bottom r = 0.2, vertical sides up to 0.05 m, then a chamfer to r = 0.5 at 0.1 m.
        ImpactModel m =
            paper_scene(BlockProfile::polyline({{0.2, 0.0}, {0.2, 0.05}, {0.5, 0.1}}), false);
        const auto r = simulate_impact(m, adaptive());
        CHECK(r.summary.first_wave_complete);
        CHECK(r.summary.penetration_at_end > 0.1); // through both kinks (2000 kg/m at 28 m/s)
        for (const auto& w : r.waveform)
            CHECK(std::abs(w.velocity - velocity_without_gravity(m, w.penetration)) <
                  1e-8 * m.impact_velocity);
    }

    TEST_CASE("uniform output sampling interpolates the adaptive steps") {
        const ImpactModel m = paper_scene(BlockProfile::capped_cylinder(1.0, 0.8, 0.175), false);
        auto s = adaptive();
        s.output_interval = 1e-4;
        const auto r = simulate_impact(m, s);
        REQUIRE(r.waveform.size() > 100);
        CHECK(r.waveform[1].time == Approx(1e-4));
        for (const auto& w : r.waveform)
            CHECK(w.velocity == Approx(velocity_without_gravity(m, w.penetration)).epsilon(1e-5));
    }

    TEST_CASE("without the waveform: the same summary, bit for bit, and no samples") {
        // Shapes with curved parts, kinks, a flat wall crossed in closed form, a user polyline;
        // 2D and 3D; with and without gravity; the end criterion's two forms.
        const std::vector<BlockProfile> profiles = {
            BlockProfile::capped_cylinder(1.0, 0.8, 0.175), BlockProfile::flat(1.0, 0.025),
            BlockProfile::flat(1.0), BlockProfile::polyline({{0.2, 0.0}, {0.2, 0.05}, {0.5, 0.1}})};
        int compared = 0;
        for (const BlockProfile& profile : profiles)
            for (const Dimension dim : {Dimension::Plane2D, Dimension::Axisymmetric3D})
                for (const bool gravity : {false, true})
                    for (const EndCriterion end : {EndCriterion::Force, EndCriterion::Velocity}) {
                        ImpactModel m = paper_scene(profile, gravity);
                        m.block.dimension = dim;
                        SolverSettings full = adaptive(), summary = adaptive();
                        full.end_criterion = summary.end_criterion = end;
                        summary.keep_waveform = false;
                        const ImpactResult a = simulate_impact(m, full);
                        const ImpactResult b = simulate_impact(m, summary);
                        CAPTURE(compared);
                        CHECK(b.waveform.empty());
                        CHECK_FALSE(a.waveform.empty());
                        const ImpactSummary &x = a.summary, &y = b.summary;
                        CHECK(y.peak_force == x.peak_force);
                        CHECK(y.time_to_peak == x.time_to_peak);
                        CHECK(y.penetration_at_peak == x.penetration_at_peak);
                        CHECK(y.projected_area_at_peak == x.projected_area_at_peak);
                        CHECK(y.first_wave_duration == x.first_wave_duration);
                        CHECK(y.impulse == x.impulse);
                        CHECK(y.penetration_at_end == x.penetration_at_end);
                        CHECK(y.velocity_at_end == x.velocity_at_end);
                        CHECK(y.steps == x.steps);
                        CHECK(y.warnings == x.warnings);
                        CHECK(y.notes == x.notes);
                        ++compared;
                    }
        CHECK(compared == 32);
    }

    TEST_CASE("events on the dense output to a tolerance: within 1e-9 of round-off") {
        // Every event: kinks (the cap, the rounded edge, the polyline), peaks inside a step
        // and on a kink, the end by force and by velocity, and no impact wave (a slow block);
        // 2D and 3D, with gravity (the Monte Carlo's rtol 1e-6 and event tolerance 1e-6).
        const std::vector<BlockProfile> profiles = {
            BlockProfile::capped_cylinder(1.0, 0.8, 0.175), BlockProfile::flat(1.0, 0.025),
            BlockProfile::polyline({{0.2, 0.0}, {0.2, 0.05}, {0.5, 0.1}}),
            BlockProfile::hemisphere(1.0)};
        int compared = 0;
        for (const BlockProfile& profile : profiles)
            for (const Dimension dim : {Dimension::Plane2D, Dimension::Axisymmetric3D})
                for (const double mass : {2000.0, 8000.0})
                    for (const double v0 : {28.0, 1e-3})
                        for (const EndCriterion end :
                             {EndCriterion::Force, EndCriterion::Velocity}) {
                            ImpactModel m = paper_scene(profile, true);
                            m.block.dimension = dim;
                            m.mass = mass;
                            m.impact_velocity = v0;
                            SolverSettings exact = adaptive(1e-6), dense = adaptive(1e-6);
                            exact.end_criterion = dense.end_criterion = end;
                            dense.event_tolerance = 1e-6;
                            const ImpactSummary x = simulate_impact(m, exact).summary;
                            const ImpactSummary y = simulate_impact(m, dense).summary;
                            CAPTURE(compared);
                            CHECK(y.first_wave_complete == x.first_wave_complete);
                            CHECK(y.warnings == x.warnings);
                            for (const auto& [a, b] :
                                 {std::pair{y.peak_force, x.peak_force},
                                  {y.time_to_peak, x.time_to_peak},
                                  {y.penetration_at_peak, x.penetration_at_peak},
                                  {y.first_wave_duration, x.first_wave_duration},
                                  {y.impulse, x.impulse},
                                  {y.penetration_at_end, x.penetration_at_end},
                                  {y.velocity_at_end, x.velocity_at_end}})
                                CHECK(std::abs(a - b) <= 1e-9 * std::abs(b));
                            ++compared;
                        }
        CHECK(compared == 64);
    }

} // TEST_SUITE
