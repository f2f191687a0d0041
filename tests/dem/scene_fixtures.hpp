#pragma once
// Small scenes shared by the scene, probe and calibration tests: a 1.0 m × 0.2 m cushion of the
// paper's grains (about 80 clumps) packed once per test executable, and a light flat block.
#include "rockshed/dem/packing.hpp"
#include "rockshed/dem/scene.hpp"

namespace rockshed::test {

inline dem::PackingParams small_cushion_params() {
    dem::PackingParams p;
    p.width = 1.0;
    p.thickness = 0.2;
    p.interior_margin = 0.04;
    p.seed = 5;
    return p;
}

inline const dem::Packing& small_cushion() {
    static const dem::Packing pk = dem::generate_packing(small_cushion_params());
    return pk;
}

/// A 0.3 m flat block of 150 kg/m: D/d_max = 7.5, so the size-ratio guard is lowered
/// (these tests check conservation laws, not the converged force).
inline dem::SceneParams small_scene(dem::LoadingMode mode, double velocity) {
    dem::SceneParams s;
    s.block.profile = core::BlockProfile::flat(0.3);
    s.block.mass = 150.0;
    s.block.surface_disc_diameter = 0.03;
    s.mode = mode;
    s.velocity = velocity;
    s.min_size_ratio = 5.0;
    s.cell_size = 0.05;
    s.observation_penetration = 0.02;
    return s;
}

inline core::BlockProfile small_envelope() {
    return core::BlockProfile::flat(0.3, 0.015);
}

} // namespace rockshed::test
