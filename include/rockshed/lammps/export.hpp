#pragma once
// The embedded DEM's block scene written as a LAMMPS run folder (LAMMPS 29 Sep 2021,
// Debian 12 package `lammps`: packages GRANULAR, RIGID, MOLECULE). Pure functions: the
// folder is returned as file names and contents; writing them is the caller's
// (the CLI through its output-set writer, run_lammps into a temporary folder).
//
// The same physics as dem::run_scene (docs/dem.md "LAMMPS engine"): `dimension 2`,
// discs of mass ρ π r² · 1 m (`set ... density/disc`), clumps and the block as rigid
// bodies (`fix rigid/small molecule` with the embedded DEM's masses and inertias from
// an `infile`), fixed boundary discs that are never integrated, `pair_style granular`
// with `hooke` + `linear_history` and `damping velocity` per type pair (the clumps in
// mass classes, see ExportSettings::mass_classes), the same Δt and gravity. LAMMPS
// writes every step's forces (steps.txt) and the base force per strip (bins.txt);
// import.hpp turns them into the embedded DEM's samples by its own probe rule.
#include "rockshed/core/geometry.hpp"
#include "rockshed/dem/packing.hpp"
#include "rockshed/dem/scene.hpp"
#include "rockshed/dem/world.hpp"
#include "rockshed/lammps/run_file.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace rockshed::lammps {

struct ExportSettings {
    /// Run time after the launch [s]; 0 = the scene's duration, else its max_duration.
    double end_time = 0.0;
    /// Atom types for the clumps [-], >= 1: the clumps are sorted into this many classes
    /// of geometrically equal mass ratio, and each type pair gets the dashpot of its
    /// classes' representative masses (LAMMPS has no c = 2 h √(m_eff k) per pair).
    int mass_classes = 16;
    /// LAMMPS relaxes the cushion this long before the launch [s], >= 0, the block held
    /// in place (not integrated): the packing's shear springs cannot be handed to
    /// LAMMPS, and without them the settled cushion slips and its base force drifts
    /// for some milliseconds, which the arrival read-out would take for the wave
    /// (docs/dem.md "LAMMPS engine"). Not part of the run's time.
    double settle_time = 0.02;
    /// Viscous drag on the clumps' discs while they settle [kg/s per disc], >= 0 (LAMMPS
    /// `fix viscous`, removed at the launch). Without it the cushion, its springs reset,
    /// breathes with a period of about 40 ms and ±3 kN/m on the base for over 100 ms; at
    /// 1000 kg/s (m/γ ≈ 2 ms for the 1.8 kg mean disc: overdamped) the base force is
    /// steady to ±10 N/m after 20 ms (docs/dem.md "LAMMPS engine").
    double settle_damping = 1000.0;
    /// Thermo (progress) lines every this many output intervals [-], >= 1.
    int thermo_intervals = 10;
};

/// What the export derived, for the report and the manifest.
struct ExportInfo {
    std::size_t atoms = 0, boundary_atoms = 0, sand_atoms = 0, block_atoms = 0;
    std::size_t clumps = 0;     ///< rigid clump bodies
    double cushion_mass = 0.0;  ///< Σ clump masses [kg] (per metre of depth)
    double block_mass = 0.0;    ///< [kg]
    long long steps = 0;        ///< LAMMPS steps after the launch
    long long settle_steps = 0; ///< before the launch
    double end_time = 0.0;      ///< [s]
    int atom_types = 0;         ///< 1 boundary, 2 block, 3.. clump classes
    /// Largest |c_LAMMPS / c − 1| over the clumps' own masses against their class's
    /// representative mass [-]: the dashpot error of the mass classes.
    double max_dashpot_error = 0.0;
};

struct ExportedRun {
    std::vector<RunFile> files; ///< in.rockshed, data.rockshed, bodies.rockshed, ...
    ExportInfo info;
};

/// File names of the folder (inputs and the outputs LAMMPS writes).
inline constexpr const char* input_script = "in.rockshed";
inline constexpr const char* data_file = "data.rockshed";
inline constexpr const char* bodies_file = "bodies.rockshed"; ///< the clumps
inline constexpr const char* block_file = "block.rockshed";   ///< the block's rigid body
inline constexpr const char* manifest_file = "rockshed.run";
inline constexpr const char* packing_file = "packing.rockshed";
inline constexpr const char* steps_output = "steps.txt";
inline constexpr const char* bins_output = "bins.txt";
inline constexpr const char* done_output = "done.txt";
inline constexpr const char* log_output = "log.lammps";

/// The run folder of a scene, in free fall (the block a rigid body launched at v0) or at
/// constant velocity (the block's discs moved at v0 by `fix move`, immovable in m_eff as
/// the embedded DEM's kinematic body). Throws ParameterError for a bad scene (as run_scene)
/// and for settings it cannot write (key named).
ExportedRun export_run(const dem::SceneParams& params, const core::BlockProfile& envelope,
                       const dem::Packing& packing, const dem::WorldSettings& world,
                       const ExportSettings& settings = {});

/// The run time after the launch the export uses [s]: ExportSettings::end_time if set,
/// else the scene's duration, else its max_duration; at constant velocity at most until
/// the block has crossed the gap and `end_penetration` [m] and two output intervals more
/// (the embedded run stops there; a block driven on would cross the base).
double export_end_time(const dem::SceneParams& params, const ExportSettings& settings,
                       double end_penetration = 0.0);

} // namespace rockshed::lammps
