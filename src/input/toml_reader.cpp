#include "rockshed/input/toml_reader.hpp"

#include "rockshed/files/file_name.hpp"
#include "rockshed/files/output_file.hpp"
#include "rockshed/input/case_schema.hpp"
#include "toml_syntax.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace rockshed::input {

namespace {

std::string location(const std::string& file, int line, int column = 0) {
    if (line > 0 && column > 0)
        return fmt::format("{}:{}:{}", file, line, column);
    return line > 0 ? fmt::format("{}:{}", file, line) : file;
}

std::string qualified(const std::string& path, const std::string& key) {
    if (path.empty())
        return key;
    if (key.empty())
        return fmt::format("[{}]", path);
    return fmt::format("[{}] {}", path, key);
}

std::string compose(const std::string& file, int line, int column, const std::string& key,
                    const std::string& what) {
    return fmt::format("{}: {}: {}", location(file, line, column), key, what);
}

// Levenshtein distance, for "did you mean" on unknown keys.
std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] =
                std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
            diag = up;
        }
    }
    return row[b.size()];
}

std::string format_number(double x) {
    return fmt::format("{:g}", x);
}

// A TOML float or integer as a double; empty for any other type.
std::optional<double> as_number(const toml::node& node) {
    if (auto f = node.value_exact<double>())
        return *f;
    if (auto i = node.value_exact<int64_t>())
        return static_cast<double>(*i);
    return std::nullopt;
}

} // namespace

std::optional<std::string> near_miss(const std::string& name,
                                     const std::vector<std::string>& candidates) {
    std::optional<std::string> best;
    std::size_t best_distance = 3; // two edits at most: a typo, not another word
    for (const auto& c : candidates) {
        const std::size_t d = edit_distance(name, c);
        if (d < best_distance) {
            best_distance = d;
            best = c;
        }
    }
    return best;
}

InputError::InputError(std::string file, int line, std::string key, const std::string& what)
    : InputError(std::move(file), line, 0, std::move(key), what) {}

InputError::InputError(std::string file, int line, int column, std::string key,
                       const std::string& what)
    // A file name or a key may hold control characters: the message is one line of text.
    : std::runtime_error(files::printable(compose(file, line, column, key, what))),
      file_(std::move(file)), line_(line), column_(column), key_(std::move(key)) {}

TomlDocument TomlDocument::from_file(const std::string& path) {
    TomlDocument doc;
    doc.file_ = path;
    // The bound of a case file, before parsing: 1 MiB holds a profile of the most points
    // (10 000, ~0.3 MB) three times over and parses in about a quarter of a second.
    constexpr std::uintmax_t max_case_file_bytes = 1u << 20;
    std::error_code ec;
    // Only a regular file: a FIFO or a device (given, or an entry of a batch) would block
    // the parse or never end.
    if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
        throw InputError(path, 0, "file",
                         "not a regular file (a pipe or a device is not a case file)");
    const std::uintmax_t bytes =
        std::filesystem::is_regular_file(path, ec) ? std::filesystem::file_size(path, ec) : 0;
    if (!ec && bytes > max_case_file_bytes)
        throw InputError(path, 0, "size",
                         fmt::format("the file has {} bytes, more than the bound of {} for a case "
                                     "file (README \"What happens on bad input\")",
                                     bytes, max_case_file_bytes));
    files::register_input(path, "the case file"); // never replaced by an output
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in)
        throw InputError(path, 0, "file", "cannot read the case file");
    try {
        doc.root_ = toml::parse(text.str(), path);
    } catch (const toml::parse_error& e) {
        throw syntax_error(text.str(), path, e);
    }
    return doc;
}

TomlDocument TomlDocument::from_string(std::string_view text, const std::string& name) {
    TomlDocument doc;
    doc.file_ = name;
    try {
        doc.root_ = toml::parse(text, name);
    } catch (const toml::parse_error& e) {
        throw syntax_error(text, name, e);
    }
    return doc;
}

TableReader::TableReader(const toml::table& table, std::string file, std::string path,
                         const CaseSchema* schema)
    : table_(&table), file_(std::move(file)), path_(std::move(path)), schema_(schema) {
    if (schema_) {
        spec_ = schema_->table(path_);
        if (!spec_)
            throw std::logic_error("the case schema has no table [" + path_ + "]");
    }
}

void TableReader::mark_read(const std::string& key) {
    if (spec_ && !spec_->key(key) && !schema_->table(path_.empty() ? key : path_ + "." + key))
        throw std::logic_error(fmt::format("the case schema has no key {}", qualified(path_, key)));
    read_.insert(key);
}

const KeySpec& TableReader::spec_of(const std::string& key) const {
    const KeySpec* k = spec_ ? spec_->key(key) : nullptr;
    if (!k)
        throw std::logic_error(
            fmt::format("{}: the case schema gives no unit or range", qualified(path_, key)));
    return *k;
}

int TableReader::line_of(const std::string& key) const {
    if (const toml::node* node = table_->get(key)) {
        const auto line = node->source().begin.line;
        if (line > 0)
            return static_cast<int>(line);
    }
    return static_cast<int>(table_->source().begin.line);
}

InputError TableReader::error(const std::string& key, const std::string& what) const {
    return InputError(file_, line_of(key), qualified(path_, key), what);
}

bool TableReader::has(const std::string& key) const {
    return table_->contains(key);
}

std::string TableReader::describe_type(const toml::node& node) const {
    switch (node.type()) {
    case toml::node_type::string:
        return "a string";
    case toml::node_type::integer:
        return "an integer";
    case toml::node_type::floating_point:
        return "a number";
    case toml::node_type::boolean:
        return "a boolean";
    case toml::node_type::table:
        return "a table";
    case toml::node_type::array:
        return "an array";
    default:
        return "a date or time";
    }
}

const toml::node& TableReader::required(const std::string& key) {
    mark_read(key);
    const toml::node* node = table_->get(key);
    if (!node) {
        // A near miss among the keys the table has and nobody reads (with a schema: that it
        // does not know) is most likely the required key misspelt: point at its line.
        std::vector<std::string> strangers;
        for (const auto& [k, v] : *table_) {
            const std::string name(k.str());
            if (read_.count(name) || (spec_ && spec_->key(name)) ||
                (schema_ && schema_->table(path_.empty() ? name : path_ + "." + name)))
                continue;
            strangers.push_back(name);
        }
        const std::string child = path_.empty() ? key : path_ + "." + key;
        const bool is_table = schema_ && schema_->table(child);
        const std::string name = is_table ? "[" + child + "]" : qualified(path_, key);
        if (auto near = near_miss(key, strangers))
            throw InputError(file_, line_of(*near), name,
                             fmt::format("missing (required {}); \"{}\" here: did you mean \"{}\"?",
                                         is_table ? "table" : "key", *near, key));
        // A table the file lacks has no line; a key, the line of its table.
        throw InputError(file_, is_table ? 0 : static_cast<int>(table_->source().begin.line), name,
                         missing_text(key, is_table));
    }
    return *node;
}

// What a missing key or table is, and how to give it (from the schema).
std::string TableReader::missing_text(const std::string& key, bool is_table) const {
    if (is_table)
        return "missing (required table): this command needs it; docs/case-keys.md lists its keys";
    const KeySpec* k = spec_ ? spec_->key(key) : nullptr;
    if (!k)
        return "missing (required key)";
    std::string value = "a value";
    if (k->type == ValueType::Number || k->type == ValueType::NumberOrTable)
        value = k->unit().empty() ? "a number" : fmt::format("a number in {}", k->unit());
    else if (k->type == ValueType::Integer)
        value = "a whole number";
    else if (k->type == ValueType::String)
        value = "a \"text\"";
    else if (k->type == ValueType::Choice)
        value = fmt::format("\"{}\"", fmt::join(k->choices, "\" or \""));
    return fmt::format("missing (required key): add {} = {}{} (the {})", key, value,
                       path_.empty() ? "" : " to [" + path_ + "]", k->doc);
}

std::optional<double> TableReader::number_or_quantity(const std::string& key,
                                                      const toml::node& node,
                                                      const std::string& unit,
                                                      const std::string& item) const {
    if (auto x = as_number(node))
        return x;
    const auto text = node.value_exact<std::string>();
    const auto quantity = quantity_with_unit(unit);
    if (!text || !quantity)
        return std::nullopt;
    try {
        return parse_quantity(*text, *quantity);
    } catch (const std::invalid_argument& e) {
        throw error(key, item + e.what());
    }
}

namespace {

/// A subnormal number (0 < |x| < 2.2e-308) is no physical value: the model's arithmetic
/// on it underflows to 0 or overflows (a mass of 1e-320 kg never ends its first wave).
std::string subnormal_note(double x) {
    return std::fpclassify(x) == FP_SUBNORMAL
               ? fmt::format(", a subnormal number: below {:g} in magnitude",
                             std::numeric_limits<double>::min())
               : "";
}

/// The value as a message shows it: a subnormal one to its shortest exact digits (six
/// significant digits of 1e-320 read 9.99989e-321).
std::string shown(double x) {
    return std::fpclassify(x) == FP_SUBNORMAL ? fmt::format("{}", x) : format_number(x);
}

} // namespace

double TableReader::checked_number(const std::string& key, const toml::node& node,
                                   const std::string& unit, Range range) {
    const std::optional<double> value = number_or_quantity(key, node, unit, "");
    if (!value) {
        const auto quantity = quantity_with_unit(unit);
        throw error(key,
                    fmt::format("expected a number{}, got {}",
                                quantity ? fmt::format(" in {}, or a string with its unit ({})",
                                                       unit, accepted_units(*quantity))
                                         : std::string(unit.empty() ? "" : " in " + unit),
                                describe_type(node)));
    }
    const double x = *value;
    if (!std::isfinite(x))
        throw error(key, fmt::format("must be finite and {} (got {})", range.describe(unit), x));
    if (!range.contains(x) || std::fpclassify(x) == FP_SUBNORMAL)
        throw error(key, fmt::format("must be {} (got {}{})", range.describe(unit), shown(x),
                                     subnormal_note(x)));
    return x;
}

double TableReader::number(const std::string& key, const std::string& unit, Range range) {
    return checked_number(key, required(key), unit, range);
}

std::optional<double> TableReader::optional_number(const std::string& key, const std::string& unit,
                                                   Range range) {
    mark_read(key);
    const toml::node* node = table_->get(key);
    if (!node)
        return std::nullopt;
    return checked_number(key, *node, unit, range);
}

double TableReader::number_or(const std::string& key, double fallback, const std::string& unit,
                              Range range) {
    return optional_number(key, unit, range).value_or(fallback);
}

long long TableReader::integer(const std::string& key, Range range) {
    const toml::node& node = required(key);
    auto i = node.value_exact<int64_t>();
    if (!i)
        throw error(key, fmt::format("expected an integer, got {}", describe_type(node)));
    if (!range.contains(static_cast<double>(*i)))
        throw error(key, fmt::format("must be {} (got {})", range.describe(""), *i));
    return *i;
}

long long TableReader::integer_or(const std::string& key, long long fallback, Range range) {
    if (!has(key)) {
        mark_read(key);
        return fallback;
    }
    return integer(key, range);
}

bool TableReader::boolean_or(const std::string& key, bool fallback) {
    mark_read(key);
    const toml::node* node = table_->get(key);
    if (!node)
        return fallback;
    auto b = node->value_exact<bool>();
    if (!b)
        throw error(key, fmt::format("expected true or false, got {}", describe_type(*node)));
    return *b;
}

std::string TableReader::string(const std::string& key) {
    const toml::node& node = required(key);
    auto s = node.value_exact<std::string>();
    if (!s)
        throw error(key, fmt::format("expected a text in double quotes ({} = \"...\"), got {}", key,
                                     describe_type(node)));
    // Text reaches reports and messages: one line of printable characters, no NUL.
    for (const char ch : *s) {
        const auto c = static_cast<unsigned char>(ch);
        if (c < 0x20 || c == 0x7f)
            throw error(key, fmt::format("the text holds the control character U+{:04X}: a "
                                         "text value is one line of printable characters",
                                         static_cast<unsigned>(c)));
    }
    return *s;
}

std::optional<std::string> TableReader::optional_string(const std::string& key) {
    if (!has(key)) {
        mark_read(key);
        return std::nullopt;
    }
    return string(key);
}

std::string TableReader::one_of(const std::string& key, const std::vector<std::string>& allowed) {
    std::string list;
    for (const auto& a : allowed)
        list += (list.empty() ? "\"" : ", \"") + a + "\"";
    if (const toml::node& node = required(key); !node.is_string())
        throw error(key, fmt::format("expected one of {} (in double quotes), got {}", list,
                                     describe_type(node)));
    std::string s = string(key);
    if (std::find(allowed.begin(), allowed.end(), s) == allowed.end())
        throw error(key, fmt::format("unknown value \"{}\"; expected one of {}", s, list));
    return s;
}

std::optional<std::string> TableReader::optional_one_of(const std::string& key,
                                                        const std::vector<std::string>& allowed) {
    if (!has(key)) {
        mark_read(key);
        return std::nullopt;
    }
    return one_of(key, allowed);
}

TableReader TableReader::table(const std::string& key) {
    const toml::node& node = required(key);
    const toml::table* t = node.as_table();
    if (!t)
        throw error(key, fmt::format("expected a table, got {}", describe_type(node)));
    return TableReader(*t, file_, path_.empty() ? key : path_ + "." + key, schema_);
}

std::optional<TableReader> TableReader::optional_table(const std::string& key) {
    if (!has(key)) {
        mark_read(key);
        return std::nullopt;
    }
    return table(key);
}

std::vector<std::vector<double>>
TableReader::number_rows(const std::string& key, std::size_t row_length, const std::string& unit) {
    const toml::node& node = required(key);
    const toml::array* rows = node.as_array();
    if (!rows)
        throw error(key, fmt::format("expected an array of [{}] rows, got {}", row_length,
                                     describe_type(node)));
    std::vector<std::vector<double>> out;
    for (std::size_t i = 0; i < rows->size(); ++i) {
        const toml::array* row = (*rows)[i].as_array();
        if (!row || row->size() != row_length)
            throw error(key, fmt::format("row {} must be an array of {} numbers in {}", i + 1,
                                         row_length, unit));
        std::vector<double> values;
        for (std::size_t j = 0; j < row->size(); ++j) {
            const toml::node& cell = (*row)[j];
            const std::optional<double> x =
                number_or_quantity(key, cell, unit, fmt::format("row {} item {}: ", i + 1, j + 1));
            if (!x)
                throw error(key, fmt::format("row {} item {}: expected a number, got {}", i + 1,
                                             j + 1, describe_type(cell)));
            if (!std::isfinite(*x) || std::fpclassify(*x) == FP_SUBNORMAL)
                throw error(key, fmt::format("row {} item {}: must be finite and not subnormal "
                                             "(got {}{})",
                                             i + 1, j + 1, shown(*x), subnormal_note(*x)));
            values.push_back(*x);
        }
        out.push_back(std::move(values));
    }
    return out;
}

std::vector<double> TableReader::number_list(const std::string& key, const std::string& unit,
                                             Range range) {
    const toml::node& node = required(key);
    const toml::array* items = node.as_array();
    if (!items)
        throw error(key, fmt::format("expected an array of numbers, got {}", describe_type(node)));
    std::vector<double> out;
    for (std::size_t i = 0; i < items->size(); ++i) {
        const toml::node& cell = (*items)[i];
        const std::optional<double> x =
            number_or_quantity(key, cell, unit, fmt::format("item {}: ", i + 1));
        if (!x)
            throw error(
                key, fmt::format("item {}: expected a number, got {}", i + 1, describe_type(cell)));
        if (!std::isfinite(*x) || !range.contains(*x) || std::fpclassify(*x) == FP_SUBNORMAL)
            throw error(key, fmt::format("item {}: must be {} (got {}{})", i + 1,
                                         range.describe(unit), shown(*x), subnormal_note(*x)));
        out.push_back(*x);
    }
    return out;
}

// ---------------------------------------------------------------- schema-backed reads

double TableReader::number(const std::string& key) {
    const KeySpec& k = spec_of(key);
    return number(key, std::string(k.unit()), k.range);
}

std::optional<double> TableReader::optional_number(const std::string& key) {
    const KeySpec& k = spec_of(key);
    return optional_number(key, std::string(k.unit()), k.range);
}

double TableReader::number_or(const std::string& key, double fallback) {
    return optional_number(key).value_or(fallback);
}

long long TableReader::integer(const std::string& key) {
    return integer(key, spec_of(key).range);
}

long long TableReader::integer_or(const std::string& key, long long fallback) {
    return integer_or(key, fallback, spec_of(key).range);
}

std::string TableReader::one_of(const std::string& key) {
    return one_of(key, spec_of(key).choices);
}

std::optional<std::string> TableReader::optional_one_of(const std::string& key) {
    return optional_one_of(key, spec_of(key).choices);
}

std::vector<double> TableReader::number_list(const std::string& key) {
    const KeySpec& k = spec_of(key);
    return number_list(key, std::string(k.unit()), k.range);
}

std::vector<std::vector<double>> TableReader::number_rows(const std::string& key,
                                                          std::size_t row_length) {
    return number_rows(key, row_length, std::string(spec_of(key).unit()));
}

// ---------------------------------------------------------------- finish

void TableReader::finish(std::string_view context) const {
    std::vector<std::string> read; // the keys read (with a schema: not the sub-tables)
    for (const auto& k : read_)
        if (!spec_ || spec_->key(k))
            read.push_back(k);
    for (const auto& [k, node] : *table_) {
        const std::string key(k.str());
        if (read_.count(key))
            continue;
        const int line = static_cast<int>(node.source().begin.line);
        if (spec_) {
            const std::string child = path_.empty() ? key : path_ + "." + key;
            const TableSpec* sub = schema_->table(child);
            if (sub && node.is_table() && !spec_->key(key)) {
                if (sub->part != spec_->part)
                    continue; // another part's reader reads it
                throw InputError(file_, line, qualified(child, ""),
                                 fmt::format("does not apply {} (read here: {})",
                                             context.empty() ? "here" : context,
                                             fmt::join(read, ", ")));
            }
            if (spec_->key(key))
                throw InputError(file_, line, qualified(path_, key),
                                 fmt::format("does not apply {} (read here: {})",
                                             context.empty() ? "here" : context,
                                             fmt::join(read, ", ")));
        }
        // The known keys: with a schema every key of the table, else the keys read.
        std::vector<std::string> known = read;
        if (spec_) {
            known.clear();
            for (const auto& spec_key : spec_->keys)
                known.push_back(spec_key.key);
        }
        const auto near = near_miss(key, known);
        const std::string hint = near ? fmt::format("; did you mean \"{}\"?", *near) : "";
        throw InputError(
            file_, line, qualified(path_, key),
            fmt::format("unknown key{} (known keys here: {})", hint, fmt::join(known, ", ")));
    }
}

// ---------------------------------------------------------------- KeyOrigins

KeyOrigins& KeyOrigins::given_in(const TableReader& table) {
    given_.push_back(&table);
    return *this;
}

KeyOrigins& KeyOrigins::given_in(const std::optional<TableReader>& table) {
    if (table)
        given_.push_back(&*table);
    return *this;
}

KeyOrigins& KeyOrigins::taken_from(const std::string& key, const TableReader& table) {
    taken_.emplace_back(key, &table);
    return *this;
}

InputError KeyOrigins::error(const ParameterError& e) const {
    const std::string& key = e.key();
    const std::string message = e.what(); // the location names the key
    for (const TableReader* t : given_)
        if (t->has(key))
            return t->error(key, message);
    for (const auto& [k, t] : taken_)
        if (k == key)
            return t->error(key, message);
    // A default: the table that would hold the key.
    for (const TableReader* t : given_)
        if (t->spec() && t->spec()->key(key))
            return t->error(key, message);
    return fallback_->error(key, message);
}

} // namespace rockshed::input
