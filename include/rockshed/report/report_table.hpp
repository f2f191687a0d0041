#pragma once
// A report as data, and the one renderer that writes it as text, Markdown, CSV or JSON.
//
// A report (`report::Document`) is a title, lines under it, and a body of parts in
// order: records (named quantities with one value each: the inputs or the results of
// one run), tables (rows of cells under columns: one row per method, per case, per
// test), lists (warnings, notes), objects (parts grouped under one JSON key) and
// paragraphs (sentences for a reader). Every column carries its label, its display
// unit, its SI key, its precision and the conversion from SI to the display unit, so
// that text and Markdown show kN and ms while CSV and JSON carry the same value in SI
// under a unit-suffixed key.
//
// Each part says in which formats it appears (`show`): JSON has keys a reader of the
// text does not need (the version, the inputs in SI), the text has sentences JSON does
// not. JSON keys follow the order of the body. CSV is the document's one CSV table or,
// without one, its CSV fields as one row (or as key,value rows).
//
// A row that can be refused or fail carries a status: every format that shows the
// table says it (a status column in text, Markdown and CSV, a key in JSON), and no
// number of a row that did not run is printed (never a 0 or a blank number).
//
// NaN and infinity never reach a report: render() refuses a document holding one in
// any format, naming its key.
#include "rockshed/report/number_format.hpp"
#include "rockshed/report/report_format.hpp"

#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace rockshed::report {

/// The formats a part of a report appears in (a set of bits).
using Show = unsigned;
namespace show {
inline constexpr Show text = 1;
inline constexpr Show markdown = 2;
inline constexpr Show csv = 4;
inline constexpr Show json = 8;
inline constexpr Show human = text | markdown; ///< for a reader, in engineering units
inline constexpr Show machine = csv | json;    ///< for a program, in SI
inline constexpr Show all = human | machine;
} // namespace show

/// SI value -> the value in the display unit (a conversion of core/units.hpp).
using Conversion = double (*)(double);

struct Column {
    std::string label; ///< text/Markdown header: "peak force"
    std::string unit;  ///< display unit, "kN/m" ("" none): "peak force [kN/m]"
    std::string key;   ///< JSON key, CSV header, with the SI unit: "peak_force_N"
    Precision precision = Precision::fixed(3); ///< of the displayed number
    Conversion to_display = nullptr;           ///< SI -> display unit (nullptr: shown as it is)
    Show show = show::all;
    bool null_if_absent = false; ///< JSON: a missing value is null (else the key is left out)
};

/// A fraction shown in percent (a Conversion).
double percent(double fraction);

/// A column of numbers: label, display unit, SI key, decimals, SI -> display unit.
Column quantity(std::string label, std::string unit, std::string key, int decimals,
                Conversion to_display = nullptr, Show show = show::all);
/// A column of texts, integers or yes/no.
Column text_column(std::string label, std::string key, Show show = show::all);

struct Node;

/// One value: a number (SI), an integer, a text, a yes/no, a part nested in a table
/// row (JSON only needs it: e.g. the inputs of one method), or nothing.
class Cell {
  public:
    Cell() =
        default; ///< no value: "–" in text and Markdown, empty in CSV, null or left out in JSON
    static Cell number(double si);
    static Cell number(const std::optional<double>& si); ///< no value if nullopt
    static Cell integer(long long n);
    static Cell text(std::string s);
    static Cell flag(bool b);
    static Cell nested(Node part);

    enum class Kind { Absent, Number, Integer, Text, Flag, Nested };
    Kind kind() const { return kind_; }
    double number() const { return number_; }
    long long integer() const { return integer_; }
    const std::string& text() const { return text_; }
    bool flag() const { return flag_; }
    const Node& nested() const { return *nested_; }

  private:
    Kind kind_ = Kind::Absent;
    double number_ = 0.0;
    long long integer_ = 0;
    std::string text_;
    bool flag_ = false;
    std::shared_ptr<const Node> nested_;
};

/// What became of a row that can be refused or fail.
enum class Outcome {
    Ok,      ///< ran: its numbers are results
    NotRun,  ///< not evaluated (an input is missing)
    Refused, ///< refused before a result (e.g. an unstable scheme)
    Failed,  ///< failed with an error
};
/// "ok", "not run", "refused", "error".
std::string_view outcome_word(Outcome o);

struct Status {
    Outcome outcome = Outcome::Ok;
    std::string reason; ///< why it did not run (shown with the word)
    bool ok() const { return outcome == Outcome::Ok; }
};

/// Where a table shows the status of its rows. Text, Markdown and CSV: the last
/// columns; JSON: before the column `json_before`.
struct StatusColumn {
    std::string label = "status"; ///< text/Markdown header; the cell is "word (reason)"
    std::string key = "status";   ///< JSON/CSV key of the word ("": text and Markdown only)
    std::string reason_key;       ///< JSON/CSV key of the reason ("": in text and Markdown only)
    std::string json_before;      ///< key of the JSON column the status precedes ("": last)
};

struct Row {
    std::vector<Cell> cells; ///< one per column
    Status status;
    Show show = show::all;
};

struct Table {
    std::string key;     ///< JSON key of the array of row objects
    std::string caption; ///< section heading in text and Markdown ("": none)
    std::vector<Column> columns;
    std::vector<Row> rows{};
    std::optional<StatusColumn> status{}; ///< set for rows that can be refused or fail
    Show show = show::all;

    /// Adds a row; throws std::logic_error unless there is one cell per column.
    Row& add_row(std::vector<Cell> cells, Status status = {}, Show row_show = show::all);
};

/// A quantity with its value (one field of a record).
struct Field {
    Column column;
    Cell value;
};

/// Named values of one thing (the results of a run). Text: one line per field
/// ("label  value unit"); JSON: its fields in the enclosing object; CSV: see Document.
struct Record {
    std::string caption;
    std::vector<Field> fields;
    Show show = show::all;

    Record& add(Column column, Cell value);
};

/// Sentences: warnings, notes, what was chosen. JSON: an array of strings.
struct List {
    std::string key;
    std::string caption;
    std::vector<std::string> items;
    Show show = show::all;
    bool warnings = false; ///< text marks each item with "!"
};

/// Parts under one JSON key (an object), and one heading in text.
struct Object {
    std::string key;
    std::string caption;
    std::vector<Node> parts;
    Show show = show::all;
};

/// A sentence for a reader (never in CSV or JSON).
struct Paragraph {
    std::string text;
    Show show = show::human;
};

struct Node {
    std::variant<Record, Table, List, Object, Paragraph> part;
    template <class Part>
    requires(!std::is_same_v<std::decay_t<Part>, Node>) Node(Part p) : part(std::move(p)) {}
};

/// Without a CSV table, CSV holds the CSV fields of the records: as one row under a
/// header of keys, or as key,value rows.
enum class CsvFields { OneRow, KeyValueRows };

struct Document {
    std::string title;
    std::vector<std::string> meta; ///< lines under the title (text, Markdown)
    std::vector<Node> body;        ///< in order; JSON keys in this order
    CsvFields csv_fields = CsvFields::OneRow;

    void add(Node part) { body.push_back(std::move(part)); }
};

/// The conventional lists: "warnings" (marked with "!") and "notes".
List warnings_list(std::vector<std::string> items, Show show = show::all);
List notes_list(std::vector<std::string> items, Show show = show::all);

/// Throws std::runtime_error naming the key of the first NaN or infinite number of the
/// document (render() calls it; a page built from documents calls it first too); under
/// set_strict(true), also when the document carries a warning (any warnings list, nested
/// ones included), listing them.
void check_finite(const Document& doc);

/// `rockshed --strict`: every warning of a report is an error (check_finite). Set once,
/// before any report is made.
void set_strict(bool on);

/// Writes the document. Throws std::runtime_error if a number is NaN or infinite
/// (in any format: a report is written whole or not at all), std::logic_error if the
/// document is malformed (cells not matching the columns, two CSV tables, a nested
/// part in CSV).
std::string render(const Document& doc, ReportFormat format);

} // namespace rockshed::report
