// The batch report from hand-built rows: a failed row says why in every format and shows
// no number; units follow the rows; the sweep sections and the pivot.
#include "rockshed/report/study_report.hpp"

#include "report_fixtures.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/study.hpp"
#include "rockshed/input/toml_reader.hpp"
#include "rockshed/report/finite_cushion_report.hpp"

#include <doctest/doctest.h>

#include <fmt/format.h>

#include <limits>
#include <memory>
#include <string>

using namespace rockshed;
using report::ReportFormat;

namespace {

using test::has;

studies::BatchRow ok_row(std::size_t index, core::Dimension dim, double peak_force) {
    studies::BatchRow r;
    r.index = index;
    r.source = test::batch_case("cases/c" + std::to_string(index) + ".toml", dim);
    core::ImpactSummary s = test::model_result().summary;
    s.peak_force = peak_force;
    r.summary = s;
    return r;
}

std::vector<studies::BatchRow> rows() {
    std::vector<studies::BatchRow> out{ok_row(1, core::Dimension::Plane2D, 3707120.94),
                                       ok_row(2, core::Dimension::Plane2D, 3.0e6)};
    out[1].varied = {{core::StudyParameter::Mass, 1500.0}, {core::StudyParameter::Height, 20.0}};
    studies::BatchRow failed = ok_row(3, core::Dimension::Plane2D, 0.0);
    failed.summary.reset();
    failed.error = "the paper scheme is unstable for this case";
    out.push_back(failed);
    return out;
}

} // namespace

TEST_SUITE("report/batch_report") {

    TEST_CASE("batch: the title and the JSON count the inputs found, run and failed") {
        std::vector<studies::BatchRow> r = rows();
        r[1].source = r[0].source; // two points of one case's sweep, both ran
        r[2].source = r[0].source; // ... and a third point of it that failed
        studies::BatchRow skipped;
        skipped.index = 4;
        auto entry = std::make_shared<studies::BatchCase>();
        entry->name = "cases/notes.txt";
        entry->read_error = "cases/notes.txt: skipped: not a case file (*.toml)";
        skipped.source = entry;
        skipped.error = entry->read_error;
        r.push_back(skipped);
        r.push_back(ok_row(5, core::Dimension::Plane2D, 2.0e6));
        const std::string text = report::batch_report(r, ReportFormat::Text, "9.9");
        CHECK(text.rfind("rockshed batch: 3 inputs found, 2 run, 2 failed; 5 rows, 2 failed", 0) ==
              0);
        const std::string json = report::batch_report(r, ReportFormat::Json, "9.9");
        CHECK(has(json, "\"inputs_found\": 3,"));
        CHECK(has(json, "\"inputs_run\": 2,"));
        CHECK(has(json, "\"inputs_failed\": 2,"));
    }

    TEST_CASE(
        "batch text: a row per case in kN/m and ms, a failed row shows its error, no number") {
        const std::string text = report::batch_report(rows(), ReportFormat::Text, "9.9");
        CHECK(text.rfind("rockshed batch: 3 inputs found, 3 run, 1 failed; 3 rows, 1 failed", 0) ==
              0);
        CHECK(has(text, "peak force [kN/m]"));
        CHECK(has(text, "mass = 1500 kg, height = 20 m"));
        CHECK(has(text, " 3707.1 "));
        CHECK(has(text, "error (the paper scheme is unstable for this case)"));
        CHECK_FALSE(has(text, " 0.0 "));
    }

    TEST_CASE("batch: a mass sweep says whether the block's size followed the mass") {
        const std::string block = "[block]\nmass = 5000.0\ndimension = \"3d\"\nshape = "
                                  "\"hemisphere\"\n";
        const std::string rest = "[impact]\nheight = 20.0\n[cushion]\ndensity = 1600.0\n"
                                 "wave_speed = 150.0\nthickness = 0.9\n[sweep]\nparameter = "
                                 "\"mass\"\nvalues = [5000.0, 40000.0]\n";
        auto run = [](const std::string& text) {
            auto rows = studies::plan_batch({input::batch_case_of(
                input::read_case_string(text, {.sweep = true}, "m.toml"), "m.toml")});
            studies::run_batch(rows, 1);
            return rows;
        };
        const auto fixed = run(block + "diameter = 1.5\n" + rest);
        CHECK(has(report::batch_report(fixed, ReportFormat::Text, "9.9"),
                  "m.toml: the mass is varied with the block's dimensions fixed"));
        const auto sized = run(block + "size_from_mass = true\nrock_density = 2650.0\n" + rest);
        const std::string text = report::batch_report(sized, ReportFormat::Text, "9.9");
        CHECK(has(text, "m.toml: the block's diameter is re-derived from each mass"));
        CHECK_FALSE(has(text, "dimensions fixed"));
        // D = (6 M / (π ρ_r))^(1/3): 1.530 m at 5 t, twice that at 40 t, in the D column.
        const double d5 = std::cbrt(6.0 * 5000.0 / (units::pi * 2650.0));
        CHECK(has(text, fmt::format(" {:.3f} ", d5)));
        CHECK(has(text, fmt::format(" {:.3f} ", 2.0 * d5)));
        // A block sized from its mass has no diameter of its own to sweep.
        try {
            (void)input::read_case_string(
                block + "size_from_mass = true\nrock_density = 2650.0\n[impact]\nheight = 20.0\n"
                        "[cushion]\ndensity = 1600.0\nwave_speed = 150.0\nthickness = 0.9\n"
                        "[sweep]\nparameter = \"diameter\"\nvalues = [1.0, 2.0]\n",
                {.sweep = true}, "m.toml");
            FAIL("a diameter sweep of a sized block was read");
        } catch (const input::InputError& e) {
            CHECK(has(e.what(), "the block's size follows from its mass"));
        }
    }

    TEST_CASE("batch units: one unit, or both when 2D and 3D rows are mixed") {
        std::vector<studies::BatchRow> mixed = rows();
        mixed.push_back(ok_row(4, core::Dimension::Axisymmetric3D, 4.2e5));
        CHECK(
            has(report::batch_report(mixed, ReportFormat::Text, "9.9"), "peak force [kN/m | kN]"));
        CHECK(has(report::batch_report(mixed, ReportFormat::Markdown, "9.9"),
                  "peak force [kN/m \\| kN]"));
    }

    TEST_CASE("batch CSV: the sweep columns, every input, SI values, the formulas, the status "
              "and error last") {
        const std::string csv = report::batch_report(rows(), ReportFormat::Csv, "9.9");
        CHECK(
            csv.rfind(
                "row,case,dimension,sweep_1_parameter,sweep_1_value,sweep_1_unit,sweep_2_parameter,"
                "sweep_2_value,sweep_2_unit,mass_kg,height_m,density_kg_m3,wave_speed_m_s,"
                "thickness_m,diameter_m,edge_radius_m,cap_radius_m,cap_height_m,apex_angle_rad,"
                "peak_force_N,time_to_peak_s,penetration_at_peak_m,max_"
                "penetration_m,"
                "first_wave_duration_s,impulse_Ns,impact_velocity_m_s,peak_transmitted_force_N,"
                "transmitted_to_impact_ratio,slab_load_status,load_spread_half_width_50_m,"
                "load_spread_half_width_m,slab_axis_pressure_Pa,pulse_ratio,peak_force_at_wave_"
                "speed_low_N,"
                "peak_force_at_wave_speed_high_N,peak_transmitted_force_at_wave_speed_low_N,"
                "peak_transmitted_force_at_wave_speed_high_N,slab_load_regime,"
                "degree_of_compaction_percent,cushion_regime,peak_force_finite_cushion_N,"
                "penetration_finite_cushion_m,peak_transmitted_force_finite_cushion_N,"
                "slab_pressure_radius_90_m,japan-manual_peak_force_N,"
                "labiouse-1996_peak_force_N,astra-2008_peak_force_N,hertz_peak_force_N,"
                "chinese-tunnel_peak_force_N,first_wave_complete,warnings,"
                "status,error\n",
                0) == 0);
        // The flat block of the fixture: mass, no height (a velocity), ρ, Vσ, T, D, edge.
        CHECK(has(csv,
                  "\n1,cases/c1.toml,2d,,,,,,,2000,,2145,98.3,0.9,1,0,,,,3707120.94,0.0045338,"));
        CHECK(has(csv, "\n2,cases/c2.toml,2d,mass,1500,kg,height,20,m,1500,20,2145,98.3,0.9,1,0,,,,"
                       "3000000,"));
        CHECK(has(
            csv,
            "\n3,cases/c3.toml,2d,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,error,the paper "
            "scheme is "
            "unstable for this case\n"));
        // A 2D case without [codes] block_mass: no formula runs.
        // The fixture's rows carry no load on the slab: the row says what it needs.
        CHECK(has(csv, ",28,,,not run (needs: cushion.thickness),,,,,,,,,not computed (needs: "
                       "cushion.thickness),,,,,,,,,,,,true,,ok,\n"));
    }

    TEST_CASE("batch CSV: the design outputs of the load on the slab, its regime and Dc") {
        std::vector<studies::BatchRow> r = rows();
        core::TransmissionResult slab;
        slab.peak_transmitted_force = 7.0e6;
        slab.transmitted_to_impact_ratio = 1.9;
        slab.spread.half_width_50 = 0.845;
        slab.spread.half_width_90 = 1.54;
        slab.spread.axis_pressure = 2.5534e6;
        slab.pulse_ratio = 1.821;
        slab.extrapolated = true;
        r[0].slab = slab;
        r[0].degree_of_compaction = 88.9;
        r[1].slab = slab;
        r[1].slab->extrapolated = false;
        const std::string csv = report::batch_report(r, ReportFormat::Csv, "9.9");
        CHECK(has(csv, ",7000000,1.9,ok,0.845,1.54,2553400,1.821,,,,,extrapolated (outside the "
                       "calibrated range),88.9,"));
        CHECK(has(csv, ",7000000,1.9,ok,0.845,1.54,2553400,1.821,,,,,within the calibrated "
                       "range,,"));
        // Vσ from a regression: F_f and F_t at both ends of its interval beside the central.
        r[0].wave_speed_ends =
            studies::WaveSpeedEnds{{60.0, 3.1e6, 0.4, 5.9e6}, {140.0, 4.4e6, 0.25, std::nullopt}};
        const std::string with_ends = report::batch_report(r, ReportFormat::Csv, "9.9");
        CHECK(has(with_ends, ",1.821,3100000,4400000,5900000,,extrapolated"));
        const std::string text = report::batch_report(r, ReportFormat::Text, "9.9");
        CHECK(has(text, "F_f at Vσ low [kN/m]"));
        CHECK(has(text, "F_t at Vσ low [kN/m]"));
        CHECK(has(text, " 3100.0 "));
        CHECK_FALSE(has(report::batch_report(rows(), ReportFormat::Text, "9.9"), "at Vσ low"));
        const std::string json = report::batch_report(r, ReportFormat::Json, "9.9");
        CHECK(has(json, "\"slab_load_regime\": \"within the calibrated range\""));
        CHECK(has(json, "\"degree_of_compaction_percent\": 88.9"));
    }

    TEST_CASE("batch --pivot: a row per first value, F_f and F_t in a column per second value") {
        const auto source = test::batch_case("grid.toml", core::Dimension::Plane2D);
        std::vector<studies::BatchRow> grid;
        for (const double mass : {1000.0, 2000.0})
            for (const double height : {10.0, 20.0, 30.0}) {
                studies::BatchRow r;
                r.index = grid.size() + 1;
                r.source = source;
                r.varied = {{core::StudyParameter::Mass, mass},
                            {core::StudyParameter::Height, height}};
                r.summary = test::model_result().summary;
                r.summary->peak_force = mass * height; // N/m
                core::TransmissionResult t;
                t.peak_transmitted_force = 2.0 * mass * height;
                t.valid = height < 30.0; // the block reaches the slab from 30 m
                r.slab = t;
                grid.push_back(r);
            }
        grid[4].error = "failed"; // 2000 kg, 20 m
        grid[4].summary.reset();
        const report::Document doc = report::batch_pivot_document(grid, "9.9");
        const std::string text = report::render(doc, ReportFormat::Text);
        CHECK(has(text, "mass [t]  F_f at height = 10 m [kN/m]  F_f at height = 20 m [kN/m]"));
        // 1 t: F_f 10, 20, 30 kN/m; F_t 20, 40 and none (reaches the slab).
        CHECK(has(text, "1.000"));
        const std::string csv = report::render(doc, ReportFormat::Csv);
        CHECK(csv.rfind("mass_kg,peak_force_N_height_10,peak_force_N_height_20,"
                        "peak_force_N_height_30,peak_transmitted_force_N_height_10,"
                        "peak_transmitted_force_N_height_20,peak_transmitted_force_N_height_30\n",
                        0) == 0);
        CHECK(has(csv, "\n1000,10000,20000,30000,20000,40000,\n"));
        CHECK(has(csv, "\n2000,20000,,60000,40000,,\n")); // the failed point shows nothing
        CHECK(has(report::render(doc, ReportFormat::Json),
                  "\"peak_transmitted_force_N_height_30\": null"));
        // One axis, or rows of two cases: refused.
        std::vector<studies::BatchRow> one = {grid[0]};
        one[0].varied.pop_back();
        CHECK_THROWS_AS(report::batch_pivot_document(one, "9.9"), std::invalid_argument);
    }

    TEST_CASE("batch text: the inputs that vary, the formulas that ran, the warnings as text") {
        std::vector<studies::BatchRow> r = rows();
        auto c3d = std::make_shared<studies::BatchCase>(
            *test::batch_case("cases/c4.toml", core::Dimension::Axisymmetric3D));
        c3d->codes.lame_constant = 1.0e6;
        c3d->fall_height = 40.0;
        studies::BatchRow row = ok_row(4, core::Dimension::Axisymmetric3D, 2.0e6);
        row.source = c3d;
        row.summary->warnings = {"penetration beyond the cushion", "another"};
        // The row carries its formulas' forces (studies::run_batch computes them): the
        // Japan manual's on v0 (28 m/s in the fixture), H = v0²/(2 g).
        const double japan = core::japan_manual_force(
            2000.0, 28.0 * 28.0 / (2.0 * units::standard_gravity), 1.0e6, 1.0);
        row.formula_forces.assign(core::design_formula_table().size(), std::nullopt);
        row.formula_forces[0] = japan; // the table's first row is the Japan manual
        REQUIRE(core::design_formula_table()[0].kind == core::DesignFormula::JapanManual);
        r.push_back(row);
        const std::string text = report::batch_report(r, ReportFormat::Text, "9.9");
        // mass and height vary (the sweep point of row 2, the height of row 4); ρ does not.
        CHECK(has(text, "mass [t]  height [m]  peak force"));
        CHECK_FALSE(has(text, "density [kg/m³]"));
        CHECK(has(text, "japan-manual [kN]"));
        CHECK_FALSE(has(text, "hertz [kN]"));
        CHECK(has(text, fmt::format("{:.1f}", units::to_kN(japan))));
        CHECK(has(text, "penetration beyond the cushion; another"));
        const std::string csv = report::batch_report(r, ReportFormat::Csv, "9.9");
        CHECK(has(csv, report::format_exact(japan, "japan-manual_peak_force_N") +
                           ",,,,,true,"
                           "penetration beyond the cushion; another,ok,\n"));
    }

    TEST_CASE("batch: a row whose two slab models disagree says which one to use") {
        studies::BatchRow row = ok_row(1, core::Dimension::Axisymmetric3D, 3.0e6);
        row.varied = {{core::StudyParameter::Thickness, 0.4}}; // the row's T, not the case's
        core::TransmissionResult on_slab;
        on_slab.valid = false; // the transmitted-force model: the block on the slab
        row.slab = on_slab;
        core::FiniteCushionResult stopped; // the finite cushion stops it in the layer
        stopped.regime = core::CushionRegime::QuasiStatic;
        stopped.peak_block_force = 5.0e6;
        stopped.peak_transmitted_force = 5.5e6;
        stopped.penetration = 0.3;
        row.finite_cushion = stopped;
        const std::string note =
            report::slab_models_note(row.slab, row.finite_cushion, row.summary->penetration_at_end,
                                     0.4, core::Dimension::Axisymmetric3D);
        REQUIRE_FALSE(note.empty());
        CHECK(has(note, "past T = 0.400 m"));
        std::string quoted; // the CSV cell doubles its quotes
        for (const char ch : note)
            quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        const std::string csv = report::batch_report({row}, ReportFormat::Csv, "9.9");
        CHECK(has(csv, quoted));
        // Agreeing models: no such note.
        row.finite_cushion->regime = core::CushionRegime::ReachesSlab;
        CHECK_FALSE(has(report::batch_report({row}, ReportFormat::Csv, "9.9"),
                        "the two models of the load on the slab disagree"));
    }

    TEST_CASE("batch JSON: every result after the status, a failed row carries its error") {
        const std::string json = report::batch_report(rows(), ReportFormat::Json, "9.9");
        CHECK(has(json, "\"rows_total\": 3,\n  \"rows_failed\": 1,"));
        CHECK(has(json, "\"edge_radius_m\": 0,\n      \"status\": \"ok\",\n      \"peak_force_N\": "
                        "3707120.94,"));
        CHECK(has(
            json,
            "\"parameter\": \"mass\",\n          \"value\": 1500,\n          \"unit\": \"kg\""));
        CHECK(has(json, "\"status\": \"error\",\n      \"error\": \"the paper scheme is unstable "
                        "for this case\"\n    }"));
        CHECK(has(json, "\"time_constant_s\": 0.0094853,\n"));
        CHECK(has(json, "\"slab_load_status\": \"not run (needs: cushion.thickness)\",\n      "
                        "\"finite_cushion_status\": \"not run (needs: cushion.thickness)\",\n      "
                        "\"first_wave_complete\": true,\n      \"warnings\": []"));
    }

    TEST_CASE("batch: a row whose file could not be read has no dimension") {
        studies::BatchCase missing;
        missing.name = "missing.toml";
        missing.read_error = "cannot open";
        studies::BatchRow unreadable;
        unreadable.index = 1;
        unreadable.source = std::make_shared<const studies::BatchCase>(missing);
        unreadable.error = missing.read_error;
        const std::string csv = report::batch_report({unreadable}, ReportFormat::Csv, "9.9");
        CHECK(has(csv,
                  "\n1,missing.toml,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,error,cannot "
                  "open\n"));
        CHECK_FALSE(
            has(report::batch_report({unreadable}, ReportFormat::Json, "9.9"), "\"dimension\""));
    }

} // TEST_SUITE
