#pragma once
// The distribution of a Monte Carlo output for a figure: a histogram and the empirical
// exceedance curve P(X ≥ x), from the kept samples (core::MonteCarloResult::outputs).
#include "rockshed/core/uncertainty.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace rockshed::studies {

/// Equal bins over [low, low + width · counts.size()].
struct Histogram {
    double low = 0.0;   ///< lower edge of the first bin [the output's SI unit]
    double width = 0.0; ///< of every bin [the output's SI unit]; 0: every value equal
    std::vector<std::size_t> counts;
};

/// P(X ≥ value[i]) = probability[i], value ascending (probability descending).
struct ExceedanceCurve {
    std::vector<double> value;       ///< [the output's SI unit]
    std::vector<double> probability; ///< [-], in (0, 1]
};

struct OutputDistribution {
    Histogram histogram;        ///< of the samples that have a value
    ExceedanceCurve exceedance; ///< over every sample, those above all ranked highest
    std::size_t samples = 0;    ///< every sample (with a value, and above all)
    std::size_t above_all = 0;  ///< samples ranked above every value (no bounded value)
};

/// The histogram (`bins` equal bins) and the exceedance curve (at most about `points`
/// points, spaced evenly in log P so that the tail keeps its resolution down to 1/n) of
/// `values`, with `above_all` more samples ranked above every value (a block that reaches
/// the slab has no F_t; it exceeds every F_t, as the quantiles rank it). Throws
/// std::invalid_argument for no value, bins or points < 2.
OutputDistribution output_distribution(std::vector<double> values, std::size_t above_all,
                                       std::size_t bins, std::size_t points);

/// The peak force F_f and, when the samples have a cushion thickness, the force on the
/// slab F_t. Throws std::invalid_argument if the result kept no samples.
struct MonteCarloDistributions {
    OutputDistribution peak_force;
    std::optional<OutputDistribution> transmitted_force;
};
MonteCarloDistributions monte_carlo_distributions(const core::MonteCarloResult& r,
                                                  std::size_t bins = 40, std::size_t points = 200);

} // namespace rockshed::studies
