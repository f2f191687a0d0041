#include "toml_syntax.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <optional>
#include <vector>

namespace rockshed::input {

namespace {

/// toml++'s description (a part of it) and the plain words that replace it; the first
/// row that matches is used. {key} and {table} are the line's key and table.
struct SyntaxHint {
    std::string_view raw;
    std::string_view plain;
};

constexpr SyntaxHint syntax_hints[] = {
    {"redefine existing table", "the table is given twice{first}: merge the two into one"},
    {"cannot redefine existing", "the key is given twice in this table{first}: keep one"},
    {"invalid utf-8", "the file is not UTF-8 text (a binary file, or another encoding): a case "
                      "file is TOML text"},
    {"expected value, saw", "no value after '=': give a number (2000.0), a \"string\" in double "
                            "quotes, or true or false"},
    {"could not determine value type", "not a value: give a number (2000.0), a \"string\" in "
                                       "double quotes, or true or false"},
    {"could not be interpreted as a value", "the number is out of range (a real number is "
                                            "below 1.8e308 in magnitude)"},
    {"not representable in 64 bits", "the whole number is out of range (at most "
                                     "9223372036854775807); write it as a real number (1e20)"},
    {"expected '=', saw ':'", "a key and its value are joined by '=' (key = value), not ':'"},
    {"expected '=', saw", "after the key comes '=' (key = value); a key is one word: write "
                          "wave_speed, not wave speed"},
    {"pair: expected a comment or whitespace, saw ','", "a number has no thousands separator: "
                                                        "write 2000 or 2_000 (a list of values "
                                                        "is an array: [1, 2])"},
    {"pair: expected a comment or whitespace", "something follows the value on its line: a "
                                               "unit goes inside the quotes with the number "
                                               "(mass = \"2 t\"), a comment after #"},
    {"header: expected a comment or whitespace", "after a table header [name] only a comment "
                                                 "(#) may follow on its line"},
    {"header: expected ']'", "the table header has no closing ']': write [name]"},
    {"control characters other than TAB", "the string has no closing quote on its line (a "
                                          "string is one line: \"text\")"},
    {"encountered end-of-file", "the file ends inside a value: a closing quote, ']' or '}' is "
                                "missing"},
    {"parsing boolean", "true and false are written in lower case"},
    {"parsing date", "not a valid date or time (and no key of a case file takes one)"},
    {"inline table", "an inline table { key = value, ... } closes with '}' on its line"},
    {"parsing array", "an array [a, b] is not closed with ']'"},
    {"root table: expected keys, tables", "a line is a table header [name], key = value, or a "
                                          "comment (#)"},
    {"underscores may only follow digits", "not a number: an underscore stands only between "
                                           "digits (2_000)"},
    {"parsing floating-point", "not a number: write it as 2000, 2000.0 or 2.0e3"},
    {"integer", "not a number: write it as 2000, 2000.0 or 2.0e3"},
};

std::string trim(std::string_view s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string_view::npos)
        return {};
    return std::string(s.substr(b, s.find_last_not_of(" \t\r") - b + 1));
}

std::vector<std::string_view> lines_of(std::string_view text) {
    std::vector<std::string_view> lines;
    for (std::size_t at = 0; at <= text.size();) {
        const std::size_t end = std::min(text.find('\n', at), text.size());
        lines.push_back(text.substr(at, end - at));
        at = end + 1;
    }
    return lines;
}

/// The table a header line opens ("block" of "[block]", "x" of "[[x]]"), if it is one.
std::optional<std::string> header_of(std::string_view line) {
    std::string t = trim(line.substr(0, std::min(line.find('#'), line.size())));
    if (t.empty() || t.front() != '[')
        return std::nullopt;
    t.erase(0, t.find_first_not_of('['));
    t = t.substr(0, t.find(']'));
    return trim(t);
}

/// The key of a key = value line: before the '=', else the first word ("mass" of
/// "mass: 2.0").
std::string key_of(std::string_view line) {
    const std::size_t eq = line.find('=');
    if (eq != std::string_view::npos)
        return trim(line.substr(0, eq));
    const std::string t = trim(line);
    return t.substr(0, std::min(t.find_first_of(" \t:"), t.size()));
}

/// Where the problem is: the table of the line and its key (or the header itself), and
/// the line an earlier definition of the same key or table is on (0 if none).
struct Place {
    std::string table;
    std::string key;
    bool header = false;
    int first = 0;
};

Place place_of(const std::vector<std::string_view>& lines, int line) {
    Place p;
    const std::size_t at = static_cast<std::size_t>(std::max(line, 1) - 1);
    if (at >= lines.size())
        return p;
    if (auto h = header_of(lines[at])) {
        p.table = *h, p.header = true;
    } else {
        p.key = key_of(lines[at]);
        for (std::size_t k = at; k-- > 0;)
            if (auto above = header_of(lines[k])) {
                p.table = *above;
                break;
            }
    }
    std::string table; // the table of each earlier line
    for (std::size_t k = 0; k < at && p.first == 0; ++k) {
        if (auto h = header_of(lines[k])) {
            table = *h;
            if (p.header && table == p.table)
                p.first = static_cast<int>(k + 1);
        } else if (!p.header && !p.key.empty() && table == p.table && key_of(lines[k]) == p.key) {
            p.first = static_cast<int>(k + 1);
        }
    }
    return p;
}

std::string named(const Place& p) {
    if (p.header || p.key.empty())
        return p.table.empty() ? "syntax" : "[" + p.table + "]";
    return p.table.empty() ? p.key : fmt::format("[{}] {}", p.table, p.key);
}

std::string plain_words(std::string_view description, const Place& p) {
    std::string lower(description);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const SyntaxHint& h : syntax_hints) {
        std::string raw(h.raw);
        std::transform(raw.begin(), raw.end(), raw.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (lower.find(raw) == std::string::npos)
            continue;
        std::string out(h.plain);
        const std::string first = p.first > 0 ? fmt::format(" (first at line {})", p.first) : "";
        if (const auto at = out.find("{first}"); at != std::string::npos)
            out.replace(at, 7, first);
        return out;
    }
    // Another parser text: its words, without the parser's framing.
    const std::string_view framing = "Error while parsing ";
    std::string_view rest = description;
    if (rest.substr(0, framing.size()) == framing)
        rest.remove_prefix(framing.size());
    return "not valid TOML: " + std::string(rest);
}

} // namespace

InputError syntax_error(std::string_view text, const std::string& file,
                        const toml::parse_error& e) {
    const int line = static_cast<int>(e.source().begin.line);
    const int column = static_cast<int>(e.source().begin.column);
    const Place p = place_of(lines_of(text), line);
    // Bytes that are not UTF-8 make no key: the file is named.
    const bool not_text = e.description().find("utf-8") != std::string_view::npos;
    return InputError(file, line, column, not_text ? "file" : named(p),
                      plain_words(e.description(), p) + " (TOML syntax)");
}

} // namespace rockshed::input
