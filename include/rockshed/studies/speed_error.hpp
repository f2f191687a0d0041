#pragma once
// Speed against error: on a set of scenes, the runtime and the peak-force error of each
// method — the design formulas, the analytical model (the paper's scheme at several δt,
// the adaptive integrator), the DEM at three resolutions — against the adaptive
// integrator at a tight tolerance and against the finest DEM of the scene.
//
// For the formulas and for the model against the DEM the "error" is a difference
// between models, not a numerical error; each row says which reference it is measured
// against.
#include "rockshed/core/design_formulas.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/dem/packing.hpp"
#include "rockshed/studies/scene_case.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace rockshed::studies {

/// The tolerance of the reference integration (adaptive integrator) [-].
inline constexpr double tight_rtol = 1.0e-13;

/// The DEM of a scene at another resolution: particle diameters and time steps × 2
/// (coarse), × 1 (the case's) and × 1/2 (fine: the DEM reference).
enum class DemResolution { Coarse, Case, Fine };
/// The factor of the particle diameters and time steps [-].
double resolution_scale(DemResolution r);

/// A scene of the table: a case's model, its design formulas' inputs and, for a 2D case
/// with a DEM scene, the DEM rows.
struct SpeedErrorScene {
    std::string name;              ///< how the table names it (e.g. the case file's stem)
    core::ImpactModel model;       ///< the case's analytical model
    core::DesignScenario formulas; ///< the design formulas' scenario (its origins named)
    core::DesignInputs codes;      ///< the formulas' own inputs
    std::optional<SceneCase> dem;  ///< the DEM scene: DEM rows and the model on the DEM's scene
    PackingSource packings;        ///< where the DEM's packings come from (with `dem`)
};

/// Progress of the table, one call per step.
struct SpeedErrorProgress {
    enum class Stage {
        Analytical, ///< the model's integrators and the design formulas
        DemPacking, ///< the packing of a DEM resolution is asked for
        DemRun,     ///< the DEM run of a resolution
    };
    std::string scene;
    Stage stage = Stage::Analytical;
    DemResolution resolution = DemResolution::Case; ///< DEM stages
    double d_min = 0.0, d_max = 0.0;                ///< the DEM's particles there [m]
};

struct SpeedErrorSettings {
    bool dem = true;        ///< run the DEM rows of the scenes that have a DEM scene
    bool finest_dem = true; ///< run the fine DEM (the reference); else the case's is the reference
    int repeats = 101;      ///< timing repeats of the analytical methods and formulas (median)
    std::function<void(const SpeedErrorProgress&)> progress; ///< optional
};

/// The analytical model with one integrator setting.
struct ModelMethod {
    core::SolverSettings solver;
    bool on_dem_scene = false; ///< on the DEM's scene (model_on_dem_scene), else the case's
    double density = 0.0;      ///< ρ the model ran with [kg/m³]
    double wave_speed = 0.0;   ///< Vσ the model ran with [m/s]
};
/// One design formula; one timed call evaluates all of them.
struct FormulaMethod {
    core::DesignFormula formula = core::DesignFormula::JapanManual;
    core::Confidence confidence = core::Confidence::Checked; ///< of this result
    std::size_t formulas_evaluated = 0; ///< the call's runtime is shared among these
};
/// The DEM at one resolution.
struct DemMethod {
    DemResolution resolution = DemResolution::Case;
    dem::PackingParams packing;  ///< the cushion at this resolution (the packing asked for)
    std::size_t discs = 0;       ///< sand discs of the packing
    double simulated_time = 0.0; ///< [s]
    /// D/d_max where it is below the case's min_size_ratio (deliberately coarse; the
    /// run's guard is lowered to it); none otherwise.
    std::optional<double> coarse_size_ratio;
};

enum class MethodOutcome {
    Ran,     ///< its numbers are results
    Refused, ///< refused before a result (an unstable scheme): no numbers
    NotRun,  ///< an input is missing (a formula): no numbers
};

struct SpeedErrorRow {
    std::string scene;
    std::variant<ModelMethod, FormulaMethod, DemMethod> method;
    double runtime_s = 0.0;    ///< median wall clock of one evaluation (DEM: the run) [s]
    double peak_force = 0.0;   ///< [N] (3D) or [N/m] (2D)
    double time_to_peak = 0.0; ///< [s] (0 if the method gives none)
    std::optional<double> error_vs_tight;      ///< |F − F_tight| / F_tight [-]
    std::optional<double> error_vs_finest_dem; ///< |F − F_DEM,finest| / F_DEM,finest [-]
    MethodOutcome outcome = MethodOutcome::Ran;
    std::string reason; ///< why it did not run
};

struct SpeedErrorTable {
    std::vector<SpeedErrorRow> rows; ///< per scene: model, formulas, then DEM and model on it
};

/// The integrator settings the table times: the adaptive integrator at rtol 1e-6 and
/// 1e-10 (the default), the paper's scheme at δt 0.2, 0.05 (the paper's) and 0.01 ms.
std::vector<core::SolverSettings> timed_solvers();

/// The scene's DEM at a resolution: d_min, d_max and the packing's Δt scaled (Δt_crit ∝
/// √(m/k) ∝ d at fixed k for 2D discs), the run's Δt scaled and rounded down to a whole
/// fraction of the output interval (the probes sample every output interval), and the
/// size-ratio guard lowered to D/d_max where the coarse particles are below it.
SceneCase at_resolution(const SceneCase& c, DemResolution r);

/// The table of the scenes, in their order. Throws what the DEM throws (a refused
/// integrator is a row with outcome Refused, a formula without its inputs one NotRun).
SpeedErrorTable run_speed_error(const std::vector<SpeedErrorScene>& scenes,
                                const SpeedErrorSettings& settings);

} // namespace rockshed::studies
