// The design formulas' scenario of a case: each input with the key it came from.
#include "rockshed/input/design_scenario.hpp"

#include "rockshed/core/design_scenario.hpp"

namespace rockshed::input {

std::string velocity_origin(const Case& c) {
    return c.fall_height ? "[impact] height, v = √(2 g H)" : "[impact] velocity";
}

core::DesignScenario design_scenario(const Case& c) {
    return core::design_scenario(c.impact_model, c.shape, c.codes, velocity_origin(c));
}

} // namespace rockshed::input
