#pragma once
// Monte Carlo over the analytical model: distributions of the inputs, a counter-based
// random number generator, and statistics of the outputs with their sampling error.
// Pure: no parsing, no printing; bad inputs throw ParameterError.
//
// Determinism: the random numbers of sample i are a function of (seed, i) only
// (SplitMix64 keyed by the seed and the sample index), every sample writes its own
// slot, and the statistics are computed afterwards in index order. The result is
// therefore bit-identical for any number of threads. The normal deviates come from
// our own inverse cdf (Wichura's AS241), not from <random>, whose distributions
// differ between standard libraries.
#include "rockshed/core/impact_model.hpp"
#include "rockshed/core/study_parameters.hpp"
#include "rockshed/core/wave_speed_regression.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace rockshed::core {

/// One step of SplitMix64 (Steele, Lea & Flood 2014): state += 0x9E3779B97F4A7C15,
/// then the variant-13 finalizer of the state. Passes BigCrush.
std::uint64_t splitmix64_next(std::uint64_t& state);
/// The finalizer alone (a bijective 64-bit mix).
std::uint64_t splitmix64_mix(std::uint64_t x);

/// The random numbers of one sample: a SplitMix64 sequence whose start is keyed by the
/// seed and the sample index, so sample i draws the same numbers whichever thread runs
/// it and whatever ran before.
class SampleStream {
  public:
    SampleStream(std::uint64_t seed, std::uint64_t sample_index);
    std::uint64_t next_u64() { return splitmix64_next(state_); }
    /// Uniform on the open interval (0, 1): ((u >> 11) + 0.5) · 2⁻⁵³, never 0 or 1.
    double uniform();
    /// Standard normal deviate: normal_quantile(uniform()).
    double standard_normal();

  private:
    std::uint64_t state_;
};

/// Φ⁻¹(p), the standard normal quantile, p in (0, 1): Wichura, Algorithm AS241
/// (PPND16), Appl. Statist. 37 (1988) 477–484, relative accuracy about 1e-16.
/// Throws ParameterError (key "p") outside (0, 1).
double normal_quantile(double p);
/// Φ(x) = ½ erfc(−x/√2).
double normal_cdf(double x);

enum class DistributionKind { Normal, LogNormal, Uniform, StudentT };

/// A distribution of one input. Build with the named constructors (they validate).
struct Distribution {
    DistributionKind kind = DistributionKind::Normal;
    double location = 0.0; ///< normal: mean; lognormal: μ of ln X; t: location
    double scale = 0.0;    ///< normal: std; lognormal: σ of ln X; t: scale
    double low = 0.0;      ///< uniform: lower bound
    double high = 0.0;     ///< uniform: upper bound
    int dof = 0;           ///< t: degrees of freedom ν

    static Distribution normal(double mean, double stddev);
    /// Lognormal with the given mean and standard deviation of X itself:
    /// σ² = ln(1 + (s/m)²), μ = ln m − σ²/2.
    static Distribution lognormal(double mean, double stddev);
    static Distribution uniform(double low, double high);
    /// location + scale · T, T Student's t with ν degrees of freedom.
    static Distribution student_t(double location, double scale, int dof);

    /// One draw. Normal and lognormal by the inverse cdf; uniform by low + (high−low) u;
    /// t by Bailey's polar method (Math. Comp. 62 (1994) 779–781), exact for any ν.
    double sample(SampleStream& rng) const;
    double mean() const;
    double stddev() const;
    double quantile(double p) const; ///< closed form (t: core::student_t_quantile)
};

/// An uncertain input of the case.
struct UncertainInput {
    StudyParameter parameter = StudyParameter::Mass;
    Distribution distribution; ///< in SI (apex angle in rad)
};

/// Vσ from the case's regression line on density, with its uncertainty: the density
/// measure x may be uncertain, and the new observation scatters about the line with
/// the prediction standard error s·sqrt(1 + 1/n + (x − x̄)²/Sxx) (Montgomery & Runger,
/// Applied Statistics, eq. 11-33), as a normal or as Student's t with n − 2 degrees of
/// freedom (the exact predictive distribution of the ordinary least-squares line).
struct WaveSpeedRegressionInput {
    enum class Scatter { None, Normal, StudentT };
    LinearFit fit;                                      ///< Vσ = a + b x [m/s], x [%]
    double predictor = 0.0;                             ///< the case's x [%]
    std::optional<Distribution> predictor_distribution; ///< uncertain x [%], if any
    Scatter scatter = Scatter::StudentT;

    /// Vσ for one sample (x drawn first, then the scatter). Sets `x_out` to the x used.
    double sample(SampleStream& rng, double& x_out) const;
};

struct UncertaintyModel {
    std::vector<UncertainInput> inputs;
    std::optional<WaveSpeedRegressionInput> wave_speed_regression; ///< instead of a WaveSpeed input
};

struct MonteCarloSettings {
    std::size_t samples = 10000; ///< number of samples
    std::uint64_t seed = 1;      ///< the same seed gives the same samples, bit for bit
    unsigned jobs = 0;           ///< threads; 0 = all cores
    double confidence = 0.95;    ///< level of the quantiles' intervals
    std::vector<double> probabilities{0.05, 0.50, 0.95, 0.99}; ///< quantiles to report
    bool keep_samples = false; ///< return every sample's outputs (tests, CSV dumps)
};

/// A p-quantile with a distribution-free confidence interval from order statistics:
/// with B ~ Binomial(n, p) the number of samples below the true quantile ξ_p,
/// P(X_(l) ≤ ξ_p < X_(u)) = P(l ≤ B ≤ u − 1) ≥ confidence (ranks from the exact
/// binomial distribution, equal tails).
struct QuantileEstimate {
    double probability = 0.0; ///< p
    double value = 0.0;       ///< estimate: linear interpolation of the order statistics
                              ///<     (Hyndman & Fan 1996, definition 7)
    double low = 0.0;         ///< X_(l)
    double high = 0.0;        ///< X_(u)
};

/// Sample statistics with their sampling error.
struct SampleStatistics {
    std::size_t count = 0;
    double mean = 0.0;
    double stddev = 0.0;              ///< s, with n − 1
    double mean_standard_error = 0.0; ///< s / √n
    double stddev_standard_error = 0.0; ///< delta method: sqrt((m4 − s⁴ (n−3)/(n−1)) / n) / (2 s)
    double min = 0.0;
    double max = 0.0;
    std::vector<QuantileEstimate> quantiles;
};

/// Statistics of `values` (sorted inside; at least 2 values). Throws ParameterError
/// (key "samples") when the sample is too small for an interval of a quantile.
SampleStatistics summarize(std::vector<double> values, const std::vector<double>& probabilities,
                           double confidence = 0.95);

/// The outputs of one sample, SI.
struct SampleOutput {
    double peak_force = 0.0;          ///< [N | N/m]
    double penetration = 0.0;         ///< at the end of the first wave [m]
    double first_wave_duration = 0.0; ///< [s]
};

struct MonteCarloResult {
    std::size_t samples = 0;
    std::uint64_t seed = 0;
    SampleStatistics peak_force;
    SampleStatistics penetration;
    SampleStatistics first_wave_duration;
    std::size_t rejected_draws = 0;         ///< draws outside an input's physical range, redrawn
    std::size_t incomplete_waves = 0;       ///< samples whose first wave did not end
    std::size_t samples_with_warnings = 0;  ///< samples whose run carried a model warning
    std::size_t extrapolated_predictor = 0; ///< samples with x outside the regression's data
    std::uint64_t fingerprint = 0;          ///< FNV-1a of every sample's outputs, in index order
    std::vector<SampleOutput> outputs;      ///< every sample, if keep_samples
};

/// Runs the model on `settings.samples` draws of the inputs around `base` (whose
/// block was built from `shape`). A draw outside an input's physical range (e.g. a
/// negative mass from a wide normal) is redrawn and counted: the inputs are then the
/// distributions truncated to their physical range. A sample the model rejects throws
/// ParameterError or ComputationError naming the sample and its inputs.
MonteCarloResult run_monte_carlo(const ImpactModel& base, const ShapeParameters& shape,
                                 const SolverSettings& solver, const UncertaintyModel& inputs,
                                 const MonteCarloSettings& settings);

} // namespace rockshed::core
