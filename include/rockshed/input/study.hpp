#pragma once
// Parameter studies of a case file: the [sweep] and [uncertainty] tables, the cases of
// a batch (run by rockshed::studies), and their reports.
//
//   [sweep]            one input over a list or a range; [sweep.second] makes a grid
//   [uncertainty]      Monte Carlo: sample count, seed, and one sub-table per
//                      uncertain input ([uncertainty.mass], ...) with its distribution
//
// docs/studies.md lists every key with its unit. Values are in the unit the case file
// uses for that key (SI; the cone's apex angle in degrees).
#include "rockshed/core/study_parameters.hpp"
#include "rockshed/core/uncertainty.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/studies/batch.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rockshed::input {

/// [sweep]: one axis, or two ([sweep.second]) for a grid, the first axis outermost;
/// values in case units (as written in the file).
using studies::Sweep;
using studies::SweepAxis;

/// One input of the Monte Carlo as the case file gave it, for the report.
struct UncertainInputDescription {
    std::string keyword;          ///< "mass", "wave_speed", "Dc" ...
    std::string distribution;     ///< e.g. "normal(mean 2000, std 100) kg"
    std::optional<double> mean;   ///< of the input, case units (none for the regression)
    std::optional<double> stddev; ///< case units (none where it does not exist)
};

/// [uncertainty] slab_models: which models of the load on the slab every sample runs
/// (docs/studies.md). Both by default; one alone is faster (the finite cushion alone: a quarter
/// less CPU on the 3D weight, bench/results/uncertainty.md) where a study needs only that one.
enum class MonteCarloSlabModels {
    Both,             ///< "both": the transmitted-force model and the finite cushion
    FiniteCushion,    ///< "finite_cushion": the finite cushion's F_f, S and F_t only
    TransmittedForce, ///< "transmitted_force": the transmitted-force model's F_t only
};
const std::vector<ChoiceKeyword<MonteCarloSlabModels>>& monte_carlo_slab_models_table();
std::string_view keyword(MonteCarloSlabModels m);

/// [uncertainty]: everything the Monte Carlo needs.
struct UncertaintyStudy {
    core::UncertaintyModel inputs;
    core::MonteCarloSettings settings; ///< its transmitted_force/finite_cushion from slab_models
    MonteCarloSlabModels slab_models = MonteCarloSlabModels::Both;
    core::SolverSettings solver; ///< the case's solver, with the Monte Carlo's rtol
    std::vector<UncertainInputDescription> described;
    /// Where the study is given: the case file (as messages name it) and the line of its
    /// [uncertainty] table, at which a sample the model refuses is an InputError.
    std::string file;
    int line = 0;
};

class CaseDocument; // input/case_file.hpp

/// [sweep] of a parsed case file on its model part; nullopt if the file has none.
/// Throws InputError naming file, line and key.
std::optional<Sweep> read_sweep(const CaseDocument& doc, const Case& c);
/// [uncertainty] of a parsed case file on its model part; nullopt if the file has none.
/// A command reads both as the sweep and uncertainty parts of read_case_file
/// (input/case_file.hpp).
std::optional<UncertaintyStudy> read_uncertainty(const CaseDocument& doc, const Case& c);

/// The value of a study parameter in the case, in case units (nullopt: the case does
/// not give it, e.g. the height of a case that gives the velocity).
std::optional<double> case_value(const Case& c, core::StudyParameter p);

// ---------------------------------------------------------------- batch

/// The cases of a batch, in input order: each argument is a case file or a directory
/// (its *.toml files, sorted by name). A file that cannot be read gives a case carrying
/// the error (studies::BatchCase::read_error); so does every other entry of a directory
/// ("DIR/x: skipped: <why>": a dangling link, a folder, not a regular file, not *.toml,
/// unreadable), nothing left out silently. Throws std::runtime_error for a directory
/// that cannot be listed or holds no case file.
std::vector<studies::BatchCase> read_batch_cases(const std::vector<std::string>& inputs);

struct CaseFile; // input/case_file.hpp

/// The batch case of a case file's model and sweep (read_case_file with {.sweep = true});
/// `rockshed report` runs the case's sweep. Throws std::logic_error without the model.
studies::BatchCase batch_case_of(const CaseFile& study, const std::string& name);

/// The CSV/JSON key of a study parameter's SI value: "mass_kg", "wave_speed_m_s",
/// "apex_angle_rad".
std::string study_parameter_si_key(core::StudyParameter p);

/// "mass = 1500 kg, height = 20 m" (case units).
std::string describe_point(const std::vector<core::ParameterValue>& varied);

} // namespace rockshed::input
