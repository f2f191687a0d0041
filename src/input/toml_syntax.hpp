#pragma once
// A TOML syntax error in plain words: toml++'s parser text ("Error while parsing
// key-value pair: expected '=', saw ':'") becomes what is wrong and how to write it,
// at file:line:column, naming the table and the key of the line.
#include "rockshed/input/toml_reader.hpp"

#include <string>
#include <string_view>

namespace rockshed::input {

/// The InputError of a parse error of `text` (the file `file`).
InputError syntax_error(std::string_view text, const std::string& file, const toml::parse_error& e);

} // namespace rockshed::input
