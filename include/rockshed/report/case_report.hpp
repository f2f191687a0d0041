#pragma once
// `rockshed report`: the whole report of one case as one report document, so that the
// HTML page and the text and Markdown reports carry the same content in the same order:
// the design values first (F_f, F_t, S with their regime and validity, the governing
// posture, every warning), then the inputs, the results of the first wave and of the load
// on the slab, the results at the ends of Vσ's prediction interval, the block postures,
// the figures, the design formulas, the case's studies and the assumptions.
#include "rockshed/report/html_report.hpp"

#include <optional>

namespace rockshed::report {

/// The first section ("design", "Design values"): F_f, F_t, S (and T) with their SI keys,
/// a table of each value's regime and validity, the governing posture of a natural block,
/// and every warning of the case, its run, its load on the slab and, with `compare`, the
/// design formulas' penetrations deeper than T; with `ends` (a regression's Vσ), F_f and
/// F_t at both ends of Vσ's interval beside them; with `finite` the finite cushion's F_f
/// (the design block force), F_t and S with its regime. Maps results only: no model is run.
report::Object design_values(const input::Case& c, const core::ImpactResult& r,
                             const std::optional<core::TransmissionResult>& slab,
                             const CompareReport* compare = nullptr,
                             const std::optional<studies::WaveSpeedEnds>& ends = {},
                             const std::optional<core::FiniteCushionResult>& finite = {});

/// The report of `rockshed report` as one document whose body is its sections in order,
/// each a report::Object with a key and a caption (keys: design, inputs, results, slab,
/// finite (with HtmlReportInputs::finite), interval, posture, figures, formulas, section1 …
/// sectionN, assumptions). The figures' section lists their captions (their drawings are in the
/// HTML page only). Throws std::logic_error without a case and a result.
report::Document case_report_document(const HtmlReportInputs& in);

} // namespace rockshed::report
