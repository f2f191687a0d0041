#pragma once
// A case file, read and validated: everything in SI, plus where each value came from.
#include "rockshed/core/design_formulas.hpp"
#include "rockshed/core/impact_model.hpp"

#include <optional>
#include <string>

namespace rockshed::io {

/// Where the cushion's stress-wave velocity came from (given, or a regression on the
/// cushion's density, issue 3).
struct WaveSpeedSource {
    std::string kind = "given";     ///< "given" | "regression"
    double value = 0.0;             ///< Vσ used by the model [m/s]
    // Regression only:
    std::string data_file;          ///< data file the line was fitted to
    std::string material;           ///< "sand" | "gravel"
    std::string predictor;          ///< "Dr" | "Dc"
    double predictor_value = 0.0;   ///< [%]
    double prediction_low = 0.0;    ///< 95 % prediction interval [m/s]
    double prediction_high = 0.0;   ///< [m/s]
    bool extrapolated = false;      ///< query outside the data range (allowed by the case)
};

struct Case {
    std::string file;                ///< path of the case file
    std::string title;               ///< optional [case] title
    core::ShapeParameters shape;     ///< [block] shape and its parameters
    core::ImpactModel model;         ///< block, impact and cushion in SI
    std::string material;            ///< [cushion] material: "sand" | "gravel" | "other"
    std::optional<double> fall_height; ///< [impact] height [m], if given instead of velocity
    WaveSpeedSource wave_speed;      ///< provenance of Vσ
    core::SolverSettings solver;     ///< [solver]
    core::DesignInputs codes;        ///< [codes] inputs of the design formulas (issue 3)
};

/// Reads and validates a case file. Throws InputError naming file, line and key.
Case read_case_file(const std::string& path);
/// The same from text (tests feed TOML inline); `name` stands for the file in messages.
Case read_case_string(std::string_view text, const std::string& name = "<string>");

} // namespace rockshed::io
