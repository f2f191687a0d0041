#pragma once
// The Monte Carlo's parts shared by its sources (private to rockshed::core): one sample's
// run record, the copula of the correlated inputs, the one redraw loop, and the draws of
// a sample's inputs (uncertainty_draws.cpp, uncertainty_correlation.cpp).
#include "rockshed/core/error.hpp"
#include "rockshed/core/uncertainty.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rockshed::core::uncertainty_detail {

/// A number in messages: six significant digits.
inline std::string num(double x) {
    return message_number(x, 6);
}

constexpr int max_attempts = 1000; // redraws of one input before the sample is an error

/// The one redraw loop: `draw()` draws and says whether the draw is kept; it is called at
/// most max_attempts times. Returns the number of refused draws before the kept one;
/// throws `failure()` (an exception object) when none is kept.
template <typename Draw, typename Failure>
std::uint32_t redraw_until_kept(Draw&& draw, Failure&& failure) {
    for (int attempt = 0; attempt < max_attempts; ++attempt)
        if (draw())
            return static_cast<std::uint32_t>(attempt);
    throw failure();
}

/// One sample's outputs and what happened on the way.
struct SampleRun {
    SampleOutput output;
    std::uint32_t rejected = 0; ///< draws refused (outside the physical range) before the kept one
    std::uint32_t below_floor = 0; ///< Vσ draws at or below the floor, redrawn
    std::uint32_t above_limit = 0; ///< density draws above the density limit, redrawn
    bool reaches_slab = false;     ///< the block reaches the slab: no F_t
};

/// The Gaussian copula of the correlated inputs: their positions in the inputs and the
/// Cholesky factor of their correlation.
struct Copula {
    std::vector<std::size_t> index; ///< into UncertaintyModel::inputs, in the matrix's order
    std::vector<double> lower;      ///< L, row-major k × k
};

/// The copula of the model's correlation: each variable an uncertain input given once,
/// the matrix a correlation (correlation_cholesky). Throws ParameterError ("correlation").
std::optional<Copula> make_copula(const UncertaintyModel& inputs);

/// Whether a draw of `p` is kept: within its physical range (else counted in
/// `rejected`) and, for the density, at most `density_limit` (else in `above`).
bool keep_draw(StudyParameter p, double x, double density_limit, std::uint32_t& rejected,
               std::uint32_t& above);

/// The correlated inputs of one sample into `values`: y = L z for standard normals z, each
/// input its distribution's value at y; the whole vector redrawn while one is refused.
void draw_correlated(const UncertaintyModel& inputs, const Copula& c, SampleStream& rng,
                     std::size_t sample, std::vector<ParameterValue>& values, SampleRun& run);

/// The uncertain inputs must be parameters of the shape, each given once, Vσ either
/// as a distribution or by the regression, and not both height and velocity.
void check_uncertain_inputs(const ShapeParameters& shape, const UncertaintyModel& inputs);

/// Every input of sample i from its own stream: the draws in input order (the correlated
/// ones by the copula), then Vσ above the floor max(v0, wave_speed_floor) (a plain Vσ
/// input redrawn, or the regression's, appended).
std::vector<ParameterValue> draw_sample_inputs(const ImpactModel& base,
                                               const UncertaintyModel& inputs, const Copula* copula,
                                               SampleStream& rng, std::size_t i, SampleRun& run);

} // namespace rockshed::core::uncertainty_detail
