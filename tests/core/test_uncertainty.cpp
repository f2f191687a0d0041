// Monte Carlo: the generator, the normal transform, the samplers and the statistics
// against closed forms, with tolerances derived from the sampling error; determinism
// across thread counts; the model's closed form (flat block without gravity) carried
// through the whole Monte Carlo.
#include "rockshed/core/error.hpp"
#include "rockshed/core/uncertainty.hpp"

#include "model_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace rockshed::core;
using doctest::Approx;
using rockshed::ComputationError;
using rockshed::ParameterError;

namespace {

// Fraction of `values` at or below x.
double fraction_below(const std::vector<double>& values, double x) {
    std::size_t k = 0;
    for (const double v : values)
        k += v <= x ? 1 : 0;
    return static_cast<double>(k) / static_cast<double>(values.size());
}

// 4 standard errors of an empirical cdf at probability p: the count below the true
// quantile is Binomial(n, p).
double cdf_tolerance(double p, std::size_t n) {
    return 4.0 * std::sqrt(p * (1.0 - p) / static_cast<double>(n));
}

std::vector<double> draws(const Distribution& d, std::size_t n, std::uint64_t seed) {
    std::vector<double> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        SampleStream rng(seed, i);
        out[i] = d.sample(rng);
    }
    return out;
}

// The flat block without gravity: F(0) = ρ Vσ v0 D is the peak (v only decreases), and
// v(S) = v0 − ρ Vσ D S / M ends the wave (F = 1 % of the peak) at S = 0.99 M v0 /(ρ Vσ D).
ImpactModel flat_without_gravity() {
    ImpactModel m = rockshed::test::paper_scene(BlockProfile::flat(1.0, 0.0), false);
    m.thickness = 0.0;
    return m;
}

ShapeParameters flat_shape() {
    ShapeParameters s;
    s.kind = ShapeKind::Flat;
    s.diameter = 1.0;
    return s;
}

} // namespace

TEST_SUITE("uncertainty") {

    TEST_CASE("SplitMix64 reproduces the published sequence from state 0") {
        std::uint64_t state = 0;
        CHECK(splitmix64_next(state) == 0xE220A8397B1DCDAFULL);
        CHECK(splitmix64_next(state) == 0x6E789E6AA1B965F4ULL);
    }

    TEST_CASE("a sample's stream depends on (seed, index) only") {
        SampleStream a(7, 12345), b(7, 12345), c(7, 12346), d(8, 12345);
        const double a1 = a.uniform();
        CHECK(a1 == b.uniform());
        CHECK(a1 != c.uniform());
        CHECK(a1 != d.uniform());
    }

    TEST_CASE("uniform draws lie in the open unit interval with mean 1/2") {
        const std::size_t n = 100000;
        double sum = 0.0;
        bool open_interval = true;
        for (std::size_t i = 0; i < n; ++i) {
            SampleStream rng(3, i);
            const double u = rng.uniform();
            open_interval = open_interval && u > 0.0 && u < 1.0;
            sum += u;
        }
        CHECK(open_interval);
        // Var(U) = 1/12.
        CHECK(std::fabs(sum / static_cast<double>(n) - 0.5) <
              4.0 * std::sqrt(1.0 / 12.0 / static_cast<double>(n)));
    }

    TEST_CASE("AS241 inverts the normal cdf (erfc) to near machine precision, tails included") {
        for (double p : {1e-300, 1e-50, 1e-12, 1e-6, 0.001, 0.01, 0.05, 0.075, 0.1, 0.3, 0.5, 0.7,
                         0.9, 0.95, 0.99}) {
            const double z = normal_quantile(p);
            // Relative error of the cdf at z; the cdf of the upper half is taken from the
            // lower tail to keep the comparison free of cancellation.
            const double back = p < 0.5 ? normal_cdf(z) : 1.0 - normal_cdf(-z);
            CHECK(std::fabs(back - p) <= 1e-13 * p);
            if (p >= 1e-3)
                CHECK(normal_quantile(1.0 - p) ==
                      Approx(-z).epsilon(1e-12)); // symmetry (1 − p exact enough)
        }
        CHECK(normal_quantile(0.975) == Approx(1.959963984540054).epsilon(1e-15));
        CHECK(normal_quantile(0.5) == 0.0);
        CHECK_THROWS_AS(normal_quantile(0.0), ParameterError);
        CHECK_THROWS_AS(normal_quantile(1.0), ParameterError);
    }

    TEST_CASE(
        "each sampler matches its closed-form mean, std and quantiles within the sampling error") {
        const std::size_t n = 200000;
        const std::vector<double> ps{0.01, 0.05, 0.5, 0.95, 0.99};
        const std::vector<Distribution> dists{
            Distribution::normal(2000.0, 150.0),  Distribution::lognormal(98.3, 20.0),
            Distribution::uniform(35.0, 45.0),    Distribution::student_t(90.0, 5.0, 8),
            Distribution::student_t(0.0, 1.0, 3),
        };
        std::uint64_t seed = 11;
        for (const auto& d : dists) {
            CAPTURE(static_cast<int>(d.kind));
            CAPTURE(d.dof);
            const auto x = draws(d, n, seed++);
            const SampleStatistics s = summarize(x, {0.5});
            if (!(d.kind == DistributionKind::StudentT &&
                  d.dof <= 4)) { // ν = 3: infinite 4th moment
                CHECK(std::fabs(s.mean - d.mean()) <
                      4.0 * d.stddev() / std::sqrt(static_cast<double>(n)));
                CHECK(std::fabs(s.stddev - d.stddev()) < 4.0 * s.stddev_standard_error);
            }
            for (const double p : ps) {
                CAPTURE(p);
                CHECK(std::fabs(fraction_below(x, d.quantile(p)) - p) < cdf_tolerance(p, n));
            }
        }
    }

    TEST_CASE("the lognormal is parametrised by the mean and std of the variable itself") {
        const Distribution d = Distribution::lognormal(100.0, 30.0);
        CHECK(d.mean() == Approx(100.0).epsilon(1e-14));
        CHECK(d.stddev() == Approx(30.0).epsilon(1e-14));
        CHECK(d.quantile(0.5) ==
              Approx(100.0 / std::sqrt(1.09)).epsilon(1e-14)); // median e^μ = m/√(1+cv²)
    }

    TEST_CASE("summary statistics of a known sample") {
        // 1..5: mean 3, s² = 2.5; type-7 quantiles interpolate the order statistics.
        const auto s = summarize({5.0, 1.0, 4.0, 2.0, 3.0}, {0.5, 0.25}, 0.5);
        CHECK(s.mean == 3.0);
        CHECK(s.stddev == Approx(std::sqrt(2.5)).epsilon(1e-15));
        CHECK(s.mean_standard_error == Approx(std::sqrt(2.5 / 5.0)).epsilon(1e-15));
        CHECK(s.min == 1.0);
        CHECK(s.max == 5.0);
        CHECK(s.quantiles[0].value == 3.0);
        CHECK(s.quantiles[1].value == 2.0);
        CHECK_THROWS_AS(summarize({1.0}, {0.5}), ParameterError);
    }

    TEST_CASE("quantile interval ranks are the exact binomial ones (independent check by the "
              "incomplete beta)") {
        // With the data 1..n the interval's ends are the ranks l and u themselves.
        const std::size_t n = 1000;
        std::vector<double> v(n);
        for (std::size_t i = 0; i < n; ++i)
            v[i] = static_cast<double>(i + 1);
        for (const double p : {0.05, 0.5, 0.95, 0.99}) {
            CAPTURE(p);
            const auto q = summarize(v, {p}).quantiles[0];
            const auto l = static_cast<double>(q.low), u = static_cast<double>(q.high);
            const double nd = static_cast<double>(n);
            // P(B <= k) = I_{1-p}(n - k, k + 1).
            auto cdf = [&](double k) {
                return k < 0 ? 0.0 : regularized_incomplete_beta(nd - k, k + 1.0, 1.0 - p);
            };
            CHECK(cdf(l - 1.0) <= 0.025);       // lower tail within α
            CHECK(cdf(l) > 0.025);              // and l is the largest such rank
            CHECK(1.0 - cdf(u - 1.0) <= 0.025); // upper tail within α
            CHECK(1.0 - cdf(u - 2.0) > 0.025);  // and u is the smallest such rank
            CHECK(cdf(u - 1.0) - cdf(l - 1.0) >= 0.95);
        }
        CHECK_THROWS_WITH_AS(summarize(std::vector<double>(v.begin(), v.begin() + 100), {0.99}),
                             "too few samples (100) for a 95 % interval of the 99 % quantile",
                             ParameterError);
    }

    TEST_CASE(
        "the quantile intervals cover the true quantile in about 95 % of repeated experiments") {
        const std::size_t n = 1000, repeats = 400;
        const Distribution d = Distribution::normal(0.0, 1.0);
        const std::vector<double> ps{0.05, 0.5, 0.95, 0.99};
        std::vector<int> covered(ps.size(), 0);
        for (std::size_t r = 0; r < repeats; ++r) {
            const auto s = summarize(draws(d, n, 1000 + r), ps);
            for (std::size_t k = 0; k < ps.size(); ++k) {
                const double xi = d.quantile(ps[k]);
                covered[k] += (s.quantiles[k].low <= xi && xi < s.quantiles[k].high) ? 1 : 0;
            }
        }
        // The intervals are conservative (coverage >= 95 % by construction, slightly more
        // from the discreteness); 3 binomial standard errors of 400 trials below 0.95.
        for (std::size_t k = 0; k < ps.size(); ++k) {
            CAPTURE(ps[k]);
            const double coverage = covered[k] / static_cast<double>(repeats);
            CHECK(coverage >= 0.95 - 3.0 * std::sqrt(0.95 * 0.05 / repeats));
            CHECK(coverage <= 0.995);
        }
    }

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

    TEST_CASE("draws outside the physical range are redrawn and counted (truncation)") {
        const ImpactModel m = flat_without_gravity();
        UncertaintyModel u;
        u.inputs.push_back(
            {StudyParameter::Mass, Distribution::normal(1000.0, 1000.0)}); // P(M <= 0) = Φ(−1)
        MonteCarloSettings s;
        s.samples = 20000;
        s.seed = 9;
        const auto r = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        const double draws_total = static_cast<double>(s.samples + r.rejected_draws);
        const double p = normal_cdf(-1.0);
        CHECK(std::fabs(static_cast<double>(r.rejected_draws) / draws_total - p) <
              4.0 * std::sqrt(p * (1.0 - p) / draws_total));
        CHECK(r.penetration.min > 0.0);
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

    TEST_CASE("the regression's scatter reproduces its own 95 % prediction interval") {
        // A line through 6 points; the prediction interval from core::predict (Student t
        // quantile by bisection of the incomplete beta) is independent of the sampler.
        const std::vector<double> x{80.0, 84.0, 86.0, 89.0, 92.0, 95.0};
        const std::vector<double> y{70.0, 84.0, 83.0, 97.0, 101.0, 118.0};
        WaveSpeedRegressionInput reg;
        reg.fit = fit_line(x, y);
        reg.predictor = 89.1;
        const LinePrediction pi = predict(reg.fit, 89.1, false);
        const std::size_t n = 100000;
        for (auto scatter : {WaveSpeedRegressionInput::Scatter::StudentT,
                             WaveSpeedRegressionInput::Scatter::Normal}) {
            reg.scatter = scatter;
            std::vector<double> v(n);
            double xo = 0.0;
            for (std::size_t i = 0; i < n; ++i) {
                SampleStream rng(77, i);
                v[i] = reg.sample(rng, xo);
            }
            const double below = fraction_below(v, pi.low),
                         above = 1.0 - fraction_below(v, pi.high);
            if (scatter == WaveSpeedRegressionInput::Scatter::StudentT) {
                CHECK(std::fabs(below - 0.025) < cdf_tolerance(0.025, n));
                CHECK(std::fabs(above - 0.025) < cdf_tolerance(0.025, n));
            } else {
                // A normal scatter is narrower than the t interval: the tails beyond it hold
                // 2 Φ(−t_{0.975, 4}) = 2 Φ(−2.776) in total.
                const double tail = normal_cdf(-pi.t_quantile);
                CHECK(std::fabs(below - tail) < cdf_tolerance(tail, n));
                CHECK(std::fabs(above - tail) < cdf_tolerance(tail, n));
            }
        }
        reg.scatter = WaveSpeedRegressionInput::Scatter::None;
        reg.predictor_distribution = Distribution::normal(89.1, 1.0);
        SampleStream rng(1, 1);
        double xo = 0.0;
        const double vs = reg.sample(rng, xo);
        CHECK(vs ==
              Approx(reg.fit.at(xo)).epsilon(1e-15)); // no scatter: on the line at the drawn x
    }

    TEST_CASE("the Wilson interval solves its quadratic and stays in [0, 1]") {
        const double z = normal_quantile(0.975);
        for (const auto& [k, n] :
             {std::pair<std::size_t, std::size_t>{7, 50}, {0, 1000}, {1000, 1000}, {312, 10000}}) {
            CAPTURE(k);
            CAPTURE(n);
            const ProbabilityEstimate e = wilson_interval(k, n, 0.95);
            const double nd = static_cast<double>(n);
            const double ph = static_cast<double>(k) / nd;
            CHECK(e.value == ph);
            CHECK(e.low <= ph);
            CHECK(ph <= e.high);
            // Each bound p satisfies (p̂ − p)² = z² p (1 − p) / n, unless clamped at 0 or 1.
            for (const double b : {e.low, e.high})
                if (b > 0.0 && b < 1.0)
                    CHECK((ph - b) * (ph - b) == Approx(z * z * b * (1.0 - b) / nd).epsilon(1e-9));
        }
        // No event in n samples: the upper bound is z²/(n + z²), not 0.
        const ProbabilityEstimate none = wilson_interval(0, 1000, 0.95);
        CHECK(none.low == 0.0);
        CHECK(none.high == Approx(z * z / (1000.0 + z * z)).epsilon(1e-12));
        CHECK_THROWS_AS(wilson_interval(3, 2, 0.95), ParameterError);
        CHECK_THROWS_AS(wilson_interval(0, 0, 0.95), ParameterError);
    }

    TEST_CASE("kurtosis flags a heavy-tailed sample and not a normal one") {
        const std::size_t n = 20000;
        const auto normal = summarize(draws(Distribution::normal(0.0, 1.0), n, 3), {0.5});
        CHECK(std::fabs(normal.kurtosis - 3.0) < 4.0 * std::sqrt(24.0 / static_cast<double>(n)));
        CHECK_FALSE(normal.heavy_tailed);
        // Cauchy (t with 1 dof): no finite moment at all.
        const auto cauchy = summarize(draws(Distribution::student_t(0.0, 1.0, 1), n, 3), {0.5});
        CHECK(cauchy.kurtosis > heavy_tail_kurtosis);
        CHECK(cauchy.heavy_tailed);
    }

    TEST_CASE("Vσ draws at or below max(v0, floor) are redrawn and counted") {
        const ImpactModel m = flat_without_gravity(); // v0 = 28 m/s
        const Distribution vs = Distribution::lognormal(40.0, 20.0);
        UncertaintyModel u;
        u.inputs.push_back({StudyParameter::WaveSpeed, vs});
        MonteCarloSettings s;
        s.samples = 20000;
        s.seed = 11;
        s.keep_samples = true;
        for (const double floor : {0.0, 35.0}) {
            CAPTURE(floor);
            u.wave_speed_floor = floor;
            const auto r = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
            const double bound = std::max(28.0, floor);
            double lowest = 1e300;
            for (const auto& o : r.outputs) {
                lowest = std::min(lowest, o.wave_speed);
                REQUIRE(o.inputs.size() == 1);
                CHECK(o.inputs[0] == o.wave_speed);
            }
            CHECK(lowest > bound);
            // The share of the draws refused is the lognormal's P(Vσ <= bound).
            const double draws_total = static_cast<double>(s.samples + r.wave_speed_below_floor);
            const double p = normal_cdf((std::log(bound) - vs.location) / vs.scale);
            CHECK(std::fabs(static_cast<double>(r.wave_speed_below_floor) / draws_total - p) <
                  4.0 * std::sqrt(p * (1.0 - p) / draws_total));
        }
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

    // Pearson's correlation of two columns.
    double correlation(const std::vector<double>& a, const std::vector<double>& b) {
        const double n = static_cast<double>(a.size());
        double ma = 0.0, mb = 0.0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            ma += a[i] / n;
            mb += b[i] / n;
        }
        double sab = 0.0, saa = 0.0, sbb = 0.0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            sab += (a[i] - ma) * (b[i] - mb);
            saa += (a[i] - ma) * (a[i] - ma);
            sbb += (b[i] - mb) * (b[i] - mb);
        }
        return sab / std::sqrt(saa * sbb);
    }

    TEST_CASE("an uncertain density carries through to Dc = ρ/ρ_max and to Vσ of the regression") {
        const std::vector<double> x{80.0, 84.0, 86.0, 89.0, 92.0, 95.0};
        const std::vector<double> y{170.0, 184.0, 183.0, 197.0, 201.0, 218.0};
        ImpactModel m = flat_without_gravity();
        m.density = 1600.0;
        UncertaintyModel u;
        u.inputs.push_back({StudyParameter::Density, Distribution::normal(1600.0, 15.0)});
        WaveSpeedRegressionInput reg;
        reg.fit = fit_line(x, y);
        reg.predictor = 100.0 * 1600.0 / 1800.0;
        reg.predictor_name = "Dc";
        reg.scatter = WaveSpeedRegressionInput::Scatter::None;
        DensityMeasure dc;
        dc.max_dry_density = 1800.0;
        reg.from_density = dc;
        u.wave_speed_regression = reg;
        MonteCarloSettings s;
        s.samples = 1000;
        s.keep_samples = true;
        const auto r = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        double spread = 0.0;
        for (const auto& o : r.outputs) {
            const double rho = o.inputs[0];
            REQUIRE(o.predictor.has_value());
            CHECK(*o.predictor == Approx(100.0 * rho / 1800.0).epsilon(1e-14));
            CHECK(o.wave_speed == Approx(reg.fit.at(100.0 * rho / 1800.0)).epsilon(1e-12));
            spread = std::max(spread, std::fabs(*o.predictor - reg.predictor));
        }
        CHECK(spread > 1.0); // Dc follows ρ: ±3 σ of ρ is ±2.5 % of Dc
        // Dr from the void ratios: e = ρ_s/ρ − 1, Dr = (e_max − e)/(e_max − e_min).
        DensityMeasure dr;
        dr.kind = DensityMeasure::Kind::Dr;
        dr.grain_density = 2650.0;
        dr.min_void_ratio = 0.5;
        dr.max_void_ratio = 0.9;
        CHECK(dr.at(1600.0) ==
              Approx(100.0 * (0.9 - (2650.0 / 1600.0 - 1.0)) / 0.4).epsilon(1e-14));
        CHECK(dr.max_density() == Approx(2650.0 / 1.5).epsilon(1e-15));
        CHECK(dr.at(dr.max_density()) == Approx(100.0).epsilon(1e-12));
    }

    TEST_CASE("density draws above ρ_max are redrawn and counted: the density truncated there") {
        ImpactModel m = flat_without_gravity();
        UncertaintyModel u;
        u.inputs.push_back({StudyParameter::Density, Distribution::normal(1750.0, 50.0)});
        u.density_limit = 1800.0; // P(ρ > 1800) = Φ(−1)
        MonteCarloSettings s;
        s.samples = 20000;
        s.seed = 5;
        s.keep_samples = true;
        const auto r = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        double highest = 0.0;
        for (const auto& o : r.outputs)
            highest = std::max(highest, o.inputs[0]);
        CHECK(highest <= 1800.0);
        const double total = static_cast<double>(s.samples + r.density_above_limit);
        const double p = normal_cdf(-1.0);
        CHECK(std::fabs(static_cast<double>(r.density_above_limit) / total - p) <
              4.0 * std::sqrt(p * (1.0 - p) / total));
        CHECK(r.rejected_draws == 0);
    }

    TEST_CASE(
        "correlated inputs: a Gaussian copula keeps the marginals and gives the correlation") {
        ImpactModel m = flat_without_gravity();
        UncertaintyModel u;
        u.inputs.push_back({StudyParameter::Mass, Distribution::normal(2000.0, 100.0)});
        u.inputs.push_back({StudyParameter::Velocity, Distribution::normal(28.0, 1.5)});
        u.inputs.push_back({StudyParameter::Density, Distribution::uniform(2000.0, 2200.0)});
        u.correlation = InputCorrelation{{StudyParameter::Velocity, StudyParameter::Mass},
                                         {1.0, 0.6, 0.6, 1.0}};
        MonteCarloSettings s;
        s.samples = 20000;
        s.seed = 11;
        s.keep_samples = true;
        const auto r = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        std::vector<double> mass, v0, rho;
        for (const auto& o : r.outputs) {
            mass.push_back(o.inputs[0]);
            v0.push_back(o.inputs[1]);
            rho.push_back(o.inputs[2]);
        }
        // Normal marginals: the normal scores are the inputs, so Pearson's r estimates 0.6
        // with standard error (1 − ρ²)/√n = 0.0045.
        const double se = (1.0 - 0.36) / std::sqrt(20000.0);
        CHECK(std::fabs(correlation(mass, v0) - 0.6) < 4.0 * se);
        CHECK(std::fabs(correlation(mass, rho)) < 4.0 / std::sqrt(20000.0)); // independent
        // The marginals are kept: the mass's mean and std, the velocity's median.
        const auto ms = summarize(mass, {0.5});
        CHECK(std::fabs(ms.mean - 2000.0) < 4.0 * 100.0 / std::sqrt(20000.0));
        CHECK(std::fabs(ms.stddev - 100.0) < 4.0 * 100.0 / std::sqrt(2.0 * 20000.0));
        CHECK(std::fabs(fraction_below(v0, 28.0) - 0.5) < cdf_tolerance(0.5, 20000));
        // Without the correlation the same seed draws independent inputs.
        u.correlation.reset();
        const auto ind = run_monte_carlo(m, flat_shape(), SolverSettings{}, u, s);
        std::vector<double> mi, vi;
        for (const auto& o : ind.outputs) {
            mi.push_back(o.inputs[0]);
            vi.push_back(o.inputs[1]);
        }
        CHECK(std::fabs(correlation(mi, vi)) < 4.0 / std::sqrt(20000.0));
    }

    TEST_CASE("a correlation matrix must be symmetric, with a unit diagonal, positive definite") {
        // A 2 × 2 correlation [[1, r], [r, 1]] has L = [[1, 0], [r, √(1 − r²)]].
        const auto l = correlation_cholesky({1.0, 0.6, 0.6, 1.0}, 2);
        CHECK(l[0] == 1.0);
        CHECK(l[1] == 0.0);
        CHECK(l[2] == Approx(0.6).epsilon(1e-15));
        CHECK(l[3] == Approx(0.8).epsilon(1e-15));
        auto message = [](const std::vector<double>& r, std::size_t k) {
            try {
                (void)correlation_cholesky(r, k);
            } catch (const ParameterError& e) {
                CHECK(e.key() == "correlation");
                return std::string(e.what());
            }
            return std::string("no error");
        };
        CHECK(message({1.0, 0.5, 0.4, 1.0}, 2).find("must be symmetric") != std::string::npos);
        CHECK(message({1.0, 0.5, 0.5, 0.9}, 2).find("the diagonal must be 1") != std::string::npos);
        CHECK(message({1.0, 1.5, 1.5, 1.0}, 2).find("not a correlation") != std::string::npos);
        // Pairwise fine, jointly impossible: eigenvalues of this matrix include −0.8.
        CHECK(message({1.0, 0.9, 0.9, 0.9, 1.0, -0.9, 0.9, -0.9, 1.0}, 3)
                  .find("not positive definite") != std::string::npos);
        CHECK(message({1.0, 1.0, 1.0, 1.0}, 2).find("not positive definite") != std::string::npos);
        CHECK(message({1.0, 0.0, 0.0}, 2).find("matrix") != std::string::npos);
    }

    TEST_CASE("quantiles with exceedances: samples above every value rank at the top") {
        // 80 values 1 … 80 (shuffled) and 20 samples above them, n = 100 (Hyndman & Fan
        // definition 7: h = 99 p, between the floor(h)+1-th and the next order statistic).
        std::vector<double> v;
        for (int k = 0; k < 80; ++k)
            v.push_back(static_cast<double>((k * 37) % 80 + 1));
        const auto s = summarize_with_exceedances(v, 20, {0.5, 0.75, 0.85});
        CHECK(s.count == 80);
        CHECK(s.mean == Approx(40.5));
        CHECK(s.max == 80.0);
        CHECK(s.quantiles[0].value == Approx(50.5)); // h = 49.5: the 50th and 51st
        CHECK_FALSE(s.quantiles[0].exceeded);
        CHECK_FALSE(s.quantiles[0].high_exceeded);
        CHECK(s.quantiles[1].value == Approx(75.25)); // h = 74.25: the 75th and 76th
        CHECK_FALSE(s.quantiles[1].exceeded);
        CHECK(s.quantiles[2].exceeded); // h = 84.15: the 85th is above every value
        CHECK(s.quantiles[2].high_exceeded);
        // Dropping the 20 (the statistics before) put the 85 % quantile inside the values.
        CHECK(summarize(v, {0.85}).quantiles[0].value == Approx(68.15));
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
