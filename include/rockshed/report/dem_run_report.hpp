#pragma once
// Reports of the DEM runs as report documents (report/report_table.hpp): `dem impact`,
// `dem calibrate`, `check`. Text and Markdown in kN/m and ms, CSV and JSON in SI with
// unit-suffixed keys. Labels name the case's own settings (moving-average window,
// output interval, arrival threshold).
#include "rockshed/dem/calibration.hpp"
#include "rockshed/dem/packing.hpp"
#include "rockshed/dem/scene.hpp"
#include "rockshed/files/packing_cache.hpp"
#include "rockshed/report/report_format.hpp"
#include "rockshed/report/report_table.hpp"
#include "rockshed/studies/calibration.hpp"
#include "rockshed/studies/check.hpp"

#include "rockshed/input/dem_run.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rockshed::report {

/// Report of `dem impact`.
report::Document dem_run_document(const input::DemRunCase& c, const dem::DemRunResult& r,
                                  const files::CachedPacking& pk, const std::string& version);
std::string dem_run_report(const input::DemRunCase& c, const dem::DemRunResult& r,
                           const files::CachedPacking& pk, ReportFormat format,
                           const std::string& version);

/// Waveform CSV in SI (one row per output interval).
std::string dem_waveform_csv(const dem::DemRunResult& r);

/// The base's line pressure p(x, t) as CSV in SI, `t_s,x_m,p_Pa,p_dynamic_Pa` (x the
/// centre of a bin, p with and over the static profile, averaged like F_t), one block of
/// rows per time at the sample nearest to it, in time order, each sample once. Throws
/// std::invalid_argument naming the range if a time [s from the first contact] is
/// negative, not finite or after the run.
std::string dem_base_profile_csv(const dem::DemRunResult& r, const std::vector<double>& times);
/// The spacing of the default times of the base profile [s].
inline constexpr double base_profile_step = 2.0e-3;
/// The default times: the peak transmitted force, and every base_profile_step from the
/// first contact to the end of the run [s].
std::vector<double> default_base_profile_times(const dem::DemRunResult& r);

/// Report of `dem calibrate`: the three definitions over the seeds, each seed's values,
/// the loading runs and their windows, the waveform fits, the scores and the
/// recommended Vσ, the k_n search.
report::Document dem_calibration_document(const input::DemRunCase& c,
                                          const studies::CalibrationResult& r,
                                          const std::string& version);
std::string dem_calibration_report(const input::DemRunCase& c, const studies::CalibrationResult& r,
                                   ReportFormat format, const std::string& version);

/// The `[cushion] wave_speed = …` lines to paste into a case: the recommended Vσ with its
/// definition, seeds, 95 % interval, the rockshed version and the case file.
std::string calibration_toml(const input::DemRunCase& c, const studies::CalibrationResult& r,
                             const std::string& version);

/// A scene predicted by the check's recommended Vσ (`check --against`), named as the
/// report names it (its case file).
struct NamedPrediction {
    std::string scene;
    studies::Prediction prediction;
};

/// Report of `rockshed check` (and of its cross-validation on `against`).
report::Document check_document(const input::DemRunCase& c, const studies::CheckResult& r,
                                const std::string& version,
                                const std::vector<NamedPrediction>& against = {});
std::string check_report(const input::DemRunCase& c, const studies::CheckResult& r,
                         ReportFormat format, const std::string& version,
                         const std::vector<NamedPrediction>& against = {});

/// How the case's DEM forces are smoothed, for labels: "1 ms moving average" (or
/// "0.5 ms interval means" without a moving average).
std::string dem_smoothing(const dem::SceneParams& scene);
/// "the 1 ms moving average of the 0.5 ms interval means", for sentences.
std::string dem_smoothing_sentence(const dem::SceneParams& scene);

} // namespace rockshed::report
