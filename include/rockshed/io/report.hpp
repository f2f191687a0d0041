#pragma once
// Reports of the analytical model: text and Markdown in engineering units (kN, ms,
// m, kN·s), CSV and JSON in SI with unit-suffixed keys. All formats render the same
// list of result rows, so they cannot disagree.
#include "rockshed/core/impact_model.hpp"
#include "rockshed/io/case.hpp"

#include <string>
#include <vector>

namespace rockshed::io {

enum class ReportFormat { Text, Markdown, Csv, Json };
ReportFormat parse_report_format(const std::string& name); ///< "text"|"markdown"|"csv"|"json"

/// One reported quantity: SI value with its SI key, and its engineering rendering.
struct ResultRow {
    std::string key;        ///< JSON/CSV key with SI unit suffix, e.g. "peak_force_N"
    std::string label;      ///< human label, e.g. "peak impact force"
    double si_value = 0.0;  ///< the value in SI
    double eng_value = 0.0; ///< the value in the engineering unit
    std::string eng_unit;   ///< e.g. "kN/m"
    int decimals = 3;       ///< decimals in text/Markdown
};

/// One echoed input: a label and its value(s) with units, e.g. "cushion", "ρ = 2145 kg/m³, …".
struct InputRow {
    std::string label;
    std::string text;
};
/// The inputs of a case as every report echoes them.
std::vector<InputRow> input_rows(const Case& c);

/// The rows of an impact summary (the unit of force and area depends on 2D/3D).
std::vector<ResultRow> impact_rows(const core::ImpactSummary& s, core::Dimension dim);

/// The full report of `rockshed impact`.
std::string impact_report(const Case& c, const core::ImpactResult& r, ReportFormat format,
                          const std::string& version);

/// Waveform CSV in SI: t_s, penetration_m, velocity_m_s, stress_Pa, contact_area_m2,
/// projected_area_m2, contact_angle_deg, force_N.
std::string waveform_csv(const core::ImpactResult& r);

/// "2D plane strain, per metre of depth" or "3D axisymmetric".
std::string dimension_phrase(core::Dimension dim);
/// The force unit of reports: "kN/m" (2D) or "kN" (3D).
std::string force_unit(core::Dimension dim);

} // namespace rockshed::io
