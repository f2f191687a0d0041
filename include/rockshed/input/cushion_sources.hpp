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

/// [codes]: inputs of the design formulas. Throws InputError.
core::DesignInputs read_design_inputs(TableReader& table);

} // namespace rockshed::input
