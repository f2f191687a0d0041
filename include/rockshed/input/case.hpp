#pragma once
// The model part of a case file, read and validated: [case], [block], [impact],
// [cushion], [solver], [codes]; everything in SI, plus where each value came from.
//
// The types that describe a case's inputs, one line each (all in rockshed::input unless
// named otherwise). A command reads them in one call, read_case_file(path, parts), which
// parses the file once (CaseDocument) and returns the parts asked for in one CaseFile
// (input/case_file.hpp):
//   CaseFile          what was read of one case file: its name and title and the parts
//                     below as optionals; the model with its sweep and uncertainty is what
//                     the studies and the Monte Carlo report take (batch_case_of)
//   CaseParts         which parts a command asks for (input/case_file.hpp)
//   Case              the analytical model of a case (this header): block, impact,
//                     cushion, solver, [codes]; holds a core::ImpactModel (impact_model),
//                     where Vσ came from (WaveSpeedSource), the density measures
//                     (DensityMeasures), the numbers given with a unit (GivenQuantity)
//   DemCase           the DEM cushion: packing and world settings (input/dem_case.hpp)
//   DemRunCase        a 2D DEM run: a Case (model), a DemCase (dem) and the scene
//                     (input/dem_run.hpp); studies::SceneCase is the run as the studies take it
//   Dem3dCase         the 3D scene through LAMMPS on a Case (input/dem3d_case.hpp)
//   Sweep             [sweep] (studies::Sweep); studies::BatchCase is one case of a batch
//   UncertaintyStudy  [uncertainty]: the Monte Carlo's inputs and settings (input/study.hpp)
//   SpeedErrorScenes  the scenes of speed against error (input/speed_error_scenes.hpp)
//   InputError, Range the error of bad input and a number's range (input/input_error.hpp)
//   ChoiceKeyword     a choice and its keyword, one table per choice (input/choice_keyword.hpp)
#include "rockshed/core/design_formulas.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/core/postures.hpp"
#include "rockshed/core/study_parameters.hpp"
#include "rockshed/core/wave_speed_regression.hpp"
#include "rockshed/input/choice_keyword.hpp"
#include "rockshed/input/data_table.hpp"
#include "rockshed/input/given_quantity.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rockshed::input {

/// How the cushion's stress-wave velocity Vσ is known.
enum class WaveSpeedKind {
    Given,      ///< [cushion] wave_speed = a number
    Regression, ///< [cushion.wave_speed]: a line fitted to a data file, at the cushion's density
};
/// Where a regression's predictor (Dc or Dr) came from.
enum class PredictorOrigin {
    Given,         ///< [cushion.wave_speed] value
    MaxDryDensity, ///< Dc = ρ/ρ_max from [cushion] max_dry_density
    VoidRatios,    ///< Dr from [cushion] grain_density, min_void_ratio, max_void_ratio
};
/// [cushion] material.
enum class CushionMaterial { Sand, Gravel, Other };

/// The keyword tables of the choices above (one table each; reports print the keywords).
const std::vector<ChoiceKeyword<WaveSpeedKind>>& wave_speed_kind_table();
const std::vector<ChoiceKeyword<PredictorOrigin>>& predictor_origin_table();
const std::vector<ChoiceKeyword<CushionMaterial>>& cushion_material_table();
std::string_view keyword(WaveSpeedKind k);   ///< "given" | "regression"
std::string_view keyword(PredictorOrigin o); ///< "given" | "max_dry_density" | "void_ratios"
std::string_view keyword(CushionMaterial m); ///< "sand" | "gravel" | "other"

/// Where the cushion's stress-wave velocity came from (given, or a regression on the
/// cushion's density, docs/wave-speed-and-design-formulas.md).
struct WaveSpeedSource {
    WaveSpeedKind kind = WaveSpeedKind::Given;
    double value = 0.0; ///< Vσ used by the model [m/s]
    // Regression only:
    std::string data_file; ///< data file the line was fitted to
    std::string material;  ///< the data file's material of the rows fitted ("Sand")
    DensityPredictor predictor = DensityPredictor::Dr; ///< the fit's x (density_predictor_table)
    double predictor_value = 0.0;                      ///< [%]
    double prediction_low = 0.0;                       ///< 95 % prediction interval [m/s]
    double prediction_high = 0.0;                      ///< [m/s]
    bool extrapolated = false;        ///< query outside the data range (allowed by the case)
    bool allow_extrapolation = false; ///< the case allows the line outside its data range
    core::LinearFit fit;              ///< the fitted line (Vσ in m/s against the predictor in %)
    /// Where the predictor came from: given, or derived from the cushion's densities.
    PredictorOrigin predictor_origin = PredictorOrigin::Given;
};

/// The cushion's density measures derived from what was measured ([cushion]
/// max_dry_density; min_void_ratio, max_void_ratio, grain_density); absent when not given.
struct DensityMeasures {
    std::optional<double> degree_of_compaction; ///< Dc = ρ/ρ_max [%]
    std::optional<double> relative_density;     ///< Dr = (e_max − e)/(e_max − e_min) [%]
    std::optional<double> max_dry_density;      ///< ρ_max [kg/m³]
    std::optional<double> void_ratio;           ///< e = ρ_s/ρ − 1 [-]
    std::optional<double> min_void_ratio;       ///< e_min [-] (with the two below: Dr)
    std::optional<double> max_void_ratio;       ///< e_max [-]
    std::optional<double> grain_density;        ///< ρ_s [kg/m³]
};

struct Case {
    std::string file;                   ///< path of the case file
    std::string title;                  ///< optional [case] title
    core::ShapeParameters shape;        ///< [block] shape and its parameters (posture
                                        ///< "envelope": the governing posture's shape)
    std::optional<double> rock_density; ///< [kg/m³] [block] posture = "envelope" or size_from_mass
    /// How the block's size follows a varied mass (sweeps, tables, Monte Carlo).
    core::BlockSizing sizing;
    /// posture = "envelope": every posture on the case's cushion and the governing one,
    /// whose shape is `shape` and `impact_model.block.profile` (every command runs it).
    std::optional<core::PostureEnvelope> envelope;
    core::ImpactModel impact_model;                    ///< block, impact and cushion in SI
    CushionMaterial material = CushionMaterial::Other; ///< [cushion] material
    std::optional<double> fall_height; ///< [impact] height [m], if given instead of velocity
    WaveSpeedSource wave_speed;        ///< provenance of Vσ
    core::SolverSettings solver;       ///< [solver]
    core::DesignInputs codes;          ///< [codes] inputs of the design formulas
    DensityMeasures density_measures;  ///< Dc, Dr derived from the cushion's densities
    std::vector<GivenQuantity> given_with_units; ///< numbers the file gave with a unit
    /// Warnings about the inputs (implausible values, a weak Vσ regression), in every report.
    std::vector<std::string> warnings;
};

/// A regression's 95 % prediction interval of Vσ (low, high) [m/s]; none for a given Vσ.
std::optional<std::pair<double, double>> wave_speed_interval(const Case& c);

class CaseDocument; // input/case_file.hpp

/// The model part of a parsed case file. Throws InputError naming file, line and key.
Case read_case(const CaseDocument& doc);
/// [case] title, "" if none.
std::string read_case_title(const CaseDocument& doc);

} // namespace rockshed::input
