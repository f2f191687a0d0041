#pragma once
// A file's name as reports and messages show it. A path may hold any byte but "/" and
// NUL: a newline, an escape sequence (ESC [ 31 m) or a carriage return in a case file's
// name would break a report's lines, a CSV row or a terminal. Everywhere a path (or a
// message holding one) is printed, it goes through printable() first.
#include <string>
#include <string_view>

namespace rockshed::files {

/// `text` with every control character (U+0000–U+001F, U+007F) written as \xNN, so that
/// it is one line of printable text; every other byte (UTF-8 included) as it is.
std::string printable(std::string_view text);

} // namespace rockshed::files
