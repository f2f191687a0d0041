#pragma once
// Readers of two model tables with sources of their own: the wave speed from a regression
// on density ([cushion.wave_speed] as a table, fitted to a data file) and the inputs of
// the design formulas ([codes]). Both take a TableReader on the case schema.
#include "rockshed/core/design_formulas.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/input/toml_reader.hpp"

namespace rockshed::input {

/// [cushion] max_dry_density, min_void_ratio, max_void_ratio, grain_density: the density
/// measures of the cushion of dry density `density` [kg/m³]. Throws InputError.
DensityMeasures read_density_measures(TableReader& cushion, double density);

/// [cushion.wave_speed] given as a table: fit the regression named there and evaluate
/// it at its `value`, or without one at the measure derived in `measures`. `case_dir`
/// resolves relative data paths. Warnings (a weak fit) are appended to `warnings`.
/// Throws InputError.
WaveSpeedSource read_wave_speed_regression(TableReader& table, const std::string& case_dir,
                                           const DensityMeasures& measures,
                                           std::vector<std::string>& warnings);

/// The case the model runs, as far as a DEM calibration of its Vσ depends on it.
struct CalibratedCase {
    double density = 0.0;   ///< ρ [kg/m³]
    double diameter = 0.0;  ///< D of the block [m]
    double thickness = 0.0; ///< T [m]
    bool plane = false;     ///< 2D
};
/// [cushion.dem_calibration]: the warnings for each way the case differs from the DEM
/// calibration its given Vσ came from (density by more than 2 %, block diameter or
/// cushion thickness by more than 10 %, 2D against 3D), each naming the mismatch.
std::vector<std::string> dem_calibration_mismatches(TableReader& table, const CalibratedCase& c);

/// [codes]: inputs of the design formulas. Throws InputError.
core::DesignInputs read_design_inputs(TableReader& table);

} // namespace rockshed::input
