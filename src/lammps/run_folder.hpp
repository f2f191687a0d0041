#pragma once
// The texts of the run folder besides the data file (export.cpp builds the atoms):
// the input script, the manifest import.cpp checks, run.sh and the README.
#include "rockshed/dem/packing.hpp"
#include "rockshed/dem/scene.hpp"
#include "rockshed/dem/scene_record.hpp"
#include "rockshed/dem/world.hpp"
#include "rockshed/lammps/export.hpp"

#include <string>
#include <vector>

namespace rockshed::lammps {

/// What the script needs beyond the scene.
struct ScriptInputs {
    const dem::SceneParams* params = nullptr;
    const dem::WorldSettings* world = nullptr;
    const dem::SceneSetup* setup = nullptr;
    std::vector<double> class_mass; ///< representative mass of each clump class [kg]
    double block_mass = 0.0;        ///< [kg]
    double block_extent = 0.0;      ///< the block's reach from its owning atom [m]
    double cushion_mass = 0.0;      ///< [kg]
    double sand_density = 0.0;      ///< ρ_s of the clumps' and boundary discs [kg/m³]
    long long base_first = 0, base_last = 0, wall_first = 0, wall_last = 0; ///< atom IDs
    int sand_types_last = 0;                                                ///< the last clump type
    double end_time = 0.0;                                                  ///< [s]
    long long steps = 0;                                                    ///< after the launch
    long long settle_steps = 0;  ///< before the launch, the block held
    double settle_damping = 0.0; ///< fix viscous on the clumps while settling [kg/s]
    int thermo_intervals = 10;   ///< thermo every this many output intervals
    double floor = 0.0;          ///< the energy guard's floor [m] (dem::PhysicsGuard)
};

/// The box of dem::PhysicsGuard: the extreme centres of the fixed bodies and the margin
/// (GuardLimits::box_margin_diameters largest disc diameters, the block's included) [m].
struct GuardBox {
    double x_lo = 0.0, x_hi = 0.0, y_lo = 0.0, margin = 0.0;
    double floor() const { return y_lo - margin; } ///< of the energy guard
};
GuardBox guard_box(const dem::Packing& packing, const dem::BodyDef& block);

std::string script_text(const ScriptInputs& in);
std::string manifest_text(const ScriptInputs& in, const dem::Packing& packing,
                          const ExportInfo& info);
std::string run_script_text();
std::string readme_text(const ScriptInputs& in, const ExportInfo& info);

/// The columns of steps.txt after the step number, in order.
inline constexpr int steps_columns = 8; // fblock fbase fwall x y vy penetration energy

} // namespace rockshed::lammps
