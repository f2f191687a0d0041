#pragma once
// A small DEM scene with its analytical model, built in code: the 0.3 m flat block of
// the DEM tests (150 kg/m, here at 20 m/s) on their 1.0 m × 0.2 m cushion, short runs.
// On so thin a cushion the wave reflected from the base is back (2T/c − w/2 at the
// arrival speed c) after about 1 ms, before the punch at 15 or 20 m/s reaches even
// S = 2 d_max: the loading runs have no window, the other definitions do.
#include "dem/scene_fixtures.hpp"
#include "rockshed/core/geometry.hpp"
#include "rockshed/studies/scene_case.hpp"

namespace rockshed::test {

inline studies::SceneCase small_scene_case() {
    studies::SceneCase c;
    c.scene = small_scene(dem::LoadingMode::FreeFall, 20.0);
    c.scene.max_duration = 0.02; // the wave crosses T = 0.2 m in under 3 ms
    c.envelope = small_envelope();
    c.model.block = {core::BlockProfile::flat(0.3, 0.015), core::Dimension::Plane2D};
    c.model.mass = 150.0;
    c.model.impact_velocity = 20.0;
    c.model.density = 2145.0;
    c.model.wave_speed = 40.0;
    c.model.thickness = 0.2;
    c.packing = small_cushion_params();
    c.world.material = c.packing.material;
    c.calibration.velocities = {15.0, 20.0};
    return c;
}

} // namespace rockshed::test
