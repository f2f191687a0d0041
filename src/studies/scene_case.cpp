// The DEM scene of a study and where its packings come from.
#include "rockshed/studies/scene_case.hpp"

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace rockshed::studies {

PackingSource fixed_packing(dem::Packing packing) {
    auto held = std::make_shared<const dem::Packing>(std::move(packing));
    const std::string key = dem::packing_key(held->params);
    return [held, key](const dem::PackingParams& asked) {
        if (dem::packing_key(asked) != key)
            throw std::invalid_argument(
                "fixed_packing: asked for a packing of other parameters (key " +
                dem::packing_key(asked) + ") than the one it holds (key " + key + ")");
        return *held;
    };
}

PackingSource generated_packings(const dem::ProgressCallback& progress) {
    return [progress](const dem::PackingParams& p) { return dem::generate_packing(p, progress); };
}

std::vector<double> default_loading_velocities(double velocity) {
    return {0.25 * velocity, 0.5 * velocity, 0.75 * velocity, velocity};
}

dem::CalibrationScenes calibration_scenes(const SceneCase& c) {
    dem::CalibrationScenes s;
    s.free_fall = c.scene;
    s.free_fall.mode = dem::LoadingMode::FreeFall;
    s.free_fall.velocity = c.scene.velocity;
    s.free_fall.duration = 0.0;
    s.free_fall_envelope = c.envelope;
    s.loading = c.scene;
    const double D = 2.0 * c.scene.block.profile.max_radius();
    s.loading.block.profile = core::BlockProfile::flat(D);
    s.loading.mode = dem::LoadingMode::ConstantVelocity;
    s.loading.velocity = c.scene.velocity;
    // The punch's discs round its edge with their radius (dem::envelope_profile).
    s.loading_envelope = core::BlockProfile::flat(D, 0.5 * c.scene.block.surface_disc_diameter);
    s.velocities = c.calibration.velocities.empty() ? default_loading_velocities(c.scene.velocity)
                                                    : c.calibration.velocities;
    if (c.model.wave_speed > 0.0)
        s.wave_speed_guess = c.model.wave_speed;
    return s;
}

core::ImpactModel model_on_dem_scene(const SceneCase& c, double density) {
    core::ImpactModel m = c.model;
    m.block.profile = c.envelope;
    m.impact_velocity = c.scene.velocity; // the DEM's, which [dem.scene] velocity may set
    m.density = density;
    return m;
}

} // namespace rockshed::studies
