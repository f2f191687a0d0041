#pragma once
// Calibration of the cushion's stress-wave velocity Vσ with the DEM (docs/validation.md
// "Stress-wave velocity: three definitions"): the two the DEM measures alone.
//   arrival: Vσ = T / t_p from a free-fall run (seed paper Sect. 2.4, Fig. 5);
//   loading: σ = F / A' on the plateau of constant-velocity runs across a velocity
//            range, before the reflected wave is back, fitted by σ = ρ Vσ v over the
//            runs with a plateau (Sects. 3–4, Figs. 7–8; model Sect. 5.1).
// The third, "waveform" (the Vσ with which the model reproduces the DEM's free fall),
// needs the model on the DEM's scene: studies/waveform_fit.hpp.
// And the inverse problem: the k_n (k_s at a fixed ratio) that gives a target Vσ,
// starting from Vσ ∝ √k_n (a 1D lattice of masses m on springs k carries waves at
// a √(k/m)), then log-secant steps.
#include "rockshed/dem/scene.hpp"

#include <functional>
#include <string>
#include <vector>

namespace rockshed::dem {

/// Least squares of σ = s v (through the origin, the model's form) and of
/// σ = a + b v (to show whether an intercept is needed).
struct StressVelocityFit {
    double slope_origin = 0.0;            ///< s = Σ vσ / Σ v² [Pa·s/m]
    double rms_residual_origin = 0.0;     ///< [Pa]
    std::vector<double> residuals_origin; ///< σ_i − s v_i [Pa]
    double intercept = 0.0;               ///< a [Pa]
    double slope = 0.0;                   ///< b [Pa·s/m]
    double r_squared = 0.0;               ///< of the line with intercept [-]
};
/// Throws ParameterError with fewer than one point (two for the intercept line).
StressVelocityFit fit_stress_velocity(const std::vector<double>& velocity,
                                      const std::vector<double>& stress);

struct LoadingPoint {
    double velocity = 0.0;                               ///< prescribed v [m/s]
    double stress = 0.0;                                 ///< mean F/A' on the window [Pa]
    double wave_speed = 0.0;                             ///< F/(ρ v A') on the window [m/s]
    bool plateau = false;                                ///< window past full engagement
    LoadingShortfall shortfall = LoadingShortfall::None; ///< why no plateau
    int samples = 0;                                     ///< samples in the window (0: no value)
    double window_start = 0.0, window_end = 0.0;         ///< [s]
    double window_start_penetration = 0.0, window_end_penetration = 0.0; ///< S [m]
    double return_time = 0.0;        ///< the window's end bound 2T/c − w/2 [s]
    double wave_speed_arrival = 0.0; ///< T/t_p of this run: c of that bound [m/s] (0 if not found)
    bool in_fit = false;             ///< used by the fit σ = ρ Vσ v
    double max_overlap_ratio = 0.0;  ///< [-]
    double runtime_s = 0.0;          ///< [s]
};

struct WaveSpeedCalibration {
    double density = 0.0;              ///< ρ of the cushion [kg/m³]
    std::vector<LoadingPoint> loading; ///< constant-velocity runs
    StressVelocityFit fit;             ///< σ against v, over the runs in_fit
    std::size_t fit_runs = 0;          ///< runs in the fit
    bool fit_on_plateaus = true;       ///< else no run had a plateau: the rising parts
    double wave_speed_loading = 0.0;   ///< s / ρ [m/s] (0: no run had a value)
    DemRunResult free_fall;            ///< the free-fall run (arrival definition)
    double wave_speed_arrival = 0.0;   ///< [m/s]
    std::vector<std::string> warnings;
    double runtime_s = 0.0; ///< [s] all runs
};

struct CalibrationScenes {
    SceneParams free_fall; ///< the case's block at its v0
    core::BlockProfile free_fall_envelope = core::BlockProfile::flat(1.0);
    SceneParams loading; ///< constant-velocity scene (a flat punch: A' constant after S = d/2)
    core::BlockProfile loading_envelope = core::BlockProfile::flat(1.0);
    std::vector<double> velocities; ///< loading velocities [m/s]
    /// Sizes the loading runs (3 T / this, past the return of the reflected wave): the
    /// speed of the wave across the layer, the free fall's arrival T/t_p once measured.
    double wave_speed_guess = 100.0; ///< [m/s]
};

/// Progress of the calibration (which run, then the run's own progress).
struct CalibrationCallbacks {
    std::function<void(const std::string&)> stage;
    RunCallbacks run;
};

/// A constant-velocity run at v on the loading scene, long enough for the wave
/// reflected from the base to be back at the block (3 T / reflection_speed: the
/// slower runs' own arrival speed down to 2/3 of it), never deeper than T/2.
SceneParams loading_scene(const SceneParams& base, double velocity, double thickness,
                          double reflection_speed);

/// The loading point of a constant-velocity run at v (its summary's loading read-out).
LoadingPoint loading_point(double velocity, const DemRunResult& run);

/// Fits σ = ρ Vσ v over the loading points with a plateau (else, with a warning, over
/// those with a value on the rising part), marking those used (each run's own warnings
/// say why it has no plateau). Without any value: a warning and Vσ = 0 (no loading
/// definition).
void fit_loading(WaveSpeedCalibration& calibration);

/// Runs the free-fall run, then the loading runs, each only until the wave reflected
/// from the base is back at the block (3 T over the free fall's arrival speed).
WaveSpeedCalibration calibrate_wave_speed(const CalibrationScenes& scenes, const Packing& packing,
                                          const WorldSettings& world,
                                          const CalibrationCallbacks& cb = {});

/// The definitions of Vσ (docs/validation.md "Stress-wave velocity: three definitions").
enum class WaveSpeedDefinition {
    Arrival,  ///< T / t_p of the free fall (seed paper Sect. 2.4)
    Loading,  ///< σ = ρ Vσ v on the loading plateaus (Sects. 3–4)
    Waveform, ///< the model's first wave closest to the DEM's (studies/waveform_fit.hpp)
};
/// "arrival", "loading", "waveform" (the case-file and CLI keyword).
const char* definition_keyword(WaveSpeedDefinition definition);

/// The packing re-settled under another contact law (k_n changes the overlaps at rest):
/// `time` [s] of settling from the packing's state, then re-measured.
Packing resettle(const Packing& packing, const WorldSettings& world, double time);

struct StiffnessIteration {
    double normal_stiffness = 0.0; ///< k_n [N/m]
    double shear_stiffness = 0.0;  ///< k_s [N/m]
    double wave_speed = 0.0;       ///< measured Vσ [m/s]
    double relative_error = 0.0;   ///< (Vσ − target)/target [-]
    double runtime_s = 0.0;
};

struct StiffnessSearch {
    double target = 0.0; ///< [m/s]
    WaveSpeedDefinition definition = WaveSpeedDefinition::Arrival;
    std::vector<StiffnessIteration> iterations;
    bool converged = false;
    double normal_stiffness = 0.0; ///< the last k_n [N/m]
    double shear_stiffness = 0.0;
};

struct StiffnessSearchSettings {
    double tolerance = 0.01; ///< |Vσ − target| / target to stop [-]
    int max_iterations = 6;
    double resettle_time = 0.05; ///< [s] settling under each new k_n
};

/// The world with the contact stiffness k_n (k_s = k_n × the world's ratio). Throws
/// ParameterError (key normal_stiffness) if the time step is not stable under it.
WorldSettings with_normal_stiffness(const WorldSettings& world, double normal_stiffness,
                                    const Packing& packing);

/// Vσ of `definition` (arrival or loading) measured with the contact stiffness k_n, on
/// the packing re-settled under it. Loading: one constant-velocity run at the loading
/// scene's velocity, sized by the guess scaled by √(k_n / k_n,world). Throws
/// ParameterError for the waveform definition (it needs the model: studies).
double measure_wave_speed(double normal_stiffness, WaveSpeedDefinition definition,
                          const CalibrationScenes& scenes, const Packing& packing,
                          const WorldSettings& world, double resettle_time,
                          const CalibrationCallbacks& cb = {});

/// Vσ measured with the contact stiffness k_n [N/m].
using WaveSpeedMeasure = std::function<double(double normal_stiffness)>;

/// The k_n search with any measure of Vσ, from the world's k_n.
StiffnessSearch find_stiffness_for_wave_speed(double target, WaveSpeedDefinition definition,
                                              const WaveSpeedMeasure& measure,
                                              const WorldSettings& world,
                                              const StiffnessSearchSettings& settings,
                                              const CalibrationCallbacks& cb = {});

StiffnessSearch find_stiffness_for_wave_speed(double target, WaveSpeedDefinition definition,
                                              const CalibrationScenes& scenes,
                                              const Packing& packing, const WorldSettings& world,
                                              const StiffnessSearchSettings& settings,
                                              const CalibrationCallbacks& cb = {});

} // namespace rockshed::dem
