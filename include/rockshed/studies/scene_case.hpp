#pragma once
// A DEM scene and the analytical model of the same impact: what the workflows over the
// DEM take (the model-against-DEM check, the Vσ calibration, speed against error).
// io reads it from a case file (input::scene_case); tests and studies build it in code.
//
// The packing a workflow runs on is asked for by its parameters through a
// PackingSource, so that a caller decides where packings come from (io: the packing
// cache; tests: a packing generated once) and a workflow over several packing seeds
// asks for each one.
#include "rockshed/core/impact_model.hpp"
#include "rockshed/dem/calibration.hpp"
#include "rockshed/dem/packing.hpp"
#include "rockshed/dem/scene.hpp"
#include "rockshed/dem/world.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace rockshed::studies {

/// How `dem calibrate` measures Vσ and, optionally, searches the k_n that gives a target.
struct CalibrationSettings {
    /// Velocities of the constant-velocity loading runs [m/s]; empty = the defaults of
    /// the scene's velocity (default_loading_velocities).
    std::vector<double> velocities;
    std::optional<double> target_wave_speed; ///< [m/s]; none = no k_n search
    dem::WaveSpeedDefinition definition = dem::WaveSpeedDefinition::Arrival; ///< of the target
    dem::StiffnessSearchSettings search;
    /// Packing seeds of the calibration and the check: the case's seed and the next ones
    /// (studies::packing_seeds) [-], >= 1.
    std::size_t seeds = 3;
};

/// One DEM scene with its analytical counterpart (SI).
struct SceneCase {
    /// The analytical model of the same block, impact velocity and cushion, with the
    /// case's density and Vσ (the check runs it on the DEM packing's density and with
    /// each Vσ the DEM gives, beside this one).
    core::ImpactModel model;
    core::SolverSettings solver; ///< the model's integrator
    dem::SceneParams scene;      ///< the DEM run: block of discs, mode, velocity, read-outs
    /// A'(S) of the block of discs (dem::envelope_profile): the model's profile in the
    /// check and the loading definition's A'.
    core::BlockProfile envelope = core::BlockProfile::flat(1.0);
    dem::PackingParams packing; ///< the cushion the scene runs on (seed included)
    dem::WorldSettings world;   ///< production run: Δt, material, gravity
    CalibrationSettings calibration;
    /// The engine that runs this scene on a packing in the workflows' ensembles
    /// (run_scenes); empty = the embedded DEM (dem::run_scene). The CLI's `--engine
    /// lammps` sets one that exports, runs and imports the scene with LAMMPS.
    std::function<dem::DemRunResult(const SceneCase&, const dem::Packing&)> engine;
    /// The engine's name in reports: "embedded" (the 2D DEM) or the one that set `engine`.
    std::string engine_name = "embedded";
};

/// Gives the packing of these parameters. A workflow calls it once per packing it needs
/// (one per resolution, one per seed) and may call it from several threads at once.
/// Throws what the packing's generation throws.
using PackingSource = std::function<dem::Packing(const dem::PackingParams&)>;

/// A source holding one packing: gives it for its own parameters, and throws
/// std::invalid_argument for any other (dem::packing_key differs), so that a workflow
/// never runs on a packing of other parameters than it asked for.
PackingSource fixed_packing(dem::Packing packing);

/// A source that generates every packing it is asked for (no cache).
PackingSource generated_packings(const dem::ProgressCallback& progress = {});

/// The loading velocities when a case gives none: 1/4, 1/2, 3/4 and 1 × v [m/s], so
/// that the fit σ = ρ Vσ v spans the impact's velocities down from v.
std::vector<double> default_loading_velocities(double velocity);

/// The scenes of the Vσ calibration: the case's block in free fall at the scene's
/// velocity ([dem.scene] velocity, by default the model's impact velocity), and a flat punch of the
/// same width D at constant velocity (A' constant past S = d/2: a plateau) over the calibration's
/// velocities (else the defaults of the scene's velocity). The case's Vσ, when it has one, sizes
/// the loading runs.
dem::CalibrationScenes calibration_scenes(const SceneCase& c);

/// The analytical model on the DEM's scene: the block's A'(S) is the envelope of the
/// block of discs, the impact velocity the scene's and the cushion's ρ the DEM
/// packing's (`density`, kg/m³); the rest is the case's. What the model must reproduce when it is
/// compared with the DEM.
core::ImpactModel model_on_dem_scene(const SceneCase& c, double density);

} // namespace rockshed::studies
