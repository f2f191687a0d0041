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
#include "rockshed/core/finite_cushion.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/core/normal_distribution.hpp"
#include "rockshed/core/postures.hpp"
#include "rockshed/core/study_parameters.hpp"
#include "rockshed/core/transmitted_force.hpp"
#include "rockshed/core/wave_speed_regression.hpp"

#include <cstdint>
#include <optional>
#include <string>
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
    /// The value at the standard normal deviate y: F⁻¹(Φ(y)) (the Gaussian copula's
    /// marginal); normal and lognormal directly from y (exact in the tails), uniform and
    /// t through Φ(y) kept within (2⁻⁵³, 1 − 2⁻⁵³).
    double from_normal(double y) const;
    double mean() const;
    double stddev() const;
    double quantile(double p) const; ///< closed form (t: core::student_t_quantile)
};

/// An uncertain input of the case.
struct UncertainInput {
    StudyParameter parameter = StudyParameter::Mass;
    Distribution distribution; ///< in SI (apex angle in rad)
};

/// A density measure of the cushion as a function of its dry density ρ [kg/m³], so that
/// a drawn density carries through to the regression's predictor (and Vσ):
///   Dc = 100 ρ/ρ_max (relative compaction); Dr = 100 (e_max − e)/(e_max − e_min) with
///   e = ρ_s/ρ − 1 (ASTM D4254), as the case reader derives them.
struct DensityMeasure {
    enum class Kind { Dc, Dr };
    Kind kind = Kind::Dc;
    double max_dry_density = 0.0;    ///< ρ_max [kg/m³] (Dc)
    double grain_density = 0.0;      ///< ρ_s [kg/m³] (Dr)
    double min_void_ratio = 0.0;     ///< e_min [-] (Dr)
    double max_void_ratio = 0.0;     ///< e_max [-] (Dr)
    double at(double density) const; ///< the measure at ρ [%]
    /// The densest cushion the measure allows [kg/m³]: ρ_max (Dc = 100 %), or
    /// ρ_s/(1 + e_min) (Dr = 100 %).
    double max_density() const;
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
    /// As in the deterministic run ([cushion] wave_speed allow_extrapolation): without
    /// it, a Monte Carlo whose samples draw x outside the data range is refused.
    bool allow_extrapolation = false;
    std::string predictor_name = "x"; ///< "Dc" | "Dr", for messages
    /// The case derived x from its density: a drawn density gives the sample's x
    /// (instead of `predictor`; then `predictor_distribution` must be absent).
    std::optional<DensityMeasure> from_density;

    /// Vσ for one sample (x drawn first, then the scatter). Sets `x_out` to the x used.
    double sample(SampleStream& rng, double& x_out) const;
    /// Vσ at a given x: the line and its scatter.
    double sample_at(SampleStream& rng, double x) const;
};

/// Correlated inputs: a Gaussian copula. The standard normals z of the listed inputs
/// get the correlation R by y = L z (L the lower Cholesky factor of R, R = L Lᵀ), and each
/// input is its distribution's value at y (Distribution::from_normal): the marginals are
/// kept and R is the correlation of the normal scores (for normal inputs, of the inputs).
struct InputCorrelation {
    std::vector<StudyParameter> variables; ///< in the order of the matrix's rows
    std::vector<double> matrix;            ///< R, row-major, k × k [-]
};

/// The lower Cholesky factor of a correlation matrix (row-major, k × k), by Eigen's LLT.
/// Throws ParameterError (key "correlation") unless it is k × k, symmetric, with a unit
/// diagonal, entries in [−1, 1], and positive definite.
std::vector<double> correlation_cholesky(const std::vector<double>& matrix, std::size_t k);

struct UncertaintyModel {
    std::vector<UncertainInput> inputs;
    std::optional<WaveSpeedRegressionInput> wave_speed_regression; ///< instead of a WaveSpeed input
    /// Lower bound of the Vσ samples [m/s] besides the sample's own impact velocity v0:
    /// a Vσ draw (plain distribution or regression) at or below max(v0, this) is redrawn
    /// and counted (docs/studies.md: the model's stress wave must run ahead of the block).
    double wave_speed_floor = 0.0;
    /// How the block's size follows a drawn mass (the case's [block] sizing); posture
    /// envelope: every sample runs its governing posture.
    BlockSizing sizing;
    /// The densest cushion the case's density measure allows [kg/m³] (ρ_max, or ρ_s/(1 +
    /// e_min)): a density draw above it is redrawn and counted (the density's distribution
    /// truncated there); absent: no such bound.
    std::optional<double> density_limit;
    std::optional<InputCorrelation> correlation; ///< correlated inputs, if any
};

/// Sample excess over which an output's distribution counts as heavy-tailed: the
/// kurtosis m4/m2² (3 for a normal, 9 for an exponential, 41 for a lognormal with
/// cov 1). Its mean and std are then carried by a few samples and the human reports
/// give its quantiles only (docs/studies.md).
inline constexpr double heavy_tail_kurtosis = 20.0;

struct MonteCarloSettings {
    std::size_t samples = 10000; ///< number of samples
    std::uint64_t seed = 1;      ///< the same seed gives the same samples, bit for bit
    unsigned jobs = 0;           ///< threads; 0 = all cores
    double confidence = 0.95;    ///< level of the quantiles' intervals
    std::vector<double> probabilities{0.05, 0.50, 0.95, 0.99}; ///< quantiles to report
    bool keep_samples = false; ///< return every sample's outputs (tests, CSV dumps)
    /// The load on the slab of every sample when the case gives T (docs/model.md), with
    /// `transmission_steps_per_travel` steps per travel time: 15 keeps 1e6 samples within
    /// 10 s on 2 cores, with the peak F_t within 0.7 % of a step 80 times finer on the
    /// 95 scenes of tests/core (bench/results/model.md); the single run uses 20.
    bool transmitted_force = true;
    double transmission_steps_per_travel = 15.0;
    /// The finite-cushion model of every sample when the case gives T (core/finite_cushion,
    /// peaks only), with `finite_cushion_steps_per_travel` steps per travel time.
    bool finite_cushion = true;
    double finite_cushion_steps_per_travel = 15.0;
    /// A sample's first wave locates its events (peak, end, kinks) to rtol times the step
    /// on the step's dense output, not by regula falsi to round-off
    /// (SolverSettings::event_tolerance); the change per sample is measured in
    /// bench/results/uncertainty.md.
    bool events_to_rtol = true;
    /// A sample's finite cushion takes the subsonic edge's share once a step
    /// (FiniteCushionSettings::edge_share_per_step; the change per sample is measured in
    /// bench/results/uncertainty.md).
    bool edge_share_per_step = true;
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
    /// summarize_with_exceedances: the estimate (or its interval's upper end) ranks among
    /// the exceeding samples, above every value: it is no number (value, high are 0).
    bool exceeded = false;
    bool high_exceeded = false;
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
    double kurtosis = 0.0;     ///< m4 / m2² (0 for a constant sample)
    bool heavy_tailed = false; ///< kurtosis > heavy_tail_kurtosis
    std::vector<QuantileEstimate> quantiles;
};

/// A probability estimated from `count` of `samples` with its Wilson score interval
/// (Wilson 1927, JASA 22, 209–212; Brown, Cai & DasGupta 2001, Statist. Sci. 16, 101):
/// p̃ = (p̂ + z²/2n)/(1 + z²/n), half-width z/(1 + z²/n)·sqrt(p̂(1 − p̂)/n + z²/4n²),
/// z = Φ⁻¹(1 − (1 − confidence)/2). Unlike p̂ ± z·SE it stays in [0, 1] and does not
/// collapse to a zero width when no sample (or every sample) counts.
struct ProbabilityEstimate {
    std::size_t count = 0;   ///< samples for which the event occurred
    std::size_t samples = 0; ///< n
    double value = 0.0;      ///< p̂ = count / n
    double low = 0.0;        ///< Wilson interval
    double high = 0.0;
};
ProbabilityEstimate wilson_interval(std::size_t count, std::size_t samples, double confidence);

/// Statistics of `values` (sorted inside; at least 2 values). Throws ParameterError
/// (key "samples") when the sample is too small for an interval of a quantile.
SampleStatistics summarize(std::vector<double> values, const std::vector<double>& probabilities,
                           double confidence = 0.95);

/// Statistics of `values` when `exceeding` further samples lie above every value (a
/// sample whose block reaches the slab has no bounded F_t: it exceeds any F_t). The
/// quantiles and their intervals rank all values.size() + exceeding samples; a rank among
/// the exceeding ones is flagged (QuantileEstimate::exceeded, high_exceeded). Mean, std,
/// min, max and kurtosis are those of `values` (at least 2).
SampleStatistics summarize_with_exceedances(std::vector<double> values, std::size_t exceeding,
                                            const std::vector<double>& probabilities,
                                            double confidence = 0.95);

/// The outputs of one sample, SI, with the inputs it ran on (kept for an export).
/// One sample's finite-cushion results (core/finite_cushion.hpp).
struct FiniteCushionOutput {
    double peak_block_force = 0.0;       ///< F_f [N | N/m] (reaches_slab: the bound)
    double penetration = 0.0;            ///< deepest S [m] (reaches_slab: T)
    double peak_transmitted_force = 0.0; ///< F_t over static [N | N/m] (reaches_slab: the bound)
    CushionRegime regime = CushionRegime::FirstWave;
    bool within_validated_range = true;
};

struct SampleOutput {
    double peak_force = 0.0;          ///< [N | N/m]
    double penetration = 0.0;         ///< at the end of the first wave [m]
    double first_wave_duration = 0.0; ///< [s]
    /// The peak force on the slab F_t [N | N/m]; absent without T or when the block
    /// reaches the slab (then no F_t is a result).
    std::optional<double> peak_transmitted_force;
    std::vector<double> inputs;      ///< the drawn inputs, SI, in UncertaintyModel::inputs order
    std::optional<double> predictor; ///< the regression's x [%], if Vσ came from it
    double wave_speed = 0.0;         ///< Vσ the sample ran with [m/s]
    double impact_velocity = 0.0;    ///< v0 [m/s]
    double thickness = 0.0;          ///< T [m] (0: not given)
    bool first_wave_complete = true;
    bool warned = false;       ///< the run carried a model warning
    bool extrapolated = false; ///< x outside the regression's data
    /// The finite cushion of the sample (the governing posture's), when it ran (T > 0).
    std::optional<FiniteCushionOutput> finite_cushion;
};

/// The finite cushion over the samples that ran it (every number, bounds included: the
/// regime counts say how many are reaches_slab bounds).
struct FiniteCushionStatistics {
    SampleStatistics peak_block_force;       ///< F_f [N | N/m]
    SampleStatistics penetration;            ///< [m]
    SampleStatistics peak_transmitted_force; ///< F_t [N | N/m]
    /// Samples per regime, in cushion_regime_table() order.
    std::vector<std::size_t> regime_counts;
    ProbabilityEstimate p_reaches_slab;      ///< P(regime reaches_slab), Wilson interval
    std::size_t outside_validated_range = 0; ///< samples the model warned extrapolated
};

struct MonteCarloResult {
    std::size_t samples = 0;
    std::uint64_t seed = 0;
    SampleStatistics peak_force;
    SampleStatistics penetration;
    SampleStatistics first_wave_duration;
    /// F_t: mean, std over the samples that have one (count = those samples); quantiles
    /// over every sample, those whose block reaches the slab ranked above every F_t
    /// (summarize_with_exceedances), when at least 2 have one.
    std::optional<SampleStatistics> peak_transmitted_force;
    std::size_t samples_reaching_slab = 0; ///< samples whose block reaches the slab: no F_t
    /// P(the block reaches the slab) with its Wilson interval, when the slab load ran.
    std::optional<ProbabilityEstimate> p_reach_slab;
    std::size_t density_above_limit = 0;    ///< density draws above density_limit, redrawn
    std::size_t rejected_draws = 0;         ///< draws outside an input's physical range, redrawn
    std::size_t incomplete_waves = 0;       ///< samples whose first wave did not end
    std::size_t samples_with_warnings = 0;  ///< samples whose run carried a model warning
    std::size_t extrapolated_predictor = 0; ///< samples with x outside the regression's data
    bool extrapolation_allowed = false;     ///< the case allowed it (else such a run is refused)
    std::size_t wave_speed_below_floor = 0; ///< Vσ draws at or below the floor, redrawn
    /// P(S > T/2) and P(S > T), S the penetration at the end of the first wave and T the
    /// sample's cushion thickness (absent when the case gives no thickness).
    std::optional<ProbabilityEstimate> p_penetration_over_half_thickness;
    std::optional<ProbabilityEstimate> p_penetration_over_thickness;
    std::uint64_t fingerprint = 0; ///< FNV-1a of every sample's outputs, in index order
    /// The finite cushion's statistics, when at least 2 samples ran it, and the FNV-1a of
    /// its outputs in index order (apart from `fingerprint`, which is that of the first
    /// wave and the transmitted force as before).
    std::optional<FiniteCushionStatistics> finite_cushion;
    std::uint64_t finite_cushion_fingerprint = 0;
    std::vector<SampleOutput> outputs; ///< every sample, if keep_samples
};

/// Runs the model on `settings.samples` draws of the inputs around `base` (whose
/// block was built from `shape`). A draw outside an input's physical range (e.g. a
/// negative mass from a wide normal) is redrawn and counted: the inputs are then the
/// distributions truncated to their physical range; so is a Vσ at or below the floor
/// (UncertaintyModel::wave_speed_floor). A sample the model rejects throws
/// ParameterError or ComputationError naming the sample and its inputs. Samples whose
/// density measure falls outside the regression's data make the run throw
/// ParameterError (key "wave_speed", with their count) unless the regression allows
/// extrapolation; then they are counted.
MonteCarloResult run_monte_carlo(const ImpactModel& base, const ShapeParameters& shape,
                                 const SolverSettings& solver, const UncertaintyModel& inputs,
                                 const MonteCarloSettings& settings);

} // namespace rockshed::core
