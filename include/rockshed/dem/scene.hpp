#pragma once
// DEM impact and loading runs (seed paper Sects. 2–5): the falling block as a
// rigid body of discs built from the analytical model's BlockProfile, placed on a
// packed cushion, run in free fall or at a prescribed constant velocity, and probed
// every output interval (impact force, transmitted force, penetration, velocity,
// stress under the block; scene_samples.hpp). The library never prints: it returns
// result structs and reports progress through a callback.
#include "rockshed/core/geometry.hpp"
#include "rockshed/dem/packing.hpp"
#include "rockshed/dem/scene_samples.hpp"
#include "rockshed/dem/world.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rockshed::dem {

// --- the block -------------------------------------------------------------------

/// What the block of discs is made from (2D, per metre of depth).
struct BlockSpec {
    core::BlockProfile profile = core::BlockProfile::flat(1.0); ///< the same outline the model uses
    double mass = 2000.0; ///< M [kg] per metre of depth, > 0 (disc density adjusted)
    /// Diameter of the surface discs [m]. The disc envelope rounds every convex corner
    /// of the outline with radius d/2: the flat block's contact width grows along that
    /// curvature up to S = d/2 (seed paper Sect. 5.2.1: 0.025 m, hence 0.05 m default).
    double surface_disc_diameter = 0.05;
    /// Centre spacing of the surface discs along the outline / their radius [-], in
    /// (0, 2]: 1 keeps the scallops between discs at 13 % of the radius, so sand grains
    /// (d >= 0.02 m) cannot lodge between them (docs/validation.md "Block of discs").
    double surface_spacing_ratio = 1.0;
    /// Height of the whole block [m]; 0 = profile height + D (the paper's "square"
    /// flat block is D × D; Sect. 5.2.1).
    double block_height = 0.0;
    /// Lattice spacing of the interior discs [m]; 0 = 2 × surface_disc_diameter. The
    /// interior lattice is scaled about the centroid so that the body has the inertia
    /// of the solid shape.
    double interior_spacing = 0.0;
};

struct BlockBody {
    BodyDef def;                    ///< a free body (density set so its mass is M)
    std::size_t surface_discs = 0;  ///< discs on the outline
    std::size_t interior_discs = 0; ///< ballast lattice inside
    double edge_rounding = 0.0;     ///< radius of the rounding of convex corners [m] = d/2
    double width = 0.0;             ///< 2 × max half-width [m]
    double height = 0.0;            ///< block height [m]
    double solid_area = 0.0;        ///< area of the solid outline [m²] (per metre)
    double solid_inertia = 0.0;     ///< I of the solid shape of mass M about its centroid [kg·m²]
    double inertia = 0.0;           ///< I of the body of discs [kg·m²]
    double mass = 0.0;              ///< of the body of discs [kg]
    double disc_density = 0.0;      ///< adjusted disc density [kg/m³]
};

/// Builds the block with its lowest point at (x_centre, y_bottom). Throws
/// ParameterError (key "mass", "surface_disc_diameter", "block_height", "points") on
/// impossible input, e.g. a non-convex outline (the disc envelope needs a convex one).
BlockBody build_block(const BlockSpec& spec, double x_centre, double y_bottom);

/// The model profile that matches the disc envelope's lower surface: for a flat base
/// the edge rounding is max(edge, d/2); other shapes keep their profile (the disc
/// envelope rounds only the shoulder, above the cap).
core::BlockProfile envelope_profile(const core::ShapeParameters& shape, double edge_rounding);

// --- the run ---------------------------------------------------------------------

enum class LoadingMode {
    FreeFall,         ///< starts just above the surface at v0 under gravity (Sects. 3, 5.2)
    ConstantVelocity, ///< the block's velocity prescribed at v0 throughout (Sect. 4)
};

struct SceneParams {
    BlockSpec block;
    LoadingMode mode = LoadingMode::FreeFall;
    double velocity = 0.0; ///< v0 [m/s], downward positive, > 0
    double gap = 1.0e-3;   ///< initial clearance below the block [m]
    /// Block centre from the middle of the cushion, along x [m]: 0 falls centred; the
    /// block must stay a particle clear of the side walls.
    double block_offset = 0.0;
    double min_size_ratio = 20.0; ///< required D / d_max [-] (Sect. 2.4: converges beyond 10–20)
    double min_width_ratio = 4.0; ///< W / D below which a warning is given [-] (Sect. 2.2)
    double duration = 0.0;        ///< simulated time [s]; 0 = until the first wave and rebound end
    double max_duration = 0.2;    ///< cap of the automatic length [s]
    double end_penetration = 0.0; ///< constant velocity: stop at this S [m]; 0 = auto
    double output_interval = 5.0e-4;      ///< sampling [s] (Sect. 2.3: 0.5 ms)
    double average_window = 1.0e-3;       ///< moving average width [s] (Sect. 2.3: 1 ms)
    double cell_size = 0.1;               ///< stress cells [m] (Sect. 2.2, Fig. 3b)
    double observation_penetration = 0.1; ///< S of the Fig. 7 stress read-out [m]
    double arrival_threshold = 1.0e3; ///< transmitted force over static for t_p [N/m] (Sect. 2.4)
    double snapshot_interval = 0.0;   ///< particle snapshots every this [s]; 0 = none
    /// Bins of the base force along x [m], > 0: W is cut into round(W / this) equal bins
    /// (BaseForceBins). 0.1 m is the paper's cell (Sect. 2.2, Fig. 3b): 2.5 to 5 grain
    /// diameters, so a bin holds several force chains (docs/dem.md "Base force and its
    /// spread").
    double base_bin_width = 0.1;
};

/// One particle state for a snapshot (VTK).
struct ParticleSnapshot {
    double time = 0.0;                              ///< [s] from the first contact
    std::vector<double> x, y, radius;               ///< discs [m]
    std::vector<double> vx, vy;                     ///< disc velocity [m/s]
    std::vector<std::int32_t> body;                 ///< body index
    std::vector<std::int32_t> kind;                 ///< 0 sand, 1 block, 2 boundary
    std::vector<double> sxx, syy, sxy, mean_stress; ///< particle stress of the disc's body [Pa]
};

struct DemRunSummary {
    // Peaks: from the moving average of the interval samples (seed paper Sect. 2.3).
    double peak_impact_force = 0.0;        ///< [N/m]
    double time_to_peak = 0.0;             ///< [s] from the first contact
    double peak_transmitted_force = 0.0;   ///< [N/m], static value included
    double peak_transmitted_dynamic = 0.0; ///< [N/m], minus the static value
    double time_to_peak_transmitted = 0.0; ///< [s]
    double static_transmitted_force = 0.0; ///< before the impact [N/m]
    double force_ratio = 0.0;              ///< F_t,dyn peak / F_f peak [-]
    double max_penetration = 0.0;          ///< [m]
    double time_of_max_penetration = 0.0;  ///< [s]
    double rebound_velocity = 0.0;         ///< largest upward speed after max penetration [m/s]
    double impulse = 0.0;                  ///< ∫ F_f dt over the run [N·s/m]
    double initial_momentum = 0.0;         ///< M v at the start (downward) [N·s/m]
    double final_momentum = 0.0;           ///< M v at the end (downward) [N·s/m]
    double weight_impulse = 0.0;           ///< M g × run time [N·s/m]
    // Stress-wave velocity (seed paper Sect. 2.4, Fig. 5 and Sects. 3–4).
    double arrival_time = 0.0; ///< t_p: first contact → F_t = static + threshold [s]
    bool arrival_found = false;
    double layer_thickness = 0.0;    ///< T: the cushion's thickness (Sect. 2.4) [m]
    double wave_speed_arrival = 0.0; ///< T / t_p (seed paper Sect. 2.4) [m/s]
    double contact_level = 0.0; ///< the block's lowest point at first contact above the base [m]
    /// Contact level / t_p: the variant over the height the wave actually crosses [m/s]
    double wave_speed_arrival_contact_level = 0.0;
    double wave_speed_loading = 0.0; ///< mean F/(ρ v A'(S)) on the window [m/s]
    bool loading_plateau = false;    ///< window past full engagement (else rising part)
    LoadingShortfall loading_shortfall = LoadingShortfall::None; ///< why no plateau
    double loading_window_start = 0.0;                           ///< [s]
    double loading_window_end = 0.0;                             ///< [s]
    double loading_window_start_penetration = 0.0;               ///< S at the window's start [m]
    double loading_window_end_penetration = 0.0;                 ///< S at the window's end [m]
    double loading_return_time = 0.0;     ///< 2T/(T/t_p) − w/2: the window's end bound [s]
    double loading_engagement_time = 0.0; ///< full engagement [s] (0: not reached)
    int loading_samples = 0;              ///< samples in the window
    double loading_stress = 0.0;          ///< mean F/A' on the window [Pa]
    // The first wave's end and the second wave: the wave reflected from the base back at
    // the block (seed paper Sect. 5.2.2; read_first_wave, read_second_wave).
    double first_wave_end = 0.0; ///< the trough, else F_f at 1 % of the peak [s]
    /// The first wave's own peak (read_first_wave_peak): below peak_impact_force when a
    /// later wave is the larger, else equal to it.
    double first_wave_peak_force = 0.0;   ///< [N/m]
    double first_wave_time_to_peak = 0.0; ///< [s] from the first contact
    bool second_wave_found = false;       ///< else time and force are 0, not results
    double second_wave_time = 0.0;        ///< of the second impact-force peak [s]
    double second_wave_peak_force = 0.0;  ///< moving average there [N/m]
    // The base force along x at the time of the peak transmitted force (read_load_spread).
    double impact_point_x = 0.0;             ///< the block's centre x at first contact [m]
    double base_bin_width = 0.0;             ///< Δx of the bins [m]
    bool load_spread_found = false;          ///< a force over static at the peak (> 0)
    double load_spread_half_width_50 = 0.0;  ///< holds 50 % of the force over static [m]
    double load_spread_half_width_90 = 0.0;  ///< holds 90 % [m]
    double peak_line_pressure = 0.0;         ///< largest p(x), static included [Pa]
    double peak_line_pressure_dynamic = 0.0; ///< largest p(x) over static [Pa]
    // Fig. 7 read-out.
    double observation_velocity = 0.0;      ///< v at S = observation_penetration [m/s]
    double observation_mean_stress = 0.0;   ///< σm of the cells under the block there [Pa]
    double observation_impact_stress = 0.0; ///< F_f / D there [Pa]
    bool observation_reached = false;
    // Hard case and bookkeeping.
    double max_overlap_ratio = 0.0; ///< largest δ / r_min of the run [-]
    double max_overlap_time = 0.0;  ///< [s] from the start
    long long overlap_warnings = 0; ///< contact-steps past the threshold
    long long crossed_centres = 0;
    double duration = 0.0;     ///< simulated [s] from the start
    double contact_time = 0.0; ///< first contact after the start [s]
    long long steps = 0;
    double runtime_s = 0.0; ///< wall clock of the run [s]
    StepProfile profile;    ///< time per stage of World::step (the rest: probes)
    std::string end_reason; ///< why the run stopped
    std::vector<std::string> warnings;
    std::vector<std::string> notes; ///< what was chosen and why
};

/// What the run derived from the parameters rather than took from them, to be reported
/// as such (docs/dem.md "Time step"; SceneInfo::stable_time_step is the allowed Δt).
struct DerivedParameters {
    double critical_time_step = 0.0; ///< Δt_crit of the stiffest free body pair [s]
    double lightest_body_mass = 0.0; ///< the lightest free body (a clump) [kg]
    /// Dashpots of a pair of the lightest bodies, c = 2 h √(m_eff k) with m_eff = m/2
    /// (seed paper Table 1 note) [N·s/m]; heavier pairs are damped more.
    double normal_dashpot = 0.0;
    double shear_dashpot = 0.0; ///< [N·s/m]
    /// Constant velocity: the S where the run stops [m] (0 in free fall), and whether
    /// it is the automatic one (default_end_penetration) rather than the given one.
    double end_penetration = 0.0;
    bool end_penetration_automatic = false;
};

/// How the scene was sized and built (printed by the CLI).
struct SceneInfo {
    BlockBody block;
    double block_width = 0.0;       ///< D [m]
    double cushion_width = 0.0;     ///< W [m]
    double cushion_thickness = 0.0; ///< T [m] (packing)
    double contact_level = 0.0;     ///< y of the block's lowest point at the start − gap [m]
    double density = 0.0;           ///< ρ of the cushion, interior window [kg/m³]
    double void_ratio = 0.0;        ///< e, interior window [-]
    std::size_t sand_discs = 0, clumps = 0, boundary_discs = 0, bottom_bodies = 0;
    double time_step = 0.0, stable_time_step = 0.0; ///< [s]
    int steps_per_sample = 0;
    double projected_area_full = 0.0; ///< A'max of the envelope profile [m]
    DerivedParameters derived;
};

struct DemRunResult {
    SceneInfo scene;
    std::vector<DemSample> samples;
    BaseForceBins base_force; ///< the base force along x, one row per sample
    DemRunSummary summary;
};

/// Progress of a run (the CLI prints it on stderr).
struct RunProgress {
    double time = 0.0, penetration = 0.0, velocity = 0.0, impact_force = 0.0;
    double max_overlap_ratio = 0.0;
};

struct RunCallbacks {
    std::function<void(const RunProgress&)> progress;      ///< every ~5 ms simulated
    std::function<void(const ParticleSnapshot&)> snapshot; ///< every snapshot_interval
};

/// The cushion width W when the case gives none [m]: 5 m and at least 4 D, rounded up
/// to 0.1 m (seed paper Sect. 2.2: the side walls do not matter beyond about 4 D).
/// Throws ParameterError (key "width") unless D is finite and > 0.
double default_cushion_width(double block_width);

/// Where a constant-velocity run stops when the case gives no end penetration [m]:
/// 0.15 m past the envelope's profile height (the curved part fully engaged), at most
/// T/2 (docs/validation.md "Commands and case keys"). Throws ParameterError (key
/// "thickness") unless T is finite and > 0.
double default_end_penetration(const core::BlockProfile& envelope, double cushion_thickness);
/// The end penetration of a run: the given one, or the default.
double end_penetration(const SceneParams& params, const core::BlockProfile& envelope,
                       double cushion_thickness);

/// Checks a scene against its cushion before anything runs: block wider than the box,
/// cushion thinner than 3 particles, D / d_max below min_size_ratio, bad velocities,
/// output interval not a multiple of Δt. Throws ParameterError naming the key and why.
/// Returns the warnings (e.g. W < 4 D).
std::vector<std::string> check_scene(const SceneParams& params, const PackingParams& packing,
                                     const WorldSettings& world);

/// The shape's A'(S) used for Vσ_loading and by `check`: the envelope profile.
/// Runs one scene on a copy of the packing. Throws ParameterError (bad scene) or
/// ComputationError (unstable run: never a result).
DemRunResult run_scene(const SceneParams& params, const core::BlockProfile& envelope,
                       const Packing& packing, const WorldSettings& world,
                       const RunCallbacks& callbacks = {});

} // namespace rockshed::dem
