// Reports of the DEM runs (`dem impact`, `dem calibrate`, `check`) from hand-built run
// results: the labels name the case's own settings, the check finds its runs by kind.
#include "rockshed/io/dem_run_report.hpp"

#include "report_fixtures.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <string>
#include <vector>

using namespace rockshed;
using doctest::Approx;
using io::ReportFormat;

namespace {

using test::has;

std::string impact_text(const io::DemRunCase& c, ReportFormat f = ReportFormat::Text) {
    return io::dem_run_report(c, test::dem_result(), io::CachedPacking{}, f, "9.9");
}

dem::WaveSpeedCalibration calibration() {
    dem::WaveSpeedCalibration cal;
    cal.density = 2147.0;
    cal.wave_speed_loading = 122.0;
    cal.wave_speed_arrival = 326.0;
    cal.fit.slope_origin = 2147.0 * 122.0;
    cal.fit.residuals_origin = {1.0e4, -2.0e4};
    cal.fit.slope = 2.6e5;
    cal.free_fall = test::dem_result();
    cal.loading = {{14.0, 3.6e6, 120.0, true, 0.005, 0.012, 300.0, 1.36, 2.0},
                   {28.0, 7.4e6, 123.0, false, 0.004, 0.010, 310.0, 2.13, 2.5}};
    return cal;
}

studies::CheckRun run(studies::CheckRunKind kind, double wave_speed, double l2) {
    studies::CheckRun r;
    r.kind = kind;
    r.wave_speed = wave_speed;
    r.model.summary.peak_force = 3.0e6;
    r.first_wave_l2_error = l2;
    return r;
}

studies::CheckResult check_result() {
    studies::CheckResult r;
    r.dem = test::dem_result();
    r.calibration = calibration();
    r.model.density = 2147.0;
    r.runs = {run(studies::CheckRunKind::Arrival, 326.3, 1.06),
              run(studies::CheckRunKind::LoadingFit, 122.0, 0.265),
              run(studies::CheckRunKind::Case, 98.3, 0.131)};
    r.best = 2;
    return r;
}

// A run with the base force and its spread measured, and a second wave.
dem::DemRunResult spread_result() {
    dem::DemRunResult r = test::dem_result();
    dem::DemRunSummary& m = r.summary;
    m.second_wave_found = true;
    m.second_wave_time = 0.0125;
    m.second_wave_peak_force = 1.25e6;
    m.impact_point_x = 2.5;
    m.load_spread_found = true;
    m.load_spread_half_width_50 = 0.375;
    m.load_spread_half_width_90 = 1.25;
    m.peak_line_pressure = 2.5e6;
    m.peak_line_pressure_dynamic = 2.25e6;
    m.base_bin_width = 0.1;
    return r;
}

// Three samples (0.5, 1, 1.5 ms) over two bins of 0.5 m, no moving average.
dem::DemRunResult profile_result() {
    dem::DemRunResult r;
    for (int j = 1; j <= 3; ++j) {
        dem::DemSample s;
        s.time = j * 5e-4;
        r.samples.push_back(s);
    }
    r.base_force.bin_width = 0.5;
    r.base_force.count = 2;
    r.base_force.static_force = {100.0, 200.0};
    r.base_force.interval_force = {100.0, 200.0, 150.0, 400.0, 100.0, 300.0};
    r.summary.time_to_peak_transmitted = 1e-3;
    return r;
}

} // namespace

TEST_SUITE("io/dem_run_report") {
    TEST_CASE("dem impact: the base force and its spread in their own block, SI keys") {
        const io::DemRunCase c = test::dem_case();
        const std::string json =
            io::dem_run_report(c, spread_result(), {}, ReportFormat::Json, "9.9");
        for (const char* part :
             {"\"second_wave_found\": true", "\"second_wave_time_s\": 0.0125",
              "\"second_wave_peak_force_N\": 1250000", "\"impact_point_x_m\": 2.5",
              "\"load_spread_half_width_50_m\": 0.375", "\"load_spread_half_width_m\": 1.25",
              "\"peak_line_pressure_Pa\": 2500000", "\"peak_line_pressure_dynamic_Pa\": 2250000",
              "\"base_profile_bin_width_m\": 0.1"})
            CHECK_MESSAGE(has(json, part), part);
        // Added after the results, before the run's other keys, which keep their order.
        CHECK(json.find("\"runtime_s\"") < json.find("\"second_wave_found\""));
        CHECK(json.find("\"base_profile_bin_width_m\"") < json.find("\"mode\""));
        const std::string text =
            io::dem_run_report(c, spread_result(), {}, ReportFormat::Text, "9.9");
        CHECK(has(text, "\nBase force and its spread\n"));
        CHECK(has(text, "12.50 ms\n"));    // the second peak's time
        CHECK(has(text, "1250.0 kN/m\n")); // and force
        CHECK(has(text, "2500.0 kPa\n"));  // the peak line pressure
        CHECK(has(io::dem_run_report(c, spread_result(), {}, ReportFormat::Csv, "9.9"),
                  "\nload_spread_half_width_m,1.25\n"));
    }

    TEST_CASE("dem impact: no second wave and no spread are a flag and nulls, not zeros") {
        dem::DemRunResult r = spread_result();
        r.summary.second_wave_found = false;
        r.summary.load_spread_found = false;
        const io::DemRunCase c = test::dem_case();
        const std::string json = io::dem_run_report(c, r, {}, ReportFormat::Json, "9.9");
        for (const char* part :
             {"\"second_wave_found\": false", "\"second_wave_time_s\": null",
              "\"second_wave_peak_force_N\": null", "\"load_spread_half_width_50_m\": null",
              "\"load_spread_half_width_m\": null"})
            CHECK_MESSAGE(has(json, part), part);
        CHECK_FALSE(has(json, "\"second_wave_time_s\": 0"));
        const std::string csv = io::dem_run_report(c, r, {}, ReportFormat::Csv, "9.9");
        CHECK(has(csv, "\nsecond_wave_time_s,\n"));
        CHECK(has(csv, "\nsecond_wave_found,false\n"));
    }

    TEST_CASE("base profile CSV: the samples nearest the times, once each, in time order") {
        const dem::DemRunResult r = profile_result();
        // 1.1 ms and 1 ms are the same sample; 0 is the first (0.5 ms).
        const std::string csv = io::dem_base_profile_csv(r, {1.1e-3, 1e-3, 0.0});
        CHECK(csv == "t_s,x_m,p_Pa,p_dynamic_Pa\n"
                     "0.0005,0.25,200,0\n0.0005,0.75,400,0\n"
                     "0.001,0.25,300,100\n0.001,0.75,800,400\n");
        CHECK_THROWS_WITH_AS(io::dem_base_profile_csv(r, {2e-3}),
                             "base profile time 2 ms is outside the run: times from the first "
                             "contact in [0, 1.5] ms",
                             std::invalid_argument);
        CHECK_THROWS_AS(io::dem_base_profile_csv(r, {-1e-3}), std::invalid_argument);
        CHECK_THROWS_AS(io::dem_base_profile_csv(r, {std::numeric_limits<double>::quiet_NaN()}),
                        std::invalid_argument);
    }

    TEST_CASE("base profile: the default times are the peak of F_t and every 2 ms") {
        dem::DemRunResult r = profile_result();
        for (int j = 4; j <= 10; ++j) { // samples to 5 ms
            dem::DemSample s;
            s.time = j * 5e-4;
            r.samples.push_back(s);
        }
        r.summary.time_to_peak_transmitted = 3.5e-3;
        const std::vector<double> t = io::default_base_profile_times(r);
        REQUIRE(t.size() == 4);
        CHECK(t[0] == 3.5e-3);
        CHECK(t[1] == 0.0);
        CHECK(t[2] == Approx(2e-3));
        CHECK(t[3] == Approx(4e-3));
    }

    TEST_CASE(
        "labels of the paper's settings: 1 ms moving average, 0.5 ms means, static + 1 kN/m") {
        const std::string text = impact_text(test::dem_case());
        CHECK(has(text, "peak impact force F_f (1 ms moving average)"));
        CHECK(has(text, "t_p: first contact to F_t = static + 1 kN/m"));
        CHECK(
            has(text, "peaks are taken from the 1 ms moving average of the 0.5 ms interval means"));
    }

    TEST_CASE("labels follow the case's settings, not the paper's") {
        io::DemRunCase c = test::dem_case();
        c.scene.output_interval = 1.0e-3;
        c.scene.average_window = 4.0e-3;
        c.scene.arrival_threshold = 2500.0;
        const std::string text = impact_text(c);
        CHECK(has(text, "peak impact force F_f (4 ms moving average)"));
        CHECK(has(text, "F_t = static + 2.5 kN/m"));
        CHECK(has(text, "peaks are taken from the 4 ms moving average of the 1 ms interval means"));
        CHECK_FALSE(has(text, "1 ms moving average"));
        CHECK_FALSE(has(text, "0.5 ms"));
        CHECK_FALSE(has(text, "1 kN/m"));
        c.scene.average_window = 0.0; // no moving average: the interval means themselves
        const std::string raw = impact_text(c);
        CHECK(has(raw, "peak impact force F_f (1 ms interval means)"));
        CHECK(has(raw, "peaks are taken from the 1 ms interval means (no moving average)"));
        CHECK(io::dem_smoothing(c.scene) == "1 ms interval means");
    }

    TEST_CASE("dem impact: JSON in SI with the scene's choices; CSV as key,value rows") {
        const std::string json = impact_text(test::dem_case(), ReportFormat::Json);
        CHECK(
            json.rfind(
                "{\n  \"rockshed_version\": \"9.9\",\n  \"title\": \"DEM free-fall impact run\",\n"
                "  \"velocity_m_s\": 28,\n  \"peak_impact_force_N\": 3387697.5,",
                0) == 0);
        for (const char* part :
             {"\"mode\": \"free_fall\"", "\"end_reason\": \"the block left the cushion\"",
              "\"choices\": [", "cushion width W = 5 m from [dem.packing] (5.00 D)"})
            CHECK_MESSAGE(has(json, part), part);
        CHECK(json.find("\"steps\"") < json.find("\"mode\""));
        const std::string csv = impact_text(test::dem_case(), ReportFormat::Csv);
        CHECK(csv.rfind("key,value\nvelocity_m_s,28\npeak_impact_force_N,3387697.5\n", 0) == 0);
        CHECK(has(impact_text(test::dem_case(), ReportFormat::Text), " 3387.7 kN/m\n"));
    }

    TEST_CASE("derived values: time steps, dashpots, end penetration, how the cushion was sized") {
        io::DemRunCase c = test::dem_case();
        c.dem.width_derived = true;
        dem::DemRunResult r = test::dem_result();
        r.scene.cushion_width = 6.4;
        r.scene.cushion_thickness = 0.9;
        r.scene.derived.critical_time_step = 1.577e-4;
        r.scene.derived.lightest_body_mass = 2.503;
        r.scene.derived.normal_dashpot = 10010.0;
        r.scene.derived.shear_dashpot = 5003.0;
        const std::string json = io::dem_run_report(c, r, {}, ReportFormat::Json, "9.9");
        CHECK(has(json, "\"critical_time_step_s\": 0.0001577,\n  \"stable_time_step_s\": 7.88e-05,"));
        CHECK(has(json, "\"normal_dashpot_N_s_m\": 10010,\n  \"shear_dashpot_N_s_m\": 5003,"));
        CHECK(has(json, "\"cushion_width_m\": 6.4,\n  \"cushion_width_derived\": true,"));
        CHECK(has(json, "\"cushion_thickness_from_cushion\": false"));
        CHECK_FALSE(has(json, "end_penetration")); // a free fall has none
        const std::string text = io::dem_run_report(c, r, {}, ReportFormat::Text, "9.9");
        CHECK(has(text, "Derived values\n  critical time step of the lightest pair"));
        CHECK(has(text, "0.0001577 s\n"));
        // A constant-velocity run: where it stops, and whether that was the automatic S.
        c.scene.mode = dem::LoadingMode::ConstantVelocity;
        r.scene.derived.end_penetration = 0.325;
        r.scene.derived.end_penetration_automatic = true;
        const std::string cv = io::dem_run_report(c, r, {}, ReportFormat::Json, "9.9");
        CHECK(has(cv, "\"end_penetration_m\": 0.325,\n  \"end_penetration_automatic\": true,"));
        // check and calibrate report those of their free-fall run.
        CHECK(has(io::dem_calibration_report(c, calibration(), std::nullopt, ReportFormat::Json,
                                             "9.9"),
                  "\"critical_time_step_s\": 0,"));
    }

    TEST_CASE("dem impact: a non-finite result is refused naming its key") {
        dem::DemRunResult r = test::dem_result();
        r.summary.force_ratio = std::numeric_limits<double>::quiet_NaN();
        CHECK_THROWS_WITH_AS(
            io::dem_run_report(test::dem_case(), r, {}, ReportFormat::Markdown, "9.9"),
            doctest::Contains("force_ratio"), std::runtime_error);
    }

    TEST_CASE("the DEM waveform CSV: one row per sample, SI") {
        const std::string csv = io::dem_waveform_csv(test::dem_result());
        CHECK(csv.rfind("t_s,impact_force_N,impact_force_avg_N,transmitted_force_N,", 0) == 0);
        CHECK(has(csv, "\n0.0005,100000,90000,94000,94000,0,0,0.01,27.9,200000,0.1\n"));
    }

    TEST_CASE("dem calibrate: the loading runs, the stiffness search only when asked") {
        const io::DemRunCase c = test::dem_case();
        const std::string json =
            io::dem_calibration_report(c, calibration(), std::nullopt, ReportFormat::Json, "9.9");
        CHECK(has(json, "\"loading_runs\": [\n    {\n      \"velocity_m_s\": 14,\n      "
                        "\"stress_Pa\": 3600000,"));
        CHECK(has(json, "\"residual_Pa\": -20000"));
        CHECK_FALSE(has(json, "stiffness_search"));
        CHECK(has(json, "need not agree (docs/validation.md)"));
        dem::StiffnessSearch search;
        search.target = 98.3;
        search.definition = dem::WaveSpeedDefinition::Loading;
        search.converged = true;
        search.normal_stiffness = 1.2e7;
        search.iterations = {{2e7, 5e6, 122.0, 0.241, 30.0}, {1.2e7, 3e6, 98.0, -0.003, 31.0}};
        const std::string text =
            io::dem_calibration_report(c, calibration(), search, ReportFormat::Text, "9.9");
        CHECK(has(text, "k_n for the target Vsigma = 98.3 m/s (loading definition"));
        CHECK(has(text, "converged: k_n = 1.2e+07 N/m"));
        CHECK(has(text, "24.10")); // the first iteration's error in %
        CHECK(has(text, "plateau (else the rising part)"));
        io::DemRunCase slow = c;
        slow.scene.arrival_threshold = 500.0;
        CHECK(has(io::dem_calibration_report(slow, calibration(), std::nullopt, ReportFormat::Text,
                                             "9.9"),
                  "the transmitted force 0.5 kN/m over static"));
    }

    TEST_CASE("check: the runs by kind; the better of the two DEM definitions by L2") {
        const io::DemRunCase c = test::dem_case();
        const std::string text = io::check_report(c, check_result(), ReportFormat::Text, "9.9");
        CHECK(has(text, "the DEM's first wave is reproduced best by Vsigma = 98.3 m/s (case "
                        "[cushion] wave_speed): "
                        "first-wave L2 error 13.1 %"));
        CHECK(has(text, "of the two DEM definitions, the loading one reproduces the DEM better: L2 "
                        "26.5 % against 106.0 %"));
        CHECK(has(text, "DEM: peak impact force (1 ms moving average)"));
        const std::string json = io::check_report(c, check_result(), ReportFormat::Json, "9.9");
        CHECK(has(json, "\"name\": \"arrival (DEM free fall, T/t_p)\""));
        CHECK(has(json, "\"best\": \"case [cushion] wave_speed\""));
        CHECK(has(json, "the model has no reflected wave (docs/model.md)"));
        CHECK_FALSE(has(json, "design.md\""));

        studies::CheckResult no_arrival = check_result(); // e.g. the arrival was not found
        no_arrival.runs.erase(no_arrival.runs.begin());
        no_arrival.best = 1;
        CHECK(no_arrival.run(studies::CheckRunKind::Arrival) == nullptr);
        CHECK_FALSE(has(io::check_report(c, no_arrival, ReportFormat::Text, "9.9"),
                        "of the two DEM definitions"));
    }

} // TEST_SUITE
