// Speed against error: the table's report from hand-built rows; a refused or not-run
// method has a status in every format, never a 0.
#include "rockshed/report/speed_error.hpp"

#include <doctest/doctest.h>

#include <string>
#include <variant>

using namespace rockshed;
using report::ReportFormat;

namespace {

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

report::SpeedErrorReport table() {
    report::SpeedErrorReport t;
    studies::SpeedErrorRow ran;
    ran.scene = "type2";
    ran.method = studies::ModelMethod{rockshed::core::SolverSettings{}};
    ran.runtime_s = 2.5e-5;
    ran.peak_force = 3.7e6;
    ran.time_to_peak = 0.0045;
    ran.error_vs_tight = 1.2e-9;
    t.table.rows.push_back(ran);
    studies::SpeedErrorRow refused;
    refused.scene = "type2";
    rockshed::core::SolverSettings paper;
    paper.integrator = rockshed::core::Integrator::Paper;
    paper.dt = 2e-4;
    refused.method = studies::ModelMethod{paper};
    refused.outcome = studies::MethodOutcome::Refused;
    refused.reason = "unstable: dt above the limit";
    t.table.rows.push_back(refused);
    return t;
}

} // namespace

TEST_SUITE("report/speed_error") {

    TEST_CASE(
        "runtime to 3 digits, errors in scientific notation, a refused method with its reason") {
        const std::string text =
            report::format_speed_error(table(), ReportFormat::Text, "test machine");
        CHECK(has(text, "machine: test machine"));
        CHECK(has(text, "2.5e-05"));
        CHECK(has(text, "1.20e-09"));
        CHECK(has(text, "refused (unstable: dt above the limit)"));
    }

    TEST_CASE("CSV and JSON carry the status, a refused method has no number") {
        const std::string csv = report::format_speed_error(table(), ReportFormat::Csv, "m");
        CHECK(csv.rfind("scene,family,method,runtime_s,peak_force_N,time_to_peak_s,error_vs_tight,"
                        "error_vs_finest_dem,"
                        "status,status_reason\n",
                        0) == 0);
        CHECK(has(
            csv,
            "\ntype2,model,paper scheme dt 0.2 ms,,,,,,refused,unstable: dt above the limit\n"));
        const std::string json = report::format_speed_error(table(), ReportFormat::Json, "m");
        CHECK(has(json, "\"error_vs_finest_dem\": null"));
        CHECK(has(
            json,
            "\"status\": \"refused\",\n      \"status_reason\": \"unstable: dt above the limit\""));
        CHECK_FALSE(has(json, "\"peak_force_N\": 0"));
        CHECK(has(json, "\"method\": \"paper scheme dt 0.2 ms\",\n      \"runtime_s\": null,\n     "
                        " \"peak_force_N\": null,"));
    }

    TEST_CASE("labels and notes from the rows: the default, the paper's dt, the DEM's packing") {
        report::SpeedErrorReport t;
        studies::SpeedErrorRow model;
        model.scene = "s";
        model.method = studies::ModelMethod{rockshed::core::SolverSettings{}, true, 2147.0, 98.3};
        t.table.rows.push_back(model);
        rockshed::core::SolverSettings paper;
        paper.integrator = rockshed::core::Integrator::Paper;
        model.method = studies::ModelMethod{paper};
        t.table.rows.push_back(model);
        studies::SpeedErrorRow dem_row;
        dem_row.scene = "s";
        rockshed::dem::PackingParams coarse;
        coarse.d_min = 0.04;
        coarse.d_max = 0.08;
        dem_row.method =
            studies::DemMethod{studies::DemResolution::Coarse, coarse, 1234, 0.1, 3.75};
        t.table.rows.push_back(dem_row);
        dem_row.method = studies::DemMethod{studies::DemResolution::Fine, {}, 99, 0.05, {}};
        t.table.rows.push_back(dem_row);
        t.packings_from_cache = {rockshed::dem::packing_key(coarse)};
        studies::SpeedErrorRow formula;
        formula.scene = "s";
        formula.method = studies::FormulaMethod{rockshed::core::DesignFormula::Hertz,
                                                rockshed::core::Confidence::Checked, 3};
        t.table.rows.push_back(formula);
        const std::string json = report::format_speed_error(t, ReportFormat::Json, "m");
        CHECK(has(json, "\"method\": \"adaptive rtol 1e-10 (default), DEM scene (ρ = 2147 kg/m³, "
                        "Vσ = 98.3 m/s)\""));
        CHECK(has(json, "\"method\": \"paper scheme dt 0.05 ms (the paper's)\""));
        CHECK(has(json, "\"family\": \"dem\",\n      \"method\": \"DEM coarse, d 0.040–0.080 m, "
                        "1234 discs\""));
        CHECK(has(json, "\"note\": \"D/d_max = 3.8, below the converged 10–20 of seed paper Sect. "
                        "2.4 (deliberately coarse); 100 ms simulated; packing from the cache\""));
        CHECK(has(json, "\"note\": \"50 ms simulated; packing generated\""));
        CHECK(has(json, "\"method\": \"DEM fine (reference), d 0.020–0.040 m, 99 discs\""));
        CHECK(has(json, "\"family\": \"formula\""));
        CHECK(has(json, "runtime = one call of all formulas / 3"));
        CHECK(has(json, "against the adaptive integrator at rtol = 1e-13 on the same model"));
    }

} // TEST_SUITE
