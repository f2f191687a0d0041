#pragma once
// The cushion's stress-wave velocity from its density (seed paper Sect. 5.3, Fig. 17):
// an ordinary least-squares line Vσ = a + b·x of the measured Vσ on a density measure
// x (relative density Dr or degree of compaction Dc, in %), per material, and a
// prediction interval at a query value. Core: no parsing, no printing; bad data throws
// ParameterError naming the offending input.
#include <cstddef>
#include <string>
#include <vector>

namespace rockshed::core {

/// A straight-line least-squares fit y = intercept + slope·x and its statistics.
/// Units are those of the data: here x in %, y in m/s.
struct LinearFit {
    double intercept = 0.0;     ///< a [m/s]
    double slope = 0.0;         ///< b [m/s per %]
    std::size_t n = 0;          ///< number of points
    double r2 = 0.0;            ///< coefficient of determination 1 − SSres/SStot [-]
                                ///<     (1 when SStot = 0: a constant response is fitted exactly)
    double residual_se = 0.0;   ///< s = sqrt(SSres/(n − 2)) [m/s]
    double x_mean = 0.0;        ///< x̄ [%]
    double sxx = 0.0;           ///< Σ(x − x̄)² [%²]
    double x_min = 0.0;         ///< data range of the predictor [%]
    double x_max = 0.0;         ///< [%]
    std::vector<double> x;      ///< predictor of every point [%]
    std::vector<double> y;      ///< response of every point [m/s]
    std::vector<double> fitted; ///< a + b·x of every point [m/s]
    std::vector<double> residuals; ///< y − fitted of every point [m/s]

    std::size_t degrees_of_freedom() const { return n - 2; }
    double at(double x_query) const { return intercept + slope * x_query; }
};

/// Fits the line by least squares (Eigen, Householder QR on the [1, x] design matrix).
/// Needs at least 3 points (n − 2 ≥ 1 degree of freedom for the interval), a
/// predictor that is not constant, and finite values. Throws ParameterError with key
/// "data" otherwise.
LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

/// The fitted value at a query and its prediction interval for a new observation.
struct LinePrediction {
    double x = 0.0;            ///< query [%]
    double value = 0.0;        ///< a + b·x [m/s]
    double low = 0.0;          ///< lower bound of the prediction interval [m/s]
    double high = 0.0;         ///< upper bound [m/s]
    double confidence = 0.95;  ///< two-sided level of the interval [-]
    double t_quantile = 0.0;   ///< Student t quantile used, dof n − 2 [-]
    bool extrapolated = false; ///< x outside [x_min, x_max] (only when allowed)
};

/// ŷ ± t_{(1+c)/2, n−2} · s · sqrt(1 + 1/n + (x − x̄)²/Sxx) (the textbook interval for a
/// new observation, e.g. Montgomery & Runger, Applied Statistics, eq. 11-33).
/// A query outside the data range throws ParameterError (key "at") unless
/// `allow_extrapolation`; then the result says `extrapolated`.
LinePrediction predict(const LinearFit& fit, double x, bool allow_extrapolation,
                       double confidence = 0.95);

/// I_x(a, b), the regularized incomplete beta function, a, b > 0, x in [0, 1]
/// (continued fraction by the modified Lentz method). Throws ParameterError on bad
/// arguments and ComputationError if the fraction does not converge.
double regularized_incomplete_beta(double a, double b, double x);

/// P(T ≤ t) for Student's t with `dof` > 0 degrees of freedom:
/// 1 − ½ I_{ν/(ν+t²)}(ν/2, ½) for t ≥ 0, by symmetry below.
double student_t_cdf(double t, double dof);

/// The p-quantile of Student's t (p in (0, 1)): the cdf inverted by bisection to
/// machine precision.
double student_t_quantile(double p, double dof);

} // namespace rockshed::core
