// Correlated inputs: the Cholesky factor of their correlation (Eigen) and the Gaussian
// copula's draw (include/rockshed/core/uncertainty.hpp, uncertainty_sampling.hpp).
#include "rockshed/core/error.hpp"
#include "rockshed/core/uncertainty.hpp"
#include "uncertainty_sampling.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace rockshed::core {

using uncertainty_detail::num;

std::vector<double> correlation_cholesky(const std::vector<double>& matrix, std::size_t k) {
    if (k == 0 || matrix.size() != k * k)
        throw ParameterError("correlation", "needs a " + std::to_string(k) + " × " +
                                                std::to_string(k) + " matrix (got " +
                                                std::to_string(matrix.size()) + " entries)");
    Eigen::MatrixXd r(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k));
    for (std::size_t i = 0; i < k; ++i)
        for (std::size_t j = 0; j < k; ++j) {
            const double x = matrix[i * k + j];
            const std::string at =
                "entry (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ") = " + num(x);
            if (!std::isfinite(x) || std::fabs(x) > 1.0)
                throw ParameterError("correlation", at + " is not a correlation in [−1, 1]");
            if (i == j && x != 1.0)
                throw ParameterError("correlation", at + ": the diagonal must be 1");
            if (x != matrix[j * k + i])
                throw ParameterError("correlation",
                                     at + " differs from entry (" + std::to_string(j + 1) + ", " +
                                         std::to_string(i + 1) + "): the matrix must be symmetric");
            r(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = x;
        }
    const Eigen::LLT<Eigen::MatrixXd> llt(r);
    const Eigen::MatrixXd l = llt.matrixL();
    // LLT reports a non-positive pivot; a pivot at rounding level is a singular matrix too.
    bool definite = llt.info() == Eigen::Success;
    for (Eigen::Index i = 0; definite && i < l.rows(); ++i)
        definite = l(i, i) > 1e-8;
    if (!definite)
        throw ParameterError("correlation", "is not positive definite (no Cholesky factor): the "
                                            "correlations contradict each other");
    std::vector<double> out(k * k, 0.0);
    for (std::size_t i = 0; i < k; ++i)
        for (std::size_t j = 0; j <= i; ++j)
            out[i * k + j] = l(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    return out;
}

namespace uncertainty_detail {

/// The correlated inputs of one sample into `values`: y = L z for standard normals z, each
/// input its distribution's value at y; the whole vector redrawn while one is refused.
void draw_correlated(const UncertaintyModel& inputs, const Copula& c, SampleStream& rng,
                     std::size_t sample, std::vector<ParameterValue>& values, SampleRun& run) {
    const std::size_t k = c.index.size();
    const double limit = inputs.density_limit.value_or(std::numeric_limits<double>::infinity());
    std::vector<double> z(k);
    redraw_until_kept(
        [&] {
            for (double& zj : z)
                zj = rng.standard_normal();
            bool kept = true;
            for (std::size_t a = 0; a < k && kept; ++a) {
                double y = 0.0;
                for (std::size_t b = 0; b <= a; ++b)
                    y += c.lower[a * k + b] * z[b];
                const UncertainInput& in = inputs.inputs[c.index[a]];
                const double x = in.distribution.from_normal(y);
                kept = keep_draw(in.parameter, x, limit, run.rejected, run.above_limit);
                values[c.index[a]].value = x;
            }
            return kept;
        },
        [&] {
            return ParameterError("correlation", "Monte Carlo sample " + std::to_string(sample) +
                                                     ": no draw of the correlated inputs within "
                                                     "their physical ranges in " +
                                                     std::to_string(max_attempts) + " attempts");
        });
}

/// The copula of the model's correlation: each variable an uncertain input given once,
/// the matrix a correlation (correlation_cholesky). Throws ParameterError ("correlation").
std::optional<Copula> make_copula(const UncertaintyModel& inputs) {
    if (!inputs.correlation)
        return std::nullopt;
    const InputCorrelation& r = *inputs.correlation;
    Copula c;
    for (const StudyParameter p : r.variables) {
        const auto it = std::find_if(inputs.inputs.begin(), inputs.inputs.end(),
                                     [&](const UncertainInput& in) { return in.parameter == p; });
        const std::string key(study_parameter_entry(p).keyword);
        if (it == inputs.inputs.end())
            throw ParameterError("correlation", "\"" + key +
                                                    "\" is not an uncertain input with a "
                                                    "distribution of its own");
        const auto k = static_cast<std::size_t>(it - inputs.inputs.begin());
        if (std::find(c.index.begin(), c.index.end(), k) != c.index.end())
            throw ParameterError("correlation", "\"" + key + "\" is listed twice");
        c.index.push_back(k);
    }
    if (c.index.size() < 2)
        throw ParameterError("correlation", "needs at least 2 variables");
    c.lower = correlation_cholesky(r.matrix, c.index.size());
    return c;
}

} // namespace uncertainty_detail

} // namespace rockshed::core
