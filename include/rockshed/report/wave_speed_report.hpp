#pragma once
// Reports of the wave-speed regression (seed paper Sect. 5.3, Fig. 17): one fit with
// its residuals and an optional prediction, and the table of how each predictor (Dr,
// Dc) reproduces the paper's modified Vσ. Text and Markdown in m/s and %; CSV and JSON
// with unit-suffixed keys. Non-finite numbers never reach a report (they throw).
#include "rockshed/core/wave_speed_regression.hpp"
#include "rockshed/input/data_table.hpp"
#include "rockshed/report/report_format.hpp"
#include "rockshed/report/report_table.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rockshed::report {

struct WaveSpeedFitReport {
    input::WaveSpeedPoints points;
    core::LinearFit fit;
    std::optional<core::LinePrediction> prediction; ///< with --at
};

/// The fit as a report document: the line, its points and residuals, the prediction.
report::Document wave_speed_fit_document(const WaveSpeedFitReport& report);
std::string format_wave_speed_fit(const WaveSpeedFitReport& report, ReportFormat format);

/// One test of the data, with both fits evaluated at its Dr and Dc.
struct PredictorTableRow {
    std::string specimen;
    std::string material;
    double dr = 0.0;        ///< [%]
    double dc = 0.0;        ///< [%]
    double measured = 0.0;  ///< Vσ [m/s]
    double modified = 0.0;  ///< the paper's Vσmod [m/s]
    double fitted_dr = 0.0; ///< line on Dr at this Dr [m/s]
    double fitted_dc = 0.0; ///< line on Dc at this Dc [m/s]
};

/// A fit of one material on one predictor and how it reproduces Vσmod.
struct PredictorFitSummary {
    std::string material;
    input::DensityPredictor predictor = input::DensityPredictor::Dr;
    core::LinearFit fit;
    double rms_error = 0.0;     ///< RMS of (fitted − Vσmod) over the material's tests [m/s]
    double max_abs_error = 0.0; ///< largest |fitted − Vσmod| [m/s]
};

struct PredictorTable {
    std::string file;
    std::vector<PredictorTableRow> rows;   ///< file order
    std::vector<PredictorFitSummary> fits; ///< per material: Dr then Dc
};

/// Needs the columns material, Dr_percent, Dc_percent, wave_speed_m_s and
/// modified_wave_speed_m_s (the seed paper's Table 2 layout). Throws input::InputError.
PredictorTable build_predictor_table(const input::DataTable& table);
/// The table as a report document: the fits, then the tests.
report::Document predictor_table_document(const PredictorTable& table);
std::string format_predictor_table(const PredictorTable& table, ReportFormat format);

} // namespace rockshed::report
