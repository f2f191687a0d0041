// The renderer of report documents (report/report_table.hpp): one walk of the document per
// format. Text and Markdown show display units and only the parts a reader needs;
// CSV and JSON carry SI under the columns' keys.
#include "rockshed/report/report_table.hpp"

#include "rockshed/report/json_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>

namespace rockshed::report {

// ---------------------------------------------------------------- building

Column quantity(std::string label, std::string unit, std::string key, int decimals,
                Conversion to_display, Show show) {
    return {std::move(label),
            std::move(unit),
            std::move(key),
            Precision::fixed(decimals),
            to_display,
            show,
            false};
}

double percent(double fraction) {
    return 100.0 * fraction;
}

Column text_column(std::string label, std::string key, Show show) {
    return {std::move(label), "", std::move(key), Precision::fixed(0), nullptr, show, false};
}

Cell Cell::number(double si) {
    Cell c;
    c.kind_ = Kind::Number;
    c.number_ = si;
    return c;
}

Cell Cell::number(const std::optional<double>& si) {
    return si ? number(*si) : Cell();
}

Cell Cell::integer(long long n) {
    Cell c;
    c.kind_ = Kind::Integer;
    c.integer_ = n;
    return c;
}

Cell Cell::text(std::string s) {
    Cell c;
    c.kind_ = Kind::Text;
    c.text_ = std::move(s);
    return c;
}

Cell Cell::flag(bool b) {
    Cell c;
    c.kind_ = Kind::Flag;
    c.flag_ = b;
    return c;
}

Cell Cell::nested(Node part) {
    Cell c;
    c.kind_ = Kind::Nested;
    c.nested_ = std::make_shared<const Node>(std::move(part));
    return c;
}

std::string_view outcome_word(Outcome o) {
    switch (o) {
    case Outcome::Ok:
        return "ok";
    case Outcome::NotRun:
        return "not run";
    case Outcome::Refused:
        return "refused";
    case Outcome::Failed:
        return "error";
    }
    throw std::logic_error("outcome_word: unknown outcome");
}

Row& Table::add_row(std::vector<Cell> cells, Status row_status, Show row_show) {
    if (cells.size() != columns.size())
        throw std::logic_error(fmt::format("report table \"{}\": {} cells for {} columns", key,
                                           cells.size(), columns.size()));
    rows.push_back({std::move(cells), std::move(row_status), row_show});
    return rows.back();
}

Record& Record::add(Column column, Cell value) {
    fields.push_back({std::move(column), std::move(value)});
    return *this;
}

List warnings_list(std::vector<std::string> items, Show show) {
    return {"warnings", "Warnings", std::move(items), show, true};
}

List notes_list(std::vector<std::string> items, Show show) {
    return {"notes", "Notes", std::move(items), show, false};
}

namespace {

// ---------------------------------------------------------------- common

Show bit(ReportFormat f) {
    switch (f) {
    case ReportFormat::Text:
        return show::text;
    case ReportFormat::Markdown:
        return show::markdown;
    case ReportFormat::Csv:
        return show::csv;
    case ReportFormat::Json:
        return show::json;
    }
    throw std::logic_error("report: unknown format");
}

std::string_view quantity_of(const Column& c) {
    return c.key.empty() ? c.label : c.key;
}

// A number of a row that did not run is never printed.
bool printable(const Cell& cell, bool row_ok) {
    return cell.kind() != Cell::Kind::Absent && (row_ok || cell.kind() != Cell::Kind::Number);
}

void check_cells(const Table& t, const Row& r) {
    if (r.cells.size() != t.columns.size())
        throw std::logic_error(fmt::format("report table \"{}\": {} cells for {} columns", t.key,
                                           r.cells.size(), t.columns.size()));
}

void check_finite(const Node& node);

void check_cell(const Column& column, const Cell& cell, bool row_ok) {
    if (cell.kind() == Cell::Kind::Number && row_ok)
        require_finite(cell.number(), quantity_of(column));
    if (cell.kind() == Cell::Kind::Nested)
        check_finite(cell.nested());
}

// Every number of the document, in every format: a report is written whole or not at all.
void check_finite(const Node& node) {
    if (const auto* r = std::get_if<Record>(&node.part)) {
        for (const Field& f : r->fields)
            check_cell(f.column, f.value, true);
    } else if (const auto* t = std::get_if<Table>(&node.part)) {
        for (const Row& row : t->rows) {
            check_cells(*t, row);
            for (std::size_t k = 0; k < row.cells.size(); ++k)
                check_cell(t->columns[k], row.cells[k], row.status.ok());
        }
    } else if (const auto* o = std::get_if<Object>(&node.part)) {
        for (const Node& p : o->parts)
            check_finite(p);
    }
}

// ---------------------------------------------------------------- text and Markdown

// Display width in code points (UTF-8 continuation bytes take no column).
std::size_t width(const std::string& s) {
    std::size_t w = 0;
    for (const char c : s)
        if ((static_cast<unsigned char>(c) & 0xC0) != 0x80)
            ++w;
    return w;
}

std::string pad(const std::string& s, std::size_t w, bool right) {
    const std::string fill(w > width(s) ? w - width(s) : 0, ' ');
    return right ? fill + s : s + fill;
}

std::string md_cell(const std::string& s) {
    std::string out;
    for (const char ch : s)
        out += ch == '|' ? std::string("\\|") : std::string(1, ch);
    return out;
}

std::string header_of(const Column& c) {
    return c.unit.empty() ? c.label : fmt::format("{} [{}]", c.label, c.unit);
}

std::string human_cell(const Column& c, const Cell& cell, bool row_ok) {
    if (!printable(cell, row_ok))
        return "–";
    switch (cell.kind()) {
    case Cell::Kind::Number: {
        const double shown = c.to_display ? c.to_display(cell.number()) : cell.number();
        return format_number(shown, c.precision, quantity_of(c));
    }
    case Cell::Kind::Integer:
        return fmt::format("{}", cell.integer());
    case Cell::Kind::Text:
        return cell.text();
    case Cell::Kind::Flag:
        return cell.flag() ? "yes" : "no";
    default:
        return "–";
    }
}

bool is_numeric(const Cell& cell) {
    return cell.kind() == Cell::Kind::Number || cell.kind() == Cell::Kind::Integer;
}

// Already formatted cells under a header, aligned (text) or as a Markdown table.
struct Grid {
    std::vector<std::string> header;
    std::vector<bool> right; ///< per column: numbers, right-aligned
    std::vector<std::vector<std::string>> rows;

    std::string text(const std::string& indent) const {
        std::vector<std::size_t> w(header.size(), 0);
        for (std::size_t c = 0; c < header.size(); ++c)
            w[c] = width(header[c]);
        for (const auto& row : rows)
            for (std::size_t c = 0; c < row.size(); ++c)
                w[c] = std::max(w[c], width(row[c]));
        auto line = [&](const std::vector<std::string>& cells, bool is_header) {
            std::string out = indent;
            for (std::size_t c = 0; c < cells.size(); ++c)
                out += (c ? "  " : "") + pad(cells[c], w[c], right[c] && !is_header);
            while (!out.empty() && out.back() == ' ')
                out.pop_back();
            return out + "\n";
        };
        std::string out = line(header, true);
        for (const auto& row : rows)
            out += line(row, false);
        return out;
    }

    std::string markdown() const {
        auto line = [](const std::vector<std::string>& cells) {
            std::string out = "|";
            for (const auto& c : cells)
                out += " " + md_cell(c) + " |";
            return out + "\n";
        };
        std::string out = line(header) + "|";
        for (std::size_t c = 0; c < header.size(); ++c)
            out += right[c] ? "---:|" : "---|";
        return out + "\n" + [&] {
            std::string body;
            for (const auto& row : rows)
                body += line(row);
            return body;
        }();
    }
};

// Where a part goes: its Markdown heading level below the title, and its text indent
// (a part nested in a table row is indented under the row).
struct Place {
    int level = 0;
    int indent = 0;
};

class HumanWriter {
  public:
    HumanWriter(ReportFormat f) : format_(f), md_(f == ReportFormat::Markdown) {}

    std::string document(const Document& doc) const {
        std::string out = md_ ? "# " + doc.title + "\n" : doc.title + "\n";
        if (md_ && !doc.meta.empty())
            out += "\n";
        for (const std::string& m : doc.meta)
            out += (md_ ? "- " : "  ") + m + "\n";
        for (const Node& n : doc.body) {
            const std::string block = node(n, {});
            if (!block.empty())
                out += "\n" + block;
        }
        return out;
    }

  private:
    bool visible(Show s) const { return (s & bit(format_)) != 0; }
    static std::string spaces(int indent) {
        return std::string(2 * static_cast<std::size_t>(indent), ' ');
    }
    static std::string content(Place at) { return spaces(at.indent + 1); }

    std::string heading(const std::string& caption, Place at) const {
        if (caption.empty())
            return "";
        if (md_)
            return std::string(static_cast<std::size_t>(at.level) + 2, '#') + " " + caption +
                   "\n\n";
        return spaces(at.indent) + caption + "\n";
    }

    std::string node(const Node& n, Place at) const {
        return std::visit(
            [&](const auto& part) { return visible(part.show) ? render(part, at) : ""; }, n.part);
    }

    std::string render(const Record& r, Place at) const {
        Grid g{{"quantity", "value", "unit"}, {false, true, false}, {}};
        for (const Field& f : r.fields)
            if (visible(f.column.show))
                g.rows.push_back(
                    {f.column.label, human_cell(f.column, f.value, true), f.column.unit});
        if (g.rows.empty())
            return "";
        if (md_)
            return heading(r.caption, at) + g.markdown();
        // "label  value unit": the unit follows its number.
        std::size_t wl = 0, wv = 0;
        for (const auto& row : g.rows)
            wl = std::max(wl, width(row[0])), wv = std::max(wv, width(row[1]));
        std::string out = heading(r.caption, at);
        for (const auto& row : g.rows) {
            const std::string line =
                content(at) + pad(row[0], wl, false) + "  " + pad(row[1], wv, true);
            out += (row[2].empty() ? line : line + " " + row[2]) + "\n";
        }
        return out;
    }

    std::string render(const Table& t, Place at) const {
        std::vector<const Row*> rows;
        for (const Row& r : t.rows)
            if (visible(r.show))
                rows.push_back(&r);
        if (rows.empty())
            return ""; // a reader is not shown an empty table
        std::vector<std::size_t> cols, nested;
        for (std::size_t k = 0; k < t.columns.size(); ++k) {
            if (!visible(t.columns[k].show))
                continue;
            bool any = false, is_nested = false;
            for (const Row* r : rows) {
                check_cells(t, *r);
                const Cell& cell = r->cells[k];
                any = any || (printable(cell, r->status.ok()) &&
                              !(cell.kind() == Cell::Kind::Text && cell.text().empty()));
                is_nested = is_nested || r->cells[k].kind() == Cell::Kind::Nested;
            }
            if (is_nested)
                nested.push_back(k);
            else if (any)
                cols.push_back(k); // a column with no value is left out
        }
        Grid g;
        for (const std::size_t k : cols) {
            g.header.push_back(header_of(t.columns[k]));
            g.right.push_back(std::any_of(rows.begin(), rows.end(),
                                          [&](const Row* r) { return is_numeric(r->cells[k]); }));
        }
        if (t.status)
            g.header.push_back(t.status->label), g.right.push_back(false);
        for (const Row* r : rows) {
            std::vector<std::string> cells;
            for (const std::size_t k : cols)
                cells.push_back(human_cell(t.columns[k], r->cells[k], r->status.ok()));
            if (t.status) {
                const std::string word(outcome_word(r->status.outcome));
                cells.push_back(r->status.reason.empty() ? word
                                                         : word + " (" + r->status.reason + ")");
            }
            g.rows.push_back(std::move(cells));
        }
        std::string out = heading(t.caption, at) + (md_ ? g.markdown() : g.text(content(at)));
        for (const Row* r : rows)
            out += details(t, *r, nested, at);
        return out;
    }

    // The parts nested in a row, under "<the row's first text>: <column label>".
    std::string details(const Table& t, const Row& r, const std::vector<std::size_t>& nested,
                        Place at) const {
        std::string title;
        for (std::size_t k = 0; k < t.columns.size() && title.empty(); ++k)
            if (visible(t.columns[k].show) && r.cells[k].kind() == Cell::Kind::Text)
                title = r.cells[k].text();
        // One heading level below the table's own (a table without a caption has none, so
        // its details take the level its heading would have had: no level is skipped).
        const Place sub{t.caption.empty() ? at.level : at.level + 1, at.indent + 1};
        std::string out;
        for (const std::size_t k : nested) {
            if (r.cells[k].kind() != Cell::Kind::Nested)
                continue;
            const std::string block = node(r.cells[k].nested(), {sub.level + 1, sub.indent});
            if (block.empty())
                continue;
            out += "\n" + heading(title + ": " + t.columns[k].label, sub) + block;
        }
        return out;
    }

    std::string render(const List& l, Place at) const {
        if (l.items.empty())
            return "";
        std::string out = heading(l.caption, at);
        for (const std::string& item : l.items)
            out +=
                md_ ? "- " + item + "\n" : content(at) + (l.warnings ? "! " : "- ") + item + "\n";
        return out;
    }

    std::string render(const Object& o, Place at) const {
        std::string out;
        for (const Node& n : o.parts) {
            const std::string block =
                node(n, {o.caption.empty() ? at.level : at.level + 1, at.indent});
            if (!block.empty())
                out += (out.empty() ? "" : "\n") + block;
        }
        return out.empty() ? "" : heading(o.caption, at) + out;
    }

    std::string render(const Paragraph& p, Place at) const {
        return md_ ? p.text + "\n" : content(at) + p.text + "\n";
    }

    ReportFormat format_;
    bool md_;
};

// ---------------------------------------------------------------- CSV

std::string csv_cell(const std::string& cell) {
    if (cell.find_first_of(",\"\n\r") == std::string::npos)
        return cell;
    std::string out = "\"";
    for (const char c : cell)
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

/// A text cell a spreadsheet would run as a formula (it begins with =, +, -, @, a tab or
/// a carriage return) gets a leading apostrophe: shown as text, never evaluated. Numbers
/// are number cells and keep their sign.
std::string csv_text(const std::string& text) {
    const bool formula =
        !text.empty() && std::string_view("=+-@\t\r").find(text[0]) != std::string_view::npos;
    return csv_cell(formula ? "'" + text : text);
}

std::string csv_value(const Column& c, const Cell& cell, bool row_ok) {
    if (!printable(cell, row_ok))
        return "";
    switch (cell.kind()) {
    case Cell::Kind::Number:
        return format_exact(cell.number(), quantity_of(c));
    case Cell::Kind::Integer:
        return fmt::format("{}", cell.integer());
    case Cell::Kind::Text:
        return csv_text(cell.text());
    case Cell::Kind::Flag:
        return cell.flag() ? "true" : "false";
    case Cell::Kind::Nested:
        throw std::logic_error(fmt::format("report: column \"{}\" nests a part in CSV", c.key));
    default:
        return "";
    }
}

std::string csv_line(const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t k = 0; k < cells.size(); ++k)
        out += (k ? "," : "") + cells[k];
    return out + "\n";
}

void collect_csv(const std::vector<Node>& parts, std::vector<const Table*>& tables,
                 std::vector<const Field*>& fields) {
    for (const Node& n : parts) {
        if (const auto* t = std::get_if<Table>(&n.part); t && (t->show & show::csv))
            tables.push_back(t);
        if (const auto* r = std::get_if<Record>(&n.part); r && (r->show & show::csv))
            for (const Field& f : r->fields)
                if (f.column.show & show::csv)
                    fields.push_back(&f);
        if (const auto* o = std::get_if<Object>(&n.part); o && (o->show & show::csv))
            collect_csv(o->parts, tables, fields);
    }
}

std::string csv_table(const Table& t) {
    std::vector<std::string> header;
    for (const Column& c : t.columns)
        if (c.show & show::csv)
            header.push_back(csv_cell(c.key));
    const bool word = t.status && !t.status->key.empty();
    const bool reason = t.status && !t.status->reason_key.empty();
    if (word)
        header.push_back(csv_cell(t.status->key));
    if (reason)
        header.push_back(csv_cell(t.status->reason_key));
    std::string out = csv_line(header);
    for (const Row& r : t.rows) {
        if (!(r.show & show::csv))
            continue;
        check_cells(t, r);
        std::vector<std::string> cells;
        for (std::size_t k = 0; k < t.columns.size(); ++k)
            if (t.columns[k].show & show::csv)
                cells.push_back(csv_value(t.columns[k], r.cells[k], r.status.ok()));
        if (word)
            cells.push_back(csv_cell(std::string(outcome_word(r.status.outcome))));
        if (reason)
            cells.push_back(csv_text(r.status.reason));
        out += csv_line(cells);
    }
    return out;
}

std::string csv_document(const Document& doc) {
    std::vector<const Table*> tables;
    std::vector<const Field*> fields;
    collect_csv(doc.body, tables, fields);
    if (tables.size() > 1)
        throw std::logic_error("report: more than one CSV table in \"" + doc.title + "\"");
    if (tables.size() == 1)
        return csv_table(*tables.front());
    if (doc.csv_fields == CsvFields::KeyValueRows) {
        std::string out = "key,value\n";
        for (const Field* f : fields)
            out += csv_line({csv_cell(f->column.key), csv_value(f->column, f->value, true)});
        return out;
    }
    std::vector<std::string> keys, values;
    for (const Field* f : fields) {
        keys.push_back(csv_cell(f->column.key));
        values.push_back(csv_value(f->column, f->value, true));
    }
    return csv_line(keys) + csv_line(values);
}

// ---------------------------------------------------------------- JSON

void json_parts(JsonWriter& j, const std::vector<Node>& parts);
void json_value(JsonWriter& j, const Node& n);

void json_field(JsonWriter& j, const Column& c, const Cell& cell, bool row_ok) {
    if (!(c.show & show::json))
        return;
    if (!printable(cell, row_ok)) {
        if (c.null_if_absent)
            j.key(c.key).null();
        return;
    }
    j.key(c.key);
    switch (cell.kind()) {
    case Cell::Kind::Number:
        j.value(cell.number());
        break;
    case Cell::Kind::Integer:
        j.value(cell.integer());
        break;
    case Cell::Kind::Text:
        j.value(std::string_view(cell.text()));
        break;
    case Cell::Kind::Flag:
        j.value(cell.flag());
        break;
    case Cell::Kind::Nested:
        json_value(j, cell.nested());
        break;
    default:
        j.null();
    }
}

void json_status(JsonWriter& j, const StatusColumn& s, const Status& st) {
    if (!s.key.empty())
        j.field(s.key, outcome_word(st.outcome));
    if (!s.reason_key.empty() && !st.reason.empty())
        j.field(s.reason_key, st.reason);
}

void json_rows(JsonWriter& j, const Table& t) {
    j.begin_array();
    for (const Row& r : t.rows) {
        if (!(r.show & show::json))
            continue;
        check_cells(t, r);
        j.begin_object();
        bool status_written = !t.status;
        for (std::size_t k = 0; k < t.columns.size(); ++k) {
            const Column& c = t.columns[k];
            if (!status_written && !t.status->json_before.empty() &&
                c.key == t.status->json_before && (c.show & show::json)) {
                json_status(j, *t.status, r.status);
                status_written = true;
            }
            json_field(j, c, r.cells[k], r.status.ok());
        }
        if (!status_written)
            json_status(j, *t.status, r.status);
        j.end_object();
    }
    j.end_array();
}

void json_fields(JsonWriter& j, const Record& r) {
    for (const Field& f : r.fields)
        json_field(j, f.column, f.value, true);
}

// A nested part as a JSON value.
void json_value(JsonWriter& j, const Node& n) {
    if (const auto* t = std::get_if<Table>(&n.part))
        json_rows(j, *t);
    else if (const auto* l = std::get_if<List>(&n.part)) {
        j.begin_array();
        for (const std::string& s : l->items)
            j.value(std::string_view(s));
        j.end_array();
    } else if (const auto* r = std::get_if<Record>(&n.part)) {
        j.begin_object();
        json_fields(j, *r);
        j.end_object();
    } else if (const auto* o = std::get_if<Object>(&n.part)) {
        j.begin_object();
        json_parts(j, o->parts);
        j.end_object();
    } else {
        j.null();
    }
}

// Parts as members of the enclosing object: a record's fields inline, the others
// under their key.
void json_parts(JsonWriter& j, const std::vector<Node>& parts) {
    for (const Node& n : parts) {
        if (const auto* r = std::get_if<Record>(&n.part)) {
            if (r->show & show::json)
                json_fields(j, *r);
            continue;
        }
        const std::string* key = nullptr;
        Show s = 0;
        if (const auto* t = std::get_if<Table>(&n.part))
            key = &t->key, s = t->show;
        if (const auto* l = std::get_if<List>(&n.part))
            key = &l->key, s = l->show;
        if (const auto* o = std::get_if<Object>(&n.part))
            key = &o->key, s = o->show;
        if (!key || !(s & show::json))
            continue; // paragraphs are for a reader only
        j.key(*key);
        json_value(j, n);
    }
}

} // namespace

namespace {

// --strict: set once by the command line before any report is made.
std::atomic<bool> strict_mode{false};

// The items of every warnings list of a part, nested ones included.
void collect_warnings(const Node& node, std::vector<std::string>& out);

void collect_cell_warnings(const Cell& cell, std::vector<std::string>& out) {
    if (cell.kind() == Cell::Kind::Nested)
        collect_warnings(cell.nested(), out);
}

void collect_warnings(const Node& node, std::vector<std::string>& out) {
    if (const auto* l = std::get_if<List>(&node.part); l && l->warnings)
        out.insert(out.end(), l->items.begin(), l->items.end());
    else if (const auto* r = std::get_if<Record>(&node.part))
        for (const Field& f : r->fields)
            collect_cell_warnings(f.value, out);
    else if (const auto* t = std::get_if<Table>(&node.part))
        for (const Row& row : t->rows)
            for (const Cell& c : row.cells)
                collect_cell_warnings(c, out);
    else if (const auto* o = std::get_if<Object>(&node.part))
        for (const Node& p : o->parts)
            collect_warnings(p, out);
}

} // namespace

void set_strict(bool on) {
    strict_mode = on;
}

void check_finite(const Document& doc) {
    for (const Node& n : doc.body)
        check_finite(n);
    if (!strict_mode)
        return;
    std::vector<std::string> warnings;
    for (const Node& n : doc.body)
        collect_warnings(n, warnings);
    if (!warnings.empty())
        throw std::runtime_error(fmt::format(
            "--strict: the report carries {} warning{}, so nothing is written: {}", warnings.size(),
            warnings.size() == 1 ? "" : "s", fmt::join(warnings, "; ")));
}

std::string render(const Document& doc, ReportFormat format) {
    check_finite(doc);
    switch (format) {
    case ReportFormat::Text:
    case ReportFormat::Markdown:
        return HumanWriter(format).document(doc);
    case ReportFormat::Csv:
        return csv_document(doc);
    case ReportFormat::Json: {
        JsonWriter j;
        j.begin_object();
        json_parts(j, doc.body);
        j.end_object();
        return j.str();
    }
    }
    throw std::logic_error("report: unknown format");
}

} // namespace rockshed::report
