#pragma once
// `rockshed report`: one self-contained HTML page an engineer can hand in (inputs with
// units, results, design formulas, figures inline, assumptions and limits, version and
// date). Prints to PDF from a browser (print stylesheet, A4). Every reported number
// carries its SI value in data-key / data-si attributes, so a test can check the page
// against the JSON report.
#include "rockshed/core/finite_cushion.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/report/compare_report.hpp"
#include "rockshed/report/report_table.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rockshed::report {

struct HtmlFigure {
    std::string caption;
    std::string svg; ///< an inline <svg> document
};

/// A further section of the page: every part of the document a reader sees, under its
/// captions (the case's [sweep] rows, its Monte Carlo).
struct HtmlSection {
    std::string heading;
    report::Document document;
};

struct HtmlReportInputs {
    const input::Case* case_data = nullptr;
    const core::ImpactResult* result = nullptr;
    /// optional: the load on the slab (core::slab_load), a section after the first wave
    const std::optional<core::TransmissionResult>* slab = nullptr;
    /// optional: the finite cushion (studies::finite_cushion_of), a section after the slab load
    const std::optional<core::FiniteCushionResult>* finite = nullptr;
    const CompareReport* compare = nullptr; ///< optional: design formulas side by side
    /// Vσ from a regression: the model at the ends of its interval (studies::wave_speed_ends)
    std::optional<studies::WaveSpeedEnds> wave_speed_ends;
    std::vector<HtmlFigure> figures;
    std::vector<HtmlSection> sections; ///< after the design formulas, in order
    std::string version;
    std::string date; ///< ISO 8601, e.g. 2026-12-12
};

std::string html_report(const HtmlReportInputs& in);

/// HTML text escaping (&, <, >, ").
std::string html_escape(const std::string& s);

} // namespace rockshed::report
