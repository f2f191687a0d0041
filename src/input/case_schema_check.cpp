// The check of a parsed case file against the case schema: every table and key name,
// before any part is read. The first problem by line is reported, with the known names
// of its table and a hint: a near miss in the same table, or the table a misplaced key
// or sub-table belongs to.
#include "rockshed/input/case_schema.hpp"

#include <fmt/format.h>

#include <optional>
#include <stdexcept>

namespace rockshed::input {

namespace {

std::string last_of(std::string_view path) {
    const auto dot = path.rfind('.');
    return std::string(dot == std::string_view::npos ? path : path.substr(dot + 1));
}

std::string join_path(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
}

std::string bracketed(const std::string& path) {
    return "[" + path + "]";
}

// The first line a node (or, for an implicit table, one of its values) is on.
int first_line(const toml::node& node) {
    int line = static_cast<int>(node.source().begin.line);
    if (line > 0)
        return line;
    if (const toml::table* t = node.as_table())
        for (auto&& [k, v] : *t) {
            const int l = first_line(v);
            if (l > 0 && (line == 0 || l < line))
                line = l;
        }
    return line;
}

struct Problem {
    int line = 0;
    std::string key;
    std::string what;
};

class Checker {
  public:
    Checker(const CaseSchema& schema, std::string file) : schema_(schema), file_(std::move(file)) {}

    void walk(const toml::table& table, const std::string& path) {
        const TableSpec& spec = *schema_.table(path);
        for (auto&& [k, node] : table) {
            const std::string key(k.str());
            const std::string child = join_path(path, key);
            const TableSpec* sub = schema_.table(child);
            if (sub && node.is_table())
                walk(*node.as_table(), child);
            else if (spec.key(key))
                continue; // its value is the reader's to check
            else if (sub)
                add(node, path, key,
                    fmt::format("expected a table {}, got a value", bracketed(child)));
            else if (node.is_table())
                add(node, child, "", unknown_table(path, key));
            else
                add(node, path, key, unknown_key(spec, key, table));
        }
    }

    void raise() const {
        if (problem_)
            throw InputError(file_, problem_->line, problem_->key, problem_->what);
    }

  private:
    void add(const toml::node& node, const std::string& path, const std::string& key,
             std::string what) {
        const int line = first_line(node);
        if (problem_ && problem_->line <= line)
            return;
        const std::string where = path.empty()  ? key
                                  : key.empty() ? bracketed(path)
                                                : fmt::format("{} {}", bracketed(path), key);
        problem_ = Problem{line, where, std::move(what)};
    }

    std::string unknown_key(const TableSpec& spec, const std::string& key,
                            const toml::table& table) const {
        std::vector<std::string> known;
        for (const auto& k : spec.keys)
            known.push_back(k.key);
        std::string hint;
        // A key with a unit in its name (height_cm) is its key, however far the spelling.
        std::optional<std::string> near;
        for (const auto& k : spec.keys)
            if (!near && !unit_in_name(spec, key, k.key).empty())
                near = k.key;
        if (!near)
            near = near_miss(key, known);
        if (near) {
            hint = fmt::format("; did you mean \"{}\"?", *near);
            if (spec.has_required_key(*near) && !table.contains(*near))
                hint += fmt::format(" (\"{}\" is required and missing)", *near);
            hint += unit_in_name(spec, key, *near);
        } else {
            std::vector<std::string> homes;
            for (const auto& t : schema_.tables())
                if (&t != &spec && t.key(key))
                    homes.push_back(bracketed(t.path));
            if (!homes.empty())
                hint = fmt::format("; it is a key of {}", fmt::join(homes, ", "));
        }
        if (known.empty())
            return fmt::format("unknown key{} (the top level holds tables only: {})", hint,
                               tables_under(spec.path));
        return fmt::format("unknown key{} (known keys here: {})", hint, fmt::join(known, ", "));
    }

    // A unit written into the key's name (mass_t): the unit goes into the value.
    static std::string unit_in_name(const TableSpec& spec, const std::string& key,
                                    const std::string& near) {
        const KeySpec* k = spec.key(near);
        if (!k || key.rfind(near + "_", 0) != 0)
            return "";
        const std::string unit = key.substr(near.size() + 1);
        try {
            (void)parse_quantity("1 " + unit, k->quantity);
        } catch (const std::invalid_argument&) {
            return "";
        }
        return fmt::format("; a unit goes into the value: {} = \"2 {}\"", near, unit);
    }

    std::string unknown_table(const std::string& path, const std::string& name) const {
        std::vector<std::string> siblings;
        for (const TableSpec* t : schema_.children(path))
            siblings.push_back(last_of(t->path));
        std::string hint;
        if (auto near = near_miss(name, siblings)) {
            hint = fmt::format("; did you mean {}?", bracketed(join_path(path, *near)));
        } else {
            std::vector<std::string> homes;
            for (const auto& t : schema_.tables())
                if (!t.path.empty() && last_of(t.path) == name)
                    homes.push_back(bracketed(t.path));
            if (!homes.empty())
                hint = fmt::format("; did you mean {}?", fmt::join(homes, " or "));
        }
        if (siblings.empty())
            return fmt::format("unknown table{} ({} has no sub-tables)", hint, bracketed(path));
        return fmt::format("unknown table{} (known tables here: {})", hint, tables_under(path));
    }

    std::string tables_under(const std::string& path) const {
        std::vector<std::string> names;
        for (const TableSpec* t : schema_.children(path))
            names.push_back(bracketed(t->path));
        return fmt::format("{}", fmt::join(names, ", "));
    }

    const CaseSchema& schema_;
    std::string file_;
    std::optional<Problem> problem_;
};

} // namespace

void CaseSchema::check(const toml::table& root, const std::string& file) const {
    Checker checker(*this, file);
    checker.walk(root, "");
    checker.raise();
}

} // namespace rockshed::input
