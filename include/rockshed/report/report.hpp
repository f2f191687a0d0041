#pragma once
// The report of the analytical model (`rockshed impact`): the case's inputs, the
// results of the first wave, warnings and notes, as one report document
// (report/report_table.hpp). Text and Markdown in kN, ms, m, kN·s; CSV and JSON in SI with
// unit-suffixed keys.
#include "rockshed/core/finite_cushion.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/core/transmitted_force.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/report/report_format.hpp"
#include "rockshed/report/report_table.hpp"
#include "rockshed/studies/batch.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rockshed::report {

/// One echoed input: a label and its value(s) with units, e.g. "cushion", "ρ = 2145 kg/m³, …".
struct InputRow {
    std::string label;
    std::string text;
};
/// The inputs of a case as every report echoes them.
std::vector<InputRow> input_rows(const input::Case& c);
/// The same as a table for a reader (columns "input", "value"), in text and Markdown.
report::Table input_echo(const input::Case& c);

/// The numbers the case gave with a unit: key, as given, value and unit of the key (SI;
/// angles in degrees). Text, Markdown and JSON (`inputs.given_with_units`).
report::Table given_with_units_table(const std::vector<input::GivenQuantity>& given);
/// The case's input warnings, then the run's: the first wave's, the two slab models' (where
/// run) and the non-governing postures' (posture_warnings): what every report of the run shows.
std::vector<std::string>
case_and_run_warnings(const input::Case& c, const core::ImpactSummary& s,
                      const std::optional<core::TransmissionResult>& slab,
                      const std::optional<core::FiniteCushionResult>& finite);
/// A posture envelope's warnings of the postures that do not govern, labelled by posture
/// (studies::other_posture_warnings): every report lists them after the governing posture's
/// run. None without an envelope.
std::vector<std::string> posture_warnings(const input::Case& c);

/// The results of an impact summary, one field per quantity, in the order of the
/// reports (the units of force and area depend on 2D/3D).
report::Record impact_results(const core::ImpactSummary& s, core::Dimension dim);

/// The state of a load on the slab, as every report words it: "ok", "not run (needs:
/// cushion.thickness)" (none: the model has no T) or "invalid (the block reaches the slab)".
std::string slab_load_status(const std::optional<core::TransmissionResult>& slab);

/// The regime of a load on the slab, as every report words it: "within the calibrated
/// range", "extrapolated (outside the calibrated range)", "invalid (the block reaches the
/// slab)" or "not computed (needs: cushion.thickness)".
std::string slab_load_regime(const std::optional<core::TransmissionResult>& slab);

/// The results of the load on the slab, one field per quantity: peak_transmitted_force_N,
/// time_to_peak_transmitted_s, transmitted_to_impact_ratio, load_spread_half_width_m
/// (90 % of F_t), load_spread_half_width_50_m, slab_axis_pressure_Pa, second_wave_time_s,
/// second_wave_peak_force_N, travel_time_s, pulse_ratio, size_ratio and slab_load_status
/// ("ok", "not run (needs: cushion.thickness)" or "invalid (...)"). No number is shown
/// when the model does not apply.
report::Record slab_results(const std::optional<core::TransmissionResult>& slab,
                            core::Dimension dim);

/// The central values of a run (F_f, S, F_t when the load on the slab is a result) in the
/// form of an end of Vσ's interval, to stand beside them.
studies::WaveSpeedEnd central_values(const core::ImpactModel& m, const core::ImpactSummary& s,
                                     const std::optional<core::TransmissionResult>& slab);

/// F_f, F_t and S at the low end of Vσ's 95 % prediction interval, at the central Vσ and at
/// the high end (JSON `wave_speed_prediction_interval`: end, wave_speed_m_s, peak_force_N,
/// peak_transmitted_force_N, max_penetration_m). Maps studies::wave_speed_ends.
report::Table wave_speed_interval_table(core::Dimension dim, const studies::WaveSpeedEnd& central,
                                        const studies::WaveSpeedEnds& ends);

/// The report of `rockshed impact`: the paper's first wave, and the load on the slab when
/// given; with `ends` (studies::wave_speed_ends of a regression's Vσ) the results at both
/// ends of Vσ's prediction interval beside the central ones; with `finite` the finite
/// cushion (finite_cushion_report.hpp).
report::Document impact_document(const input::Case& c, const core::ImpactResult& r,
                                 const std::string& version,
                                 const std::optional<core::TransmissionResult>& slab = {},
                                 const std::optional<studies::WaveSpeedEnds>& ends = {},
                                 const std::optional<core::FiniteCushionResult>& finite = {});
std::string impact_report(const input::Case& c, const core::ImpactResult& r, ReportFormat format,
                          const std::string& version,
                          const std::optional<core::TransmissionResult>& slab = {},
                          const std::optional<studies::WaveSpeedEnds>& ends = {},
                          const std::optional<core::FiniteCushionResult>& finite = {});

/// Waveform CSV in SI: t_s, penetration_m, velocity_m_s, stress_Pa, contact_area_m2,
/// projected_area_m2, contact_angle_deg, force_N (the paper's first wave). With the load
/// on the slab, two columns more from the coupled run, block_force_with_return_N and
/// transmitted_force_N (interpolated at the first wave's times), and rows after the first
/// wave up to the end of the coupled run in which the first wave's columns are empty.
std::string waveform_csv(const core::ImpactResult& r,
                         const std::optional<core::TransmissionResult>& slab = {});

/// "2D plane strain, per metre of depth" or "3D axisymmetric".
std::string dimension_phrase(core::Dimension dim);
/// "2d" or "3d", as in the case file and the JSON reports.
std::string dimension_keyword(core::Dimension dim);
/// The force unit of reports: "kN/m" (2D) or "kN" (3D).
std::string force_unit(core::Dimension dim);

} // namespace rockshed::report
