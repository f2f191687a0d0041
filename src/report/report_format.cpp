#include "rockshed/report/report_format.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <stdexcept>

namespace rockshed::report {

namespace {

constexpr std::array<ReportFormatEntry, 4> formats{{
    {ReportFormat::Text, "text", "aligned text in kN, ms, t", "txt", false, true},
    {ReportFormat::Markdown, "markdown", "Markdown tables in kN, ms, t", "md", false, true},
    {ReportFormat::Csv, "csv", "the report's table in SI, unit-suffixed column keys", "csv", true,
     false},
    {ReportFormat::Json, "json", "the whole report in SI, unit-suffixed keys", "json", false,
     false},
}};

} // namespace

std::span<const ReportFormatEntry> report_format_table() {
    return formats;
}

const ReportFormatEntry& report_format_entry(ReportFormat format) {
    for (const auto& e : formats)
        if (e.format == format)
            return e;
    throw std::logic_error("report_format_entry: unknown format");
}

ReportFormat parse_report_format(std::string_view keyword) {
    for (const auto& e : formats)
        if (e.keyword == keyword)
            return e.format;
    throw std::invalid_argument(fmt::format("unknown report format \"{}\" ({})", keyword,
                                            fmt::join(report_format_keywords(), ", ")));
}

std::vector<std::string> report_format_keywords() {
    std::vector<std::string> out;
    for (const auto& e : formats)
        out.emplace_back(e.keyword);
    return out;
}

} // namespace rockshed::report
