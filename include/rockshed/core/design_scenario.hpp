#pragma once
// The design formulas' scenario of a block and cushion (core::DesignScenario): each
// input with the key it came from, for the formulas of design_formulas.hpp.
#include "rockshed/core/design_formulas.hpp"
#include "rockshed/core/geometry.hpp"
#include "rockshed/core/impact_model.hpp"

#include <string>

namespace rockshed::core {

/// The scenario of the model's block (its shape as `shape` gives it) and cushion; a 2D
/// model has no 3D mass unless [codes] block_mass gives it. `velocity_origin` names where
/// v0 came from.
DesignScenario design_scenario(const ImpactModel& model, const ShapeParameters& shape,
                               const DesignInputs& codes, const std::string& velocity_origin);

/// The peak force of each formula of design_formula_table(), in its order (absent where
/// a formula needs an input the scenario does not give) [N].
std::vector<std::optional<double>> design_formula_forces(const DesignScenario& scenario,
                                                         const DesignInputs& codes);

} // namespace rockshed::core
