// The table of report formats, read by the CLI's -f,--format and by every renderer.
#include "rockshed/report/report_format.hpp"

#include <doctest/doctest.h>

#include <stdexcept>
#include <string>
#include <vector>

using namespace rockshed::report;

TEST_SUITE("report/report_format") {

    TEST_CASE("every keyword parses to its format and back") {
        CHECK(report_format_keywords() ==
              std::vector<std::string>{"text", "markdown", "csv", "json"});
        for (const auto& e : report_format_table()) {
            CHECK(parse_report_format(e.keyword) == e.format);
            CHECK(report_format_entry(e.format).keyword == e.keyword);
            CHECK_FALSE(e.description.empty());
        }
    }

    TEST_CASE("an unknown keyword names itself and the known ones") {
        CHECK_THROWS_WITH_AS(parse_report_format("xml"),
                             "unknown report format \"xml\" (text, markdown, csv, json)",
                             std::invalid_argument);
        CHECK_THROWS_AS(parse_report_format("Text"), std::invalid_argument);
    }

    TEST_CASE("only CSV is one table, text and Markdown are in engineering units") {
        for (const auto& e : report_format_table()) {
            CHECK(e.tabular == (e.format == ReportFormat::Csv));
            CHECK(e.engineering_units ==
                  (e.format == ReportFormat::Text || e.format == ReportFormat::Markdown));
        }
        CHECK(report_format_entry(ReportFormat::Markdown).extension == "md");
        CHECK(report_format_entry(ReportFormat::Text).extension == "txt");
    }

} // TEST_SUITE
