#pragma once
// The error of bad input and the allowed interval of a number: what every reader and
// data table of the input library reports in, without TOML (toml_reader.hpp reads the
// values; the definitions are in src/input/toml_reader.cpp).
#include <limits>
#include <stdexcept>
#include <string>

namespace rockshed::input {

/// Bad input: the message already reads "FILE:LINE: [table] key: what is wrong"
/// ("FILE:LINE:COLUMN: ..." where the column is known, a syntax error).
class InputError : public std::runtime_error {
  public:
    InputError(std::string file, int line, std::string key, const std::string& what);
    InputError(std::string file, int line, int column, std::string key, const std::string& what);
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    int column() const { return column_; }
    const std::string& key() const { return key_; }

  private:
    std::string file_;
    int line_;
    int column_ = 0;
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
    static Range non_negative() {
        return {0.0, std::numeric_limits<double>::infinity(), true, true};
    }
    static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
    static Range open(double lo, double hi) { return {lo, hi, false, false}; }
    static Range any() { return {}; }
};

} // namespace rockshed::input
