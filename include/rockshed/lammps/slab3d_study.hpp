#pragma once
// The load on the slab against the cushion's thickness in 3D, with LAMMPS
// (docs/slab3d/README.md): blocks of revolution dropped on cushions W × W × T of spheres
// (Scene3dDefinition, docs/lammps-3d.md), each beside the analytical model of the
// same impact (core::simulate_impact, Axisymmetric3D), which gives the dimensionless
// pulse duration before LAMMPS runs:
//
//   Π = t_pulse / (2 T / Vσ),  t_pulse = (first-wave impulse) / (peak force) of the model,
//
// as in the 2D study (studies/slab_study.hpp, docs/slab-load.md). The scatter over seeds
// and the files are the program's (bench/slab3d_study.cpp).
//
// One cushion per (D, T, seed) is poured and settled once (the pour is most of a scene's
// cost); every block on it starts from that cushion's restart file. The pour's definition
// is therefore the same for every block on it (slab3d_cushion_definition): it carries the
// tallest block of that D (the cap) only for the height of the box.
//
// Pure but for run_slab3d_pour / run_slab3d_impact, which start LAMMPS through
// run_lammps_stages in a temporary folder; no file is written here.
#include "rockshed/core/geometry.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/lammps/import.hpp"
#include "rockshed/lammps/run.hpp"
#include "rockshed/lammps/scene3d.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rockshed::lammps {

/// The block shapes of the study (bodies of revolution).
enum class Slab3dShape {
    Flat, ///< flat base, its edge rounded by the surface spheres (d_b/2)
    Cap,  ///< the 2D study's cap scaled with D: R = 0.8 D, h = 0.175 D
};
/// "flat" or "cap" (the 2D study's keywords).
const char* slab3d_shape_keyword(Slab3dShape shape);

/// One waveform point (moving averages, seed paper Sect. 2.3), as the 2D study's.
struct Slab3dWaveformPoint {
    double time = 0.0;                ///< from the first contact [s]
    double impact_force = 0.0;        ///< F_f [N]
    double transmitted_dynamic = 0.0; ///< F_t over static [N]
    double penetration = 0.0;         ///< S [m]
    double velocity = 0.0;            ///< v, downward positive [m/s]
};

/// One impact of the 3D study.
struct Slab3dScene {
    std::string id;    ///< unique, e.g. "cap_D1.0_M2t_v20_T0.9_s1"
    std::string group; ///< why the scene is in the table ("T sweep", "full scale", ...)
    Slab3dShape shape = Slab3dShape::Flat;
    double diameter = 1.0;    ///< D [m]
    double mass = 2000.0;     ///< M [kg]
    double velocity = 20.0;   ///< v0 [m/s]
    double drop_height = 0.0; ///< H [m] of a full-scale set-up (v0 = √(2 g H)); 0 = none
    double thickness = 0.9;   ///< T [m]
    std::uint32_t seed = 1;   ///< packing seed
    /// The impact run from the release [s]; 0 = slab3d_run_duration's. Set by the study
    /// program where a block is still sinking at the end (Slab3dStudySettings::
    /// max_extended_duration), never in the table.
    double run_duration = 0.0;
};

/// The cushion and run settings every scene shares (docs/slab3d/README.md "Scene table").
struct Slab3dStudySettings {
    double size_ratio = 10.0; ///< D / d_max [-] (chosen for the wall time: README)
    double grain_ratio = 0.5; ///< d_min / d_max [-] (docs/lammps-3d.md default)
    double width_ratio = 3.0; ///< W / D [-], rounded up to 0.1 m (default_cushion_width_3d)
    /// c of k_n = π ρ_s d50 c² / 6 [m/s] (docs/lammps-3d.md) in the impact: 100 m/s, the
    /// stiffer cushion (docs/slab3d/README.md "The stiffer cushion"; the first study's 33)
    double chain_wave_speed = 100.0;
    /// c of the pour [m/s]; where it differs from chain_wave_speed the cushion is poured
    /// at it and re-settled at chain_wave_speed for resettle_time (a third of the steps)
    double pour_wave_speed = 33.0;
    double resettle_ramp_time = 0.2; ///< the ramp from pour_wave_speed (ResettleRamp) [s]
    int resettle_ramp_stages = 20;   ///< its steps of c [-]
    double resettle_time = 0.1;      ///< then the settling at chain_wave_speed [s]
    /// ρ of the model [kg/m³]: the dry density of the 3D cushions, e ≈ 0.53 with ρ_s = 2650
    /// kg/m³ (bench/results/lammps3d.md: e = 0.52–0.55); the CSV gives each packing's own.
    double model_density = 1730.0;
    /// Vσ of the model [m/s]: the speed of the main front through these cushions, 1.06 c
    /// (33–37 m/s at c = 33 m/s on the D = 1 m cushions of the first study; all time scales
    /// go with √(m/k), docs/slab3d/README.md); the CSV gives each packing's own.
    double model_wave_speed = 105.0;
    double cap_radius_ratio = 0.8;       ///< R / D of the cap [-] (2D study: R = 0.8 D)
    double cap_height_ratio = 0.175;     ///< h / D of the cap [-] (2D study: h = 0.175 D)
    double block_sphere_diameter = 0.05; ///< d_b [m]: flat edge rounded by 0.025 m (2D)
    int rings = 20;                      ///< radial rings of the base force [-]
    double deposition_time = 1.5;        ///< pouring [s], at least the fall below + margin
    double deposition_margin = 0.5;      ///< after the top layer's free fall [s]
    double settle_time = 0.5;            ///< settling with μ [s] (docs/lammps-3d.md)
    double run_round_trips = 2.0;        ///< run length past the model's peak [2T/Vσ]
    double run_pulse_durations = 1.0;    ///< and pulse durations [-]
    double run_margin = 0.005;           ///< added for the gap and the read-out's average [s]
    double max_run_duration = 0.15;      ///< cap of an impact run [s]
    /// A block still sinking at the end of its run is run again twice as long, up to this
    /// [s] (the model's pulse is shorter than the DEM's for the slow heavy blocks)
    double max_extended_duration = 0.6;
    double waveform_interval = 1.0e-3; ///< of the written waveforms [s]
};

/// The study's table (about 40 scenes on 12 cushions; docs/slab3d/README.md).
std::vector<Slab3dScene> slab3d_study_scenes();
/// The central case whose seeds give the scatter: the 5 t full-scale weight (cap, D = 1.25 m)
/// from H = 20 m on T = 0.7 m (the observations' 1.1–1.2 at 70 cm).
Slab3dScene slab3d_central_scene();
/// Two tiny scenes on one tiny cushion (D = 0.5 m, T = 0.4 m, D/d_max 5): tests and trials.
std::vector<Slab3dScene> slab3d_tiny_scenes();

/// The block's outline (LAMMPS and model): flat with the edge rounded by d_b/2, or the
/// cap R = cap_radius_ratio D, h = cap_height_ratio D.
core::BlockProfile slab3d_profile(Slab3dShape shape, double diameter,
                                  const Slab3dStudySettings& settings);

/// The model's first wave and Π (no LAMMPS).
struct Slab3dModelReadout {
    double peak_force = 0.0;          ///< F_f peak [N]
    double time_to_peak = 0.0;        ///< [s]
    double impulse = 0.0;             ///< ∫ F dt over the first wave [N·s]
    double first_wave_duration = 0.0; ///< [s]
    double penetration = 0.0;         ///< S at the end of the first wave [m]
    double pulse_duration = 0.0;      ///< t_pulse = impulse / peak force [s]
    double round_trip_time = 0.0;     ///< 2 T / Vσ [s]
    double pulse_ratio = 0.0;         ///< Π [-]
};
core::ImpactModel slab3d_model(const Slab3dScene& scene, const Slab3dStudySettings& settings);
Slab3dModelReadout slab3d_model_readout(const Slab3dScene& scene,
                                        const Slab3dStudySettings& settings);
/// The impact run: the model's peak time, run_round_trips round trips, run_pulse_durations
/// pulses and run_margin, rounded up to whole 0.5 ms, at most max_run_duration [s].
double slab3d_run_duration(const Slab3dModelReadout& model, const Slab3dStudySettings& settings);

/// The cushion a scene runs on: one per (D, T, seed).
struct Slab3dPackingKey {
    double diameter = 0.0;  ///< D [m] (W and the grains scale with it)
    double thickness = 0.0; ///< T [m]
    std::uint32_t seed = 1;
    bool operator==(const Slab3dPackingKey& o) const {
        return diameter == o.diameter && thickness == o.thickness && seed == o.seed;
    }
    std::string label() const; ///< "D1.25_T0.7_s1"
};
Slab3dPackingKey slab3d_packing_key(const Slab3dScene& scene);
/// The distinct cushions of `scenes`, in the order of first use.
std::vector<Slab3dPackingKey> slab3d_packings(const std::vector<Slab3dScene>& scenes);

/// The pour-and-settle definition of a cushion: the same for every scene on it (the block
/// is the cap of that D, 2000 kg, 20 m/s: only the box height and the script's comment
/// depend on it).
Scene3dDefinition slab3d_cushion_definition(const Slab3dPackingKey& key,
                                            const Slab3dStudySettings& settings);
/// The pour of that cushion: slab3d_cushion_definition at pour_wave_speed.
Scene3dDefinition slab3d_pour_definition(const Slab3dPackingKey& key,
                                         const Slab3dStudySettings& settings);
/// Whether the cushion is poured at another stiffness and re-settled (resettle_script).
bool slab3d_resettles(const Slab3dStudySettings& settings);
/// A scene's definition: its cushion's, with the scene's block and impact run.
Scene3dDefinition slab3d_definition(const Slab3dScene& scene, const Slab3dStudySettings& settings);

/// The text of a LAMMPS script that determines its run, the study's cache key
/// (bench/slab3d_study.cpp): the script without its comments, blank lines and read-outs,
/// so that a report gaining a line (settle_report.txt's kinetic energy, the impact's
/// guards.txt) leaves the key of a recorded run as it was. A read-out is a `print`,
/// `thermo` or `thermo_style` line, an output fix (`fix ID GROUP print` or `ave/time`:
/// they write, they push no atom), and a `compute` or `variable` that no kept line uses
/// (by c_NAME, v_NAME, ${NAME} or $(...NAME...)), those used by kept ones kept in turn.
/// The kept lines keep their order and text, white space folded. An output's format is
/// not in the key: the stored outputs are parsed, and the parsers refuse a line of
/// another field count.
std::string slab3d_cache_text(const std::string& script);
/// The 16 hex digits of FNV-1a of `text`: the cache's folder suffix.
std::string slab3d_cache_hash(const std::string& text);

/// One scene's result (SI).
struct Slab3dSceneResult {
    Slab3dScene scene;
    Slab3dStudySettings settings; ///< those the scene ran with
    std::string packing;          ///< Slab3dPackingKey::label
    double width = 0.0, d_min = 0.0, d_max = 0.0;
    double normal_stiffness = 0.0; ///< k_n [N/m]
    double time_step = 0.0;        ///< [s]
    double run_duration = 0.0;     ///< impact run from the release [s]
    Slab3dModelReadout model;
    SettleReport settle;
    Scene3dReadout dem;          ///< read_run
    double first_wave_end = 0.0; ///< dem::read_first_wave on the F_f moving average [s]
    /// The block's lowest point came within one d_max of the base (its tops at z = 0).
    bool reached_base = false;
    double base_reach_time = 0.0; ///< first sample within d_max, from the contact [s]
    double min_clearance = 0.0;   ///< lowest point's smallest height above the base [m]
    /// Before base_reach_time (the whole run if the block stays clear): the peaks of the
    /// wave through the cushion, apart from the strike through the compacted layer.
    double peak_impact_before_base = 0.0;      ///< F_f [N]
    double peak_transmitted_before_base = 0.0; ///< F_t over static [N]
    /// Half-rise to half-rise: the first sample with F_t over static at half its peak
    /// before the base less the first with F_f at half its peak before the base [s], and
    /// T over it [m/s] (0 if not positive).
    double front_travel_time = 0.0;
    double front_wave_speed = 0.0;
    double force_ratio = 0.0;          ///< F_t over static / F_f (DEM peaks) [-]
    double ratio_to_model = 0.0;       ///< F_t over static / the model's F_f [-]
    double packing_wave_speed = 0.0;   ///< the cushion's Vσ (assign_packing_wave_speeds) [m/s]
    int packing_wave_speed_scenes = 0; ///< scenes behind it; 0: the study's mean
    /// Grains pressed out of the box through the base (dropped, Scene3dDefinition::
    /// ignore_lost_grains): the base force after the first loss misses their part.
    std::size_t grains_lost = 0;
    /// The run wrote guards.txt and passed its guards (Scene3dRun::guards_measured); false:
    /// a run made before the guards existed, not checked by them.
    bool guards_measured = false;
    std::vector<Slab3dWaveformPoint> waveform; ///< every waveform_interval from the contact
};

/// The read-outs of one finished run (parse_run_output's result) of `scene`, whose
/// cushion held `grains_at_end` grains at the end (slab3d_grains_at_end).
Slab3dSceneResult slab3d_read_scene(const Slab3dScene& scene, const Slab3dStudySettings& settings,
                                    const Scene3dRun& run, std::size_t grains_at_end);

/// Each cushion's Vσ: the mean over its scenes of the main front's speed
/// (front_wave_speed, those within [c/2, 3 c] of the chain speed; the arrival T/t_p of
/// the 1 kN precursor is about three times faster, as in 2D); a cushion without one gets
/// the mean over all cushions (packing_wave_speed_scenes = 0).
void assign_packing_wave_speeds(std::vector<Slab3dSceneResult>& results);

/// One row of scenes.csv: {key, value} with SI keys carrying their unit suffix (the 2D
/// study's keys where the quantity is the same); the same keys for every scene.
std::vector<std::pair<std::string, std::string>> slab3d_scene_row(const Slab3dSceneResult& r);

/// Whether two scenes differ only in the packing seed.
bool same_but_seed(const Slab3dScene& a, const Slab3dScene& b);

// --- running LAMMPS (run_lammps_stages: a temporary folder, removed after) ---------

/// Pours and settles a cushion: the outputs hold settled.restart, settle_report.txt and
/// pour.log.
RunOutputs run_slab3d_pour(const Scene3dDefinition& cushion, const RunOptions& options);
/// Re-settles a poured cushion (its settled.restart) at `cushion`'s stiffness for
/// cushion.settle_time (resettle_script): the outputs hold settled.restart,
/// settle_report.txt and resettle.log.
RunOutputs run_slab3d_resettle(const Scene3dDefinition& cushion, const ResettleRamp& ramp,
                               const std::string& restart, const RunOptions& options);
/// The ramp of the study's re-settling (from pour_wave_speed).
ResettleRamp slab3d_resettle_ramp(const Slab3dStudySettings& settings);
/// The impact of `def` from a cushion's restart file and settle report (run_slab3d_pour's).
RunOutputs run_slab3d_impact(const Scene3dDefinition& def, const std::string& restart,
                             const std::string& settle_report, const RunOptions& options);
/// The grains left at the end of an impact (impact_end.txt); ComputationError without it.
std::size_t slab3d_grains_at_end(const RunOutputs& outputs);
/// parse_run_output on an impact's outputs (file names as the run folder's), with its
/// guards.txt where it has one (a run past a guard is then an error).
Scene3dRun parse_slab3d_impact(const RunOutputs& outputs, const Scene3dDefinition& def);

} // namespace rockshed::lammps
