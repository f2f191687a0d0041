#pragma once
// A small table of already formatted cells, rendered as aligned text, Markdown or CSV
// (private to the I/O layer: the wave-speed and compare reports use it).
#include <string>
#include <vector>

namespace rockshed::io::detail {

struct ReportTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;

    std::string text(const std::string& indent = "  ") const; ///< columns padded, numbers right-aligned
    std::string markdown() const;
    std::string csv() const; ///< RFC 4180 quoting where a cell needs it
};

/// Formats a report number with `decimals` places; NaN and infinity throw (they never
/// reach a report). `what` names the quantity in the error.
std::string fixed(double value, int decimals, const char* what);

/// Throws std::invalid_argument unless `format` is text, markdown, csv or json.
void check_format(const std::string& format);

/// Quotes a CSV cell if it holds a comma, quote or newline.
std::string csv_cell(const std::string& cell);

} // namespace rockshed::io::detail
