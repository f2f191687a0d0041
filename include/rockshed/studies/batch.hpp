#pragma once
// The batch: many cases, and every point of a case's sweep, planned into rows and run
// in parallel on the analytical model. Rows keep their order; a row that fails carries
// its error and the others still run; the results do not depend on the thread count.
#include "rockshed/core/design_formulas.hpp"
#include "rockshed/core/finite_cushion.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/core/postures.hpp"
#include "rockshed/core/study_parameters.hpp"
#include "rockshed/core/transmitted_force.hpp"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rockshed::studies {

/// The model's results at one value of Vσ (an end of its prediction interval).
struct WaveSpeedEnd {
    double wave_speed = 0.0;  ///< Vσ [m/s]
    double peak_force = 0.0;  ///< F_f, the first wave's peak [N | N/m]
    double penetration = 0.0; ///< S at the end of the first wave [m]
    /// F_t on the slab [N | N/m]; absent without T, or where the block reaches the slab
    std::optional<double> transmitted_force;
};

/// The results at both ends of a regression's 95 % prediction interval of Vσ.
struct WaveSpeedEnds {
    WaveSpeedEnd low, high;
};

/// The model (and the load on the slab when the model gives T) at Vσ = `low` and at
/// `high`, the rest of `model` kept. None when `low` is not above v0: the model's stress
/// wave cannot run ahead of the block there (docs/studies.md).
std::optional<WaveSpeedEnds> wave_speed_ends(const core::ImpactModel& model,
                                             const core::SolverSettings& solver, double low,
                                             double high);

/// One swept input: its values in case units (as a case file writes them; the cone's
/// apex angle in degrees). core::study_parameter_entry converts them to SI.
struct SweepAxis {
    core::StudyParameter parameter = core::StudyParameter::Mass;
    std::vector<double> values;
};

/// One axis, or two for a grid, the first axis outermost.
struct Sweep {
    std::vector<SweepAxis> axes;
    std::size_t size() const; ///< number of points (the product of the axes' lengths)
};

/// One case of a batch as it was read.
struct BatchCase {
    std::string name;  ///< how the reports name the case (its file, as given)
    std::string title; ///< "" if none
    core::ShapeParameters shape;
    core::ImpactModel model;  ///< block, impact and cushion in SI
    core::BlockSizing sizing; ///< how the block's size follows a swept mass
    core::SolverSettings solver;
    /// Vσ's 95 % prediction interval [m/s] (low, high), when Vσ comes from a regression:
    /// each row that does not sweep Vσ is also run at both ends.
    std::optional<std::pair<double, double>> wave_speed_interval;
    std::optional<double> fall_height; ///< [impact] height [m], if the case gives it
    core::DesignInputs codes;          ///< [codes], for the design formulas of each row
    /// ρ_max [kg/m³] of `[cushion] max_dry_density`, if given: each row's Dc = ρ/ρ_max.
    std::optional<double> max_dry_density;
    std::optional<Sweep> sweep;
    /// Warnings about the case's inputs (implausible values, a weak Vσ regression): every
    /// row of the case carries them before its run's warnings.
    std::vector<std::string> input_warnings;
    /// Why the case could not be read ("" if it was): its one row fails with this error.
    std::string read_error;
    bool readable() const { return read_error.empty(); }
};

/// One row of a batch: a case, or one point of a case's sweep.
struct BatchRow {
    std::size_t index = 0;                    ///< 1-based position in the whole batch
    std::shared_ptr<const BatchCase> source;  ///< the row's case
    std::vector<core::ParameterValue> varied; ///< the sweep point, SI
    /// The block the row ran (its case's shape with the point's values, resized from the
    /// mass by the case's sizing; posture envelope: the governing posture's shape), if it ran.
    std::optional<core::ShapeParameters> shape;
    std::optional<core::Posture> posture;       ///< posture envelope: the governing posture
    std::string error;                          ///< why the row failed ("" if it ran)
    std::optional<core::ImpactSummary> summary; ///< the result, if it ran
    /// The load on the slab (no waveform), when the row's case gives T > 0.
    std::optional<core::TransmissionResult> slab;
    /// The finite cushion (no waveform: F_f, S, F_t, r50/r90, regime, validity) on the
    /// row's block, when the row's case gives T > 0 (docs/model.md, "The finite cushion").
    std::optional<core::FiniteCushionResult> finite_cushion;
    /// The peak force of each design formula (core::design_formula_table(), in its order)
    /// on the row's block; absent where a formula lacks an input or the row failed [N].
    std::vector<std::optional<double>> formula_forces;
    /// The row's results at the ends of Vσ's prediction interval (a regression's Vσ that
    /// the row does not sweep, with its low end above the row's v0).
    std::optional<WaveSpeedEnds> wave_speed_ends;
    /// Dc = ρ/ρ_max [%] of the row's density, when the case gives ρ_max and the row ran.
    std::optional<double> degree_of_compaction;
    bool ok() const { return error.empty() && summary.has_value(); }
    /// Whether the row's case was read (a row of an unreadable case has no model).
    bool readable() const { return source && source->readable(); }
    /// The case's dimension (2D results are per metre of depth); 2D without a case.
    core::Dimension dimension() const {
        return source ? source->model.block.dimension : core::Dimension::Plane2D;
    }
};

/// The most rows of one batch (cases × sweep points), as one case's sweep.
inline constexpr std::size_t max_batch_rows = 1000000;

/// The rows of the cases in their order, numbered from 1: one per case, or one per
/// point of its sweep (the second axis innermost). A case that could not be read gives
/// one row carrying its read error. Throws std::invalid_argument, before any row is made,
/// for more than max_batch_rows rows.
std::vector<BatchRow> plan_batch(std::vector<BatchCase> cases);

/// Keeps rows [k·n/N, (k+1)·n/N) of the n rows (0 <= k < N): slice k of N, for a job
/// array; the rows keep their batch-wide index. Throws std::invalid_argument for a bad
/// slice.
std::vector<BatchRow> slice_rows(std::vector<BatchRow> rows, std::size_t k, std::size_t n);

/// Runs every row of a readable case on `jobs` threads (0 = all cores): the case's
/// model with the row's point, by the case's solver. A row whose model throws gets the
/// message in `error` ("key: what" for a parameter); the others still run.
void run_batch(std::vector<BatchRow>& rows, unsigned jobs);

} // namespace rockshed::studies
