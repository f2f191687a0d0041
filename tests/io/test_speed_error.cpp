// Speed against error: the table's report from hand-built rows; a refused or not-run
// method has a status in every format, never a 0.
#include "rockshed/io/speed_error.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace rockshed;
using io::ReportFormat;

namespace {

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

io::SpeedErrorTable table() {
    io::SpeedErrorTable t;
    t.rows.push_back({"type2",
                      "model",
                      "adaptive rtol 1e-10",
                      2.5e-5,
                      3.7e6,
                      0.0045,
                      1.2e-9,
                      std::nullopt,
                      "",
                      {}});
    io::SpeedErrorRow refused{"type2",
                              "model",
                              "paper scheme dt 0.2 ms",
                              0.0,
                              0.0,
                              0.0,
                              std::nullopt,
                              std::nullopt,
                              "",
                              {io::report::Outcome::Refused, "unstable: dt above the limit"}};
    t.rows.push_back(refused);
    t.notes = {"error_vs_tight: against rtol = 1e-13"};
    return t;
}

} // namespace

TEST_SUITE("io/speed_error") {

    TEST_CASE(
        "runtime to 3 digits, errors in scientific notation, a refused method with its reason") {
        const std::string text =
            io::format_speed_error(table(), ReportFormat::Text, "test machine");
        CHECK(has(text, "machine: test machine"));
        CHECK(has(text, "2.5e-05"));
        CHECK(has(text, "1.20e-09"));
        CHECK(has(text, "refused (unstable: dt above the limit)"));
    }

    TEST_CASE("CSV and JSON carry the status; a refused method has no number") {
        const std::string csv = io::format_speed_error(table(), ReportFormat::Csv, "m");
        CHECK(csv.rfind("scene,family,method,runtime_s,peak_force_N,time_to_peak_s,error_vs_tight,"
                        "error_vs_finest_dem,"
                        "status,status_reason\n",
                        0) == 0);
        CHECK(has(
            csv,
            "\ntype2,model,paper scheme dt 0.2 ms,,,,,,refused,unstable: dt above the limit\n"));
        const std::string json = io::format_speed_error(table(), ReportFormat::Json, "m");
        CHECK(has(json, "\"error_vs_finest_dem\": null"));
        CHECK(has(
            json,
            "\"status\": \"refused\",\n      \"status_reason\": \"unstable: dt above the limit\""));
        CHECK_FALSE(has(json, "\"peak_force_N\": 0"));
        CHECK(has(json, "\"method\": \"paper scheme dt 0.2 ms\",\n      \"runtime_s\": null,\n     "
                        " \"peak_force_N\": null,"));
    }

} // TEST_SUITE
