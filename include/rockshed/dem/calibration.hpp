#pragma once
// Calibration of the cushion's stress-wave velocity Vσ with the DEM (docs/validation.md
// "Stress-wave velocity: the two definitions do not agree"): both definitions.
//   arrival: Vσ = T / t_p from a free-fall run (seed paper Sect. 2.4, Fig. 5);
//   loading: σ = F / A' on the plateau of constant-velocity runs across a velocity
//            range, fitted by σ = ρ Vσ v (Sects. 3–4, Figs. 7–8; model Sect. 5.1).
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
    double velocity = 0.0;                       ///< prescribed v [m/s]
    double stress = 0.0;                         ///< mean F/A' on the window [Pa]
    double wave_speed = 0.0;                     ///< F/(ρ v A') on the window [m/s]
    bool plateau = false;                        ///< window past full engagement
    double window_start = 0.0, window_end = 0.0; ///< [s]
    double wave_speed_arrival = 0.0;             ///< T/t_p of this run [m/s] (0 if not found)
    double max_overlap_ratio = 0.0;              ///< [-]
    double runtime_s = 0.0;                      ///< [s]
};

struct WaveSpeedCalibration {
    double density = 0.0;              ///< ρ of the cushion [kg/m³]
    std::vector<LoadingPoint> loading; ///< constant-velocity runs
    StressVelocityFit fit;             ///< σ against v
    double wave_speed_loading = 0.0;   ///< s / ρ [m/s]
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
    /// Sizes the loading runs (2.4 T / guess): the main front's speed, e.g. the case's
    /// Vσ. Not the arrival T/t_p, which follows a faster precursor (docs/validation.md).
    double wave_speed_guess = 100.0; ///< [m/s]
};

/// Progress of the calibration (which run, then the run's own progress).
struct CalibrationCallbacks {
    std::function<void(const std::string&)> stage;
    RunCallbacks run;
};

/// A constant-velocity run at v on the loading scene, long enough for the wave
/// reflected from the base to be back at the block (2.4 T / Vσ_guess), never deeper
/// than T/2.
SceneParams loading_scene(const SceneParams& base, double velocity, double thickness,
                          double wave_speed_guess);

/// Runs the free-fall run, then the loading runs, each only until the wave reflected
/// from the base is back at the block (2.4 T / wave_speed_guess).
WaveSpeedCalibration calibrate_wave_speed(const CalibrationScenes& scenes, const Packing& packing,
                                          const WorldSettings& world,
                                          const CalibrationCallbacks& cb = {});

enum class WaveSpeedDefinition { Arrival, Loading };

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

/// Vσ of `definition` measured with the contact stiffness k_n (k_s = k_n × the
/// world's ratio), on the packing re-settled under it. Loading: one constant-velocity
/// run at the loading scene's velocity.
double measure_wave_speed(double normal_stiffness, WaveSpeedDefinition definition,
                          const CalibrationScenes& scenes, const Packing& packing,
                          const WorldSettings& world, double resettle_time,
                          const CalibrationCallbacks& cb = {});

StiffnessSearch find_stiffness_for_wave_speed(double target, WaveSpeedDefinition definition,
                                              const CalibrationScenes& scenes,
                                              const Packing& packing, const WorldSettings& world,
                                              const StiffnessSearchSettings& settings,
                                              const CalibrationCallbacks& cb = {});

} // namespace rockshed::dem
