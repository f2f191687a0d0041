#pragma once
// `rockshed batch TEMPLATE.toml --table cases.csv`: one case per row of a spreadsheet
// table applied to a template case file.
//
// The table is CSV (input/data_table.hpp: a header row, "quoted" cells, '#' comments).
// Each column names a case key by its dotted path, `block.mass`, `impact.height`,
// `cushion.wave_speed.value`, optionally with a unit in brackets: `block.mass [t]`.
// A row's cell replaces the template's value of that key; an empty cell keeps it. The
// template must give every key the table sets (any value), so that an error in a row
// names the template's line of that key; the key must be in the case schema and the
// unit one of the key's quantity (unit_table() below; without a unit, the case file's
// own unit). Each row becomes one case of the batch, named "TABLE:LINE", that is read
// and validated as a case file would be; a row that does not read is a failed row.
//
// The units here are a small table local to this feature (SI factors of the units an
// engineer's spreadsheet uses); the case-file unit strings are a
// separate table.
#include "rockshed/input/case_schema.hpp"
#include "rockshed/studies/batch.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace rockshed::input {

/// A unit a table header may give: value in the case file's unit = value × factor.
struct TableUnit {
    Quantity quantity;
    std::string_view unit; ///< as written in the header: "t", "kN/m2"
    double factor;         ///< to the case file's unit of the quantity (kg, Pa, deg, ...)
};
const std::vector<TableUnit>& table_unit_table();

/// One column of a case table: the key it sets and the factor of its unit.
struct CaseTableColumn {
    std::string header;  ///< as written: "block.mass [t]"
    std::string table;   ///< "block"
    std::string key;     ///< "mass"
    std::string unit;    ///< "t" ("" : the case file's unit)
    double factor = 1.0; ///< to the case file's unit
    const KeySpec* spec = nullptr;
};

/// The text of the template with the row's cells in place of its values. Throws
/// InputError naming the table's file, line and column.
std::string apply_case_row(std::string_view template_text, const std::string& template_name,
                           const std::vector<CaseTableColumn>& columns,
                           const std::vector<std::string>& cells, const std::string& table_file,
                           int table_line);

/// The cases of a batch from a template and a table, one per row, in table order.
/// Throws InputError for a bad header (unknown key, a unit of another quantity, a key
/// the template does not give) or an unreadable file; a row whose case does not read
/// is a case carrying its error (studies::BatchCase::read_error).
std::vector<studies::BatchCase> read_case_table(const std::string& template_path,
                                                const std::string& table_path);

} // namespace rockshed::input
