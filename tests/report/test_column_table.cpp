// The column table: a column defined once with its value; a row without its results has
// no value in their columns, in every format.
#include "rockshed/report/column_table.hpp"

#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <optional>
#include <string>
#include <vector>

using namespace rockshed::report;
namespace units = rockshed::units;

namespace {

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

struct Result {
    double force = 0.0; ///< [N]
    double time = 0.0;  ///< [s]
};
struct Run {
    std::string name;
    std::optional<Result> result; ///< none: the run failed
    std::string error;
};

const std::vector<Run> runs = {{"a", Result{12345.0, 0.0125}, ""},
                               {"b", std::nullopt, "diverged"},
                               {"c", Result{2000.0, 0.004}, ""}};

Status status(const Run& r) {
    return r.result ? Status{} : Status{Outcome::Failed, r.error};
}

// The name on every row; the force and the time only where the run has a result. `calls`
// counts the calls of the results' functions.
ColumnTable<Run> columns(int* calls, bool time_first) {
    ColumnTable<Run> cols;
    cols.add(text_column("run", "run"), [](const Run& r) { return Cell::text(r.name); });
    auto results = cols.over<Result>([](const Run& r) { return r.result ? &*r.result : nullptr; });
    auto force = [calls](const Result& r) {
        ++*calls;
        return Cell::number(r.force);
    };
    auto time = [calls](const Result& r) {
        ++*calls;
        return Cell::number(r.time);
    };
    const Column f = quantity("force", "kN", "force_N", 1, units::to_kN);
    const Column t = quantity("time", "ms", "time_s", 2, units::to_ms);
    if (time_first)
        results.add(t, time).add(f, force);
    else
        results.add(f, force).add(t, time);
    return cols;
}

Document document(const Table& t) {
    Document doc;
    doc.title = "Runs";
    doc.add(t);
    return doc;
}

} // namespace

TEST_SUITE("report/column_table") {

    TEST_CASE("a row without its results is never asked for them") {
        int calls = 0;
        const Table t =
            columns(&calls, false)
                .table({"runs", "", {}, {}, StatusColumn{"status", "status", "error", ""}}, runs,
                       status);
        CHECK(calls == 4); // two columns of results, two runs with a result
        REQUIRE(t.rows.size() == 3);
        REQUIRE(t.columns.size() == 3);
        CHECK(t.rows[1].cells[0].kind() == Cell::Kind::Text);
        CHECK(t.rows[1].cells[1].kind() == Cell::Kind::Absent);
        CHECK(t.rows[1].cells[2].kind() == Cell::Kind::Absent);
        CHECK(t.rows[1].status.outcome == Outcome::Failed);
        CHECK(t.rows[0].status.ok());
        CHECK(t.rows[0].cells[1].number() == 12345.0);
    }

    TEST_CASE("a failed row has no value in every format") {
        int calls = 0;
        const Document doc =
            document(columns(&calls, false)
                         .table({"runs", "", {}, {}, StatusColumn{"status", "status", "error", ""}},
                                runs, status));

        const std::string text = render(doc, ReportFormat::Text);
        const std::size_t b_at = text.find("\n  b ");
        REQUIRE(b_at != std::string::npos);
        const std::string failed_line = text.substr(b_at + 1, text.find('\n', b_at + 1) - b_at - 1);
        CHECK(has(failed_line, "–"));
        CHECK(has(failed_line, "error (diverged)"));
        CHECK_FALSE(has(failed_line, "0.0"));
        CHECK(has(text, "12.3")); // the runs that ran show their kN

        const std::string markdown = render(doc, ReportFormat::Markdown);
        CHECK(has(markdown, "| b | – | – |"));

        const std::string csv = render(doc, ReportFormat::Csv);
        CHECK(has(csv, "run,force_N,time_s,status,error\n"));
        CHECK(has(csv, "\nb,,,error,diverged\n"));
        CHECK(has(csv, "\na,12345"));

        const std::string json = render(doc, ReportFormat::Json);
        const std::size_t b = json.find("\"run\": \"b\"");
        REQUIRE(b != std::string::npos);
        const std::string failed_object = json.substr(b, json.find('}', b) - b);
        CHECK_FALSE(has(failed_object, "force_N"));
        CHECK_FALSE(has(failed_object, "time_s"));
        CHECK(has(failed_object, "diverged"));
    }

    TEST_CASE("a column's header and its cell stay together whatever the order") {
        int calls = 0;
        const Table a = columns(&calls, false).table({"runs", "", {}}, runs, status);
        const Table b = columns(&calls, true).table({"runs", "", {}}, runs, status);
        REQUIRE(a.columns.size() == b.columns.size());
        CHECK(a.columns[1].key == "force_N");
        CHECK(b.columns[1].key == "time_s");
        // Each key has the same value in both tables, wherever its column stands.
        for (std::size_t ka = 0; ka < a.columns.size(); ++ka)
            for (std::size_t kb = 0; kb < b.columns.size(); ++kb) {
                if (a.columns[ka].key != b.columns[kb].key)
                    continue;
                for (std::size_t r = 0; r < a.rows.size(); ++r) {
                    const Cell& x = a.rows[r].cells[ka];
                    const Cell& y = b.rows[r].cells[kb];
                    REQUIRE(x.kind() == y.kind());
                    if (x.kind() == Cell::Kind::Number)
                        CHECK(x.number() == y.number());
                    if (x.kind() == Cell::Kind::Text)
                        CHECK(x.text() == y.text());
                }
            }
        CHECK(b.rows[2].cells[1].number() == 0.004);
        CHECK(b.rows[2].cells[2].number() == 2000.0);
        // And in JSON: the same key/value pairs.
        const std::string ja = render(document(a), ReportFormat::Json);
        CHECK(has(ja, "\"force_N\": 2000"));
        CHECK(has(ja, "\"time_s\": 0.004"));
    }

    TEST_CASE("columns and cells of one row come from the same entries") {
        int calls = 0;
        const ColumnTable<Run> cols = columns(&calls, false);
        CHECK(cols.size() == 3);
        const std::vector<Column> header = cols.columns();
        const std::vector<Cell> cells = cols.cells(runs[2]);
        REQUIRE(header.size() == cells.size());
        CHECK(header[0].key == "run");
        CHECK(cells[0].text() == "c");
        CHECK(header[2].key == "time_s");
        CHECK(cells[2].number() == 0.004);
    }

    TEST_CASE("number and text columns, an empty optional as no value, one row as a record") {
        struct Point {
            std::string name;
            std::optional<double> force; ///< [N]
        };
        ColumnTable<Point> cols;
        cols.text(text_column("point", "point"), [](const Point& p) { return p.name; })
            .number(quantity("force", "kN", "force_N", 1, units::to_kN),
                    [](const Point& p) { return p.force; });
        const std::vector<Cell> given = cols.cells({"p1", 1500.0});
        CHECK(given[0].text() == "p1");
        CHECK(given[1].number() == 1500.0);
        CHECK(cols.cells({"p2", std::nullopt})[1].kind() == Cell::Kind::Absent);

        const Record rec = cols.record("Point", {"p1", 1500.0});
        CHECK(rec.caption == "Point");
        REQUIRE(rec.fields.size() == 2);
        CHECK(rec.fields[1].column.key == "force_N");
        CHECK(rec.fields[1].value.number() == 1500.0);
        Document doc;
        doc.add(rec);
        CHECK(has(render(doc, ReportFormat::Text), "1.5 kN"));
    }
}
