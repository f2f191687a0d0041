#include "rockshed/core/design_scenario.hpp"

namespace rockshed::core {

DesignScenario design_scenario(const ImpactModel& model, const ShapeParameters& shape,
                               const DesignInputs& codes, const std::string& velocity_origin) {
    const bool is_2d = model.block.dimension == Dimension::Plane2D;
    DesignScenario s;
    s.g = model.g;
    if (codes.block_mass) {
        s.mass = {"m", codes.block_mass, "kg", "[codes] block_mass"};
    } else if (is_2d) {
        s.mass = {"m", std::nullopt, "kg",
                  "[codes] block_mass: the case is 2D, its [block] mass is per metre"};
    } else {
        s.mass = {"m", model.mass, "kg", "[block] mass"};
    }
    s.impact_velocity = {"v", model.impact_velocity, "m/s", velocity_origin};
    // A user profile has no diameter key: its widest point is the wall above it.
    const double d = shape.diameter > 0.0 ? shape.diameter : 2.0 * model.block.profile.max_radius();
    s.block_diameter = {
        "D", d, "m", shape.diameter > 0.0 ? "[block] diameter" : "[block] profile, widest point"};
    if (codes.block_radius)
        s.block_radius = {"R", codes.block_radius, "m", "[codes] block_radius"};
    else
        s.block_radius = {"R", 0.5 * d, "m",
                          is_2d ? "[block] half-width (2D case)" : "[block] diameter / 2"};
    if (model.thickness > 0.0)
        s.cushion_thickness = {"T", model.thickness, "m", "[cushion] thickness"};
    else
        s.cushion_thickness = {"T", std::nullopt, "m", "[cushion] thickness"};
    return s;
}

std::vector<std::optional<double>> design_formula_forces(const DesignScenario& scenario,
                                                         const DesignInputs& codes) {
    std::vector<std::optional<double>> out(design_formula_table().size());
    const auto outcomes = evaluate_design_formulas(scenario, codes);
    for (std::size_t k = 0; k < outcomes.size() && k < out.size(); ++k)
        if (outcomes[k].evaluated)
            out[k] = outcomes[k].peak_force;
    return out;
}

} // namespace rockshed::core
