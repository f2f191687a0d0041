#pragma once
// The error of bad input and the allowed interval of a number: what every reader and
// data table of the input library reports in, without TOML (toml_reader.hpp reads the
// values; InputError is defined in src/input/toml_reader.cpp).
#include "rockshed/core/range.hpp"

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

/// An allowed interval for a number (core/range.hpp, the one range of the program).
using core::Range;

} // namespace rockshed::input
