#include "rockshed/io/wave_speed_report.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

using namespace rockshed::io;
namespace core = rockshed::core;

namespace {
const std::string table2 = std::string(ROCKSHED_SOURCE_DIR) + "/data/seed_paper_table2.csv";

WaveSpeedFitReport sand_report(DensityPredictor p, std::optional<double> at, bool allow = false) {
    const DataTable t = DataTable::read(table2);
    WaveSpeedFitReport r;
    r.points = select_points(t, "sand", p);
    r.fit = fit_points(r.points);
    if (at) r.prediction = core::predict(r.fit, *at, allow);
    return r;
}
} // namespace

TEST_SUITE("io/wave_speed_report") {

TEST_CASE("JSON carries the required keys, in SI") {
    const std::string json =
        format_wave_speed_fit(sand_report(DensityPredictor::Dr, 27.6), ReportFormat::Json);
    for (const char* key : {"\"intercept_m_s\"", "\"slope_m_s_per_percent\"", "\"r2\"", "\"n\": 6",
                            "\"residual_se_m_s\"", "\"wave_speed_m_s\"", "\"prediction_low_m_s\"",
                            "\"prediction_high_m_s\"", "\"residual_m_s\"", "\"extrapolated\": false"})
        CHECK_MESSAGE(json.find(key) != std::string::npos, key);
    const std::string no_at =
        format_wave_speed_fit(sand_report(DensityPredictor::Dr, std::nullopt), ReportFormat::Json);
    CHECK(no_at.find("prediction_low_m_s") == std::string::npos);
}

TEST_CASE("text says when the query is extrapolated, and when it is not") {
    const std::string inside =
        format_wave_speed_fit(sand_report(DensityPredictor::Dr, 30.0), ReportFormat::Text);
    CHECK(inside.find("Dr is within the data range [2.7, 74.0] %") != std::string::npos);
    CHECK(inside.find("95 % prediction interval") != std::string::npos);
    const std::string outside = format_wave_speed_fit(sand_report(DensityPredictor::Dr, 90.0, true),
                                                      ReportFormat::Markdown);
    CHECK(outside.find("EXTRAPOLATED") != std::string::npos);
    const std::string csv =
        format_wave_speed_fit(sand_report(DensityPredictor::Dc, 90.0), ReportFormat::Csv);
    CHECK(csv.rfind("kind,specimen,material,predictor,predictor_percent,wave_speed_m_s,fitted_m_s,residual_m_s,", 0) == 0);
    CHECK(csv.find("\nquery,,Sand,Dc,90,") != std::string::npos);
}

TEST_CASE("non-finite numbers never reach a report") {
    WaveSpeedFitReport r = sand_report(DensityPredictor::Dr, std::nullopt);
    r.fit.intercept = std::nan("");
    for (const char* f : {"text", "markdown", "json"})
        CHECK_THROWS_AS(format_wave_speed_fit(r, parse_report_format(f)), std::runtime_error);
    r = sand_report(DensityPredictor::Dr, std::nullopt);
    r.fit.residuals[2] = INFINITY;
    CHECK_THROWS_AS(format_wave_speed_fit(r, ReportFormat::Csv), std::runtime_error);
    CHECK_THROWS_AS(parse_report_format("xml"), std::invalid_argument);
}

TEST_CASE("Dr vs Dc table: fits are per material and per predictor, evaluated at each test") {
    const PredictorTable t = build_predictor_table(DataTable::read(table2));
    CHECK(t.rows.size() == 12);
    CHECK(t.fits.size() == 4);
    for (const auto& s : t.fits) {
        for (const auto& row : t.rows) {
            if (row.material != s.material) continue;
            const double x = s.predictor == DensityPredictor::Dr ? row.dr : row.dc;
            const double fitted = s.predictor == DensityPredictor::Dr ? row.fitted_dr : row.fitted_dc;
            CHECK(fitted == doctest::Approx(s.fit.intercept + s.fit.slope * x));
        }
    }
    // The finding the docs report: the lines on Dc reproduce the printed Vσmod to within
    // its rounding, the lines on Dr (the predictor the text names) do not.
    for (const auto& s : t.fits) {
        CAPTURE(s.material);
        if (s.predictor == DensityPredictor::Dc) CHECK(s.rms_error < 1.0);
        else CHECK(s.rms_error > 5.0);
    }
    const std::string md = format_predictor_table(t, ReportFormat::Markdown);
    CHECK(md.find("| test | material | Dr [%] | Dc [%] | Vσ measured [m/s] | Vσmod paper [m/s] | fitted by Dr [m/s] "
                  "| fitted by Dc [m/s] |") != std::string::npos);
    CHECK(format_predictor_table(t, ReportFormat::Csv)
              .rfind("specimen,material,Dr_percent,Dc_percent,", 0) == 0);
    CHECK(format_predictor_table(t, ReportFormat::Json).find("\"rms_error_vs_modified_m_s\"") !=
          std::string::npos);
}

TEST_CASE("Dr vs Dc table needs the modified column") {
    const DataTable t = DataTable::parse("material,Dr_percent,Dc_percent,wave_speed_m_s\nsand,1,80,100\n", "m.csv");
    CHECK_THROWS_WITH_AS(build_predictor_table(t), doctest::Contains("no column \"modified_wave_speed_m_s\""),
                         InputError);
}

} // TEST_SUITE
