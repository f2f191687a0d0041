// The design formulas' scenario of a case: each input with the key it came from.
#include "rockshed/input/design_scenario.hpp"

namespace rockshed::input {

namespace {

double block_diameter(const Case& c) {
    // A user profile has no diameter key: its widest point is the wall above it.
    return c.shape.diameter > 0.0 ? c.shape.diameter : 2.0 * c.model.block.profile.max_radius();
}

} // namespace

std::string velocity_origin(const Case& c) {
    return c.fall_height ? "[impact] height, v = √(2 g H)" : "[impact] velocity";
}

core::DesignScenario design_scenario(const Case& c) {
    const bool is_2d = c.model.block.dimension == core::Dimension::Plane2D;
    core::DesignScenario s;
    s.g = c.model.g;
    if (c.codes.block_mass) {
        s.mass = {"m", c.codes.block_mass, "kg", "[codes] block_mass"};
    } else if (is_2d) {
        s.mass = {"m", std::nullopt, "kg",
                  "[codes] block_mass: the case is 2D, its [block] mass is per metre"};
    } else {
        s.mass = {"m", c.model.mass, "kg", "[block] mass"};
    }
    s.impact_velocity = {"v", c.model.impact_velocity, "m/s", velocity_origin(c)};
    const double d = block_diameter(c);
    s.block_diameter = {
        "D", d, "m", c.shape.diameter > 0.0 ? "[block] diameter" : "[block] profile, widest point"};
    if (c.codes.block_radius)
        s.block_radius = {"R", c.codes.block_radius, "m", "[codes] block_radius"};
    else
        s.block_radius = {"R", 0.5 * d, "m",
                          is_2d ? "[block] half-width (2D case)" : "[block] diameter / 2"};
    if (c.model.thickness > 0.0)
        s.cushion_thickness = {"T", c.model.thickness, "m", "[cushion] thickness"};
    else
        s.cushion_thickness = {"T", std::nullopt, "m", "[cushion] thickness"};
    return s;
}

} // namespace rockshed::input
