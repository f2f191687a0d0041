#pragma once
// Reference data for the regression tests: a CSV file with a header row, one case per
// row; lines starting with '#' are comments (where the values come from, why the
// tolerance is what it is). Cells may be double-quoted (a quote inside doubled).
// Deliberately independent of rockshed::input, so that core tests read it too.
#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rockshed::test {

struct ReferenceRow {
    std::string file;
    int line = 0;
    std::map<std::string, std::string> cells;

    bool has(const std::string& column) const {
        const auto it = cells.find(column);
        return it != cells.end() && !it->second.empty();
    }
    const std::string& text(const std::string& column) const {
        const auto it = cells.find(column);
        if (it == cells.end())
            throw std::runtime_error(where() + ": no column " + column);
        return it->second;
    }
    double number(const std::string& column) const {
        const std::string& s = text(column);
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0')
            throw std::runtime_error(where() + ": column " + column + ": not a number: \"" + s +
                                     "\"");
        return v;
    }
    std::string where() const { return file + ":" + std::to_string(line); }
};

inline std::vector<std::string> split_csv_line(const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
                out.back() += line[++i];
            else if (c == '"')
                quoted = false;
            else
                out.back() += c;
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            out.emplace_back();
        } else if (c != '\r') {
            out.back() += c;
        }
    }
    return out;
}

/// The rows of a reference file, `path` relative to the source tree.
inline std::vector<ReferenceRow> read_reference(const std::string& path) {
    const std::string full = std::string(ROCKSHED_SOURCE_DIR) + "/" + path;
    std::ifstream in(full);
    if (!in)
        throw std::runtime_error("cannot read the reference file " + full);
    std::vector<std::string> header;
    std::vector<ReferenceRow> rows;
    int number = 0;
    for (std::string line; std::getline(in, line);) {
        ++number;
        if (line.empty() || line[0] == '#')
            continue;
        std::vector<std::string> cells = split_csv_line(line);
        if (header.empty()) {
            header = std::move(cells);
            continue;
        }
        if (cells.size() != header.size())
            throw std::runtime_error(path + ":" + std::to_string(number) + ": " +
                                     std::to_string(cells.size()) + " cells, the header has " +
                                     std::to_string(header.size()));
        ReferenceRow row{path, number, {}};
        for (std::size_t k = 0; k < header.size(); ++k)
            row.cells[header[k]] = cells[k];
        rows.push_back(std::move(row));
    }
    if (rows.empty())
        throw std::runtime_error(path + ": no rows");
    return rows;
}

} // namespace rockshed::test
