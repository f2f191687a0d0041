#pragma once
// The report of the analytical model (`rockshed impact`): the case's inputs, the
// results of the first wave, warnings and notes, as one report document
// (io/report_table.hpp). Text and Markdown in kN, ms, m, kN·s; CSV and JSON in SI with
// unit-suffixed keys.
#include "rockshed/core/impact_model.hpp"
#include "rockshed/io/case.hpp"
#include "rockshed/io/report_format.hpp"
#include "rockshed/io/report_table.hpp"

#include <string>
#include <vector>

namespace rockshed::io {

/// One echoed input: a label and its value(s) with units, e.g. "cushion", "ρ = 2145 kg/m³, …".
struct InputRow {
    std::string label;
    std::string text;
};
/// The inputs of a case as every report echoes them.
std::vector<InputRow> input_rows(const Case& c);
/// The same as a table for a reader (columns "input", "value"), in text and Markdown.
report::Table input_echo(const Case& c);

/// The numbers the case gave with a unit: key, as given, value and unit of the key (SI;
/// angles in degrees). Text, Markdown and JSON (`inputs.given_with_units`).
report::Table given_with_units_table(const std::vector<GivenQuantity>& given);
/// The case's input warnings, then the run's: what every report of the run shows.
std::vector<std::string> case_and_run_warnings(const Case& c, const core::ImpactSummary& s);

/// The results of an impact summary, one field per quantity, in the order of the
/// reports (the units of force and area depend on 2D/3D).
report::Record impact_results(const core::ImpactSummary& s, core::Dimension dim);

/// The report of `rockshed impact`.
report::Document impact_document(const Case& c, const core::ImpactResult& r,
                                 const std::string& version);
std::string impact_report(const Case& c, const core::ImpactResult& r, ReportFormat format,
                          const std::string& version);

/// Waveform CSV in SI: t_s, penetration_m, velocity_m_s, stress_Pa, contact_area_m2,
/// projected_area_m2, contact_angle_deg, force_N.
std::string waveform_csv(const core::ImpactResult& r);

/// "2D plane strain, per metre of depth" or "3D axisymmetric".
std::string dimension_phrase(core::Dimension dim);
/// "2d" or "3d", as in the case file and the JSON reports.
std::string dimension_keyword(core::Dimension dim);
/// The force unit of reports: "kN/m" (2D) or "kN" (3D).
std::string force_unit(core::Dimension dim);

} // namespace rockshed::io
