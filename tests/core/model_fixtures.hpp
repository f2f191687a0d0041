#pragma once
// Scenes of the analytical model shared by the core tests.
#include "rockshed/core/impact_model.hpp"

#include <utility>

namespace rockshed::test {

// The paper's Sect. 5.2 scene (2D, per metre): D = 1.0 m, M = 2000 kg, v0 = 28 m/s,
// ρ = 2145 kg/m³, Vσ = 98.3 m/s.
inline core::ImpactModel paper_scene(core::BlockProfile profile, bool gravity = true) {
    core::ImpactModel m;
    m.block.profile = std::move(profile);
    m.block.dimension = core::Dimension::Plane2D;
    m.mass = 2000.0;
    m.impact_velocity = 28.0;
    m.density = 2145.0;
    m.wave_speed = 98.3;
    m.thickness = 0.9;
    m.gravity = gravity;
    return m;
}

inline core::SolverSettings adaptive(double rtol = 1e-10) {
    core::SolverSettings s;
    s.rtol = rtol;
    return s;
}

inline core::SolverSettings paper_scheme(double dt = 5e-5, double duration = 0.0) {
    core::SolverSettings s;
    s.integrator = core::Integrator::Paper;
    s.dt = dt;
    s.duration = duration;
    return s;
}

} // namespace rockshed::test
