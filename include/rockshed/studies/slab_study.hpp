#pragma once
// The load on the slab against the cushion's thickness, with the embedded DEM
// (docs/slab-load.md): a table of block impacts on cushions of thickness T, each run
// with the DEM (the force on the block F_f, the force on the base F_t, the second wave,
// the load's spread) beside the analytical model of the same impact, which gives the
// dimensionless pulse duration before any DEM runs:
//
//   Π = t_pulse / (2 T / Vσ),  t_pulse = (first-wave impulse) / (peak force) of the model,
//
// the block's pulse against the round trip of the stress wave through the cushion
// (seed paper Sect. 1: F_t depends on the peak and on the duration of F_f).
//
// The scenes are built in code (SlabScene: shape, D, M, v0, T, seed) on one cushion
// material (SlabStudySettings: the paper's Table 1 cushion by default); the runs go
// through run_scenes (one packing per (W, T, seed), results identical for any -j).
#include "rockshed/dem/scene.hpp"
#include "rockshed/studies/ensemble.hpp"
#include "rockshed/studies/scene_case.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rockshed::studies {

/// The block shapes of the study (2D, per metre of depth).
enum class SlabBlockShape {
    Flat, ///< flat base, edges rounded by the surface discs (seed paper type 1, Sect. 5.2.1)
    Cap,  ///< the paper's type 2 cap, R = 0.8 D, h = 0.175 D (Sect. 2.2 at D = 1 m)
};

/// "flat" or "cap".
const char* slab_shape_keyword(SlabBlockShape shape);

/// One impact of the study.
struct SlabScene {
    std::string id;    ///< unique, e.g. "type2_T0.9_s1" (names the rows of the outputs)
    std::string group; ///< why the scene is in the table (e.g. "type 2 T sweep", "long pulse")
    SlabBlockShape shape = SlabBlockShape::Flat;
    double diameter = 1.0;  ///< D [m]
    double mass = 2000.0;   ///< M [kg] per metre of depth
    double velocity = 28.0; ///< v0 [m/s]
    double thickness = 0.9; ///< T [m]
    std::uint64_t seed = 1; ///< packing seed
};

/// The cushion of examples/dem_paper_5_2_type2.toml: seed paper Table 1 grains and
/// contact law, deposition friction 3.43° (e ≈ 0.23, 2145 kg/m³: docs/dem.md), seed 1.
dem::PackingParams slab_paper_packing();

/// The cushion and the run settings every scene of the study shares.
struct SlabStudySettings {
    /// The cushion's grains, contact law and deposition; each scene sets the width, the
    /// thickness and the seed.
    dem::PackingParams packing = slab_paper_packing();
    dem::WorldSettings world; ///< Δt 2e-5 s and the Table 1 contact law
    /// The run's read-out settings (sampling, moving average, cells, bins); each scene sets
    /// the block, the mode (free fall), the velocity, the size-ratio guard and the length.
    dem::SceneParams scene;
    double surface_disc_diameter = 0.05; ///< [m]: edge rounding 0.025 m (Sect. 5.2.1)
    double density = 2145.0;         ///< ρ of the model [kg/m³] (Sect. 5.2.1, the loose cushion)
    double wave_speed = 98.3;        ///< Vσ of the model [m/s] (Sect. 5.2.1, this cushion)
    double cap_radius_ratio = 0.8;   ///< R / D of the cap [-] (Sect. 2.2: R = 0.8 m at D = 1 m)
    double cap_height_ratio = 0.175; ///< h / D of the cap [-] (Sect. 2.2: h = 0.175 m)
    double width = 0.0;              ///< W [m]; 0 = dem::default_cushion_width(D) (Sect. 2.2)
    /// D / d_max from which the DEM's peak force is converged [-] (Sect. 2.4: 10–20); a
    /// scene below it runs with the guard lowered to its own ratio and is flagged.
    double converged_size_ratio = 20.0;
    double lowest_size_ratio = 12.5; ///< below this D / d_max a scene is refused [-]
    /// Run length past the model's peak, in round trips 2T/Vσ and pulse durations (the
    /// first wave, the wave reflected from the base back at the block and the peak of F_t
    /// are over by then: docs/slab-load.md "Run length").
    double run_round_trips = 2.0;      ///< [-]
    double run_pulse_durations = 1.0;  ///< [-]
    double max_run_duration = 0.15;    ///< cap of a run [s]
    double waveform_interval = 1.0e-3; ///< of the written waveforms [s]
};

/// The analytical model of a scene (core::simulate_impact on model_on_dem_scene, with
/// the study's ρ and Vσ): known before any DEM runs.
struct SlabModelReadout {
    double peak_force = 0.0;          ///< F_f peak [N/m]
    double time_to_peak = 0.0;        ///< [s]
    double impulse = 0.0;             ///< ∫ F dt over the first wave [N·s/m]
    double first_wave_duration = 0.0; ///< [s]
    double penetration = 0.0;         ///< S at the end of the first wave [m]
    double pulse_duration = 0.0;      ///< t_pulse = impulse / peak force [s]
    double round_trip_time = 0.0;     ///< 2 T / Vσ [s]
    double pulse_ratio = 0.0;         ///< Π = t_pulse / (2 T / Vσ) [-]
};

/// One waveform point of a DEM run (moving averages, seed paper Sect. 2.3).
struct SlabWaveformPoint {
    double time = 0.0;                ///< from the first contact [s]
    double impact_force = 0.0;        ///< F_f [N/m]
    double transmitted_dynamic = 0.0; ///< F_t over static [N/m]
    double penetration = 0.0;         ///< S [m]
    double velocity = 0.0;            ///< v, downward positive [m/s]
};

/// A value computed for a scene after its run, written as a column of the scene table
/// (key in SI with its unit suffix, e.g. "model_peak_transmitted_N").
struct SlabColumn {
    std::string key;
    double value = 0.0;
};

/// One scene's result.
struct SlabSceneResult {
    SlabScene scene;
    double width = 0.0;           ///< W of the cushion [m]
    double size_ratio = 0.0;      ///< D / d_max [-]
    bool converged = true;        ///< D / d_max >= converged_size_ratio
    double thickness_ratio = 0.0; ///< D / T [-]
    /// The model's penetration at the end of the first wave over T [-]: the study aims
    /// below 1/2 (a block near the base is another problem).
    double penetration_ratio = 0.0;
    double run_duration = 0.0; ///< simulated time asked [s]
    SlabModelReadout model;
    dem::DemRunSummary dem; ///< the DEM's read-outs (docs/dem.md "Base force and its spread")
    /// The DEM's F_t over static / the model's F_f peak [-]: what a transmitted-force model
    /// driven by the model's F_f must reproduce (dem.force_ratio is over the DEM's F_f).
    double ratio_to_model = 0.0;
    std::vector<SlabWaveformPoint> waveform; ///< every waveform_interval
    std::vector<SlabColumn> columns;         ///< from the SlabColumns callback, in its order
};

/// Values to add to a scene's row after its run (e.g. a transmitted-force model's
/// prediction beside the DEM's F_t). Called once per scene, in input order, on the
/// calling thread; every scene must give the same keys in the same order.
using SlabColumns =
    std::function<std::vector<SlabColumn>(const SceneCase&, const SlabSceneResult&)>;

/// The scene table of docs/slab-load.md (about 35 runs); `quick`: four scenes on the
/// 5 m × 0.9 m and 0.5 m cushions (type 2 on three seeds, type 1) to try the program.
std::vector<SlabScene> slab_study_scenes(bool quick = false);

/// The central case whose seeds give the scatter: type 2, D = 1 m, 2000 kg/m, 28 m/s,
/// T = 0.9 m (seed paper Sect. 5.2.1).
SlabScene slab_central_scene();

/// The DEM scene and its model. Throws ParameterError (key "diameter") for D / d_max
/// below lowest_size_ratio.
SceneCase slab_scene_case(const SlabScene& scene, const SlabStudySettings& settings);

/// The model's first wave and Π (no DEM).
SlabModelReadout slab_model_readout(const SceneCase& c, const SlabStudySettings& settings);

/// The DEM run length of a scene: the model's peak time, run_round_trips round trips and
/// run_pulse_durations pulse durations, rounded up to whole output intervals, at most
/// max_run_duration [s].
double slab_run_duration(const SlabModelReadout& model, const SlabStudySettings& settings);

/// The DEM scene as run_slab_study runs it: slab_scene_case with the run's duration
/// (slab_run_duration of the model's first wave).
SceneCase slab_run_case(const SlabScene& scene, const SlabStudySettings& settings);

/// The samples nearest to interval, 2 × interval, … (each sample at most once).
std::vector<SlabWaveformPoint> waveform_every(const std::vector<dem::DemSample>& samples,
                                              double interval);

/// The scatter over packing seeds of the scenes equal to `central` but for the seed.
struct SlabSeedScatter {
    std::vector<std::string> ids; ///< the scenes, in input order
    SeedStatistics transmitted;   ///< F_t peak over static [N/m]
    SeedStatistics impact;        ///< F_f peak [N/m]
    SeedStatistics ratio;         ///< F_t / F_f [-]
};
/// Throws ParameterError (key "seeds") with fewer than two such scenes.
SlabSeedScatter seed_scatter(const std::vector<SlabSceneResult>& results, const SlabScene& central);

struct SlabStudyResult {
    std::vector<SlabSceneResult> scenes; ///< in input order
    bool has_seed_scatter = false;       ///< at least two seeds of the central scene
    SlabSeedScatter seeds;
};

/// The engine of a scene's DEM run (SceneCase::engine), by scene; empty, or an empty
/// engine: the embedded DEM. The program's `--engine lammps` gives LAMMPS's.
using SlabEngines =
    std::function<std::function<dem::DemRunResult(const SceneCase&, const dem::Packing&)>(
        const SlabScene&)>;

/// Runs the study: the model of every scene, then the DEM scenes on `jobs` threads
/// (run_scenes, each by its engine from `engines`), then `columns` per scene. Identical for
/// any `jobs`.
SlabStudyResult run_slab_study(const std::vector<SlabScene>& scenes,
                               const SlabStudySettings& settings, const PackingSource& packings,
                               unsigned jobs, const EnsembleProgress& progress = {},
                               const SlabColumns& columns = {}, const SlabEngines& engines = {});

} // namespace rockshed::studies
