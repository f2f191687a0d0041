#pragma once
// A table's columns defined once with their values: the column table over a row type.
//
// A column is its report::Column (label, unit, key, precision, formats) and the function
// that gives its cell from a row, defined together, so that a header and its cells cannot
// drift apart (no block of headers matched by position with a block of cells).
//
// Columns over a part of the row that a row may lack (the results of a batch row that
// failed, the statistics of a probability's row) are added through `over`: the part is
// asked for once per row, and a row without it has no value in those columns ("–" in
// text and Markdown, empty in CSV, null or left out in JSON) by construction: its
// functions are never called.
#include "rockshed/report/report_table.hpp"

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rockshed::report {

template <class Row> class ColumnTable {
  public:
    using Value = std::function<Cell(const Row&)>;

    /// The columns over a part of the row (`of` gives it, or nullptr where the row has none).
    template <class Part> class Over {
      public:
        /// Adds a column whose value is taken from the part (no value where there is none).
        Over& add(Column column, std::function<Cell(const Part&)> value) {
            table_->add(std::move(column), [of = of_, value = std::move(value)](const Row& r) {
                const Part* part = of(r);
                return part ? value(*part) : Cell();
            });
            return *this;
        }
        /// A column of numbers in SI (an empty optional: no value) from the part.
        Over& number(Column column, std::function<std::optional<double>(const Part&)> value) {
            return add(std::move(column), [value = std::move(value)](const Part& p) {
                return Cell::number(value(p));
            });
        }

      private:
        friend class ColumnTable;
        Over(ColumnTable* table, std::function<const Part*(const Row&)> of)
            : table_(table), of_(std::move(of)) {}
        ColumnTable* table_;
        std::function<const Part*(const Row&)> of_;
    };

    /// Adds a column with its value on every row.
    ColumnTable& add(Column column, Value value) {
        columns_.push_back({std::move(column), std::move(value)});
        return *this;
    }

    /// Adds a column of numbers in SI (an empty optional: no value).
    ColumnTable& number(Column column, std::function<std::optional<double>(const Row&)> value) {
        return add(std::move(column),
                   [value = std::move(value)](const Row& r) { return Cell::number(value(r)); });
    }
    /// Adds a column of texts.
    ColumnTable& text(Column column, std::function<std::string(const Row&)> value) {
        return add(std::move(column),
                   [value = std::move(value)](const Row& r) { return Cell::text(value(r)); });
    }

    /// The columns over a part that a row may lack.
    template <class Part> Over<Part> over(std::function<const Part*(const Row&)> of) {
        return Over<Part>(this, std::move(of));
    }

    std::size_t size() const { return columns_.size(); }

    /// The report columns, in the order they were added.
    std::vector<Column> columns() const {
        std::vector<Column> out;
        out.reserve(columns_.size());
        for (const auto& c : columns_)
            out.push_back(c.column);
        return out;
    }

    /// The cells of one row, one per column.
    std::vector<Cell> cells(const Row& row) const {
        std::vector<Cell> out;
        out.reserve(columns_.size());
        for (const auto& c : columns_)
            out.push_back(c.value(row));
        return out;
    }

    /// One row as a record: a field per column, its cell beside its column.
    Record record(std::string caption, const Row& row, Show show = show::all) const {
        Record out{std::move(caption), {}, show};
        for (const auto& c : columns_)
            out.add(c.column, c.value(row));
        return out;
    }

    /// `frame` (key, caption, status column, formats: its columns are replaced) with these
    /// columns and one row per row; `status` (if given) says what became of each row.
    template <class Rows>
    Table table(Table frame, const Rows& rows,
                const std::function<Status(const Row&)>& status = {}) const {
        frame.columns = columns();
        for (const Row& r : rows)
            frame.add_row(cells(r), status ? status(r) : Status{});
        return frame;
    }

  private:
    struct Entry {
        Column column;
        Value value;
    };
    std::vector<Entry> columns_;
};

} // namespace rockshed::report
