#pragma once
// `rockshed compare`: the seed paper's analytical model and every design formula of
// the table, side by side, with the inputs each used. A 2D model result is a force per
// metre of depth and is reported as such, never converted to or ranked against the
// forces on a 3D block that the design formulas give.
#include "rockshed/core/design_formulas.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/io/case.hpp"
#include "rockshed/io/report_format.hpp"
#include "rockshed/io/report_table.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rockshed::io {

struct CompareRow {
    std::string method;                     ///< human name
    std::string keyword;                    ///< "model" or the formula's keyword
    bool evaluated = false;                 ///< false: `needs` (or `refused`) says why
    std::optional<double> peak_force;       ///< [N], on a 3D block
    std::optional<double> peak_force_per_m; ///< [N/m], 2D model only
    std::optional<double> penetration;      ///< [m], where the method gives one
    std::string confidence; ///< "checked" | "source not checked" | "analytical model"
    std::vector<core::DesignQuantity> inputs;
    std::vector<std::string> needs;
    std::vector<std::string> notes;
    std::string refused{}; ///< why the method refused the case ("": it ran, or it needs inputs)
};

struct CompareReport {
    std::string case_file;
    std::string title;
    core::Dimension dimension = core::Dimension::Axisymmetric3D;
    std::vector<CompareRow> rows; ///< the model first, then the formulas in table order
    std::vector<std::string> notes;
};

/// What the design formulas take from a case: SI values with their origins. A 2D case
/// has no 3D block mass unless [codes] block_mass gives one.
core::DesignScenario design_scenario(const Case& c);

/// Builds the comparison from a case and its model result.
CompareReport build_compare_report(const Case& c, const core::ImpactResult& model);
/// The comparison when the model refused the case (a core::ComputationError, e.g. an
/// unstable paper scheme): its row has no numbers, the status "refused" and `why`.
CompareReport build_compare_report_model_refused(const Case& c, const std::string& why);

/// The comparison as a report document. JSON: {case_file, title, dimension, methods:
/// [{method, keyword, evaluated, peak_force_N, confidence, inputs, needs, notes}], notes};
/// a method not evaluated says why in every format: status ("ok" | "not run" |
/// "refused") and status_reason, also in CSV.
report::Document compare_document(const CompareReport& report);
/// compare_document() rendered; non-finite numbers throw.
std::string format_compare_report(const CompareReport& report, ReportFormat format);

} // namespace rockshed::io
