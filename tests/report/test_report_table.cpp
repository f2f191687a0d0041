// The report document and its one renderer: the same values in every format, display
// units for a reader, SI under unit-suffixed keys for a program.
#include "rockshed/report/report_table.hpp"

#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <stdexcept>
#include <string>

using namespace rockshed::report;
using namespace rockshed::report;
namespace units = rockshed::units;

namespace {

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// 12345 N and 12.5 ms: 12.3 kN and 12.50 ms for a reader.
Record results() {
    Record r{"Results", {}, show::all};
    r.add(quantity("peak force", "kN", "peak_force_N", 1, units::to_kN), Cell::number(12345.0))
        .add(quantity("time", "ms", "time_s", 2, units::to_ms), Cell::number(0.0125));
    return r;
}

// One method that ran, one that was refused with a number that must not be printed.
Table methods() {
    Table t{"methods",
            "Methods",
            {text_column("method", "method"), quantity("force", "kN", "force_N", 1, units::to_kN)},
            {},
            StatusColumn{"status", "status", "reason", ""}};
    t.add_row({Cell::text("a, \"quoted\""), Cell::number(2000.0)});
    t.add_row({Cell::text("b"), Cell::number(0.0)}, {Outcome::Refused, "unstable"});
    return t;
}

Document small() {
    Document doc;
    doc.title = "Small report";
    doc.meta = {"one line"};
    doc.add(results());
    doc.add(methods());
    doc.add(warnings_list({"w1"}));
    doc.add(notes_list({"n1"}));
    return doc;
}

} // namespace

TEST_SUITE("report/report_table") {

    TEST_CASE("text: title, lines, records in display units, tables, warnings marked") {
        const std::string text = render(small(), ReportFormat::Text);
        CHECK(text.rfind("Small report\n  one line\n", 0) == 0);
        CHECK(has(text, "\nResults\n  peak force   12.3 kN\n  time        12.50 ms\n"));
        CHECK(has(text, "  method       force [kN]  status\n"));
        CHECK(has(text, "  a, \"quoted\"         2.0  ok\n"));
        CHECK(has(text, "\nWarnings\n  ! w1\n"));
        CHECK(has(text, "\nNotes\n  - n1\n"));
    }

    TEST_CASE("Markdown: headings, tables with numbers right-aligned") {
        const std::string md = render(small(), ReportFormat::Markdown);
        CHECK(md.rfind("# Small report\n\n- one line\n", 0) == 0);
        CHECK(has(md, "## Results\n\n| quantity | value | unit |\n|---|---:|---|\n| peak force | "
                      "12.3 | kN |\n"));
        CHECK(has(md, "| method | force [kN] | status |\n|---|---:|---|\n"));
        CHECK(has(md, "## Warnings\n\n- w1\n"));
    }

    TEST_CASE("Markdown escapes a pipe inside a cell") {
        Document doc;
        doc.title = "t";
        Table t{"rows", "", {text_column("name", "name")}};
        t.add_row({Cell::text("a|b")});
        doc.add(t);
        CHECK(has(render(doc, ReportFormat::Markdown), "| a\\|b |"));
    }

    TEST_CASE("CSV: the table in SI, RFC 4180 quoting, the status last") {
        CHECK(
            render(small(), ReportFormat::Csv) ==
            "method,force_N,status,reason\n\"a, \"\"quoted\"\"\",2000,ok,\nb,,refused,unstable\n");
    }

    TEST_CASE("CSV without a table: the fields as one row, or as key,value rows") {
        Document doc;
        doc.title = "t";
        doc.add(results());
        CHECK(render(doc, ReportFormat::Csv) == "peak_force_N,time_s\n12345,0.0125\n");
        doc.csv_fields = CsvFields::KeyValueRows;
        CHECK(render(doc, ReportFormat::Csv) == "key,value\npeak_force_N,12345\ntime_s,0.0125\n");
    }

    TEST_CASE("JSON: SI values under their keys, in the order of the body") {
        CHECK(render(small(), ReportFormat::Json) == R"({
  "peak_force_N": 12345,
  "time_s": 0.0125,
  "methods": [
    {
      "method": "a, \"quoted\"",
      "force_N": 2000,
      "status": "ok"
    },
    {
      "method": "b",
      "status": "refused",
      "reason": "unstable"
    }
  ],
  "warnings": [
    "w1"
  ],
  "notes": [
    "n1"
  ]
}
)");
    }

    TEST_CASE("a row that did not run shows its status and no number, in every format") {
        const Document doc = small();
        const std::string text = render(doc, ReportFormat::Text);
        CHECK(has(text, "  b                     –  refused (unstable)\n"));
        CHECK_FALSE(has(render(doc, ReportFormat::Csv), "b,0,"));
        CHECK_FALSE(has(render(doc, ReportFormat::Json), "\"force_N\": 0"));
    }

    TEST_CASE(
        "JSON places the status before the named column, a missing value is null or left out") {
        Column a = quantity("a", "", "a", 1);
        a.null_if_absent = true;
        Document doc;
        doc.title = "t";
        Table t{"rows",
                "",
                {text_column("name", "name"), a, quantity("b", "", "b", 1)},
                {},
                StatusColumn{"status", "status", "error", "a"}};
        t.add_row({Cell::text("x"), Cell(), Cell()}, {Outcome::Failed, "boom"});
        doc.add(t);
        CHECK(has(render(doc, ReportFormat::Json),
                  "\"name\": \"x\",\n      \"status\": \"error\",\n "
                  "     \"error\": \"boom\",\n      \"a\": null\n"));
    }

    TEST_CASE("NaN and infinity are refused in every format, naming the key") {
        for (const double bad :
             {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
            Document doc = small();
            Record hidden{"", {}, show::json};
            hidden.add(quantity("", "", "hidden_N", 1), Cell::number(bad));
            doc.add(hidden); // shown in JSON only: text must refuse it too
            for (const ReportFormat f : {ReportFormat::Text, ReportFormat::Markdown,
                                         ReportFormat::Csv, ReportFormat::Json})
                CHECK_THROWS_WITH_AS(render(doc, f),
                                     doctest::Contains("hidden_N is not a finite number"),
                                     std::runtime_error);
        }
    }

    TEST_CASE("each part appears only in its formats") {
        Document doc;
        doc.title = "t";
        Record machine{"", {}, show::json};
        machine.add(text_column("", "version"), Cell::text("9.9"));
        doc.add(machine);
        doc.add(Paragraph{"for a reader"});
        Table t{"rows", "", {text_column("name", "name"), text_column("code", "code", show::csv)}};
        t.add_row({Cell::text("x"), Cell::text("c1")});
        doc.add(t);
        const std::string text = render(doc, ReportFormat::Text),
                          json = render(doc, ReportFormat::Json);
        CHECK_FALSE(has(text, "9.9"));
        CHECK(has(text, "  for a reader\n"));
        CHECK_FALSE(has(text, "c1"));
        CHECK(has(json, "\"version\": \"9.9\""));
        CHECK_FALSE(has(json, "for a reader"));
        CHECK_FALSE(has(json, "c1"));
        CHECK(render(doc, ReportFormat::Csv) == "name,code\nx,c1\n");
    }

    TEST_CASE("CSV: a text cell a spreadsheet would run as a formula is marked as text") {
        Document doc;
        doc.title = "t";
        Table t{"rows", "", {text_column("name", "name"), quantity("force", "kN", "f_N", 1)}};
        t.add_row({Cell::text("=HYPERLINK(\"x\")"), Cell::number(-1500.0)});
        t.add_row({Cell::text("+1"), Cell::number(2.0)});
        t.add_row({Cell::text("-2+3"), Cell::number(-0.5)});
        t.add_row({Cell::text("@SUM(A1)"), Cell::number(0.0)});
        t.add_row({Cell::text("a-b"), Cell::number(1.0)});
        doc.add(t);
        // Negative numbers stay numbers; only text cells get the apostrophe.
        CHECK(render(doc, ReportFormat::Csv) ==
              "name,f_N\n\"'=HYPERLINK(\"\"x\"\")\",-1500\n'+1,2\n"
              "'-2+3,-0.5\n'@SUM(A1),0\na-b,1\n");
    }

    TEST_CASE("a column with no value in any row is left out for a reader, kept in CSV") {
        Document doc;
        doc.title = "t";
        Table t{"rows",
                "",
                {text_column("name", "name"), quantity("per metre", "kN/m", "f_N_per_m", 1)}};
        t.add_row({Cell::text("x"), Cell()});
        doc.add(t);
        CHECK_FALSE(has(render(doc, ReportFormat::Text), "per metre"));
        CHECK(render(doc, ReportFormat::Csv) == "name,f_N_per_m\nx,\n");
    }

    TEST_CASE("a part nested in a row: JSON inside the row, text under the row's name") {
        Document doc;
        doc.title = "t";
        Table inputs{"", "", {text_column("symbol", "symbol"), quantity("value", "m", "value", 2)}};
        inputs.add_row({Cell::text("D"), Cell::number(1.5)});
        Table t{"methods", "", {text_column("method", "method"), text_column("inputs", "inputs")}};
        t.add_row({Cell::text("model"), Cell::nested(inputs)});
        doc.add(t);
        CHECK(has(render(doc, ReportFormat::Json),
                  "\"inputs\": [\n        {\n          \"symbol\": \"D\",\n          \"value\": "
                  "1.5\n        }\n      ]"));
        const std::string text = render(doc, ReportFormat::Text);
        CHECK(has(text, "  model: inputs\n    symbol  value [m]\n    D            1.50\n"));
        CHECK_THROWS_AS(render(doc, ReportFormat::Csv), std::logic_error);
    }

    TEST_CASE("Markdown headings never skip a level, also under a table without a caption") {
        // A section holding a table without a caption whose rows carry nested parts (the
        // report's design formulas): the rows' headings are one level below the section's.
        Table inputs{"", "", {text_column("symbol", "symbol"), quantity("value", "m", "value", 2)}};
        inputs.add_row({Cell::text("D"), Cell::number(1.5)});
        Table bare{"", "", {text_column("method", "method"), text_column("inputs", "inputs")}};
        bare.add_row({Cell::text("model"), Cell::nested(inputs)});
        Table captioned{"methods",
                        "Methods",
                        {text_column("method", "method"), text_column("inputs", "inputs")}};
        captioned.add_row({Cell::text("formula"), Cell::nested(inputs)});
        Document doc;
        doc.title = "t";
        doc.add(Object{"formulas", "Design formulas", {Node{bare}}, show::human});
        doc.add(Object{"more", "More", {Node{captioned}}, show::human});
        const std::string md = render(doc, ReportFormat::Markdown);
        CHECK(has(md, "## Design formulas\n\n| method |\n|---|\n| model |\n\n### model: inputs\n"));
        CHECK(has(md, "## More\n\n### Methods\n"));
        CHECK(has(md, "#### formula: inputs\n"));
        std::size_t previous = 1, at = 0;
        while ((at = md.find('#', at)) != std::string::npos) {
            if (at > 0 && md[at - 1] != '\n') {
                ++at;
                continue;
            }
            const std::size_t level = md.find_first_not_of('#', at) - at;
            CHECK_MESSAGE(level <= previous + 1, md.substr(at, md.find('\n', at) - at));
            previous = level;
            at += level;
        }
    }

    TEST_CASE("an empty list is not printed for a reader, JSON still has the key") {
        Document doc;
        doc.title = "t";
        doc.add(warnings_list({}));
        CHECK_FALSE(has(render(doc, ReportFormat::Text), "Warnings"));
        CHECK(has(render(doc, ReportFormat::Json), "\"warnings\": []"));
    }

    TEST_CASE("malformed documents are logic errors") {
        Table t{"rows", "", {text_column("a", "a"), text_column("b", "b")}};
        CHECK_THROWS_AS(t.add_row({Cell::text("only one")}), std::logic_error);
        Document doc;
        doc.title = "two tables";
        doc.add(methods());
        doc.add(methods());
        CHECK_THROWS_AS(render(doc, ReportFormat::Csv), std::logic_error);
    }

    TEST_CASE("yes/no for a reader, true/false for a program, integers as they are") {
        Document doc;
        doc.title = "t";
        Record r{"", {}, show::all};
        r.add(text_column("complete", "complete"), Cell::flag(true))
            .add(text_column("steps", "steps"), Cell::integer(47));
        doc.add(r);
        CHECK(has(render(doc, ReportFormat::Text), "complete  yes\n"));
        CHECK(render(doc, ReportFormat::Csv) == "complete,steps\ntrue,47\n");
        CHECK(has(render(doc, ReportFormat::Json), "\"complete\": true,\n  \"steps\": 47\n"));
    }

    TEST_CASE("outcome words") {
        CHECK(outcome_word(Outcome::Ok) == "ok");
        CHECK(outcome_word(Outcome::NotRun) == "not run");
        CHECK(outcome_word(Outcome::Refused) == "refused");
        CHECK(outcome_word(Outcome::Failed) == "error");
        CHECK(percent(0.125) == doctest::Approx(12.5));
    }

} // TEST_SUITE
