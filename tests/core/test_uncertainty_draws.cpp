// The draws of a sample's inputs: truncation to the physical range, the Vσ floor, the
// density's limit and its measure carried to the regression (src/core/uncertainty_draws.cpp).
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

TEST_SUITE("core/uncertainty_draws") {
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
} // TEST_SUITE
