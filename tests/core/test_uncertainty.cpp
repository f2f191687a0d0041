// The Monte Carlo run: the model's closed form (flat block without gravity) carried
// through it, determinism across thread counts, the slab models of every sample, the
// errors naming a sample, the probabilities of the penetration (src/core/uncertainty.cpp).
#include "rockshed/core/error.hpp"
#include "rockshed/core/uncertainty.hpp"

#include "uncertainty_fixtures.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

using namespace rockshed::core;
using namespace rockshed::test;
using doctest::Approx;
using rockshed::ComputationError;
using rockshed::ParameterError;

TEST_SUITE("core/uncertainty") {
    TEST_CASE("the flat block without gravity follows the closed form (deterministic run)") {
        const ImpactModel m = flat_without_gravity();
        const auto r = simulate_impact(m, SolverSettings{});
        const double k = m.density * m.wave_speed * 1.0; // ρ Vσ D
        CHECK(r.summary.peak_force == Approx(k * 28.0).epsilon(1e-12));
        CHECK(r.summary.penetration_at_end == Approx(0.99 * m.mass * 28.0 / k).epsilon(1e-8));
    }

    TEST_CASE(
        "Monte Carlo: a normal velocity gives a normal peak force and penetration (closed form)") {
        const ImpactModel m = flat_without_gravity();
        UncertaintyModel u;
        u.inputs.push_back({StudyParameter::Velocity, Distribution::normal(28.0, 1.5)});
        MonteCarloSettings s;
        s.samples = 20000;
        s.seed = 2026;
        s.keep_samples = true;
        const auto r = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        const double k = m.density * m.wave_speed;
        const double nd = static_cast<double>(s.samples);
        const Distribution force = Distribution::normal(k * 28.0, k * 1.5);
        const Distribution pen =
            Distribution::normal(0.99 * m.mass * 28.0 / k, 0.99 * m.mass * 1.5 / k);
        CHECK(std::fabs(r.peak_force.mean - force.mean()) < 4.0 * force.stddev() / std::sqrt(nd));
        CHECK(std::fabs(r.peak_force.stddev - force.stddev()) <
              4.0 * r.peak_force.stddev_standard_error);
        CHECK(std::fabs(r.penetration.mean - pen.mean()) < 4.0 * pen.stddev() / std::sqrt(nd));
        std::vector<double> f, p;
        for (const auto& o : r.outputs) {
            f.push_back(o.peak_force);
            p.push_back(o.penetration);
        }
        for (std::size_t q = 0; q < s.probabilities.size(); ++q) {
            const double pr = s.probabilities[q];
            CAPTURE(pr);
            CHECK(std::fabs(fraction_below(f, force.quantile(pr)) - pr) <
                  cdf_tolerance(pr, s.samples));
            CHECK(std::fabs(fraction_below(p, pen.quantile(pr)) - pr) <
                  cdf_tolerance(pr, s.samples));
            // The reported interval is consistent with the estimate.
            CHECK(r.peak_force.quantiles[q].low <= r.peak_force.quantiles[q].value);
            CHECK(r.peak_force.quantiles[q].value <= r.peak_force.quantiles[q].high);
        }
        CHECK(r.rejected_draws == 0);
        CHECK(r.incomplete_waves == 0);
    }

    TEST_CASE(
        "Monte Carlo: a lognormal mass gives a lognormal penetration and a fixed peak force") {
        const ImpactModel m = flat_without_gravity();
        UncertaintyModel u;
        u.inputs.push_back({StudyParameter::Mass, Distribution::lognormal(2000.0, 400.0)});
        MonteCarloSettings s;
        s.samples = 10000;
        s.seed = 5;
        s.keep_samples = true;
        const auto r = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        const double k = m.density * m.wave_speed;
        CHECK(r.peak_force.stddev == Approx(0.0).epsilon(1e-9 * k * 28.0));
        CHECK(r.peak_force.mean == Approx(k * 28.0).epsilon(1e-12));
        const Distribution mass = Distribution::lognormal(2000.0, 400.0);
        std::vector<double> p;
        for (const auto& o : r.outputs)
            p.push_back(o.penetration);
        for (const double pr : s.probabilities) {
            CAPTURE(pr);
            const double closed = 0.99 * mass.quantile(pr) * 28.0 / k;
            CHECK(std::fabs(fraction_below(p, closed) - pr) < cdf_tolerance(pr, s.samples));
        }
    }

    TEST_CASE("Monte Carlo is bit-identical for any number of threads, and the seed matters") {
        ImpactModel m = flat_without_gravity();
        m.gravity = true;
        m.block.profile = BlockProfile::capped_cylinder(1.0, 0.8, 0.175);
        ShapeParameters shape;
        shape.kind = ShapeKind::Cap;
        shape.diameter = 1.0;
        shape.cap_radius = 0.8;
        shape.cap_height = 0.175;
        UncertaintyModel u;
        u.inputs.push_back({StudyParameter::Mass, Distribution::normal(2000.0, 200.0)});
        u.inputs.push_back({StudyParameter::Height, Distribution::uniform(35.0, 45.0)});
        u.inputs.push_back({StudyParameter::CapRadius,
                            Distribution::uniform(0.6, 0.8)}); // R > 0.8: cap wider than D
        MonteCarloSettings s;
        s.samples = 3001; // not a multiple of the chunk size
        s.seed = 42;
        s.keep_samples = true;
        s.jobs = 1;
        const auto one = run_monte_carlo(m, shape, SolverSettings{}, u, s);
        for (unsigned jobs : {2u, 3u, 8u}) {
            CAPTURE(jobs);
            s.jobs = jobs;
            const auto many = run_monte_carlo(m, shape, SolverSettings{}, u, s);
            CHECK(many.fingerprint == one.fingerprint);
            REQUIRE(many.outputs.size() == one.outputs.size());
            bool identical = true;
            for (std::size_t i = 0; i < one.outputs.size(); ++i)
                identical = identical && many.outputs[i].peak_force == one.outputs[i].peak_force &&
                            many.outputs[i].penetration == one.outputs[i].penetration;
            CHECK(identical);
            CHECK(many.peak_force.quantiles[3].value == one.peak_force.quantiles[3].value);
        }
        s.seed = 43;
        CHECK(run_monte_carlo(m, shape, SolverSettings{}, u, s).fingerprint != one.fingerprint);
    }

    TEST_CASE("Monte Carlo of the force on the slab: linear in v0 without gravity, so k_t v0 per "
              "sample") {
        ImpactModel m = flat_without_gravity();
        m.thickness = 0.9;
        UncertaintyModel u;
        u.inputs.push_back({StudyParameter::Velocity, Distribution::normal(28.0, 1.5)});
        MonteCarloSettings s;
        s.samples = 2000;
        s.seed = 7;
        s.keep_samples = true;
        const auto r = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        REQUIRE(r.peak_transmitted_force.has_value());
        CHECK(r.peak_transmitted_force->count == s.samples);
        CHECK(r.samples_reaching_slab == 0);
        // F_t at v0 = 1 m/s with the Monte Carlo's step: every sample is that times its v0.
        ImpactModel unit = m;
        unit.impact_velocity = 1.0;
        TransmissionSettings ts;
        ts.steps_per_travel = s.transmission_steps_per_travel;
        const double k_t =
            simulate_transmission(unit, simulate_impact(unit, SolverSettings{}).summary,
                                  calibrated_transmission_constants(), ts)
                .peak_transmitted_force;
        bool proportional = true;
        for (const SampleOutput& o : r.outputs)
            proportional =
                proportional && o.peak_transmitted_force &&
                std::fabs(*o.peak_transmitted_force / (k_t * o.impact_velocity) - 1.0) < 1e-6;
        CHECK(proportional);
        const double nd = static_cast<double>(s.samples);
        CHECK(std::fabs(r.peak_transmitted_force->mean - k_t * 28.0) <
              4.0 * k_t * 1.5 / std::sqrt(nd));
        // Off: no statistics of F_t.
        s.transmitted_force = false;
        CHECK_FALSE(
            run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s).peak_transmitted_force);
    }

    TEST_CASE("a sample's events located to rtol: within 1e-7 of round-off, sample by sample") {
        ShapeParameters cap;
        cap.kind = ShapeKind::Cap;
        cap.diameter = 1.0, cap.cap_radius = 0.8, cap.cap_height = 0.175;
        ImpactModel m = flat_without_gravity();
        m.block.profile = make_profile(cap);
        m.gravity = true;
        m.thickness = 0.9;
        UncertaintyModel u;
        u.inputs.push_back({StudyParameter::Velocity, Distribution::normal(15.0, 3.0)});
        u.inputs.push_back({StudyParameter::Mass, Distribution::normal(3000.0, 1000.0)});
        MonteCarloSettings s;
        s.samples = 200;
        s.probabilities = {0.05, 0.5, 0.95}; // 200 samples hold their 95 % intervals
        s.keep_samples = true;
        SolverSettings solver;
        solver.rtol = 1e-6; // the Monte Carlo's default
        const auto fast = run_monte_carlo(m, cap, solver, u, s);
        s.events_to_rtol = false;
        const auto exact = run_monte_carlo(m, cap, solver, u, s);
        CHECK(fast.fingerprint != exact.fingerprint); // the events did move
        for (std::size_t i = 0; i < s.samples; ++i) {
            const SampleOutput &a = fast.outputs[i], &b = exact.outputs[i];
            CHECK(a.peak_force == Approx(b.peak_force).epsilon(1e-7));
            CHECK(a.penetration == Approx(b.penetration).epsilon(1e-7));
            CHECK(a.first_wave_duration == Approx(b.first_wave_duration).epsilon(1e-7));
            REQUIRE(a.finite_cushion.has_value());
            CHECK(a.finite_cushion->peak_transmitted_force ==
                  Approx(b.finite_cushion->peak_transmitted_force).epsilon(1e-7));
        }
    }

    TEST_CASE("Monte Carlo of the finite cushion: each sample is its own run, for any threads") {
        ImpactModel m = flat_without_gravity();
        m.gravity = true;
        m.thickness = 0.7;
        UncertaintyModel u;
        u.inputs.push_back({StudyParameter::Velocity, Distribution::normal(20.0, 4.0)});
        u.inputs.push_back({StudyParameter::Mass, Distribution::normal(3000.0, 1500.0)});
        MonteCarloSettings s;
        s.samples = 600;
        s.seed = 11;
        s.keep_samples = true;
        s.jobs = 1;
        const auto r = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        REQUIRE(r.finite_cushion.has_value());
        const FiniteCushionStatistics& f = *r.finite_cushion;
        CHECK(f.peak_block_force.count == s.samples);
        std::size_t counted = 0;
        for (const std::size_t c : f.regime_counts)
            counted += c;
        CHECK(counted == s.samples);
        // Every sample's numbers are those of the single run on its drawn inputs.
        FiniteCushionSettings fs;
        fs.peak_only = true;
        fs.steps_per_travel = s.finite_cushion_steps_per_travel;
        SolverSettings summary_only;
        summary_only.keep_waveform = false;
        bool same = true;
        for (std::size_t i = 0; i < 60; ++i) {
            const SampleOutput& o = r.outputs[i];
            REQUIRE(o.finite_cushion.has_value());
            ImpactModel mi = m;
            mi.impact_velocity = o.inputs[0];
            mi.mass = o.inputs[1];
            const FiniteCushionResult single =
                finite_cushion(mi, simulate_impact(mi, summary_only).summary, fs);
            same = same && single.peak_block_force == o.finite_cushion->peak_block_force &&
                   single.peak_transmitted_force == o.finite_cushion->peak_transmitted_force &&
                   single.penetration == o.finite_cushion->penetration &&
                   single.regime == o.finite_cushion->regime;
        }
        CHECK(same);
        s.jobs = 2;
        const auto two = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        CHECK(two.finite_cushion_fingerprint == r.finite_cushion_fingerprint);
        CHECK(two.fingerprint == r.fingerprint);
        // Off, or without T: no finite-cushion statistics, and the other results unchanged.
        s.finite_cushion = false;
        const auto off = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        CHECK_FALSE(off.finite_cushion.has_value());
        CHECK(off.fingerprint == r.fingerprint);
        m.thickness = 0.0;
        s.finite_cushion = true;
        CHECK_FALSE(run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s).finite_cushion);
    }

    TEST_CASE("Monte Carlo of the finite cushion: a thin cushion is reaches_slab, with bounds") {
        ImpactModel m = flat_without_gravity();
        m.thickness = 0.05; // the first wave's penetration is about 0.26 m
        UncertaintyModel u;
        u.inputs.push_back({StudyParameter::Velocity, Distribution::normal(28.0, 1.5)});
        MonteCarloSettings s;
        s.samples = 500;
        const auto r = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        REQUIRE(r.finite_cushion.has_value());
        const std::size_t reach =
            r.finite_cushion->regime_counts[static_cast<std::size_t>(CushionRegime::ReachesSlab)];
        CHECK(reach == r.finite_cushion->p_reaches_slab.count);
        CHECK(r.finite_cushion->p_reaches_slab.samples == s.samples);
        CHECK(r.finite_cushion->outside_validated_range >= reach);
        CHECK(std::isfinite(r.finite_cushion->peak_transmitted_force.max));
        CHECK(r.finite_cushion->peak_transmitted_force.min > 0.0);
    }

    TEST_CASE(
        "Monte Carlo of the force on the slab: samples whose block reaches the slab have none") {
        ImpactModel m = flat_without_gravity();
        m.thickness = 0.05; // the penetration is about 0.26 m
        UncertaintyModel u;
        u.inputs.push_back({StudyParameter::Velocity, Distribution::normal(28.0, 1.5)});
        MonteCarloSettings s;
        s.samples = 500;
        const auto r = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        CHECK_FALSE(r.peak_transmitted_force.has_value());
        CHECK(r.samples_reaching_slab == s.samples);
    }

    TEST_CASE("a sample the model rejects is an error naming the sample and its inputs") {
        ImpactModel m = flat_without_gravity();
        UncertaintyModel u;
        // An edge rounding up to 0.9 m on a 1 m wide base: above D/2 the shape cannot be built.
        u.inputs.push_back({StudyParameter::EdgeRadius, Distribution::uniform(0.0, 0.9)});
        MonteCarloSettings s;
        s.samples = 100;
        try {
            run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
            FAIL("expected an error");
        } catch (const ParameterError& e) {
            CHECK(e.key() == "edge_radius");
            CHECK(std::string(e.what()).find("Monte Carlo sample ") == 0);
            CHECK(std::string(e.what()).find("edge_radius = ") != std::string::npos);
        }
        // Inputs that do not fit the case.
        UncertaintyModel wrong;
        wrong.inputs.push_back({StudyParameter::CapRadius, Distribution::uniform(0.7, 0.9)});
        CHECK_THROWS_WITH_AS(run_monte_carlo(m, flat_shape(), SolverSettings{}, wrong, s),
                             "is not a parameter of shape \"flat\"", ParameterError);
        UncertaintyModel both;
        both.inputs.push_back({StudyParameter::Height, Distribution::uniform(1.0, 2.0)});
        both.inputs.push_back({StudyParameter::Velocity, Distribution::uniform(1.0, 2.0)});
        CHECK_THROWS_AS(run_monte_carlo(m, flat_shape(), SolverSettings{}, both, s),
                        ParameterError);
    }

    TEST_CASE("samples drawing the density measure outside the data are refused unless allowed") {
        const std::vector<double> x{80.0, 84.0, 86.0, 89.0, 92.0, 95.0};
        const std::vector<double> y{170.0, 184.0, 183.0, 197.0, 201.0, 218.0};
        ImpactModel m = flat_without_gravity();
        UncertaintyModel u;
        WaveSpeedRegressionInput reg;
        reg.fit = fit_line(x, y);
        reg.predictor = 93.0;
        reg.predictor_name = "Dc";
        reg.scatter = WaveSpeedRegressionInput::Scatter::None;
        reg.predictor_distribution = Distribution::normal(93.0, 2.0); // P(x > 95) = Φ(−1)
        u.wave_speed_regression = reg;
        MonteCarloSettings s;
        s.samples = 4000;
        s.seed = 8;
        CHECK_THROWS_WITH_AS(run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s),
                             doctest::Contains("Monte Carlo samples draw Dc outside the "
                                               "regression's data [80, 95] %"),
                             ParameterError);
        u.wave_speed_regression->allow_extrapolation = true;
        s.keep_samples = true;
        const auto r = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        CHECK(r.extrapolation_allowed);
        std::size_t outside = 0;
        for (const auto& o : r.outputs) {
            REQUIRE(o.predictor.has_value());
            outside += (*o.predictor < 80.0 || *o.predictor > 95.0) ? 1 : 0;
            CHECK(o.extrapolated == (*o.predictor < 80.0 || *o.predictor > 95.0));
        }
        CHECK(r.extrapolated_predictor == outside);
        const double p = normal_cdf(-1.0) + normal_cdf(-6.5);
        CHECK(std::fabs(static_cast<double>(outside) / 4000.0 - p) < cdf_tolerance(p, 4000));
    }

    TEST_CASE("P(S > T) and P(S > T/2) follow the closed form, with their Wilson intervals") {
        ImpactModel m = flat_without_gravity();
        const double k = m.density * m.wave_speed; // ρ Vσ D, D = 1 m
        // S = 0.99 M v0 / k: S > T for v0 > v* = T k / (0.99 M); choose T so that v* = 29.5.
        m.thickness = 29.5 * 0.99 * m.mass / k;
        UncertaintyModel u;
        const Distribution v0 = Distribution::normal(28.0, 1.5);
        u.inputs.push_back({StudyParameter::Velocity, v0});
        MonteCarloSettings s;
        s.samples = 20000;
        s.seed = 21;
        const auto r = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        REQUIRE(r.p_penetration_over_thickness.has_value());
        REQUIRE(r.p_penetration_over_half_thickness.has_value());
        const auto& full = *r.p_penetration_over_thickness;
        const double p = 1.0 - normal_cdf((29.5 - 28.0) / 1.5);
        CHECK(std::fabs(full.value - p) < cdf_tolerance(p, s.samples));
        CHECK(full.low < full.value);
        CHECK(full.value < full.high);
        CHECK(full.count == static_cast<std::size_t>(std::lround(full.value * 20000.0)));
        // v0 > 14.75 m/s is almost sure for N(28, 1.5).
        const auto& half = *r.p_penetration_over_half_thickness;
        CHECK(half.value == Approx(1.0 - normal_cdf((14.75 - 28.0) / 1.5)).epsilon(1e-6));
        // No thickness: no probability.
        const auto none =
            run_monte_carlo(flat_without_gravity(), flat_shape(), SolverSettings{}, u, s);
        CHECK_FALSE(none.p_penetration_over_thickness.has_value());
    }

    TEST_CASE("F_t: samples whose block reaches the slab stay in the tail as exceedances") {
        ImpactModel m = flat_without_gravity();
        const double k = m.density * m.wave_speed;
        m.thickness = 28.0 * 0.99 * m.mass / k; // S_end > T for about half the samples
        UncertaintyModel u;
        u.inputs.push_back({StudyParameter::Velocity, Distribution::normal(28.0, 1.5)});
        MonteCarloSettings s;
        s.samples = 2000;
        s.seed = 3;
        const auto r = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        REQUIRE(r.p_reach_slab.has_value());
        REQUIRE(r.peak_transmitted_force.has_value());
        CHECK(r.p_reach_slab->count == r.samples_reaching_slab);
        CHECK(r.p_reach_slab->value ==
              Approx(static_cast<double>(r.samples_reaching_slab) / 2000.0));
        CHECK(r.p_reach_slab->low < r.p_reach_slab->value);
        CHECK(r.p_reach_slab->value < r.p_reach_slab->high);
        CHECK(r.samples_reaching_slab > 100); // the half with v0 > 28 m/s, at least
        CHECK(r.peak_transmitted_force->count == 2000 - r.samples_reaching_slab);
        // More than 5 % reach the slab: the 95 % and 99 % quantiles of F_t are no number.
        const auto& q = r.peak_transmitted_force->quantiles;
        REQUIRE(q.size() == 4);
        CHECK_FALSE(q[0].exceeded);
        CHECK(q[2].exceeded);
        CHECK(q[3].exceeded);
    }
} // TEST_SUITE
