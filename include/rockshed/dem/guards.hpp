#pragma once
// Physics guards: a run that has left the physics it models stops with an error that
// names the likely cause, instead of being reported (README "What happens on bad
// input"; thresholds in docs/dem.md "Physics guards"). Checked at sample intervals, not
// every step, so the step loop stays as fast as it was.
#include "rockshed/dem/world.hpp"

#include <string>

namespace rockshed::dem {

/// Thresholds of the guards (docs/dem.md "Physics guards").
struct GuardLimits {
    /// δ / r_min past which a run is refused: 2 is δ = r_i + r_j for equal discs, centres
    /// crossed. (Overlaps past the smaller radius do happen in the seed paper's 28 m/s
    /// scene and are handled, docs/dem.md "Contact"; past crossed centres the linear
    /// contact no longer models the grains.)
    double max_overlap_ratio = 2.0;
    /// How far (in the largest disc diameters) a free body's centre may be outside the
    /// box of fixed bodies (below the base, beyond a wall) before it has left it.
    double box_margin_diameters = 2.0;
    /// How many times its value when the guard was made the free bodies' mechanical
    /// energy (translational kinetic plus potential above the box's floor) may reach
    /// without a source. Off when a kinematic body (a driven block) feeds energy in.
    double max_energy_growth = 2.0;
};

/// The box of a world's fixed bodies, taken once; check() then looks at the free
/// bodies. Throws ComputationError naming `stage` and the likely causes.
class PhysicsGuard {
  public:
    explicit PhysicsGuard(const World& world, GuardLimits limits = {});
    /// Throws if a free body left the box, a contact passed max_overlap_ratio (the
    /// largest since the world's stats were reset) or the energy grew past
    /// max_energy_growth. O(bodies): call it at sample intervals.
    void check(const World& world, const std::string& stage) const;

  private:
    double energy(const World& world) const;

    GuardLimits limits_;
    double x_lo_ = 0.0, x_hi_ = 0.0, y_lo_ = 0.0, margin_ = 0.0;
    bool has_box_ = false;
    bool energy_source_ = false; ///< a kinematic body: the energy guard is off
    double energy0_ = 0.0;       ///< [J/m] when the guard was made
};

/// The likely causes of a non-physical state, with the world's values: the normal
/// stiffness against the weight, the time step against its stability limit, the density.
std::string likely_causes(const World& world);

} // namespace rockshed::dem
