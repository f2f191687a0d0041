// Reports of the DEM runs (`dem impact`, `dem calibrate`, `check`) from hand-built run
// results: the labels name the case's own settings, the check finds its runs by kind.
#include "rockshed/report/dem_run_report.hpp"

#include "report_fixtures.hpp"

#include <doctest/doctest.h>

#include <fmt/format.h>

#include <limits>
#include <string>
#include <vector>

using namespace rockshed;
using doctest::Approx;
using report::ReportFormat;

namespace {

using test::has;

std::string impact_text(const input::DemRunCase& c, ReportFormat f = ReportFormat::Text) {
    return report::dem_run_report(c, test::dem_result(), files::CachedPacking{}, f, "9.9");
}

dem::LoadingPoint loading_point(double v, double stress, double vs, bool plateau) {
    dem::LoadingPoint p;
    p.velocity = v;
    p.stress = stress;
    p.wave_speed = vs;
    p.plateau = plateau;
    p.shortfall = plateau ? dem::LoadingShortfall::None : dem::LoadingShortfall::EngagedLate;
    p.samples = 4;
    p.in_fit = plateau;
    p.window_start = 0.0025, p.window_end = 0.005;
    p.window_start_penetration = 0.07, p.window_end_penetration = 0.14;
    p.return_time = 0.00525;
    p.wave_speed_arrival = 300.0;
    return p;
}

dem::WaveSpeedCalibration seed_calibration() {
    dem::WaveSpeedCalibration cal;
    cal.density = 2147.0;
    cal.wave_speed_loading = 122.0;
    cal.wave_speed_arrival = 326.0;
    cal.fit.slope_origin = 2147.0 * 122.0;
    cal.fit_runs = 1;
    cal.free_fall = test::dem_result();
    cal.loading = {loading_point(14.0, 3.6e6, 120.0, false),
                   loading_point(28.0, 7.4e6, 123.0, true)};
    return cal;
}

studies::DefinitionScore score(dem::WaveSpeedDefinition d, std::vector<double> values, double s) {
    studies::DefinitionScore out;
    out.definition = d;
    out.wave_speed = studies::seed_statistics(std::move(values));
    out.score = s;
    out.against_mean.peak_force_error = -0.03;
    out.against_mean.first_wave_l2_error = 0.05;
    return out;
}

// Two seeds; Vσ of the waveform definition 95 and 97 m/s: mean 96, sd √2, and the 95 %
// interval 96 ± t(0.975, 1) √2/√2 = 96 ± 12.706 (Student's t, one degree of freedom).
studies::CalibrationResult calibration() {
    studies::CalibrationResult r;
    r.seeds = {1, 2};
    for (const std::uint64_t seed : r.seeds) {
        studies::SeedCalibration s;
        s.seed = seed;
        s.calibration = seed_calibration();
        s.waveform.wave_speed = seed == 1 ? 95.0 : 97.0;
        r.runs.push_back(s);
    }
    r.peak_force = studies::seed_statistics({3.4e6, 3.6e6});
    r.density = studies::seed_statistics({2147.0, 2147.0});
    r.mean_dem = test::dem_result();
    r.definitions = {score(dem::WaveSpeedDefinition::Arrival, {326.0, 330.0}, 2.0),
                     score(dem::WaveSpeedDefinition::Loading, {122.0, 120.0}, 0.3),
                     score(dem::WaveSpeedDefinition::Waveform, {95.0, 97.0}, 0.1)};
    r.recommended = 2;
    return r;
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
    r.calibration = calibration();
    r.runs = {run(studies::CheckRunKind::Arrival, 328.0, 1.06),
              run(studies::CheckRunKind::LoadingFit, 121.0, 0.265),
              run(studies::CheckRunKind::Waveform, 96.0, 0.05),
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

TEST_SUITE("report/dem_run_report") {
    TEST_CASE("dem impact: the base force and its spread in their own block, SI keys") {
        const input::DemRunCase c = test::dem_case();
        const std::string json =
            report::dem_run_report(c, spread_result(), {}, ReportFormat::Json, "9.9");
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
            report::dem_run_report(c, spread_result(), {}, ReportFormat::Text, "9.9");
        CHECK(has(text, "\nBase force and its spread\n"));
        CHECK(has(text, "12.50 ms\n"));    // the second peak's time
        CHECK(has(text, "1250.0 kN/m\n")); // and force
        CHECK(has(text, "2500.0 kPa\n"));  // the peak line pressure
        CHECK(has(report::dem_run_report(c, spread_result(), {}, ReportFormat::Csv, "9.9"),
                  "\nload_spread_half_width_m,1.25\n"));
    }

    TEST_CASE("dem impact: a warning of the case that the run repeats is listed once") {
        input::DemRunCase c = test::dem_case();
        c.warnings = {"the cushion is narrow"};
        dem::DemRunResult r = test::dem_result();
        r.summary.warnings = {"the cushion is narrow", "the run stopped early"};
        const std::string text = report::dem_run_report(c, r, {}, ReportFormat::Text, "9.9");
        const auto first = text.find("the cushion is narrow");
        REQUIRE(first != std::string::npos);
        CHECK(text.find("the cushion is narrow", first + 1) == std::string::npos);
        CHECK(has(text, "the run stopped early"));
    }

    TEST_CASE("dem impact: no second wave and no spread are a flag and nulls, not zeros") {
        dem::DemRunResult r = spread_result();
        r.summary.second_wave_found = false;
        r.summary.load_spread_found = false;
        const input::DemRunCase c = test::dem_case();
        const std::string json = report::dem_run_report(c, r, {}, ReportFormat::Json, "9.9");
        for (const char* part :
             {"\"second_wave_found\": false", "\"second_wave_time_s\": null",
              "\"second_wave_peak_force_N\": null", "\"load_spread_half_width_50_m\": null",
              "\"load_spread_half_width_m\": null"})
            CHECK_MESSAGE(has(json, part), part);
        CHECK_FALSE(has(json, "\"second_wave_time_s\": 0"));
        const std::string csv = report::dem_run_report(c, r, {}, ReportFormat::Csv, "9.9");
        CHECK(has(csv, "\nsecond_wave_time_s,\n"));
        CHECK(has(csv, "\nsecond_wave_found,false\n"));
    }

    TEST_CASE("base profile CSV: the samples nearest the times, once each, in time order") {
        const dem::DemRunResult r = profile_result();
        // 1.1 ms and 1 ms are the same sample; 0 is the first (0.5 ms).
        const std::string csv = report::dem_base_profile_csv(r, {1.1e-3, 1e-3, 0.0});
        CHECK(csv == "t_s,x_m,p_Pa,p_dynamic_Pa\n"
                     "0.0005,0.25,200,0\n0.0005,0.75,400,0\n"
                     "0.001,0.25,300,100\n0.001,0.75,800,400\n");
        CHECK_THROWS_WITH_AS(report::dem_base_profile_csv(r, {2e-3}),
                             "base profile time 2 ms is outside the run: times from the first "
                             "contact in [0, 1.5] ms",
                             std::invalid_argument);
        CHECK_THROWS_AS(report::dem_base_profile_csv(r, {-1e-3}), std::invalid_argument);
        CHECK_THROWS_AS(report::dem_base_profile_csv(r, {std::numeric_limits<double>::quiet_NaN()}),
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
        const std::vector<double> t = report::default_base_profile_times(r);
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
        input::DemRunCase c = test::dem_case();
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
        CHECK(report::dem_smoothing(c.scene) == "1 ms interval means");
    }

    TEST_CASE("dem impact: JSON in SI with the scene's choices, CSV as key,value rows") {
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
        // The first wave's own peak, after the overall peak's time (new keys; the old ones
        // keep their place).
        CHECK(json.find("\"time_to_peak_s\"") < json.find("\"first_wave_peak_impact_force_N\""));
        CHECK(json.find("\"first_wave_peak_impact_force_N\"") <
              json.find("\"first_wave_time_to_peak_s\""));
        CHECK(json.find("\"first_wave_time_to_peak_s\"") <
              json.find("\"peak_transmitted_force_N\""));
        const std::string csv = impact_text(test::dem_case(), ReportFormat::Csv);
        CHECK(csv.rfind("key,value\nvelocity_m_s,28\npeak_impact_force_N,3387697.5\n", 0) == 0);
        CHECK(has(impact_text(test::dem_case(), ReportFormat::Text), " 3387.7 kN/m\n"));
    }

    TEST_CASE("derived values: time steps, dashpots, end penetration, how the cushion was sized") {
        input::DemRunCase c = test::dem_case();
        c.dem.width_derived = true;
        dem::DemRunResult r = test::dem_result();
        r.scene.cushion_width = 6.4;
        r.scene.cushion_thickness = 0.9;
        r.scene.derived.critical_time_step = 1.577e-4;
        r.scene.derived.lightest_body_mass = 2.503;
        r.scene.derived.normal_dashpot = 10010.0;
        r.scene.derived.shear_dashpot = 5003.0;
        const std::string json = report::dem_run_report(c, r, {}, ReportFormat::Json, "9.9");
        CHECK(
            has(json, "\"critical_time_step_s\": 0.0001577,\n  \"stable_time_step_s\": 7.88e-05,"));
        CHECK(has(json, "\"normal_dashpot_N_s_m\": 10010,\n  \"shear_dashpot_N_s_m\": 5003,"));
        CHECK(has(json, "\"cushion_width_m\": 6.4,\n  \"cushion_width_derived\": true,"));
        CHECK(has(json, "\"cushion_thickness_from_cushion\": false"));
        CHECK_FALSE(has(json, "end_penetration")); // a free fall has none
        const std::string text = report::dem_run_report(c, r, {}, ReportFormat::Text, "9.9");
        CHECK(has(text, "Derived values\n  critical time step of the lightest pair"));
        CHECK(has(text, "0.0001577 s\n"));
        // A constant-velocity run: where it stops, and whether that was the automatic S.
        c.scene.mode = dem::LoadingMode::ConstantVelocity;
        r.scene.derived.end_penetration = 0.325;
        r.scene.derived.end_penetration_automatic = true;
        const std::string cv = report::dem_run_report(c, r, {}, ReportFormat::Json, "9.9");
        CHECK(has(cv, "\"end_penetration_m\": 0.325,\n  \"end_penetration_automatic\": true,"));
        // check and calibrate report those of their (first seed's) free-fall run.
        CHECK(has(report::dem_calibration_report(c, calibration(), ReportFormat::Json, "9.9"),
                  "\"critical_time_step_s\": 0,"));
    }

    TEST_CASE("dem impact: a non-finite result is refused naming its key") {
        dem::DemRunResult r = test::dem_result();
        r.summary.force_ratio = std::numeric_limits<double>::quiet_NaN();
        CHECK_THROWS_WITH_AS(
            report::dem_run_report(test::dem_case(), r, {}, ReportFormat::Markdown, "9.9"),
            doctest::Contains("force_ratio"), std::runtime_error);
    }

    TEST_CASE("the DEM waveform CSV: one row per sample, SI") {
        const std::string csv = report::dem_waveform_csv(test::dem_result());
        CHECK(csv.rfind("t_s,impact_force_N,impact_force_avg_N,transmitted_force_N,", 0) == 0);
        CHECK(has(csv, "\n0.0005,100000,90000,94000,94000,0,0,0.01,27.9,200000,0.1\n"));
    }

    TEST_CASE("dem calibrate: the keys of each definition, the recommendation, the seeds") {
        const input::DemRunCase c = test::dem_case();
        const std::string json =
            report::dem_calibration_report(c, calibration(), ReportFormat::Json, "9.9");
        CHECK(has(json, "\"wave_speed_arrival_m_s\": 328,\n  \"wave_speed_arrival_sd_m_s\": "));
        CHECK(has(json, "\"wave_speed_loading_m_s\": 121,"));
        CHECK(has(json, "\"wave_speed_waveform_m_s\": 96,\n  \"wave_speed_waveform_sd_m_s\": "
                        "1.414"));
        CHECK(has(json, "\"wave_speed_recommended_m_s\": 96,\n  "
                        "\"wave_speed_recommended_definition\": \"waveform\","));
        CHECK(has(json, "\"free_fall_peak_impact_force_N\": 3500000,\n  "
                        "\"free_fall_peak_impact_force_sd_N\": 141421"));
        CHECK(has(json, "\"seeds\": [\n    {\n      \"seed\": 1,"));
        CHECK(has(json, "\"loading_runs\": [\n    {\n      \"seed\": 1,\n      "
                        "\"velocity_m_s\": 14,\n      \"window\": \"engaged after the return\","));
        CHECK(has(json, "\"window_S_end_m\": 0.14,"));
        CHECK_FALSE(has(json, "stiffness_search"));
        // The line to paste, with its provenance.
        CHECK(report::calibration_toml(c, calibration(), "9.9") ==
              "[cushion]\nwave_speed = 96.0  # m/s, DEM calibration (waveform definition, seeds "
              "1–2, 95 % interval 83.3–108.7 m/s), rockshed 9.9, " +
                  c.model.file +
                  fmt::format("\n\n[cushion.dem_calibration]  # the calibration's cushion and "
                              "block\ndensity = {}  # kg/m³\ndiameter = {}  # m\nthickness = {}  "
                              "# m\ndimension = \"{}\"\n",
                              report::format_exact(c.model.impact_model.density, ""),
                              report::format_exact(c.model.shape.diameter, ""),
                              report::format_exact(c.model.impact_model.thickness, ""),
                              c.model.impact_model.block.dimension == core::Dimension::Plane2D
                                  ? "2d"
                                  : "3d"));
        studies::CalibrationResult with_search = calibration();
        dem::StiffnessSearch& search = with_search.search.emplace();
        search.target = 98.3;
        search.definition = dem::WaveSpeedDefinition::Waveform;
        search.converged = true;
        search.normal_stiffness = 1.2e7;
        search.iterations = {{2e7, 5e6, 122.0, 0.241, 30.0}, {1.2e7, 3e6, 98.0, -0.003, 31.0}};
        const std::string text =
            report::dem_calibration_report(c, with_search, ReportFormat::Text, "9.9");
        CHECK(has(text, "k_n for the target Vsigma = 98.3 m/s (waveform definition"));
        CHECK(has(text, "converged: k_n = 1.2e+07 N/m"));
        CHECK(has(text, "24.10")); // the first iteration's error in %
        CHECK(has(text, "recommended Vsigma = 96.0 m/s (waveform definition)"));
        CHECK(has(text, "arrival 200.0 %, loading 30.0 %"));
        input::DemRunCase slow = c;
        slow.scene.arrival_threshold = 500.0;
        CHECK(has(report::dem_calibration_report(slow, calibration(), ReportFormat::Text, "9.9"),
                  "the transmitted force 0.5 kN/m over static"));
    }

    TEST_CASE("check: the runs by kind, the recommended one, the cross-validation table") {
        const input::DemRunCase c = test::dem_case();
        const std::string text = report::check_report(c, check_result(), ReportFormat::Text, "9.9");
        CHECK(has(text, "recommended Vsigma = 96.0 m/s (waveform definition)"));
        CHECK(has(text, "the case's own Vsigma = 98.3 m/s"));
        const std::string json = report::check_report(c, check_result(), ReportFormat::Json, "9.9");
        CHECK(has(json, "\"name\": \"arrival (DEM free fall, T/t_p)\""));
        CHECK(has(json, "\"best\": \"waveform (model's first wave closest to the DEM's)\""));
        CHECK(has(json, "the model's first wave has no reflected wave (docs/model.md)"));
        CHECK(has(json, "load on the slab (F_t columns)"));
        CHECK_FALSE(has(json, "cross_validation"));
        report::NamedPrediction p{"other.toml", {}};
        p.prediction.dem.runs.resize(3);
        p.prediction.dem.peak_force = studies::seed_statistics({2.0e6, 2.2e6, 2.4e6});
        p.prediction.model.model.summary.peak_force = 2.31e6;
        p.prediction.model.peak_force_error = 0.05;
        p.prediction.model.first_wave_l2_error = 0.12;
        p.prediction.second_wave_seeds = 2;
        p.prediction.second_wave_peak = 1.5e6;
        p.prediction.second_wave_time = 0.019;
        const std::string cv =
            report::check_report(c, check_result(), ReportFormat::Json, "9.9", {p});
        CHECK(has(cv, "\"cross_validation\": [\n    {\n      \"scene\": \"other.toml\",\n      "
                      "\"dem_peak_impact_force_N\": 2200000,\n      "
                      "\"dem_peak_impact_force_sd_N\": 200000,"));
        CHECK(has(cv, "\"second_wave\": \"DEM: 1500 kN/m at 19.0 ms (2/3 seeds); model: none"));
    }

    TEST_CASE("check: the errors with the returning wave where the slab load ran, else not run") {
        const input::DemRunCase c = test::dem_case();
        studies::CheckResult r = check_result();
        // The recommended run with its slab load; the others have none (no thickness).
        studies::CheckRun& best = r.runs[r.best];
        best.slab = core::TransmissionResult{};
        best.return_compared = true;
        best.peak_force_error_with_return = 0.125;
        best.first_wave_l2_error_with_return = 0.0375;
        const std::string json = report::check_report(c, r, ReportFormat::Json, "9.9");
        CHECK(has(json, "\"first_wave_l2_error\": 0.05,\n      "
                        "\"peak_force_error_with_return\": 0.125,\n      "
                        "\"first_wave_l2_error_with_return\": 0.0375,"));
        CHECK(has(json, "\"first_wave_l2_error\": 1.06,\n      "
                        "\"peak_force_error_with_return\": null,\n      "
                        "\"first_wave_l2_error_with_return\": null,"));
        CHECK(has(json, "\"slab_load_status\": \"not run (needs: cushion.thickness)\""));
        CHECK(has(json, "\"slab_load_status\": \"ok\""));
        const std::string text = report::check_report(c, r, ReportFormat::Text, "9.9");
        CHECK(has(text, "L2 with the returning wave"));
        CHECK(has(text, "with the returning wave (the block force of the load on the slab), the "
                        "recommended 96.0 m/s gives: peak error 12.5 %, L2 3.8 %"));
        // The slab load invalid: its status says so, and no number is shown.
        best.slab->valid = false;
        best.return_compared = false;
        const std::string invalid = report::check_report(c, r, ReportFormat::Json, "9.9");
        CHECK(has(invalid, "\"slab_load_status\": \"invalid (the block reaches the slab)\""));
        CHECK_FALSE(has(invalid, "0.0375"));
        CHECK_FALSE(has(report::check_report(c, r, ReportFormat::Text, "9.9"),
                        "with the returning wave (the block force"));
        // The cross-validation table carries the same two columns.
        report::NamedPrediction p{"other.toml", {}};
        p.prediction.dem.runs.resize(3);
        p.prediction.dem.peak_force = studies::seed_statistics({2.0e6, 2.2e6, 2.4e6});
        p.prediction.model.first_wave_l2_error = 0.12;
        p.prediction.model.slab = core::TransmissionResult{};
        p.prediction.model.return_compared = true;
        p.prediction.model.peak_force_error_with_return = -0.25;
        p.prediction.model.first_wave_l2_error_with_return = 0.0625;
        p.prediction.dem.mean_first_wave_end = 0.0125;
        const std::string cv = report::check_report(c, r, ReportFormat::Json, "9.9", {p});
        CHECK(has(cv, "\"first_wave_l2_error\": 0.12,\n      "
                      "\"peak_force_error_with_return\": -0.25,\n      "
                      "\"first_wave_l2_error_with_return\": 0.0625,"));
        CHECK(has(cv, "\"dem_first_wave_end_s\": 0.0125,"));
        CHECK(
            has(report::check_report(c, r, ReportFormat::Text, "9.9", {p}), "DEM first-wave end"));
    }

} // TEST_SUITE
