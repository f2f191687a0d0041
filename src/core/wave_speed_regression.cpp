#include "rockshed/core/wave_speed_regression.hpp"

#include "rockshed/core/error.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace rockshed::core {

namespace {

std::string number_text(double x) {
    // Short, locale-free; core does not use fmt.
    std::string s = std::to_string(x);
    while (!s.empty() && s.back() == '0')
        s.pop_back();
    if (!s.empty() && s.back() == '.')
        s.pop_back();
    return s;
}

} // namespace

LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size())
        throw ParameterError("data", "predictor and response have different lengths (" +
                                         std::to_string(x.size()) + " and " +
                                         std::to_string(y.size()) + ")");
    const std::size_t n = x.size();
    // n − 2 ≥ 1 residual degree of freedom, or neither s nor the interval exists.
    if (n < 3)
        throw ParameterError("data", "a line needs at least 3 points for its residual error and "
                                     "prediction interval (got " +
                                         std::to_string(n) + ")");
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
            throw ParameterError("data", "point " + std::to_string(i + 1) + " is not finite");

    LinearFit fit;
    fit.n = n;
    fit.x = x;
    fit.y = y;
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    fit.x_min = *lo;
    fit.x_max = *hi;
    double sum = 0.0;
    for (double xi : x)
        sum += xi;
    fit.x_mean = sum / static_cast<double>(n);
    for (double xi : x)
        fit.sxx += (xi - fit.x_mean) * (xi - fit.x_mean);
    // A constant predictor leaves the slope undetermined (Sxx = 0, singular design).
    if (fit.x_max == fit.x_min || !(fit.sxx > 0.0))
        throw ParameterError("data", "the predictor is constant (every point has " +
                                         number_text(fit.x_min) + "): the slope is undetermined");

    // Least squares on the design matrix [1, x]: QR, not the normal equations, so the
    // conditioning is that of the data and not its square.
    Eigen::MatrixXd design(static_cast<Eigen::Index>(n), 2);
    Eigen::VectorXd response(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) {
        const auto r = static_cast<Eigen::Index>(i);
        design(r, 0) = 1.0;
        design(r, 1) = x[i];
        response(r) = y[i];
    }
    const Eigen::Vector2d coef = design.colPivHouseholderQr().solve(response);
    fit.intercept = coef(0);
    fit.slope = coef(1);

    double y_mean = 0.0;
    for (double yi : y)
        y_mean += yi;
    y_mean /= static_cast<double>(n);
    double ss_res = 0.0, ss_tot = 0.0;
    fit.fitted.resize(n);
    fit.residuals.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        fit.fitted[i] = fit.at(x[i]);
        fit.residuals[i] = y[i] - fit.fitted[i];
        ss_res += fit.residuals[i] * fit.residuals[i];
        ss_tot += (y[i] - y_mean) * (y[i] - y_mean);
    }
    fit.r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 1.0;
    fit.residual_se = std::sqrt(ss_res / static_cast<double>(n - 2));
    return fit;
}

LinePrediction predict(const LinearFit& fit, double x, bool allow_extrapolation,
                       double confidence) {
    if (!std::isfinite(x))
        throw ParameterError("at", "the query value is not finite");
    if (!(confidence > 0.0 && confidence < 1.0))
        throw ParameterError("confidence",
                             "must be in (0, 1) (got " + number_text(confidence) + ")");
    LinePrediction p;
    p.x = x;
    p.confidence = confidence;
    p.extrapolated = x < fit.x_min || x > fit.x_max;
    if (p.extrapolated && !allow_extrapolation)
        throw ParameterError(
            "at", number_text(x) + " % is outside the data range [" + number_text(fit.x_min) +
                      ", " + number_text(fit.x_max) +
                      "] %; the line is not extrapolated unless extrapolation is allowed");
    p.value = fit.at(x);
    const auto n = static_cast<double>(fit.n);
    p.t_quantile =
        student_t_quantile(0.5 * (1.0 + confidence), static_cast<double>(fit.degrees_of_freedom()));
    // Interval for a new observation: variance s²(1 + 1/n + (x − x̄)²/Sxx).
    const double half = p.t_quantile * fit.residual_se *
                        std::sqrt(1.0 + 1.0 / n + (x - fit.x_mean) * (x - fit.x_mean) / fit.sxx);
    p.low = p.value - half;
    p.high = p.value + half;
    return p;
}

namespace {

// Continued fraction of I_x(a, b) (Abramowitz & Stegun 26.5.8), evaluated by the
// modified Lentz method; converges fast for x < (a + 1)/(a + b + 2).
double incomplete_beta_fraction(double a, double b, double x) {
    constexpr double tiny = 1.0e-300;
    constexpr double eps = 1.0e-16;
    constexpr int max_terms = 10000;
    double c = 1.0;
    double d = 1.0 - (a + b) * x / (a + 1.0);
    if (std::fabs(d) < tiny)
        d = tiny;
    d = 1.0 / d;
    double h = d;
    for (int m = 1; m <= max_terms; ++m) {
        const double md = m;
        // even term d_{2m}
        double coeff = md * (b - md) * x / ((a + 2.0 * md - 1.0) * (a + 2.0 * md));
        d = 1.0 + coeff * d;
        if (std::fabs(d) < tiny)
            d = tiny;
        c = 1.0 + coeff / c;
        if (std::fabs(c) < tiny)
            c = tiny;
        d = 1.0 / d;
        h *= d * c;
        // odd term d_{2m+1}
        coeff = -(a + md) * (a + b + md) * x / ((a + 2.0 * md) * (a + 2.0 * md + 1.0));
        d = 1.0 + coeff * d;
        if (std::fabs(d) < tiny)
            d = tiny;
        c = 1.0 + coeff / c;
        if (std::fabs(c) < tiny)
            c = tiny;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::fabs(delta - 1.0) < eps)
            return h;
    }
    throw ComputationError("incomplete beta: continued fraction did not converge");
}

} // namespace

double regularized_incomplete_beta(double a, double b, double x) {
    if (!(a > 0.0) || !(b > 0.0) || !std::isfinite(a) || !std::isfinite(b))
        throw ParameterError("a, b", "incomplete beta needs finite a, b > 0");
    if (!(x >= 0.0 && x <= 1.0))
        throw ParameterError("x", "incomplete beta needs x in [0, 1]");
    if (x == 0.0)
        return 0.0;
    if (x == 1.0)
        return 1.0;
    // x^a (1 − x)^b / (a B(a, b)), in logarithms to stay finite for large a, b.
    const double log_front =
        std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
    const double front = std::exp(log_front);
    if (x < (a + 1.0) / (a + b + 2.0))
        return front * incomplete_beta_fraction(a, b, x) / a;
    // Symmetry I_x(a, b) = 1 − I_{1−x}(b, a) puts the fraction where it converges.
    return 1.0 - front * incomplete_beta_fraction(b, a, 1.0 - x) / b;
}

double student_t_cdf(double t, double dof) {
    if (!(dof > 0.0) || !std::isfinite(dof))
        throw ParameterError("dof", "Student t needs dof > 0");
    if (std::isnan(t))
        throw ParameterError("t", "Student t cdf of NaN");
    if (std::isinf(t))
        return t > 0.0 ? 1.0 : 0.0;
    // P(|T| > |t|) = I_{ν/(ν+t²)}(ν/2, 1/2)  (Abramowitz & Stegun 26.7.1 with 26.5.27)
    const double tail = 0.5 * regularized_incomplete_beta(0.5 * dof, 0.5, dof / (dof + t * t));
    return t >= 0.0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double dof) {
    if (!(p > 0.0 && p < 1.0))
        throw ParameterError("p", "Student t quantile needs p in (0, 1)");
    if (!(dof > 0.0) || !std::isfinite(dof))
        throw ParameterError("dof", "Student t needs dof > 0");
    if (p == 0.5)
        return 0.0;
    if (p < 0.5)
        return -student_t_quantile(1.0 - p, dof);
    // Bracket [0, hi] with cdf(hi) ≥ p, then bisect: the cdf is monotone, so this
    // cannot fail, and 200 halvings reach the spacing of doubles.
    double lo = 0.0, hi = 1.0;
    while (student_t_cdf(hi, dof) < p) {
        lo = hi;
        hi *= 2.0;
        if (hi > 1.0e300)
            throw ComputationError("Student t quantile: no bracket");
    }
    for (int i = 0; i < 200 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (student_t_cdf(mid, dof) < p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

} // namespace rockshed::core
