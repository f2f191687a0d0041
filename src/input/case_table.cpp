// One case per row of a table applied to a template case file (input/case_table.hpp):
// the row's cells are put in place of the template's values, in its text, so that every
// message of the case reader names the template's own lines.
#include "rockshed/input/case_table.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/files/file_name.hpp"
#include "rockshed/files/output_file.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/data_table.hpp"
#include "rockshed/input/study.hpp"
#include "rockshed/input/toml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rockshed::input {

const std::vector<TableUnit>& table_unit_table() {
    // Factors to the case file's unit of each quantity (SI; degrees for angles).
    static const std::vector<TableUnit> table{
        {Quantity::Mass, "kg", 1.0},
        {Quantity::Mass, "t", units::kg_per_t},
        {Quantity::Length, "m", 1.0},
        {Quantity::Length, "cm", 1.0e-2},
        {Quantity::Length, "mm", 1.0e-3},
        {Quantity::Speed, "m/s", 1.0},
        {Quantity::Speed, "km/h", 1.0 / 3.6},
        {Quantity::Density, "kg/m3", 1.0},
        {Quantity::Density, "kg/m³", 1.0},
        {Quantity::Density, "t/m3", 1.0e3},
        {Quantity::Density, "g/cm3", 1.0e3},
        {Quantity::UnitWeight, "N/m3", 1.0},
        {Quantity::UnitWeight, "kN/m3", 1.0e3},
        {Quantity::Pressure, "Pa", 1.0},
        {Quantity::Pressure, "kPa", 1.0e3},
        {Quantity::Pressure, "kN/m2", 1.0e3},
        {Quantity::Pressure, "MPa", 1.0e6},
        {Quantity::Pressure, "MN/m2", 1.0e6},
        {Quantity::Time, "s", 1.0},
        {Quantity::Time, "ms", 1.0e-3},
        {Quantity::Angle, "deg", 1.0},
        {Quantity::Angle, "rad", 180.0 / units::pi},
        {Quantity::Percent, "%", 1.0},
    };
    return table;
}

namespace {

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path, 0, "file", "cannot open the file");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string trim(std::string_view s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string_view::npos)
        return "";
    const auto e = s.find_last_not_of(" \t");
    return std::string(s.substr(b, e - b + 1));
}

// "block.mass [t]" -> the key's table and name, its spec, and the unit's factor.
CaseTableColumn read_column(const DataTable& t, std::size_t k, int header_line) {
    CaseTableColumn c;
    c.header = t.columns()[k];
    auto error = [&](const std::string& what) {
        return InputError(t.file(), header_line, "column \"" + c.header + "\"", what);
    };
    std::string path = trim(c.header);
    if (const auto open = path.find('['); open != std::string::npos) {
        const auto close = path.find(']', open);
        if (close == std::string::npos || trim(path.substr(close + 1)) != "")
            throw error("write the unit as \"KEY [UNIT]\"");
        c.unit = trim(path.substr(open + 1, close - open - 1));
        path = trim(path.substr(0, open));
    }
    const auto dot = path.rfind('.');
    if (dot == std::string::npos)
        throw error("name a case key by its table, e.g. block.mass");
    c.table = path.substr(0, dot);
    c.key = path.substr(dot + 1);
    const TableSpec* table = case_schema().table(c.table);
    c.spec = table ? table->key(c.key) : nullptr;
    if (!c.spec)
        throw error(fmt::format("[{}] {} is not a case key (docs/case-keys.md)", c.table, c.key));
    const std::string_view case_unit = c.spec->unit();
    if (c.unit.empty())
        return c;
    if (c.spec->type != ValueType::Number && c.spec->type != ValueType::NumberOrTable)
        throw error(fmt::format("[{}] {} is not a number with a unit", c.table, c.key));
    std::vector<std::string> accepted;
    for (const auto& u : table_unit_table()) {
        if (u.quantity != c.spec->quantity)
            continue;
        accepted.emplace_back(u.unit);
        if (u.unit == c.unit) {
            c.factor = u.factor;
            return c;
        }
    }
    throw error(
        fmt::format("{} is not a unit of [{}] {} ({}); accepted: {}", c.unit, c.table, c.key,
                    case_unit.empty() ? "no unit" : std::string(case_unit),
                    accepted.empty() ? "none" : fmt::format("{}", fmt::join(accepted, ", "))));
}

// Byte offset of (line, column) in `text`, both 1-based, columns in code points (toml++).
std::size_t offset_of(std::string_view text, std::size_t line, std::size_t column) {
    std::size_t at = 0;
    for (std::size_t l = 1; l < line; ++l) {
        at = text.find('\n', at);
        if (at == std::string_view::npos)
            return text.size();
        ++at;
    }
    for (std::size_t c = 1; c < column && at < text.size(); ++c) {
        ++at; // skip the continuation bytes of a UTF-8 sequence
        while (at < text.size() && (static_cast<unsigned char>(text[at]) & 0xC0) == 0x80)
            ++at;
    }
    return at;
}

std::string toml_string(std::string_view s) {
    std::string out = "\"";
    for (const char ch : s) {
        if (ch == '"' || ch == '\\')
            out += '\\';
        out += ch;
    }
    return out + "\"";
}

// The TOML text of a cell for the column's key.
std::string toml_value(const CaseTableColumn& c, const std::string& cell, const std::string& file,
                       int line) {
    auto fail = [&](const std::string& what) { return InputError(file, line, c.header, what); };
    switch (c.spec->type) {
    case ValueType::Number:
    case ValueType::NumberOrTable: {
        double x = 0.0;
        const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), x);
        if (r.ec != std::errc() || r.ptr != cell.data() + cell.size() || !std::isfinite(x))
            throw fail(fmt::format("expected a number{}, got \"{}\"",
                                   c.unit.empty() ? "" : " in " + c.unit, cell));
        return fmt::format("{:.17g}", x * c.factor);
    }
    case ValueType::Integer: {
        long long n = 0;
        const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), n);
        if (r.ec != std::errc() || r.ptr != cell.data() + cell.size())
            throw fail(fmt::format("expected an integer, got \"{}\"", cell));
        return std::to_string(n);
    }
    case ValueType::Boolean:
        if (cell != "true" && cell != "false")
            throw fail(fmt::format("expected true or false, got \"{}\"", cell));
        return cell;
    case ValueType::String:
    case ValueType::Choice:
        return toml_string(cell);
    default:
        throw fail("a list cannot be given in a table cell");
    }
}

} // namespace

std::string apply_case_row(std::string_view template_text, const std::string& template_name,
                           const std::vector<CaseTableColumn>& columns,
                           const std::vector<std::string>& cells, const std::string& table_file,
                           int table_line) {
    const TomlDocument doc = TomlDocument::from_string(template_text, template_name);
    struct Splice {
        std::size_t begin, end;
        std::string text;
    };
    std::vector<Splice> splices;
    for (std::size_t k = 0; k < columns.size(); ++k) {
        const std::string cell = trim(cells.at(k));
        if (cell.empty())
            continue; // the template's value
        const CaseTableColumn& c = columns[k];
        const toml::node* node = doc.root().at_path(c.table + "." + c.key).node();
        if (!node)
            throw InputError(table_file, table_line, c.header,
                             fmt::format("the template {} gives no [{}] {}: add it (any value) "
                                         "for the table to replace",
                                         template_name, c.table, c.key));
        if (node->is_table() || node->is_array())
            throw InputError(table_file, table_line, c.header,
                             fmt::format("[{}] {} of the template is a {}, not a value", c.table,
                                         c.key, node->is_table() ? "table" : "list"));
        const auto& src = node->source();
        splices.push_back({offset_of(template_text, src.begin.line, src.begin.column),
                           offset_of(template_text, src.end.line, src.end.column),
                           toml_value(c, cell, table_file, table_line)});
    }
    std::sort(splices.begin(), splices.end(),
              [](const Splice& a, const Splice& b) { return a.begin > b.begin; });
    std::string out(template_text);
    for (const auto& s : splices)
        out.replace(s.begin, s.end - s.begin, s.text);
    return out;
}

std::vector<studies::BatchCase> read_case_table(const std::string& template_path,
                                                const std::string& table_path) {
    // Both are inputs no output of the command may replace.
    files::register_input(template_path, "the template case file");
    files::register_input(table_path, "the --table CSV");
    const std::string text = read_text(template_path);
    CaseDocument::from_string(text, template_path); // the template itself must parse
    const DataTable table = DataTable::read(table_path);
    // The header is the first line that is neither blank nor a comment (DataTable's rule).
    int header_line = 1;
    {
        std::istringstream in(read_text(table_path));
        for (std::string line; std::getline(in, line); ++header_line) {
            const std::string t = trim(line);
            if (!t.empty() && t != "\r" && t[0] != '#')
                break;
        }
    }
    std::vector<CaseTableColumn> columns;
    for (std::size_t k = 0; k < table.columns().size(); ++k) {
        columns.push_back(read_column(table, k, header_line));
        const CaseTableColumn& c = columns.back();
        for (std::size_t j = 0; j + 1 < columns.size(); ++j)
            if (columns[j].table == c.table && columns[j].key == c.key) // the last would win
                throw InputError(table.file(), header_line, "column \"" + c.header + "\"",
                                 fmt::format("the key {}.{} is also column {} (\"{}\"): one "
                                             "column a key",
                                             c.table, c.key, j + 1, columns[j].header));
    }
    // Messages of a row name the template (its lines are kept) and the row; the row's
    // name keeps the template's folder, against which relative paths are resolved.
    const std::string table_name = std::filesystem::path(table_path).filename().string();
    std::vector<studies::BatchCase> cases;
    for (std::size_t row = 0; row < table.size(); ++row) {
        const std::string name = fmt::format("{}:{}", table_path, table.line(row));
        const std::string read_as =
            fmt::format("{} (row {} of {})", template_path, table.line(row), table_name);
        std::vector<std::string> cells;
        for (std::size_t k = 0; k < columns.size(); ++k)
            cells.push_back(table.text(row, k));
        try {
            const std::string row_text =
                apply_case_row(text, template_path, columns, cells, table_path, table.line(row));
            cases.push_back(batch_case_of(
                read_case_string(row_text, {.sweep = true, .uncertainty = true}, read_as), name));
        } catch (const InputError& e) {
            studies::BatchCase failed;
            failed.name = files::printable(name);
            failed.read_error = e.what();
            cases.push_back(std::move(failed));
        }
    }
    return cases; // DataTable refuses a table without rows
}

} // namespace rockshed::input
