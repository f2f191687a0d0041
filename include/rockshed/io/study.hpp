#pragma once
// Parameter studies of a case file: the [sweep] and [uncertainty] tables, the batch of
// cases (and sweep points) run in parallel, and their reports.
//
//   [sweep]            one input over a list or a range; [sweep.second] makes a grid
//   [uncertainty]      Monte Carlo: sample count, seed, and one sub-table per
//                      uncertain input ([uncertainty.mass], ...) with its distribution
//
// docs/studies.md lists every key with its unit. Values are in the unit the case file
// uses for that key (SI; the cone's apex angle in degrees).
#include "rockshed/core/study_parameters.hpp"
#include "rockshed/core/uncertainty.hpp"
#include "rockshed/io/case.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rockshed::io {

/// One swept input: its values in case units (as written in the file).
struct SweepAxis {
    core::StudyParameter parameter = core::StudyParameter::Mass;
    std::vector<double> values;
};

/// [sweep]: one axis, or two ([sweep.second]) for a grid, the first axis outermost.
struct Sweep {
    std::vector<SweepAxis> axes;
    std::size_t size() const; ///< number of points (the product of the axes' lengths)
};

/// One input of the Monte Carlo as the case file gave it, for the report.
struct UncertainInputDescription {
    std::string keyword;          ///< "mass", "wave_speed", "Dc" ...
    std::string distribution;     ///< e.g. "normal(mean 2000, std 100) kg"
    std::optional<double> mean;   ///< of the input, case units (none for the regression)
    std::optional<double> stddev; ///< case units (none where it does not exist)
};

/// [uncertainty]: everything the Monte Carlo needs.
struct UncertaintyStudy {
    core::UncertaintyModel inputs;
    core::MonteCarloSettings settings;
    core::SolverSettings solver; ///< the case's solver, with the Monte Carlo's rtol
    std::vector<UncertainInputDescription> described;
};

/// A case with its studies.
struct Study {
    Case base;
    std::optional<Sweep> sweep;
    std::optional<UncertaintyStudy> uncertainty;
};

class CaseDocument; // io/case_file.hpp

/// [sweep] of a parsed case file on its model part; nullopt if the file has none.
/// Throws InputError naming file, line and key.
std::optional<Sweep> read_sweep(const CaseDocument& doc, const Case& c);
/// [uncertainty] of a parsed case file on its model part; nullopt if the file has none.
std::optional<UncertaintyStudy> read_uncertainty(const CaseDocument& doc, const Case& c);
/// The model part and both studies.
Study read_study(const CaseDocument& doc);

/// Parses a case file and reads its model and its [sweep] and [uncertainty] tables.
Study read_study_file(const std::string& path);
/// The same from text; `name` stands for the file in messages.
Study read_study_string(std::string_view text, const std::string& name = "<string>");

/// The value of a study parameter in the case, in case units (nullopt: the case does
/// not give it, e.g. the height of a case that gives the velocity).
std::optional<double> case_value(const Case& c, core::StudyParameter p);

// ---------------------------------------------------------------- batch

/// One row of a batch: a case, or one point of a case's sweep.
struct BatchRow {
    std::size_t index = 0; ///< 1-based position in the whole batch (stable under --slice)
    std::string case_file; ///< path as given (or found in a directory)
    std::shared_ptr<const Study> study;         ///< null if the file could not be read
    std::vector<core::ParameterValue> varied;   ///< the sweep point, SI
    std::string error;                          ///< why the row failed ("" if it ran)
    std::optional<core::ImpactSummary> summary; ///< the result, if it ran
    core::Dimension dimension = core::Dimension::Plane2D;
    bool ok() const { return error.empty() && summary.has_value(); }
};

/// The rows of a batch, in input order: each argument is a case file or a directory
/// (its *.toml files, sorted by name); a case with [sweep] gives one row per point.
/// A file that cannot be read gives one row carrying the error.
std::vector<BatchRow> plan_batch(const std::vector<std::string>& inputs);

/// Keeps rows [k·n/N, (k+1)·n/N) of the n rows (0 <= k < N): slice k of N, for a job
/// array. Throws std::invalid_argument for a bad slice.
std::vector<BatchRow> slice_rows(std::vector<BatchRow> rows, std::size_t k, std::size_t n);

/// Runs every row that has a study, on `jobs` threads (0 = all cores). A row whose
/// model throws gets the message in `error`; the others still run. Rows keep their order.
void run_batch(std::vector<BatchRow>& rows, unsigned jobs);

/// "mass = 1500 kg, height = 20 m" (case units).
std::string describe_point(const std::vector<core::ParameterValue>& varied);

} // namespace rockshed::io

// The reports of the batch and the Monte Carlo.
#include "rockshed/io/study_report.hpp"
