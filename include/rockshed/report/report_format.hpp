#pragma once
// The report formats, in one table: the CLI's -f,--format option and its validator,
// the help text, the file extension of a report written into a folder, and every
// function that takes a format keyword read it (see report/report_table.hpp for the
// renderer).
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rockshed::report {

enum class ReportFormat { Text, Markdown, Csv, Json };

struct ReportFormatEntry {
    ReportFormat format;
    std::string_view keyword;     ///< as on the command line: "text"
    std::string_view description; ///< for --help
    std::string_view extension;   ///< of a report file written into a folder: "txt"
    bool tabular;                 ///< one table a spreadsheet reads (not a document)
    bool engineering_units;       ///< kN, ms, t (for a reader), else SI with unit-suffixed keys
};

/// Every format, in the order of --help.
std::span<const ReportFormatEntry> report_format_table();
const ReportFormatEntry& report_format_entry(ReportFormat format);
/// Throws std::invalid_argument naming the keyword and the known ones.
ReportFormat parse_report_format(std::string_view keyword);
/// The keywords in table order: {"text", "markdown", "csv", "json"}.
std::vector<std::string> report_format_keywords();

} // namespace rockshed::report
