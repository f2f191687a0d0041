// The analytical model against closed forms (seed paper Sect. 5.1; docs/model.md).
#include "rockshed/core/error.hpp"
#include "rockshed/core/impact_model.hpp"

#include "model_fixtures.hpp"
#include "reference_data.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace rockshed::core;
using doctest::Approx;
using rockshed::ComputationError;
using rockshed::ParameterError;
using rockshed::test::adaptive;
using rockshed::test::paper_scene;
using rockshed::test::paper_scheme;

namespace {

// Golden-section maximum of f on [a, b].
double argmax(const std::function<double(double)>& f, double a, double b) {
    const double r = (std::sqrt(5.0) - 1) / 2;
    double c = b - r * (b - a), d = a + r * (b - a);
    for (int i = 0; i < 200 && b - a > 1e-15; ++i) {
        if (f(c) > f(d))
            b = d;
        else
            a = c;
        c = b - r * (b - a);
        d = a + r * (b - a);
    }
    return 0.5 * (a + b);
}

// t(S) = ∫0^S ds / v(s) by composite Simpson on a grid refined towards s = 0.
double time_to_reach(const ImpactModel& m, double S) {
    const int n = 20000; // even
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double s = S * i / n;
        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += w / velocity_without_gravity(m, s);
    }
    return sum * S / n / 3.0;
}

} // namespace

TEST_SUITE("core/impact_model") {

    TEST_CASE("flat base without gravity: F(t) = ρ Vσ A v0 exp(−ρ Vσ A t / M) to 1e-6") {
        const ImpactModel m = paper_scene(BlockProfile::flat(1.0), false);
        const auto r = simulate_impact(m, adaptive());
        const double c = m.density * m.wave_speed * 1.0;
        const double tau = m.mass / c;
        REQUIRE(r.waveform.size() > 10);
        for (const auto& w : r.waveform) {
            const double exact = c * m.impact_velocity * std::exp(-w.time / tau);
            CHECK(w.force == Approx(exact).epsilon(1e-6));
            CHECK(w.penetration ==
                  Approx(m.impact_velocity * tau * (1 - std::exp(-w.time / tau))).epsilon(1e-6));
        }
        CHECK(r.summary.peak_force == Approx(c * m.impact_velocity).epsilon(1e-12));
        CHECK(r.summary.time_to_peak == 0.0);
        // The first wave ends when F falls to 1 % of its peak: t = τ ln 100.
        CHECK(r.summary.first_wave_duration == Approx(tau * std::log(100.0)).epsilon(1e-9));
        CHECK(r.summary.first_wave_complete);
    }

    TEST_CASE("flat base with gravity: v = v_c + (v0 − v_c) e^{−t/τ}") {
        const ImpactModel m = paper_scene(BlockProfile::flat(1.0), true);
        const auto r = simulate_impact(m, adaptive());
        const double tau = m.time_constant(), vc = m.creep_velocity();
        CHECK(vc == Approx(m.g * tau));
        for (const auto& w : r.waveform)
            CHECK(w.velocity ==
                  Approx(vc + (m.impact_velocity - vc) * std::exp(-w.time / tau)).epsilon(1e-9));
    }

    TEST_CASE("a cap without gravity follows the exact v(S) = v0 − ρ Vσ Vd(S)/M") {
        for (const auto dim : {Dimension::Plane2D, Dimension::Axisymmetric3D}) {
            ImpactModel m = paper_scene(BlockProfile::capped_cylinder(1.0, 0.8, 0.175), false);
            m.block.dimension = dim;
            if (dim == Dimension::Axisymmetric3D)
                m.mass = 2000.0 / 1.27;                         // similar time scale
            const auto r = simulate_impact(m, adaptive(1e-12)); // global error ~ 50 rtol
            // Velocity error measured against the impact velocity (v itself tends to 0).
            for (const auto& w : r.waveform)
                CHECK(std::abs(w.velocity - velocity_without_gravity(m, w.penetration)) <
                      1e-8 * m.impact_velocity);
            // The peak of F(S) = ρ Vσ v(S) A'(S), found independently by golden section
            // inside the cap, or on its upper edge (right limit: the shoulder step).
            const double c = m.density * m.wave_speed;
            auto force_of_S = [&](double S) {
                return c * velocity_without_gravity(m, S) * m.block.at(S).projected_area;
            };
            double S_peak = argmax(force_of_S, 0.0, 0.175);
            if (force_of_S(0.175) > force_of_S(S_peak))
                S_peak = 0.175;
            CAPTURE(dim == Dimension::Plane2D);
            CHECK(r.summary.peak_force == Approx(force_of_S(S_peak)).epsilon(1e-9));
            CHECK(r.summary.penetration_at_peak == Approx(S_peak).epsilon(1e-5));
            CHECK(r.summary.time_to_peak == Approx(time_to_reach(m, S_peak)).epsilon(1e-5));
        }
    }

    TEST_CASE("impulse balance over the first wave: ∫F dt = M (v0 − v_end) + M g t_end") {
        for (auto profile :
             {BlockProfile::capped_cylinder(1.0, 0.8, 0.175), BlockProfile::hemisphere(1.0),
              BlockProfile::flat(1.0, 0.025), BlockProfile::cone(1.0, 1.5)}) {
            const ImpactModel m = paper_scene(profile, true);
            const auto s = simulate_impact(m, adaptive()).summary;
            const double balance = m.mass * (m.impact_velocity - s.velocity_at_end) +
                                   m.mass * m.g * s.first_wave_duration;
            CHECK(s.impulse == Approx(balance).epsilon(1e-9));
            CHECK(s.first_wave_complete);
            // End of the wave: F − Mg fell to 1 % of its peak excess.
            const double end_force = m.density * m.wave_speed * s.velocity_at_end *
                                     m.block.at(s.penetration_at_end).projected_area;
            CHECK(end_force - m.mass * m.g ==
                  Approx(0.01 * (s.peak_force - m.mass * m.g)).epsilon(1e-6));
        }
    }

    TEST_CASE("the paper scheme: 2000 steps of 0.05 ms, first order in dt") {
        const ImpactModel m = paper_scene(BlockProfile::flat(1.0), false);
        const auto r = simulate_impact(m, paper_scheme());
        CHECK(r.summary.steps == 2000);
        REQUIRE(r.waveform.size() == 2001);
        CHECK(r.waveform.back().time == Approx(0.1));
        // Step 1 by hand (Fig. 10): v(1) = I(0)/M = v0, S(1) = v0 δt, F(1) = ρ Vσ v0 A'.
        CHECK(r.waveform[1].penetration == Approx(28.0 * 5e-5));
        CHECK(r.waveform[1].force == Approx(2145.0 * 98.3 * 28.0));
        // Step 2: I(1) = M v0 − F(1) δt.
        CHECK(r.waveform[2].velocity == Approx(28.0 - 2145.0 * 98.3 * 28.0 * 5e-5 / 2000.0));
        // Order: error of S at t = 20 ms against the closed form, halving dt.
        const double tau = m.time_constant();
        const double t = 0.02;
        const double exact = m.impact_velocity * tau * (1 - std::exp(-t / tau));
        auto error = [&](double dt) {
            const auto w = simulate_impact(m, paper_scheme(dt, t)).waveform;
            return std::abs(w.back().penetration - exact);
        };
        const double e1 = error(2e-4), e2 = error(1e-4), e3 = error(5e-5);
        CHECK(std::log2(e1 / e2) == Approx(1.0).epsilon(0.05));
        CHECK(std::log2(e2 / e3) == Approx(1.0).epsilon(0.05));
    }

    TEST_CASE("hard case: 1 kg on a 1 m flat base with Vσ = 400 m/s") {
        ImpactModel m = paper_scene(BlockProfile::flat(1.0), true);
        m.mass = 1.0;
        m.wave_speed = 400.0;
        // τ = M/(ρ Vσ A') = 1.2 µs, far below the paper's δt = 50 µs: refused, with the limit.
        CHECK_THROWS_WITH_AS(simulate_impact(m, paper_scheme()),
                             doctest::Contains("stability limit M/(ρ Vσ A'max) = 0.001166 ms"),
                             ComputationError);
        const auto r = simulate_impact(m, adaptive());
        CHECK(r.summary.peak_force == Approx(2145.0 * 400.0 * 28.0));
        for (const auto& w : r.waveform) {
            CHECK(std::isfinite(w.force));
            CHECK(w.velocity >= 0.0);
        }
        // A δt just below the limit runs (monotone) but warns about its accuracy.
        auto s = paper_scheme(0.9 * paper_scheme_step_limit(m), 1e-4);
        const auto p = simulate_impact(m, s);
        CHECK(!p.summary.warnings.empty());
    }

    TEST_CASE("hard case: the paper scheme past its limit on a cap is refused, not printed") {
        ImpactModel m = paper_scene(BlockProfile::capped_cylinder(1.0, 0.8, 0.175), true);
        m.mass = 5.0;
        CHECK_THROWS_AS(simulate_impact(m, paper_scheme()), ComputationError);
    }

    TEST_CASE("hard case: waveforms past the bound of samples are refused before they are made") {
        const ImpactModel m = paper_scene(BlockProfile::capped_cylinder(1.0, 0.8, 0.175));
        // The paper scheme: one sample per step, duration / dt known before running.
        try {
            rockshed::core::simulate_impact(m, paper_scheme(5e-5, 1e4));
            FAIL("a paper scheme of 2e8 steps ran");
        } catch (const ParameterError& e) {
            CHECK(e.key() == "duration");
            CHECK(std::string(e.what()).find("2e+08 samples") != std::string::npos);
        }
        CHECK_THROWS_AS(rockshed::core::validate_settings(paper_scheme(5e-5, 1e306)),
                        ParameterError);
        CHECK_NOTHROW(rockshed::core::validate_settings(paper_scheme(5e-5, 0.1)));
        // The adaptive integrator: output_interval over a given duration, or over the first
        // wave found while running (its length is not known before).
        SolverSettings s = adaptive();
        s.output_interval = 1e-9;
        s.duration = 1.0;
        CHECK_THROWS_AS(rockshed::core::validate_settings(s), ParameterError);
        s.duration = 0.0;
        try {
            rockshed::core::simulate_impact(m, s);
            FAIL("a waveform of 5e7 samples was made");
        } catch (const ParameterError& e) {
            CHECK(e.key() == "output_interval");
        }
        s.output_interval = 1e-5; // ~5000 samples: fine
        CHECK(rockshed::core::simulate_impact(m, s).waveform.size() < max_waveform_samples);
    }

    TEST_CASE("hard case: v0 = 0 — the block settles, no impact wave") {
        for (auto profile :
             {BlockProfile::flat(1.0), BlockProfile::capped_cylinder(1.0, 0.8, 0.175)}) {
            ImpactModel m = paper_scene(profile, true);
            m.impact_velocity = 0.0;
            const auto r = simulate_impact(m, adaptive());
            // A flat base creeps up to the weight; a cap's growing area can overshoot it a little.
            if (profile.kinks().empty())
                CHECK(r.summary.peak_force <= m.mass * m.g * (1 + 1e-9));
            CHECK(r.summary.peak_force >= 0.98 * m.mass * m.g);
            CHECK(r.summary.first_wave_complete);
            bool warned = false;
            for (const auto& w : r.summary.warnings)
                warned |= w.find("no impact wave") != std::string::npos;
            CHECK(warned);
            for (const auto& w : r.waveform)
                CHECK(std::isfinite(w.force));
        }
        ImpactModel still = paper_scene(BlockProfile::flat(1.0), false);
        still.impact_velocity = 0.0;
        CHECK(simulate_impact(still, adaptive()).summary.peak_force == 0.0);
    }

    TEST_CASE("hard case: v0 = 100 m/s and a sharp cone stay finite and exact") {
        ImpactModel fast = paper_scene(BlockProfile::capped_cylinder(1.0, 0.8, 0.175), true);
        fast.impact_velocity = 100.0;
        const auto sf = simulate_impact(fast, adaptive()).summary;
        CHECK(sf.impulse == Approx(fast.mass * (100.0 - sf.velocity_at_end) +
                                   fast.mass * fast.g * sf.first_wave_duration)
                                .epsilon(1e-9));
        ImpactModel cone =
            paper_scene(BlockProfile::cone(1.0, rockshed::units::deg_to_rad(5.0)), false);
        const auto rc = simulate_impact(cone, adaptive());
        for (const auto& w : rc.waveform)
            CHECK(w.velocity ==
                  Approx(velocity_without_gravity(cone, w.penetration)).epsilon(1e-8));
        CHECK(rc.summary.first_wave_complete);
    }

    TEST_CASE("hard case: a block much wider than the cushion is thick") {
        ImpactModel m = paper_scene(BlockProfile::flat(20.0), true);
        m.thickness = 0.3;
        const auto r = simulate_impact(m, adaptive());
        CHECK(r.summary.penetration_at_end < 0.3);
        CHECK(r.summary.peak_force == Approx(2145.0 * 98.3 * 28.0 * 20.0));
        ImpactModel deep = paper_scene(BlockProfile::cone(0.5, 0.5), true);
        deep.thickness = 0.3;
        const auto d = simulate_impact(deep, adaptive()).summary;
        bool warned = false;
        for (const auto& w : d.warnings)
            warned |= w.find("reaches the cushion thickness") != std::string::npos;
        CHECK(warned);
    }

    TEST_CASE("end criterion on the velocity: v − v_c falls to end_fraction of v0 − v_c") {
        // Flat base: F − M g and v − v_c decay together, so both criteria end at the same time.
        const ImpactModel flat = paper_scene(BlockProfile::flat(1.0), true);
        auto by_velocity = adaptive();
        by_velocity.end_criterion = EndCriterion::Velocity;
        CHECK(simulate_impact(flat, by_velocity).summary.first_wave_duration ==
              Approx(simulate_impact(flat, adaptive()).summary.first_wave_duration).epsilon(1e-9));
        // A cap narrower than the block: the end condition holds exactly for each criterion.
        ImpactModel cap = paper_scene(BlockProfile::capped_cylinder(1.0, 0.65, 0.175), true);
        cap.block.dimension = Dimension::Axisymmetric3D;
        cap.impact_velocity = 6.26;
        cap.density = 1600.0;
        cap.wave_speed = 154.0;
        const auto sv = simulate_impact(cap, by_velocity).summary;
        const double vc = cap.creep_velocity();
        CHECK(sv.velocity_at_end - vc == Approx(0.01 * (cap.impact_velocity - vc)).epsilon(1e-6));
        CHECK(sv.impulse == Approx(cap.mass * (cap.impact_velocity - sv.velocity_at_end) +
                                   cap.mass * cap.g * sv.first_wave_duration)
                                .epsilon(1e-9));
    }

    TEST_CASE("invalid inputs name the key") {
        ImpactModel m = paper_scene(BlockProfile::flat(1.0));
        m.mass = -1.0;
        CHECK_THROWS_WITH_AS(simulate_impact(m, adaptive()), "must be > 0 kg (got -1)",
                             ParameterError);
        m.mass = 1.0;
        m.wave_speed = 0.0;
        CHECK_THROWS_AS(simulate_impact(m, adaptive()), ParameterError);
        m.wave_speed = 100.0;
        auto s = adaptive();
        s.end_fraction = 1.5;
        CHECK_THROWS_WITH_AS(simulate_impact(m, s), "must be in (0, 1) (got 1.5)", ParameterError);
    }

    TEST_CASE("reference data: the gravity-free model's closed form "
              "(tests/data/gravity_free_model.csv)") {
        const auto rows = rockshed::test::read_reference("tests/data/gravity_free_model.csv");
        CHECK(rows.size() == 12);
        for (const auto& row : rows) {
            CAPTURE(row.where());
            CAPTURE(row.text("case"));
            ImpactModel m;
            m.block.dimension =
                row.text("dimension") == "3d" ? Dimension::Axisymmetric3D : Dimension::Plane2D;
            const std::string shape = row.text("shape");
            const double d = row.number("diameter_m");
            if (shape == "flat")
                m.block.profile = BlockProfile::flat(
                    d, row.has("edge_radius_m") ? row.number("edge_radius_m") : 0.0);
            else if (shape == "cap")
                m.block.profile = BlockProfile::capped_cylinder(d, row.number("cap_radius_m"),
                                                                row.number("cap_height_m"));
            else if (shape == "hemisphere")
                m.block.profile = BlockProfile::hemisphere(d);
            else if (shape == "cone")
                m.block.profile =
                    BlockProfile::cone(d, row.number("apex_angle_deg") * std::acos(-1.0) / 180.0);
            else
                FAIL("unknown shape " << shape);
            m.mass = row.number("mass_kg");
            m.impact_velocity = row.number("velocity_m_s");
            m.density = row.number("density_kg_m3");
            m.wave_speed = row.number("wave_speed_m_s");
            m.gravity = false;
            const ImpactResult r = simulate_impact(m, adaptive());
            CHECK(r.summary.first_wave_complete);
            if (row.has("expected_peak_force_N")) {
                CHECK(r.summary.peak_force ==
                      Approx(row.number("expected_peak_force_N")).epsilon(row.number("peak_rtol")));
                CHECK(r.summary.time_to_peak == 0.0);
            }
            // v(S) = v0 − ρ Vσ Vd(S)/M at every output sample, Vd from the geometry.
            const double tol = row.number("velocity_rtol") * m.impact_velocity;
            double worst = 0.0;
            for (const auto& w : r.waveform) {
                const double vd = m.block.at(w.penetration).displaced_volume;
                const double v = m.impact_velocity - m.density * m.wave_speed * vd / m.mass;
                worst = std::max(worst, std::abs(w.velocity - v));
            }
            CAPTURE(worst);
            CHECK(worst <= tol);
        }
    }

} // TEST_SUITE
