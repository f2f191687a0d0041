// Reports of the wave-speed regression (seed paper Sect. 5.3, Fig. 17): a fit built by
// hand on three points whose line is known, and the Dr-vs-Dc table on the paper's data.
#include "rockshed/report/wave_speed_report.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

using namespace rockshed::report;
using namespace rockshed::input;
namespace input = rockshed::input;
namespace core = rockshed::core;

namespace {

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// Vσ = 100 + 2 Dr on three points, the middle one 1 m/s high: the least-squares line
// is Vσ = 100.333 + 2 Dr, residuals −1/3, 2/3, −1/3 m/s.
WaveSpeedFitReport three_points(std::optional<double> at = std::nullopt, bool allow = false) {
    WaveSpeedFitReport r;
    r.points.file = "sand.csv";
    r.points.material = "Sand";
    r.points.predictor = DensityPredictor::Dr;
    r.points.specimens = {"S1", "", "S3"};
    r.points.lines = {2, 3, 4};
    r.points.density = {10.0, 20.0, 30.0};
    r.points.wave_speed = {120.0, 141.0, 160.0};
    r.fit = core::fit_line(r.points.density, r.points.wave_speed);
    if (at)
        r.prediction = core::predict(r.fit, *at, allow);
    return r;
}

const std::string table2 = std::string(ROCKSHED_SOURCE_DIR) + "/data/seed_paper_table2.csv";

} // namespace

TEST_SUITE("report/wave_speed_report") {

    TEST_CASE("a weak fit is warned: fewer than 5 points, or R² below 0.5") {
        const WaveSpeedFitReport few = three_points(25.0, false);
        for (auto f : {ReportFormat::Text, ReportFormat::Markdown, ReportFormat::Json})
            CHECK(has(format_wave_speed_fit(few, f),
                      "the fit is weak: only 3 points (Student t with 1 degrees of freedom)"));
        // Five points with no trend: R² = 0.
        WaveSpeedFitReport flat = three_points();
        flat.points.density = {10.0, 20.0, 30.0, 40.0, 50.0};
        flat.points.wave_speed = {150.0, 100.0, 125.0, 100.0, 150.0};
        flat.points.specimens = {"", "", "", "", ""};
        flat.points.lines = {2, 3, 4, 5, 6};
        flat.fit = core::fit_line(flat.points.density, flat.points.wave_speed);
        REQUIRE(flat.fit.r2 < 0.5);
        CHECK(has(format_wave_speed_fit(flat, ReportFormat::Text),
                  "! the fit is weak: R² = 0.00: Dr explains only 0 % of the scatter of Vσ"));
        // Five points on a line: no warning.
        WaveSpeedFitReport good = flat;
        good.points.wave_speed = {120.0, 141.0, 160.0, 181.0, 199.0};
        good.fit = core::fit_line(good.points.density, good.points.wave_speed);
        CHECK_FALSE(has(format_wave_speed_fit(good, ReportFormat::Json), "\"warnings\""));
    }

    TEST_CASE("the fit for a reader: the line, its points and residuals") {
        const WaveSpeedFitReport r = three_points();
        REQUIRE(r.fit.slope == doctest::Approx(2.0));
        REQUIRE(r.fit.intercept == doctest::Approx(100.0 + 1.0 / 3.0));
        const std::string text = format_wave_speed_fit(r, ReportFormat::Text);
        CHECK(has(text, "line: Vσ = 100.33 + 2.0000 · Dr  [m/s, Dr in %]"));
        CHECK(has(text, "Dr [%]"));
        CHECK(has(text, "line 3")); // a point without a specimen name is named by its line
        CHECK(has(text, " 0.7\n")); // the middle residual, 2/3 m/s
    }

    TEST_CASE("JSON: the fit, the points with their file lines, the prediction only with --at") {
        const std::string json = format_wave_speed_fit(three_points(20.0), ReportFormat::Json);
        for (const char* key : {"\"data_file\": \"sand.csv\"", "\"predictor\": \"Dr\"", "\"n\": 3",
                                "\"intercept_m_s\"", "\"r2\"", "\"degrees_of_freedom\": 1",
                                "\"line\": 3", "\"residual_m_s\"", "\"query_percent\": 20",
                                "\"prediction_low_m_s\"", "\"extrapolated\": false"})
            CHECK_MESSAGE(has(json, key), key);
        CHECK(json.find("\"points\"") < json.find("\"query_percent\""));
        const std::string slope = "\"slope_m_s_per_percent\": ";
        REQUIRE(has(json, slope));
        CHECK(std::stod(json.substr(json.find(slope) + slope.size())) == doctest::Approx(2.0));
        CHECK_FALSE(
            has(format_wave_speed_fit(three_points(), ReportFormat::Json), "prediction_low_m_s"));
    }

    TEST_CASE("CSV: a row per point, then the query") {
        const std::string csv = format_wave_speed_fit(three_points(25.0), ReportFormat::Csv);
        CHECK(csv.rfind(
                  "kind,specimen,material,predictor,predictor_percent,wave_speed_m_s,fitted_m_s,"
                  "residual_m_s,"
                  "prediction_low_m_s,prediction_high_m_s,extrapolated\npoint,S1,Sand,Dr,10,120,",
                  0) == 0);
        CHECK(has(csv, "\npoint,,Sand,Dr,20,141,"));
        CHECK(has(csv, "\nquery,,Sand,Dr,25,,"));
        CHECK(csv.substr(csv.size() - 7) == ",false\n");
    }

    TEST_CASE("the prediction says whether it is inside the data or extrapolated") {
        CHECK(has(format_wave_speed_fit(three_points(15.0), ReportFormat::Text),
                  "Dr is within the data range [10.0, 30.0] %"));
        const std::string outside =
            format_wave_speed_fit(three_points(40.0, true), ReportFormat::Markdown);
        CHECK(
            has(outside,
                "Dr = 40.0 % is outside the data range [10.0, 30.0] %: the line is EXTRAPOLATED"));
        CHECK(has(outside, "95 % prediction interval"));
    }

    TEST_CASE("non-finite numbers never reach a report") {
        WaveSpeedFitReport r = three_points();
        r.fit.intercept = std::nan("");
        for (const auto& e : report_format_table())
            CHECK_THROWS_WITH_AS(format_wave_speed_fit(r, e.format), doctest::Contains("intercept"),
                                 std::runtime_error);
        r = three_points();
        r.fit.residuals[2] = std::numeric_limits<double>::infinity();
        CHECK_THROWS_WITH_AS(format_wave_speed_fit(r, ReportFormat::Csv),
                             doctest::Contains("residual_m_s"), std::runtime_error);
    }

    TEST_CASE("Dr vs Dc table on the paper's data: fits per material and predictor, at each test") {
        const PredictorTable t = build_predictor_table(DataTable::read(table2));
        CHECK(t.rows.size() == 12);
        CHECK(t.fits.size() == 4);
        for (const auto& s : t.fits) {
            for (const auto& row : t.rows) {
                if (row.material != s.material)
                    continue;
                const double x = s.predictor == DensityPredictor::Dr ? row.dr : row.dc;
                const double fitted =
                    s.predictor == DensityPredictor::Dr ? row.fitted_dr : row.fitted_dc;
                CHECK(fitted == doctest::Approx(s.fit.intercept + s.fit.slope * x));
            }
        }
        // The finding the docs report: the lines on Dc reproduce the printed Vσmod to within
        // its rounding, the lines on Dr (the predictor the text names) do not.
        for (const auto& s : t.fits) {
            CAPTURE(s.material);
            if (s.predictor == DensityPredictor::Dc)
                CHECK(s.rms_error < 1.0);
            else
                CHECK(s.rms_error > 5.0);
        }
        const std::string md = format_predictor_table(t, ReportFormat::Markdown);
        CHECK(has(md, "| test | material | Dr [%] | Dc [%] | Vσ measured [m/s] | Vσmod paper [m/s] "
                      "| fitted by Dr [m/s] "
                      "| fitted by Dc [m/s] |"));
        CHECK(format_predictor_table(t, ReportFormat::Csv)
                  .rfind("specimen,material,Dr_percent,Dc_percent,", 0) == 0);
        const std::string json = format_predictor_table(t, ReportFormat::Json);
        CHECK(has(json, "\"rms_error_vs_modified_m_s\""));
        CHECK(json.find("\"fits\"") < json.find("\"tests\""));
    }

    TEST_CASE("Dr vs Dc table needs the modified column") {
        const DataTable t = DataTable::parse(
            "material,Dr_percent,Dc_percent,wave_speed_m_s\nsand,1,80,100\n", "m.csv");
        CHECK_THROWS_WITH_AS(build_predictor_table(t),
                             doctest::Contains("no column \"modified_wave_speed_m_s\""),
                             input::InputError);
    }

} // TEST_SUITE
