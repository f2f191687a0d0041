#pragma once
// One place that reads TOML values: every value is fetched through a TableReader, which
// knows the file and the line of each key, records which keys were read, and turns
// every problem into an InputError that names file, line and key. A reader built on the
// case schema (input/case_schema.hpp) takes the unit, range and choices of each key from
// it; without a schema they are given with each call and `finish()` makes the keys that
// were never read (typos) errors, with a suggestion when a read key is close.
#include "rockshed/core/error.hpp"
#include "rockshed/input/input_error.hpp"

#include <toml++/toml.h>

#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rockshed::input {

/// The parsed document: parse errors become InputError with the file and line.
class TomlDocument {
  public:
    static TomlDocument from_file(const std::string& path);
    static TomlDocument from_string(std::string_view text, const std::string& name = "<string>");
    const toml::table& root() const { return root_; }
    const std::string& file() const { return file_; }

  private:
    toml::table root_;
    std::string file_;
};

class CaseSchema;
struct KeySpec;
struct TableSpec;

/// The closest of `candidates` to `name` if it is a likely typo of it (at most two
/// edits), for "did you mean".
std::optional<std::string> near_miss(const std::string& name,
                                     const std::vector<std::string>& candidates);

class TableReader {
  public:
    /// `path` is the dotted table name used in messages ("" for the root table). With a
    /// schema, the table must be one of its tables, and sub-tables are read with it.
    TableReader(const toml::table& table, std::string file, std::string path,
                const CaseSchema* schema = nullptr);

    // Reads whose unit, range and choices come from the schema (a key the schema does not
    // list for this table is a programming error: std::logic_error). Integers are accepted
    // where a float is asked, and so is a string with a unit of the key's quantity
    // ("5 t", input/case_schema.hpp quantity_table()), converted to the key's unit; a unit of
    // another quantity, non-finite values and values outside the range are errors that
    // state the units accepted or the valid range.
    double number(const std::string& key);
    std::optional<double> optional_number(const std::string& key);
    double number_or(const std::string& key, double fallback);
    long long integer(const std::string& key);
    long long integer_or(const std::string& key, long long fallback);
    std::string one_of(const std::string& key);
    std::optional<std::string> optional_one_of(const std::string& key);
    std::vector<double> number_list(const std::string& key);
    std::vector<std::vector<double>> number_rows(const std::string& key, std::size_t row_length);

    // The same with the unit and range given: for tables without a schema, and for keys
    // whose unit depends on another key (the values of a [sweep]).
    double number(const std::string& key, const std::string& unit, Range range = Range::any());
    std::optional<double> optional_number(const std::string& key, const std::string& unit,
                                          Range range = Range::any());
    double number_or(const std::string& key, double fallback, const std::string& unit,
                     Range range = Range::any());
    long long integer(const std::string& key, Range range);
    long long integer_or(const std::string& key, long long fallback, Range range);
    /// A string that must be one of `allowed`; the error lists them.
    std::string one_of(const std::string& key, const std::vector<std::string>& allowed);
    std::optional<std::string> optional_one_of(const std::string& key,
                                               const std::vector<std::string>& allowed);
    /// An array of arrays of numbers, e.g. points = [[0.0, 0.0], [0.5, 0.1]].
    std::vector<std::vector<double>> number_rows(const std::string& key, std::size_t row_length,
                                                 const std::string& unit);
    /// An array of numbers, e.g. values = [1.0, 2.0].
    std::vector<double> number_list(const std::string& key, const std::string& unit,
                                    Range range = Range::any());

    bool boolean_or(const std::string& key, bool fallback);
    std::string string(const std::string& key);
    std::optional<std::string> optional_string(const std::string& key);

    TableReader table(const std::string& key);
    std::optional<TableReader> optional_table(const std::string& key);

    bool has(const std::string& key) const;
    /// Errors for keys of this table that were never read. Without a schema they are
    /// unknown keys (typo guard). With one, the names were checked against it already
    /// (CaseSchema::check), so they are keys, or sub-tables of the same part, that the
    /// settings read make irrelevant; `context` says which ("with distribution = ...").
    /// Sub-tables of other parts are left to their own readers.
    void finish(std::string_view context = {}) const;

    /// An InputError pointing at `key` (or at the table when the key is absent).
    [[nodiscard]] InputError error(const std::string& key, const std::string& what) const;
    int line_of(const std::string& key) const;
    const std::string& file() const { return file_; }
    const std::string& path() const { return path_; }
    const toml::table& raw() const { return *table_; }
    const TableSpec* spec() const { return spec_; }

  private:
    const toml::node& required(const std::string& key);
    std::string missing_text(const std::string& key, bool is_table) const;
    void mark_read(const std::string& key);
    const KeySpec& spec_of(const std::string& key) const;
    std::string describe_type(const toml::node& node) const;
    double checked_number(const std::string& key, const toml::node& node, const std::string& unit,
                          Range range);
    /// A TOML number, or a string with a unit of the quantity whose case unit is `unit`
    /// ("5 t" for "kg") in that unit; nullopt for any other value. A string whose unit
    /// does not fit is an error at `key`, prefixed with `item` ("item 2: ").
    std::optional<double> number_or_quantity(const std::string& key, const toml::node& node,
                                             const std::string& unit,
                                             const std::string& item) const;

    const toml::table* table_;
    std::string file_;
    std::string path_;
    const CaseSchema* schema_ = nullptr;
    const TableSpec* spec_ = nullptr;
    mutable std::set<std::string> read_;
};

/// Where the values handed to core or dem were given. Core and dem name the offending
/// field by its case-file key (ParameterError::key()); this maps the key to the table it
/// came from, so that the InputError names that table's file line. It keeps pointers to
/// the tables: they must outlive it.
class KeyOrigins {
  public:
    /// `fallback`: the table named for a key that no other table gave.
    explicit KeyOrigins(const TableReader& fallback) : fallback_(&fallback) {}
    /// A table the values may be given in; the first one that has the key is named, else
    /// (a default was used) the first whose schema holds the key.
    KeyOrigins& given_in(const TableReader& table);
    KeyOrigins& given_in(const std::optional<TableReader>& table);
    /// A value taken from `table` under the same key when no given_in table has it
    /// (e.g. the DEM's velocity from [impact]).
    KeyOrigins& taken_from(const std::string& key, const TableReader& table);

    [[nodiscard]] InputError error(const ParameterError& e) const;

  private:
    const TableReader* fallback_;
    std::vector<const TableReader*> given_;
    std::vector<std::pair<std::string, const TableReader*>> taken_;
};

/// Runs a core or dem constructor or validator; its ParameterError becomes an
/// InputError at the key's table.
template <class F> auto in_tables(const KeyOrigins& origins, F&& f) {
    try {
        return f();
    } catch (const ParameterError& e) {
        throw origins.error(e);
    }
}
template <class F> auto in_table(const TableReader& table, F&& f) {
    return in_tables(KeyOrigins(table), std::forward<F>(f));
}

} // namespace rockshed::input
