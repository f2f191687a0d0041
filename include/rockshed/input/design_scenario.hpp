#pragma once
// The design formulas' scenario of a case (core::DesignScenario): the block's mass,
// velocity, radius, diameter and the cushion's thickness, each with the key it came from.
#include "rockshed/core/design_formulas.hpp"
#include "rockshed/input/case.hpp"

#include <string>

namespace rockshed::input {

/// The scenario of the case's block and cushion; a 2D case has no 3D mass unless
/// [codes] block_mass gives it.
core::DesignScenario design_scenario(const Case& c);

/// Where v0 came from: "[impact] height, v = √(2 g H)" or "[impact] velocity".
std::string velocity_origin(const Case& c);

} // namespace rockshed::input
