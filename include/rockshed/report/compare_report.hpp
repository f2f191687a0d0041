#pragma once
#include "rockshed/core/transmitted_force.hpp"
// `rockshed compare`: the seed paper's analytical model and every design formula of
// the table, side by side, with the inputs each used. A 2D model result is a force per
// metre of depth and is reported as such, never converted to or ranked against the
// forces on a 3D block that the design formulas give.
#include "rockshed/core/design_formulas.hpp"
#include "rockshed/core/finite_cushion.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/report/report_format.hpp"
#include "rockshed/report/report_table.hpp"
#include "rockshed/studies/batch.hpp"
#include "rockshed/studies/comparison.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rockshed::report {

/// How far a method's force may be trusted, as the comparison says it.
enum class MethodConfidence {
    Checked,          ///< a formula whose form an independent derivation confirmed
    SourceNotChecked, ///< a formula recalled, its document not at hand
    AnalyticalModel,  ///< the seed paper's model, the finite cushion (docs/model.md)
    CalibratedModel,  ///< the transmitted-force model, calibrated on the 2D DEM
};
struct MethodConfidenceEntry {
    MethodConfidence confidence;
    std::string_view label; ///< as every format prints it
};
/// Every confidence with its label (a formula's are core::confidence_label's).
const std::vector<MethodConfidenceEntry>& method_confidence_table();
std::string_view method_confidence_label(MethodConfidence c);
/// The confidence of a design formula's result.
MethodConfidence method_confidence(core::Confidence c);

struct CompareRow {
    std::string method;                     ///< human name
    std::string keyword;                    ///< "model" or the formula's keyword
    bool evaluated = false;                 ///< false: `needs` (or `refused`) says why
    std::optional<double> peak_force;       ///< [N], on a 3D block
    std::optional<double> peak_force_per_m; ///< [N/m], 2D model only
    std::optional<double> penetration;      ///< [m], where the method gives one
    MethodConfidence confidence = MethodConfidence::AnalyticalModel;
    std::vector<core::DesignQuantity> inputs;
    std::vector<std::string> needs;
    std::vector<std::string> notes;
    std::string equation = {}; ///< the method's formula as printed, in its own units
    std::string source = {};   ///< document and clause
    core::LoadTarget gives = core::LoadTarget::Block; ///< what the force acts on
    std::string refused{}; ///< why the method refused the case ("": it ran, or it needs inputs)
};

/// One posture of a natural block ([block] posture = "envelope"): the model on its
/// equivalent shape (core/postures.hpp).
struct PostureRow {
    std::string keyword;     ///< "sphere" | "flat-face" | "corner"
    std::string name;        ///< human name
    std::string shape;       ///< the equivalent shape with its dimensions, for a reader
    std::string equivalence; ///< how the shape is derived
    core::ShapeParameters parameters;
    double peak_force = 0.0;                 ///< F_f [N] the model's first-wave peak
    double penetration = 0.0;                ///< [m] at the end of the first wave
    std::optional<double> transmitted_force; ///< F_t [N] on the slab (absent: none is a result)
    bool reaches_slab = false;               ///< the block reaches the slab: no F_t
    /// F_t [N] of the finite cushion on this posture (T given; reaches_slab: its bound)
    std::optional<double> finite_transmitted_force;
    std::string finite_regime; ///< its regime keyword, "" without it
    bool governing = false;    ///< the design's posture (core::evaluate_envelope)
};

struct CompareReport {
    std::string case_file;
    std::string title;
    core::Dimension dimension = core::Dimension::Axisymmetric3D;
    std::vector<CompareRow> rows;       ///< the model first, then the formulas in table order
    std::optional<double> thickness;    ///< T [m] of the cushion, if the case gives it
    std::optional<double> block_mass;   ///< M [kg] of a natural block (posture envelope)
    std::optional<double> rock_density; ///< ρ_r [kg/m³] (posture envelope)
    std::vector<PostureRow> postures;   ///< posture envelope: one row per posture
    /// posture envelope: what chose the governing posture (core::posture_rule_name)
    std::string posture_rule;
    /// Vσ from a regression: the model at the ends of its prediction interval, beside the
    /// central values (studies::wave_speed_ends; none otherwise)
    std::optional<studies::WaveSpeedEnds> wave_speed_ends;
    studies::WaveSpeedEnd wave_speed_central; ///< the model's own F_f, S, F_t at the case's Vσ
    /// The case's input warnings (implausible values, weak fit), then those of the postures
    /// that do not govern (posture_warnings).
    std::vector<std::string> warnings;
    /// The model's run and slab-load warnings (shown as the rows' notes; --strict reads them).
    std::vector<std::string> run_warnings;
    std::vector<std::string> notes;
};

/// The postures of a natural block (the case's posture envelope), the governing one marked.
std::vector<PostureRow> posture_rows(const input::Case& c);
/// The table of the postures: each posture's F_f, F_t, penetration and the governing one
/// (compare and impact show it).
report::Table postures_table(const std::vector<PostureRow>& postures, double block_mass,
                             double rock_density);

/// The comparison of a case from its methods' results (studies::run_comparison, or
/// studies::compare_methods on a model already run): the model's row (or, refused, its
/// reason), "model-slab" (the load on the slab), "model-finite" and "model-finite-slab"
/// (the finite cushion), each saying what it needs where it has no result, then the
/// design formulas; the results at the ends of Vσ's interval beside the central values.
CompareReport build_compare_report(const input::Case& c, const studies::Comparison& methods);

/// The comparison as a report document. JSON: {case_file, title, dimension, methods:
/// [{method, keyword, evaluated, peak_force_N, confidence, inputs, needs, notes}],
/// formulas: [{method, keyword, equation, source}], warnings, notes}; a method not
/// evaluated says why in every format: status ("ok" | "not run" | "refused") and
/// status_reason, also in CSV; a method whose penetration exceeds the cushion's
/// thickness is a warning in every format.
report::Document compare_document(const CompareReport& report);
/// "FEDRO/ASTRA guideline: penetration 1.2 m exceeds the cushion thickness T = 0.9 m ..."
/// for every evaluated method whose penetration exceeds T (none without a thickness).
std::vector<std::string> penetration_warnings(const CompareReport& report);

/// compare_document() rendered; non-finite numbers throw.
std::string format_compare_report(const CompareReport& report, ReportFormat format);

} // namespace rockshed::report
