#include "report_table.hpp"

#include "rockshed/io/output_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <cctype>

namespace rockshed::io::detail {

namespace {

// Display width in code points (UTF-8 continuation bytes take no column).
std::size_t width(const std::string& s) {
    std::size_t w = 0;
    for (const char c : s)
        if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++w;
    return w;
}

bool numeric(const std::string& s) {
    if (s.empty()) return false;
    const char c = s.front();
    return std::isdigit(static_cast<unsigned char>(c)) || ((c == '-' || c == '+') && s.size() > 1);
}

} // namespace

std::string fixed(double value, int decimals, const char* what) {
    return fmt::format("{:.{}f}", finite_or_throw(value, what), decimals);
}

void check_format(const std::string& format) {
    if (format != "text" && format != "markdown" && format != "csv" && format != "json")
        throw std::invalid_argument(fmt::format("unknown report format \"{}\"", format));
}

std::string csv_cell(const std::string& cell) {
    if (cell.find_first_of(",\"\n\r") == std::string::npos) return cell;
    std::string out = "\"";
    for (const char c : cell) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string ReportTable::text(const std::string& indent) const {
    std::vector<std::size_t> w(header.size(), 0);
    for (std::size_t c = 0; c < header.size(); ++c) w[c] = width(header[c]);
    for (const auto& row : rows)
        for (std::size_t c = 0; c < row.size() && c < w.size(); ++c) w[c] = std::max(w[c], width(row[c]));
    auto line = [&](const std::vector<std::string>& cells, bool is_header) {
        std::string out = indent;
        for (std::size_t c = 0; c < cells.size(); ++c) {
            const std::string pad(w[c] - width(cells[c]), ' ');
            const bool right = !is_header && numeric(cells[c]);
            out += right ? pad + cells[c] : cells[c] + pad;
            if (c + 1 < cells.size()) out += "  ";
        }
        while (!out.empty() && out.back() == ' ') out.pop_back();
        return out + "\n";
    };
    std::string out = line(header, true);
    for (const auto& row : rows) out += line(row, false);
    return out;
}

std::string ReportTable::markdown() const {
    auto line = [](const std::vector<std::string>& cells) {
        std::string out = "|";
        for (const auto& c : cells) {
            out += ' ';
            for (const char ch : c) out += ch == '|' ? std::string("\\|") : std::string(1, ch); // a pipe would split the cell
            out += " |";
        }
        return out + "\n";
    };
    std::string out = line(header) + "|";
    for (std::size_t c = 0; c < header.size(); ++c) out += "---|";
    out += "\n";
    for (const auto& row : rows) out += line(row);
    return out;
}

std::string ReportTable::csv() const {
    auto line = [](const std::vector<std::string>& cells) {
        std::string out;
        for (std::size_t c = 0; c < cells.size(); ++c) {
            if (c) out += ',';
            out += csv_cell(cells[c]);
        }
        return out + "\n";
    };
    std::string out = line(header);
    for (const auto& row : rows) out += line(row);
    return out;
}

} // namespace rockshed::io::detail
