// Correlated inputs: the Cholesky factor's checks and the Gaussian copula's marginals and
// correlation (src/core/uncertainty_correlation.cpp).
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

namespace {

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

} // namespace

TEST_SUITE("core/uncertainty_correlation") {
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
} // TEST_SUITE
