#pragma once
// One place that reads TOML: every value is fetched through a TableReader, which
// knows the file and the line of each key, records which keys were read, and turns
// every problem into an InputError that names file, line and key. `finish()` makes
// unknown keys (typos) errors, with a suggestion when a known key is close.
#include <toml++/toml.h>

#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace rockshed::io {

/// Bad input: the message already reads "FILE:LINE: [table] key: what is wrong".
class InputError : public std::runtime_error {
public:
    InputError(std::string file, int line, std::string key, const std::string& what);
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& key() const { return key_; }

private:
    std::string file_;
    int line_;
    std::string key_;
};

/// An allowed interval for a number, with the unit used in messages.
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_inclusive = true;
    bool hi_inclusive = true;
    bool contains(double x) const;
    std::string describe(const std::string& unit) const; ///< e.g. "> 0 kg", "in [0, 90) deg"

    static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
    static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
    static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
    static Range open(double lo, double hi) { return {lo, hi, false, false}; }
    static Range any() { return {}; }
};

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

class TableReader {
public:
    /// `path` is the dotted table name used in messages ("" for the root table).
    TableReader(const toml::table& table, std::string file, std::string path);

    // Numbers (integers are accepted where a float is asked). Non-finite values and
    // values outside `range` are errors that state the valid range.
    double number(const std::string& key, const std::string& unit, Range range = Range::any());
    std::optional<double> optional_number(const std::string& key, const std::string& unit,
                                          Range range = Range::any());
    double number_or(const std::string& key, double fallback, const std::string& unit,
                     Range range = Range::any());
    long long integer(const std::string& key, Range range = Range::any());
    long long integer_or(const std::string& key, long long fallback, Range range = Range::any());

    bool boolean_or(const std::string& key, bool fallback);
    std::string string(const std::string& key);
    std::optional<std::string> optional_string(const std::string& key);
    /// A string that must be one of `allowed`; the error lists them.
    std::string one_of(const std::string& key, const std::vector<std::string>& allowed);
    std::optional<std::string> optional_one_of(const std::string& key,
                                               const std::vector<std::string>& allowed);

    TableReader table(const std::string& key);
    std::optional<TableReader> optional_table(const std::string& key);
    /// An array of arrays of numbers, e.g. points = [[0.0, 0.0], [0.5, 0.1]].
    std::vector<std::vector<double>> number_rows(const std::string& key, std::size_t row_length,
                                                 const std::string& unit);
    /// An array of numbers, e.g. values = [1.0, 2.0].
    std::vector<double> number_list(const std::string& key, const std::string& unit,
                                    Range range = Range::any());

    bool has(const std::string& key) const;
    /// Errors for any key in this table that was never read (typo guard).
    void finish() const;

    /// An InputError pointing at `key` (or at the table when the key is absent).
    [[nodiscard]] InputError error(const std::string& key, const std::string& what) const;
    int line_of(const std::string& key) const;
    const std::string& file() const { return file_; }
    const std::string& path() const { return path_; }
    const toml::table& raw() const { return *table_; }

private:
    const toml::node& required(const std::string& key);
    std::string describe_type(const toml::node& node) const;
    double checked_number(const std::string& key, const toml::node& node, const std::string& unit,
                          Range range);

    const toml::table* table_;
    std::string file_;
    std::string path_;
    mutable std::set<std::string> read_;
};

} // namespace rockshed::io
