#pragma once
// Reports of the parameter studies as report documents (io/report_table.hpp): the
// batch table (a row per case or sweep point, each with its status) and the Monte
// Carlo summary. Text and Markdown in kN, ms; CSV and JSON in SI with unit-suffixed
// keys.
#include "rockshed/core/uncertainty.hpp"
#include "rockshed/report/report_format.hpp"
#include "rockshed/report/report_table.hpp"
#include "rockshed/studies/batch.hpp"

#include "rockshed/input/study.hpp"

#include <string>
#include <vector>

namespace rockshed::report {

/// The batch table: a row per case or sweep point; a failed row says why in every
/// format and shows no number.
report::Document batch_document(const std::vector<studies::BatchRow>& rows,
                                const std::string& version);
std::string batch_report(const std::vector<studies::BatchRow>& rows, ReportFormat format,
                         const std::string& version);

/// The Monte Carlo report: inputs, settings, and for peak force, penetration and
/// first-wave duration the mean, std, quantiles with their sampling error. Throws
/// std::invalid_argument if the study has no [uncertainty] table.
report::Document uncertainty_document(const input::Study& study,
                                      const core::MonteCarloResult& result,
                                      const std::string& version);
std::string uncertainty_report(const input::Study& study, const core::MonteCarloResult& result,
                               ReportFormat format, const std::string& version);

/// Every sample of a Monte Carlo run with keep_samples, as CSV in SI: the sample index,
/// the drawn inputs (keys of study_parameter_si_key), the regression's density measure,
/// Vσ, v0 and T the sample ran with, its outputs and its flags. Throws
/// std::invalid_argument if the result kept no samples.
std::string uncertainty_samples_csv(const input::Study& study,
                                    const core::MonteCarloResult& result);

} // namespace rockshed::report
