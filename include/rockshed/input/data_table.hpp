#pragma once
// Reference data files (data/*.csv): a header row of column names, then one row per
// record; cells separated by commas, optionally "quoted"; blank lines and lines
// starting with '#' are skipped. Every problem is an InputError naming the file, the
// line of the row and the column.
#include "rockshed/core/wave_speed_regression.hpp"
#include "rockshed/input/choice_keyword.hpp"
#include "rockshed/input/input_error.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rockshed::input {

/// The cells of one CSV line: a quoted cell may hold commas and "" for a quote; unquoted
/// cells are trimmed. Throws InputError naming `file` and `line_no` on an open quote.
std::vector<std::string> split_csv_line(std::string_view line, const std::string& file,
                                        int line_no);

class DataTable {
  public:
    /// Parses CSV text; `name` stands for the file in messages.
    static DataTable parse(std::string_view text, const std::string& name);
    /// Reads and parses a file. Throws InputError (also when it cannot be opened).
    static DataTable read(const std::string& path);

    const std::string& file() const { return file_; }
    const std::vector<std::string>& columns() const { return columns_; }
    std::size_t size() const { return rows_.size(); }
    int line(std::size_t row) const { return lines_[row]; }

    bool has_column(const std::string& name) const;
    /// Index of a column; the error lists the columns the file has.
    std::size_t column(const std::string& name) const;
    const std::string& text(std::size_t row, std::size_t col) const { return rows_[row][col]; }
    /// A finite number, or an InputError "FILE:LINE: column NAME: expected a number, got "x"".
    double number(std::size_t row, std::size_t col) const;

    /// An InputError at a row (line) and column.
    [[nodiscard]] InputError error(std::size_t row, std::size_t col, const std::string& what) const;
    /// An InputError about the whole file.
    [[nodiscard]] InputError error(const std::string& what) const;

  private:
    std::string file_;
    std::vector<std::string> columns_;
    std::vector<std::vector<std::string>> rows_;
    std::vector<int> lines_;
    int header_line_ = 0; ///< the header's line in the file
};

/// The density measure a wave-speed regression uses as predictor.
enum class DensityPredictor { Dr, Dc };
/// Its keyword table: {Dr, "Dr"}, {Dc, "Dc"} (case files, --predictor, reports).
const std::vector<ChoiceKeyword<DensityPredictor>>& density_predictor_table();
const std::vector<std::string>& density_predictor_keywords(); ///< {"Dr", "Dc"}, of the table
DensityPredictor
parse_density_predictor(const std::string& keyword); ///< throws std::invalid_argument
std::string_view keyword(DensityPredictor p);        ///< "Dr" | "Dc"
std::string_view column_name(DensityPredictor p);    ///< "Dr_percent" | "Dc_percent"
std::string_view describe(DensityPredictor p);       ///< "relative density Dr" …

/// Column names of the wave-speed data layout (data/README.md).
inline constexpr std::string_view material_column = "material";
inline constexpr std::string_view specimen_column = "specimen";
inline constexpr std::string_view wave_speed_column = "wave_speed_m_s";
inline constexpr std::string_view modified_wave_speed_column = "modified_wave_speed_m_s";

/// The bounds of a data row that select_points takes: Dr or Dc in [0, 200] % (the range
/// of wave-speed fit --at) and Vσ in (0, 10 000] m/s (dem calibrate --target-wave-speed).
inline constexpr double max_predictor_percent = 200.0; ///< [%]
inline constexpr double max_wave_speed = 1.0e4;        ///< [m/s]

/// The most data rows a table may have (a data table, a --table CSV): counted before
/// each row is kept, like the case file's bounds (README "What happens on bad input").
inline constexpr std::size_t max_data_rows = 100000;

/// The points of one material (matched case-insensitively), in file order.
struct WaveSpeedPoints {
    std::string file;
    std::string material; ///< as the file spells it
    DensityPredictor predictor = DensityPredictor::Dr;
    std::vector<std::string> specimens; ///< "" if the file has no specimen column
    std::vector<int> lines;             ///< file line of each point
    std::vector<double> density;        ///< predictor [%]
    std::vector<double> wave_speed;     ///< measured Vσ [m/s]
};

/// Materials in the file, in order of first appearance.
std::vector<std::string> materials(const DataTable& table);
/// Whether the file has rows of `material` (case-insensitive).
bool has_material(const DataTable& table, const std::string& material);
/// The points of `material`. Unknown material: an InputError listing the materials.
WaveSpeedPoints select_points(const DataTable& table, const std::string& material,
                              DensityPredictor predictor);
/// A fit with R² below this, or on fewer points, is weak: warned wherever it is used.
inline constexpr double weak_fit_r2 = 0.5;
inline constexpr std::size_t weak_fit_points = 5;
/// Why a fit is weak ("R² = 0.01: Dc explains only 1 % of the scatter of Vσ; only 3
/// points (...)"), nullopt if it is not.
std::optional<std::string> weak_fit_reason(const core::LinearFit& fit, DensityPredictor p);

/// Fits the line to the points; core's errors (too few points, constant predictor)
/// become InputErrors naming the file and the material.
core::LinearFit fit_points(const WaveSpeedPoints& points);

} // namespace rockshed::input
