#include "rockshed/input/data_table.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/files/file_name.hpp"
#include "rockshed/files/output_file.hpp"
#include "rockshed/input/toml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rockshed::input {

namespace {

std::string trim(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
        ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
        --e;
    return std::string(s.substr(b, e - b));
}

std::string lower(std::string s) {
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string list_quoted(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& s : items)
        out += (out.empty() ? "" : ", ") + fmt::format("\"{}\"", s);
    return out;
}

} // namespace

std::vector<std::string> split_csv_line(std::string_view line, const std::string& file,
                                        int line_no) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false, was_quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                cell += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                cell += c;
            }
        } else if (c == '"' && trim(cell).empty()) {
            quoted = was_quoted = true;
            cell.clear();
        } else if (c == ',') {
            cells.push_back(was_quoted ? cell : trim(cell));
            cell.clear();
            was_quoted = false;
        } else {
            cell += c;
        }
    }
    if (quoted)
        throw InputError(file, line_no, "row", "unterminated quoted cell");
    cells.push_back(was_quoted ? cell : trim(cell));
    return cells;
}

DataTable DataTable::parse(std::string_view text, const std::string& name) {
    DataTable t;
    t.file_ = name;
    std::istringstream in{std::string(text)};
    std::string raw;
    int line_no = 0;
    while (std::getline(in, raw)) {
        ++line_no;
        if (!raw.empty() && raw.back() == '\r')
            raw.pop_back();
        if (line_no == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0)
            raw.erase(0, 3); // UTF-8 byte-order mark (spreadsheet exports)
        const std::string stripped = trim(raw);
        if (stripped.empty() || stripped.front() == '#')
            continue;
        auto cells = split_csv_line(raw, name, line_no);
        // Cells reach reports and messages (a material's name): printable text only.
        for (std::size_t k = 0; k < cells.size(); ++k)
            for (const char ch : cells[k])
                if (const auto c = static_cast<unsigned char>(ch); c < 0x20 || c == 0x7f)
                    throw InputError(name, line_no, fmt::format("cell {}", k + 1),
                                     fmt::format("holds the control character U+{:04X}: a cell "
                                                 "is printable text",
                                                 static_cast<unsigned>(c)));
        if (t.columns_.empty()) {
            for (std::size_t c = 0; c < cells.size(); ++c) {
                if (cells[c].empty())
                    throw InputError(name, line_no, fmt::format("column {}", c + 1),
                                     "empty column name in the header");
                for (std::size_t d = 0; d < c; ++d)
                    if (cells[d] == cells[c])
                        throw InputError(name, line_no, cells[c],
                                         "column name repeated in the header");
            }
            t.columns_ = std::move(cells);
            t.header_line_ = line_no;
            continue;
        }
        if (cells.size() != t.columns_.size())
            throw InputError(name, line_no, "row",
                             fmt::format("{} {}, the header (line {}) has {} columns ({}): give "
                                         "every column a cell (an empty one for none)",
                                         cells.size(), cells.size() == 1 ? "cell" : "cells",
                                         t.header_line_, t.columns_.size(),
                                         fmt::join(t.columns_, ", ")));
        if (t.rows_.size() >= max_data_rows)
            throw InputError(
                name, line_no, "rows",
                fmt::format("more than {} data rows, the bound of a data table", max_data_rows));
        t.rows_.push_back(std::move(cells));
        t.lines_.push_back(line_no);
    }
    if (t.columns_.empty())
        throw InputError(name, 0, "header", "no header row (the file is empty)");
    if (t.rows_.empty())
        throw InputError(name, line_no, "rows", "the file has a header but no data rows");
    return t;
}

DataTable DataTable::read(const std::string& path) {
    // Only a regular file of sane size: a device (/dev/zero) or a FIFO would never end.
    constexpr std::uintmax_t max_bytes = 64u << 20; // 64 MiB: far above any test table
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw InputError(path, 0, "file",
                         std::filesystem::exists(path, ec)
                             ? "not a regular file (a device or a pipe is not a data table)"
                             : "cannot open the data file");
    if (std::filesystem::file_size(path, ec) > max_bytes)
        throw InputError(path, 0, "file", "larger than 64 MiB: not a data table");
    files::register_input(path, "the data table"); // never replaced by an output
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path, 0, "file", "cannot open the data file");
    std::ostringstream buf;
    buf << in.rdbuf();
    return parse(buf.str(), path);
}

bool DataTable::has_column(const std::string& name) const {
    return std::find(columns_.begin(), columns_.end(), name) != columns_.end();
}

std::size_t DataTable::column(const std::string& name) const {
    const auto it = std::find(columns_.begin(), columns_.end(), name);
    if (it == columns_.end()) {
        // A column named without its unit suffix ("Dr" for "Dr_percent") or misspelt.
        std::string hint;
        for (const std::string& c : columns_)
            if (name.rfind(c + "_", 0) == 0)
                hint = fmt::format("; rename the column \"{}\" to \"{}\": the unit is part of "
                                   "the name",
                                   c, name);
        // A near miss that is itself a column of the data (Dr_percent for Dc_percent) is
        // another measure, not a typo.
        const std::vector<std::string_view> standard{material_column,
                                                     specimen_column,
                                                     wave_speed_column,
                                                     modified_wave_speed_column,
                                                     column_name(DensityPredictor::Dr),
                                                     column_name(DensityPredictor::Dc)};
        std::vector<std::string> typos;
        for (const std::string& c : columns_)
            if (std::find(standard.begin(), standard.end(), c) == standard.end())
                typos.push_back(c);
        if (hint.empty())
            if (auto near = near_miss(name, typos))
                hint = fmt::format("; rename the column \"{}\" to \"{}\"", *near, name);
        throw InputError(file_, header_line_, "header",
                         fmt::format("no column \"{}\"{} (the columns are {})", name, hint,
                                     list_quoted(columns_)));
    }
    return static_cast<std::size_t>(it - columns_.begin());
}

double DataTable::number(std::size_t row, std::size_t col) const {
    const std::string& cell = rows_[row][col];
    double x = 0.0;
    const char* end = cell.data() + cell.size();
    const auto [ptr, ec] = std::from_chars(cell.data(), end, x);
    if (cell.empty() || ec != std::errc() || ptr != end)
        throw error(row, col, fmt::format("expected a number, got \"{}\"", cell));
    if (!std::isfinite(x))
        throw error(row, col, fmt::format("must be finite (got \"{}\")", cell));
    return x;
}

InputError DataTable::error(std::size_t row, std::size_t col, const std::string& what) const {
    return InputError(file_, lines_[row], fmt::format("column {}", columns_[col]), what);
}

InputError DataTable::error(const std::string& what) const {
    return InputError(file_, 0, "data", what);
}

const std::vector<ChoiceKeyword<DensityPredictor>>& density_predictor_table() {
    static const std::vector<ChoiceKeyword<DensityPredictor>> table = {
        {DensityPredictor::Dr, "Dr"}, {DensityPredictor::Dc, "Dc"}};
    return table;
}

const std::vector<std::string>& density_predictor_keywords() {
    static const std::vector<std::string> k = [] {
        std::vector<std::string> out;
        for (const auto& e : density_predictor_table())
            out.emplace_back(e.keyword);
        return out;
    }();
    return k;
}

DensityPredictor parse_density_predictor(const std::string& keyword) {
    if (const auto p = choice_in(density_predictor_table(), keyword))
        return *p;
    throw std::invalid_argument(
        fmt::format("unknown predictor \"{}\"; expected \"Dr\" or \"Dc\"", keyword));
}

std::string_view keyword(DensityPredictor p) {
    return keyword_in(density_predictor_table(), p);
}
std::string_view column_name(DensityPredictor p) {
    return p == DensityPredictor::Dr ? "Dr_percent" : "Dc_percent";
}
std::string_view describe(DensityPredictor p) {
    return p == DensityPredictor::Dr ? "relative density Dr" : "degree of compaction Dc";
}

std::vector<std::string> materials(const DataTable& table) {
    const std::size_t col = table.column(std::string(material_column));
    std::vector<std::string> found;
    for (std::size_t r = 0; r < table.size(); ++r) {
        const std::string& m = table.text(r, col);
        const bool seen = std::any_of(found.begin(), found.end(),
                                      [&](const auto& f) { return lower(f) == lower(m); });
        if (!seen)
            found.push_back(m);
    }
    return found;
}

bool has_material(const DataTable& table, const std::string& material) {
    for (const auto& m : materials(table))
        if (lower(m) == lower(material))
            return true;
    return false;
}

WaveSpeedPoints select_points(const DataTable& table, const std::string& material,
                              DensityPredictor predictor) {
    const std::size_t mat = table.column(std::string(material_column));
    const std::size_t x = table.column(std::string(column_name(predictor)));
    const std::size_t y = table.column(std::string(wave_speed_column));
    const bool has_specimen = table.has_column(std::string(specimen_column));
    WaveSpeedPoints pts;
    pts.file = files::printable(table.file()); // as reports show it
    pts.predictor = predictor;
    for (std::size_t r = 0; r < table.size(); ++r) {
        if (lower(table.text(r, mat)) != lower(material))
            continue;
        pts.material = table.text(r, mat);
        pts.specimens.push_back(
            has_specimen ? table.text(r, table.column(std::string(specimen_column))) : "");
        pts.lines.push_back(table.line(r));
        pts.density.push_back(table.number(r, x));
        pts.wave_speed.push_back(table.number(r, y));
        // A row no test can give is refused, not fitted: Dr and Dc as --at takes them,
        // Vσ as dem calibrate --target-wave-speed does.
        if (pts.density.back() < 0.0 || pts.density.back() > max_predictor_percent)
            throw table.error(r, x,
                              fmt::format("{:g} % is not a {}: expected 0 to {:g} %",
                                          pts.density.back(), describe(predictor),
                                          max_predictor_percent));
        if (!(pts.wave_speed.back() > 0.0) || pts.wave_speed.back() > max_wave_speed)
            throw table.error(r, y,
                              fmt::format("{:g} m/s is not a stress-wave velocity: expected "
                                          "> 0 and <= {:g} m/s",
                                          pts.wave_speed.back(), max_wave_speed));
    }
    if (pts.density.empty())
        throw table.error(fmt::format("unknown material \"{}\"; the file has {}", material,
                                      list_quoted(materials(table))));
    return pts;
}

core::LinearFit fit_points(const WaveSpeedPoints& points) {
    try {
        return core::fit_line(points.density, points.wave_speed);
    } catch (const ParameterError& e) {
        throw InputError(points.file, 0,
                         fmt::format("material \"{}\", predictor {}", points.material,
                                     keyword(points.predictor)),
                         e.what());
    }
}

std::optional<std::string> weak_fit_reason(const core::LinearFit& f, DensityPredictor p) {
    const bool low_r2 = f.r2 < weak_fit_r2;
    const bool few = f.n < weak_fit_points;
    if (!low_r2 && !few)
        return std::nullopt;
    std::string why;
    if (low_r2)
        why = fmt::format("R² = {:.2f}: {} explains only {:.0f} % of the scatter of Vσ", f.r2,
                          keyword(p), 100.0 * f.r2);
    if (few)
        why += fmt::format("{}only {} points (Student t with {} degrees of freedom)",
                           why.empty() ? "" : "; ", f.n, f.degrees_of_freedom());
    return why;
}

} // namespace rockshed::input
