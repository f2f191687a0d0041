#pragma once
// Reports of the parameter studies as report documents (report/report_table.hpp): the
// batch table (a row per case or sweep point, each with its status) and the Monte
// Carlo summary. Text and Markdown in kN, ms; CSV and JSON in SI with unit-suffixed
// keys.
#include "rockshed/core/uncertainty.hpp"
#include "rockshed/report/report_format.hpp"
#include "rockshed/report/report_table.hpp"
#include "rockshed/studies/batch.hpp"

#include "rockshed/input/study.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace rockshed::report {

/// How the reports show a study parameter: its display unit ("t" for the mass, "deg" for
/// the apex angle) and the conversion from SI (nullptr: SI as it is).
struct StudyDisplay {
    std::string unit;
    report::Conversion to_display = nullptr;
    double shown(double si) const { return to_display ? to_display(si) : si; }
};
StudyDisplay study_display(core::StudyParameter p);

/// The batch table: a row per case or sweep point; a failed row says why in every
/// format and shows no number.
report::Document batch_document(const std::vector<studies::BatchRow>& rows,
                                const std::string& version);
std::string batch_report(const std::vector<studies::BatchRow>& rows, ReportFormat format,
                         const std::string& version);

/// The batch document of a case's sweep as `rockshed report` shows it: for a reader, a
/// column with one value on every row ("case", "dim", "first wave complete", …) is said
/// once in a record "Common to every row" before the table and left out of it, so that
/// the table keeps the columns that vary (text, Markdown and HTML only).
report::Document sweep_section_document(const std::vector<studies::BatchRow>& rows,
                                        const std::string& version);

/// `batch --pivot`: a two-parameter sweep of one case as one table, a row per value of the
/// first parameter (in its display unit) and, for F_f and F_t, a column per value of the
/// second (keys "peak_force_N_height_20", "peak_transmitted_force_N_height_20"). Throws
/// std::invalid_argument unless every row is a point of one case's two-parameter sweep.
report::Document batch_pivot_document(const std::vector<studies::BatchRow>& rows,
                                      const std::string& version);

/// The Monte Carlo report: inputs, settings, and for peak force, penetration and
/// first-wave duration the mean, std, quantiles with their sampling error. Throws
/// std::invalid_argument if the study has no [uncertainty] table.
report::Document uncertainty_document(const input::CaseFile& study,
                                      const core::MonteCarloResult& result,
                                      const std::string& version);
std::string uncertainty_report(const input::CaseFile& study, const core::MonteCarloResult& result,
                               ReportFormat format, const std::string& version);

/// The most Monte Carlo samples `rockshed report` keeps for the figure of their
/// distribution (a kept sample is about 100 bytes) [-].
inline constexpr std::size_t max_report_kept_samples = 2'000'000;
/// Whether the report keeps `samples` for the figure: samples <= max_report_kept_samples.
bool report_keeps_samples(std::size_t samples);
/// Why a report of `samples` has no histogram or exceedance curve ("" when it keeps them).
std::string report_samples_note(std::size_t samples);

/// Every sample of a Monte Carlo run with keep_samples, as CSV in SI: the sample index,
/// the drawn inputs (keys of study_parameter_si_key), the regression's density measure,
/// then model_wave_speed_m_s, model_impact_velocity_m_s and model_thickness_m (Vσ, v0 and
/// T the sample's model ran with), its outputs and its flags. Throws
/// std::invalid_argument if the result kept no samples.
std::string uncertainty_samples_csv(const input::CaseFile& study,
                                    const core::MonteCarloResult& result);

} // namespace rockshed::report
