#include "rockshed/core/wave_speed_regression.hpp"

#include "rockshed/core/error.hpp"

#include "reference_data.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace rockshed::core;
using rockshed::ParameterError;

namespace {

constexpr double pi = 3.14159265358979323846;

// Seed paper Table 2, as printed (inputs of the fit, not results).
struct Table2 {
    std::vector<double> dc, dr, v;
};
const Table2 sand{{89.1, 85.8, 95.8, 88.2, 94.9, 88.2},
                  {27.6, 2.7, 68.5, 21.1, 74.0, 21.1},
                  {180, 106, 214, 129, 237, 150}};
const Table2 gravel{{89.3, 92.3, 84.9, 88.5, 89.2, 85.0},
                    {65.9, 68.1, 68.4, 77.1, 53.4, 53.7},
                    {310, 391, 360, 300, 360, 360}};

// The same least squares by the normal equations, written out by hand:
// [n Σx; Σx Σx²][a; b] = [Σy; Σxy], solved by Cramer's rule.
struct HandFit {
    double a, b, r2, s;
};
HandFit normal_equations(const std::vector<double>& x, const std::vector<double>& y) {
    const double n = static_cast<double>(x.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sx += x[i];
        sy += y[i];
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
        syy += y[i] * y[i];
    }
    const double det = n * sxx - sx * sx;
    const double b = (n * sxy - sx * sy) / det;
    const double a = (sy * sxx - sx * sxy) / det;
    // R² as the squared Pearson correlation (equal to 1 − SSres/SStot for a line).
    const double r = (n * sxy - sx * sy) / std::sqrt(det * (n * syy - sy * sy));
    double ss = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        ss += (y[i] - a - b * x[i]) * (y[i] - a - b * x[i]);
    return {a, b, r * r, std::sqrt(ss / (n - 2))};
}

void check_against_hand(const std::vector<double>& x, const std::vector<double>& y) {
    const LinearFit fit = fit_line(x, y);
    const HandFit hand = normal_equations(x, y);
    CHECK(fit.n == x.size());
    CHECK(fit.intercept == doctest::Approx(hand.a).epsilon(1e-10));
    CHECK(fit.slope == doctest::Approx(hand.b).epsilon(1e-10));
    CHECK(fit.r2 == doctest::Approx(hand.r2).epsilon(1e-10));
    CHECK(fit.residual_se == doctest::Approx(hand.s).epsilon(1e-10));
    for (std::size_t i = 0; i < x.size(); ++i)
        CHECK(fit.residuals[i] == doctest::Approx(y[i] - hand.a - hand.b * x[i]).epsilon(1e-9));
}

} // namespace

TEST_SUITE("core/wave_speed_regression") {

    TEST_CASE("regularized incomplete beta against closed forms") {
        for (double x : {0.01, 0.2, 0.5, 0.77, 0.999}) {
            CHECK(regularized_incomplete_beta(2.5, 1.0, x) ==
                  doctest::Approx(std::pow(x, 2.5)).epsilon(1e-13));
            CHECK(regularized_incomplete_beta(1.0, 3.5, x) ==
                  doctest::Approx(1.0 - std::pow(1.0 - x, 3.5)).epsilon(1e-13));
            CHECK(regularized_incomplete_beta(0.5, 0.5, x) ==
                  doctest::Approx(2.0 / pi * std::asin(std::sqrt(x))).epsilon(1e-13));
            CHECK(regularized_incomplete_beta(3.0, 7.0, x) +
                      regularized_incomplete_beta(7.0, 3.0, 1.0 - x) ==
                  doctest::Approx(1.0).epsilon(1e-14));
        }
        CHECK(regularized_incomplete_beta(2.0, 3.0, 0.0) == 0.0);
        CHECK(regularized_incomplete_beta(2.0, 3.0, 1.0) == 1.0);
        CHECK_THROWS_AS(regularized_incomplete_beta(0.0, 1.0, 0.5), ParameterError);
        CHECK_THROWS_AS(regularized_incomplete_beta(1.0, 1.0, 1.5), ParameterError);
    }

    TEST_CASE("Student t quantile: closed forms for 1 and 2 degrees of freedom") {
        for (double p : {0.6, 0.9, 0.95, 0.975, 0.995, 0.9995}) {
            // ν = 1 (Cauchy): t = tan(π(p − ½));  ν = 2: t = (2p − 1)/sqrt(2p(1 − p)).
            CHECK(student_t_quantile(p, 1.0) ==
                  doctest::Approx(std::tan(pi * (p - 0.5))).epsilon(1e-9));
            CHECK(student_t_quantile(p, 2.0) ==
                  doctest::Approx((2 * p - 1) / std::sqrt(2 * p * (1 - p))).epsilon(1e-9));
            CHECK(student_t_quantile(1.0 - p, 4.0) ==
                  doctest::Approx(-student_t_quantile(p, 4.0)).epsilon(1e-12));
        }
        CHECK(student_t_quantile(0.5, 7.0) == 0.0);
    }

    TEST_CASE("Student t quantile against textbook table values (3 decimals as printed)") {
        // Two-sided 95 % (p = 0.975), and 90 %, 99 %: the usual t table.
        struct Row {
            double p, dof, t;
        };
        const Row table[] = {{0.975, 1, 12.706}, {0.975, 2, 4.303},  {0.975, 3, 3.182},
                             {0.975, 4, 2.776},  {0.975, 5, 2.571},  {0.975, 10, 2.228},
                             {0.975, 30, 2.042}, {0.95, 5, 2.015},   {0.95, 10, 1.812},
                             {0.995, 4, 4.604},  {0.995, 10, 3.169}, {0.9, 20, 1.325}};
        for (const Row& r : table) {
            CAPTURE(r.p);
            CAPTURE(r.dof);
            CHECK(std::fabs(student_t_quantile(r.p, r.dof) - r.t) <= 0.0005);
        }
        // Large ν tends to the normal quantile 1.959964.
        CHECK(student_t_quantile(0.975, 1e6) == doctest::Approx(1.959964).epsilon(1e-5));
    }

    TEST_CASE("Student t cdf inverts the quantile") {
        for (double dof : {1.0, 3.0, 4.0, 17.0})
            for (double p : {0.55, 0.8, 0.975})
                CHECK(student_t_cdf(student_t_quantile(p, dof), dof) ==
                      doctest::Approx(p).epsilon(1e-12));
    }

    TEST_CASE("Table 2 fits agree with the normal equations, both predictors and materials") {
        SUBCASE("sand, Dr") {
            check_against_hand(sand.dr, sand.v);
        }
        SUBCASE("sand, Dc") {
            check_against_hand(sand.dc, sand.v);
        }
        SUBCASE("gravel, Dr") {
            check_against_hand(gravel.dr, gravel.v);
        }
        SUBCASE("gravel, Dc") {
            check_against_hand(gravel.dc, gravel.v);
        }
    }

    TEST_CASE("fit statistics are consistent: residuals sum to zero, range, fitted values") {
        const LinearFit fit = fit_line(sand.dr, sand.v);
        double sum = 0;
        for (double r : fit.residuals)
            sum += r;
        CHECK(std::fabs(sum) < 1e-9);
        CHECK(fit.x_min == 2.7);
        CHECK(fit.x_max == 74.0);
        CHECK(fit.degrees_of_freedom() == 4);
        for (std::size_t i = 0; i < fit.n; ++i)
            CHECK(fit.fitted[i] + fit.residuals[i] == doctest::Approx(fit.y[i]));
    }

    TEST_CASE("prediction interval against the textbook formula on a small data set") {
        // x = 0, 1, 2; y = 0, 2, 1: by hand x̄ = 1, Sxx = 2, b = 1/2, a = 1/2,
        // residuals −1/2, 1, −1/2, SSres = 3/2, s = sqrt(3/2), ν = 1, t = tan(0.475 π).
        const LinearFit fit = fit_line({0, 1, 2}, {0, 2, 1});
        CHECK(fit.intercept == doctest::Approx(0.5));
        CHECK(fit.slope == doctest::Approx(0.5));
        CHECK(fit.residual_se == doctest::Approx(std::sqrt(1.5)));
        CHECK(fit.r2 == doctest::Approx(0.25)); // SSreg 1/2 of SStot 2
        const double t = std::tan(0.475 * pi);
        for (double x0 : {0.0, 1.0, 1.5, 2.0}) {
            const LinePrediction p = predict(fit, x0, false);
            const double half =
                t * std::sqrt(1.5) * std::sqrt(1.0 + 1.0 / 3.0 + (x0 - 1.0) * (x0 - 1.0) / 2.0);
            CHECK(p.value == doctest::Approx(0.5 + 0.5 * x0));
            CHECK(p.low == doctest::Approx(0.5 + 0.5 * x0 - half).epsilon(1e-9));
            CHECK(p.high == doctest::Approx(0.5 + 0.5 * x0 + half).epsilon(1e-9));
            CHECK_FALSE(p.extrapolated);
        }
        // A 90 % interval is narrower: t = tan(0.45 π).
        const LinePrediction p90 = predict(fit, 1.0, false, 0.90);
        CHECK(p90.high - p90.value ==
              doctest::Approx(std::tan(0.45 * pi) * std::sqrt(1.5) * std::sqrt(4.0 / 3.0)));
    }

    TEST_CASE("extrapolation is refused unless allowed, and flagged") {
        const LinearFit fit = fit_line(sand.dr, sand.v);
        CHECK_THROWS_WITH_AS(
            predict(fit, 80.0, false),
            "80 % is outside the data range [2.7, 74] %; the line is not extrapolated unless "
            "extrapolation is allowed",
            ParameterError);
        const LinePrediction p = predict(fit, 80.0, true);
        CHECK(p.extrapolated);
        CHECK(p.value == doctest::Approx(fit.intercept + fit.slope * 80.0));
        CHECK_FALSE(predict(fit, 74.0, false).extrapolated); // the end of the range is inside
    }

    TEST_CASE("bad data: too few points, constant predictor, lengths, non-finite") {
        CHECK_THROWS_WITH_AS(
            fit_line({1, 2}, {3, 4}),
            "a line needs at least 3 points for its residual error and prediction interval (got 2)",
            ParameterError);
        CHECK_THROWS_WITH_AS(
            fit_line({21.1, 21.1, 21.1}, {129, 150, 140}),
            "the predictor is constant (every point has 21.1): the slope is undetermined",
            ParameterError);
        CHECK_THROWS_WITH_AS(fit_line({1, 2, 3}, {1, 2}), doctest::Contains("different lengths"),
                             ParameterError);
        CHECK_THROWS_WITH_AS(fit_line({1, NAN, 3}, {1, 2, 3}), "point 2 is not finite",
                             ParameterError);
        try {
            fit_line({1, 2}, {3, 4});
        } catch (const ParameterError& e) {
            CHECK(e.key() == "data");
        }
    }

    TEST_CASE("reference data: the paper's modified Vσ against our lines "
              "(tests/data/table2_regression_lines.csv)") {
        using rockshed::test::read_reference;
        const auto table2 = read_reference("data/seed_paper_table2.csv");
        const auto bounds = read_reference("tests/data/table2_regression_lines.csv");
        CHECK(bounds.size() == 4);
        for (const auto& b : bounds) {
            CAPTURE(b.where());
            const std::string column = b.text("predictor") + "_percent";
            std::vector<double> x, measured, modified;
            for (const auto& row : table2)
                if (row.text("material") == b.text("material")) {
                    x.push_back(row.number(column));
                    measured.push_back(row.number("wave_speed_m_s"));
                    modified.push_back(row.number("modified_wave_speed_m_s"));
                }
            REQUIRE(x.size() == 6);
            const LinearFit fit = fit_line(x, measured);
            double max_abs = 0.0, sum_sq = 0.0;
            for (std::size_t i = 0; i < x.size(); ++i) {
                const double r = fit.at(x[i]) - modified[i];
                max_abs = std::max(max_abs, std::abs(r));
                sum_sq += r * r;
            }
            const double rms = std::sqrt(sum_sq / static_cast<double>(x.size()));
            CAPTURE(max_abs);
            CAPTURE(rms);
            if (b.text("bound") == "at_most") {
                CHECK(max_abs <= b.number("max_abs_residual_m_s"));
                CHECK(rms <= b.number("rms_residual_m_s"));
            } else {
                REQUIRE(b.text("bound") == "at_least");
                CHECK(max_abs >= b.number("max_abs_residual_m_s"));
            }
        }
    }

} // TEST_SUITE
