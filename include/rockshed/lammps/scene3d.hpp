#pragma once
// The 3D impact scene driven through LAMMPS (docs/lammps-3d.md): a block of revolution
// (a core::BlockProfile) dropped on a cushion W × W × T of spheres over a base of fixed
// spheres. rockshed does not integrate it: it writes the LAMMPS inputs as text (a
// pour-and-settle script, an impact script, the run folder's README and run.sh) and
// parses the text files the run writes into samples. No file I/O here: texts in, texts
// out; the caller writes and reads the files.
//
// LAMMPS: the Debian 12 package `lammps` 20220106 (the binary reports "29 Sep 2021 -
// Update 2"), packages GRANULAR and RIGID; units si (m, kg, s, N).
#include "rockshed/core/geometry.hpp"
#include "rockshed/lammps/run_file.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rockshed::lammps {

/// How the cushion's sides are closed (docs/lammps-3d.md "Side boundaries").
enum class SideBoundary {
    Periodic,    ///< periodic in x and y: no wall friction, the static base force is the weight
    FixedSpheres ///< four walls of fixed spheres, like the 2D box's walls of fixed discs
};

/// How the cushion is poured (docs/lammps-3d.md "Void ratio").
enum class Deposition {
    /// The pour aims at target_void_ratio: its friction μ_dep and a rolling resistance μ_R
    /// while pouring come from the measured curve of e against them (aimed_deposition);
    /// both are removed for the settling and the impact.
    Aimed,
    /// deposition_friction and deposition_rolling_friction as given (both at their
    /// defaults: the pour of the recorded 3D studies, e = 0.52–0.58).
    Free
};

/// The falling block: a body of revolution about the vertical axis through the box centre.
struct Scene3dBlock {
    core::BlockProfile profile = core::BlockProfile::flat(1.0); ///< outline (BlockProfile)
    double mass = 2000.0;          ///< M [kg], > 0 (sphere density set so the sum is M)
    double velocity = 20.0;        ///< v0 [m/s] downward at the start, > 0
    double height = 0.0;           ///< H [m] of the whole block; 0 = profile height + D
    double sphere_diameter = 0.05; ///< d_b of the surface spheres [m] (2D: 0.05 m discs)
    double spacing_ratio = 1.0;    ///< centre spacing / sphere radius [-], in (0, 2]
    double gap = 0.01; ///< lowest point above the highest grain centre + d_max/2 under it [m]
};

/// One 3D scene: the cushion, the contact law, the run, the probes.
struct Scene3dDefinition {
    // --- the cushion ---
    double cushion_width = 3.0;    ///< W [m] of the square box (3 D, docs/lammps-3d.md "Box width")
    double thickness = 0.9;        ///< T [m], the cushion above the base (grain centres <= T)
    double d_min = 1.0 / 24.0;     ///< smallest grain diameter [m] (D/24)
    double d_max = 1.0 / 12.0;     ///< largest grain diameter [m] (D/d_max = 12, docs "Grain size")
    int size_classes = 5;          ///< diameters: this many equal-count classes in [d_min, d_max]
    double grain_density = 2650.0; ///< ρ_s [kg/m³] (seed paper Table 1)
    double target_void_ratio = 0.65; ///< e the pour aims at [-]: sets the grains poured
    double fill_factor = 1.15;       ///< grains poured / grains the target needs [-], >= 1
    Deposition deposition = Deposition::Aimed; ///< see Deposition
    /// μ while pouring [-], Deposition::Free only (2D: 0.06, docs/dem.md).
    double deposition_friction = 0.06;
    /// μ_R of a rolling resistance while pouring (pair_style granular `rolling sds`: a
    /// torque up to μ_R F_n R) [-], Deposition::Free only; 0: none.
    double deposition_rolling_friction = 0.0;
    double base_sphere_diameter = 0.0;           ///< fixed base and wall spheres [m]; 0 = d_min
    SideBoundary sides = SideBoundary::Periodic; ///< see docs/lammps-3d.md
    // --- the contact law (pair_style granular: hooke, linear_history, Coulomb) ---
    /// k_n [N/m]; 0 = stiffness_for_wave_speed(wave_speed, d_50, ρ_s) (docs "Stiffness").
    double normal_stiffness = 0.0;
    /// c of that chain estimate [m/s]: 33 m/s gives a measured arrival T/t_p of about
    /// 100 m/s, the 2D cushion's Vσ (docs/lammps-3d.md "Stiffness": T/t_p ≈ 3.1 c).
    double wave_speed = 33.0;
    double stiffness_ratio = 0.25; ///< k_s / k_n [-] (Table 1: 5e6 / 2e7)
    double damping_ratio = 1.0;    ///< h [-] (Table 1: h_n = h_s = 1)
    double friction = 0.466;       ///< μ = tan 25° [-] (Table 1)
    // --- the run ---
    /// Δt [s]; 0 = the largest step <= time_step_safety × Δt_crit that divides the
    /// output interval. A given Δt above that limit is refused.
    double time_step = 0.0;
    /// Allowed Δt / Δt_crit [-]: 0.2, not 2D's 0.5: at 0.44 a 3D cushion never comes to
    /// rest (docs/lammps-3d.md "Time step").
    double time_step_safety = 0.2;
    double deposition_time = 1.5; ///< pouring with μ_dep [s], >= the fall of the pour's top
    /// Settling with μ after the trim [s]: 1 s, as the aimed pour (μ_dep up to μ) comes to
    /// rest slower than the free one (docs/lammps-3d.md "Void ratio": 1.4e-5 of m g T/2
    /// after 0.5 s on the default cushion, 5e-7 after 1 s).
    double settle_time = 1.0;
    double impact_duration = 0.08; ///< the impact run [s] from the block's release
    /// Grains that leave the box in the impact (a heavy block pressing them through the
    /// base's spheres, with the soft contacts) are dropped and counted in
    /// impact_end.txt (`sand_spheres_end N`) instead of stopping LAMMPS (the default,
    /// `thermo_modify lost error`).
    bool ignore_lost_grains = false;
    Scene3dBlock block;
    // --- the probes ---
    double output_interval = 5.0e-4; ///< sampling [s] (seed paper Sect. 2.3: 0.5 ms)
    int rings = 10;                  ///< radial rings of the base force about the axis
    std::uint32_t seed = 1;          ///< size classes (set type/fraction), >= 1

    /// Throws ParameterError (rockshed/core/error.hpp) naming the field and its valid range.
    void validate() const;
};

/// k_n from a wave speed [N/m]: a chain of spheres of diameter d in contact has
/// c = d √(k/m), m = ρ π d³/6, so k = π ρ d c² / 6 (docs/lammps-3d.md "Stiffness").
double stiffness_for_wave_speed(double wave_speed, double diameter, double density);

/// The levers of the pour: its sliding and rolling friction [-].
struct DepositionLevers {
    double friction = 0.0;         ///< μ_dep [-]
    double rolling_friction = 0.0; ///< μ_R [-]
};
/// One measured point of the curve of the settled e against the pour's levers.
struct DepositionPoint {
    DepositionLevers levers;
    double void_ratio = 0.0; ///< interior e after the settling, mean over the seeds [-]
};
/// The measured curve (docs/lammps-3d.md "Void ratio"), e ascending: μ_dep from 0.06 to
/// tan 25° without rolling resistance, then μ_R at μ_dep = tan 25°.
const std::vector<DepositionPoint>& deposition_curve();
/// The levers that aim the pour at `target` [-]: linear between the curve's neighbouring
/// points (μ_dep no higher than `friction`). A target within void_ratio_tolerance_3d past
/// an end of the curve gets that end; further out: ParameterError on target_void_ratio
/// naming the reachable range.
DepositionLevers aimed_deposition(double target, double friction);

/// The default cushion width for a block of diameter D [m]: 3 D rounded up to 0.1 m.
double default_cushion_width_3d(double block_diameter);

/// What a definition resolves to (the values the scripts carry).
struct Scene3dDerived {
    std::vector<double> class_diameters;   ///< the size classes [m], ascending
    double d50 = 0.0;                      ///< mean class diameter [m]
    double normal_stiffness = 0.0;         ///< k_n [N/m]
    double shear_stiffness = 0.0;          ///< k_s [N/m]
    double lightest_mass = 0.0;            ///< the lightest grain [kg]
    double reference_mass = 0.0;           ///< m_eff of two grains of the mean mass [kg]
    double normal_damping = 0.0;           ///< η_n0 of damping mass_velocity [1/s]
    DepositionLevers deposition;           ///< μ_dep and μ_R of the pour [-]
    double rolling_stiffness = 0.0;        ///< k_R of the pour's rolling resistance [N/m]
    double rolling_damping = 0.0;          ///< γ_R of it [N s/m]
    double tangential_damping_ratio = 0.0; ///< x_γ,t = η_t/η_n [-]
    double critical_time_step = 0.0;       ///< Δt_crit of the lightest pair [s]
    double time_step = 0.0;                ///< Δt used [s]
    int steps_per_sample = 0;              ///< output_interval / Δt
    double base_spacing = 0.0;             ///< base/wall sphere spacing = diameter [m]
    double grain_spacing = 0.0;            ///< pour lattice spacing [m]
    int grain_columns = 0;                 ///< lattice sites per side
    int grain_layers = 0;                  ///< lattice layers poured
    std::size_t grains_poured = 0;         ///< spheres created
    double fill_height = 0.0;              ///< top of the pour lattice [m]
    double box_top = 0.0;                  ///< z of the box's top [m]
    double ring_width = 0.0;               ///< Δr of the base rings [m]
    double ring_outer_radius = 0.0;        ///< rings cover r in [0, this] [m]: the whole base
    std::size_t base_spheres = 0;          ///< fixed spheres of the base
    std::size_t wall_spheres = 0;          ///< fixed spheres of the walls (after the trim)
    long long deposition_steps = 0, settle_steps = 0, impact_steps = 0;
    std::size_t samples = 0; ///< impact samples expected
};
Scene3dDerived derive(const Scene3dDefinition& def);

// --- the block of spheres ------------------------------------------------------------

struct SpherePosition {
    double x = 0.0, y = 0.0, z = 0.0; ///< [m], axis at x = y = 0, lowest point at z = 0
};
struct BlockSpheres {
    std::vector<SpherePosition> spheres;
    std::vector<SpherePosition> meridian; ///< generating points (x = radius, y = 0)
    double diameter = 0.0;                ///< [m]
    double density = 0.0;                 ///< [kg/m³] so that the spheres' masses add up to M
    double height = 0.0;                  ///< H [m]
    double centroid_height = 0.0;         ///< centre of mass above the lowest point [m]
};
/// Spheres whose centres lie on the block's surface moved inward by d_b/2: their
/// envelope is the outline, each convex corner rounded with radius d_b/2 (as in 2D).
BlockSpheres build_block_spheres(const Scene3dBlock& block);

// --- the base rings ------------------------------------------------------------------

/// Area of the annulus r_in <= r <= r_out about the centre of a square of side `side`
/// inside that square [m²] (the ring's share of the base).
double ring_area_in_square(double r_in, double r_out, double side);

// --- the run folder ------------------------------------------------------------------

std::string pour_script(const Scene3dDefinition& def);   ///< pour.in
std::string impact_script(const Scene3dDefinition& def); ///< impact.in
/// The stiffness ramp of resettle_script.
struct ResettleRamp {
    double from_wave_speed = 33.0; ///< c of the poured cushion [m/s]
    int stages = 20;               ///< steps of c, geometric from from_wave_speed [-]
    double time = 0.2;             ///< the whole ramp [s]
    double hold_time = 0.1;        ///< then held at the new c, still damped [s]
    /// The drag of ramp and hold, -γ v on each grain, γ = mean grain mass / this [s]:
    /// the cushion's bounce mode (±16 % of its weight on the base, 80 ms) is barely damped
    /// by the contacts' dashpots.
    double damping_time = 0.02;
};
/// resettle.in: reads a cushion settled at another stiffness (soft.restart), raises its
/// contacts' c geometrically to this definition's over the ramp (its time step all along;
/// a sudden 9-fold k_n throws the cushion up) with a drag on the grains, holds it, then
/// settles it undamped for def.settle_time with μ (the same settle report) and writes
/// settled.restart (docs/slab3d/README.md "The stiffer
/// cushion": a pour at a soft k_n costs a third of the steps).
std::string resettle_script(const Scene3dDefinition& def, const ResettleRamp& ramp);
std::string run_readme(const Scene3dDefinition& def); ///< README.txt
std::string run_shell(const Scene3dDefinition& def);  ///< run.sh

/// The four files above; validates first.
std::vector<RunFile> run_folder(const Scene3dDefinition& def);

// --- the run's output --------------------------------------------------------------

/// One output file's text and the name errors cite.
struct OutputText {
    std::string name;
    std::string text;
};
struct RunOutputTexts {
    OutputText samples;  ///< samples.txt
    OutputText rings;    ///< rings.txt
    OutputText steps;    ///< forces_step.txt
    OutputText complete; ///< complete.txt
    OutputText settle;   ///< settle_report.txt
    /// guards.txt (scene3d_guards_file); an empty name: a folder of a rockshed without it,
    /// whose overlap and energy guards are then not applied (Scene3dRun::guards_measured).
    OutputText guards = {};
};

/// The impact's guard output: every sample, "step time_s min_contact_distance_m
/// min_grain_distance_m energy_J block_x_m block_y_m" (a folder of an older rockshed: the
/// first five, without the block's axis).
inline constexpr const char* scene3d_guards_file = "guards.txt";

/// The physics guards of a 3D run (docs/lammps-3d.md "Physics guards"), as the 2D ones
/// (dem::GuardLimits): a run past one is an error, never a result.
struct Scene3dGuardLimits {
    /// Centres of two spheres in contact closer than (1 − this) × the smallest sphere
    /// diameter they can have (any two: grains, base, block; two grains: d_min): their
    /// overlap is then more than this fraction of the smaller one's diameter [-] (a lower
    /// bound: the pair's own smaller diameter is at least that). 2D: past 2 smaller radii.
    double overlap_diameter_ratio = 0.75;
    /// The moving bodies' kinetic energy plus their potential energy above the floor past
    /// this many times its value at the release [-] (2D: max_energy_growth = 2).
    double energy_growth = 2.0;
    /// The block's lowest point this many d_max below the base's sphere centres: it left
    /// the box through the base [-] (2D: box_margin_diameters = 2).
    double escape_diameters = 2.0;
    /// The block's axis further from the box's centre, in x or in y, than this fraction of
    /// (W − D)/2, the offset at which its rim reaches the box's side (a wall of fixed
    /// spheres, or with periodic sides the edge where the neighbouring impact's box
    /// begins) [-]: it left the cushion sideways (2D: the box guard on x).
    double lateral_fraction = 1.0;
};

/// The lateral guard's limit [m]: lateral_fraction × (W − D)/2.
double lateral_escape_limit(const Scene3dDefinition& def, const Scene3dGuardLimits& limits);

/// One sample every output interval (forces: means over the interval ending at `time`).
struct Scene3dSample {
    double time = 0.0;              ///< from the block's release [s]
    double block_force = 0.0;       ///< F_f: upward contact force on the block [N]
    double base_force = 0.0;        ///< F_t: downward contact force on the base [N]
    double wall_force = 0.0;        ///< downward contact force on the side walls [N]
    double block_bottom = 0.0;      ///< z of the block's lowest point [m] (instantaneous)
    double block_velocity = 0.0;    ///< downward velocity of the block [m/s] (instantaneous)
    std::vector<double> ring_force; ///< F_t per ring, ring 0 at the axis [N]
};
/// One step of forces_step.txt (instantaneous values).
struct StepForce {
    double time = 0.0;        ///< from the release [s]
    double block_force = 0.0; ///< F_f [N]
    double base_force = 0.0;  ///< F_t [N]
    double z_low = 0.0;       ///< the block's lowest point [m]
};
struct SettleReport {
    std::size_t sand_spheres = 0;
    double sand_mass = 0.0;          ///< [kg]
    double base_force = 0.0;         ///< static downward force on the base [N]
    double wall_force = 0.0;         ///< static downward force on the walls [N]
    double max_speed = 0.0;          ///< fastest grain [m/s]
    double surface_height = 0.0;     ///< highest grain top [m]
    double window_dry_density = 0.0; ///< [kg/m³]
    double window_void_ratio = 0.0;  ///< [-]
    /// The grains' kinetic energy at the end of settling [J] (translational, LAMMPS
    /// `compute ke`); < 0: not in the report (a folder of an older rockshed).
    double kinetic_energy = -1.0;
};

/// A settled 3D cushion is at rest when its grains' kinetic energy is below this fraction
/// of their potential energy above the base, m g T / 2 [-] (docs/lammps-3d.md "Rest and
/// density"); the settling is a fixed time (settle_time), and this checks that it sufficed.
inline constexpr double settle_rest_energy_ratio = 1.0e-5;
/// The settled interior void ratio may differ from target_void_ratio by this much [-]
/// before the report warns (docs/lammps-3d.md "Rest and density").
inline constexpr double void_ratio_tolerance_3d = 0.05;
/// The settled cushion's kinetic energy / (m g T / 2) [-]; < 0 when not measured.
double settle_energy_ratio(const SettleReport& s, const Scene3dDefinition& def);
/// The warnings on a settled cushion: not at rest (settle_rest_energy_ratio), or its void
/// ratio further than void_ratio_tolerance_3d from the target.
std::vector<std::string> settle_warnings(const SettleReport& s, const Scene3dDefinition& def);
struct Scene3dRun {
    std::vector<Scene3dSample> samples;
    std::vector<StepForce> steps;
    std::vector<std::size_t> ring_spheres; ///< base spheres per ring (from the first block)
    SettleReport settle;
    /// From guards.txt: false for a folder without it (the guards on overlap and energy
    /// were then not applied).
    bool guards_measured = false;
    double min_contact_distance = 0.0; ///< smallest centre distance of a contact [m]
    double min_grain_distance = 0.0;   ///< the same of two grains [m] (1e20: none)
    double start_energy = 0.0;         ///< kinetic + potential at the release [J]
    double max_energy = 0.0;           ///< largest of the run [J]
    /// From guards.txt's block_x_m, block_y_m: false for a folder of an older rockshed
    /// (five columns; the lateral guard was then not applied).
    bool lateral_measured = false;
    /// The largest of |x − W/2| and |y − W/2| of the block's axis over the run [m].
    double max_lateral_offset = 0.0;
    /// Grains the impact dropped (Scene3dDefinition::ignore_lost_grains): settle_report's
    /// count less impact_end.txt's; -1: not counted (the definition stops on a lost grain).
    long long grains_lost = -1;
};
/// Parses settle_report.txt alone (what pour.in leaves: `dem pack --engine lammps`);
/// throws ComputationError naming file and line as parse_run_output does.
SettleReport parse_settle_report(const OutputText& file);
/// Parses the files; throws ComputationError naming file and line on a malformed line, a
/// non-finite number, a missing sample or ring, a run that did not complete (no or a wrong
/// complete.txt), and a run past one of the physics guards (`limits`): the block through
/// the base, and with guards.txt an overlap, a growth of the energy or the block's axis past
/// the lateral limit (lateral_escape_limit).
Scene3dRun parse_run_output(const RunOutputTexts& texts, const Scene3dDefinition& def,
                            const Scene3dGuardLimits& limits = {});

/// The smallest sphere diameter of the scene [m]: grains, base (and wall) spheres, block.
double smallest_sphere_diameter(const Scene3dDefinition& def);

/// The read-outs of a 3D run (seed paper Sects. 2.3–2.4).
struct Scene3dReadout {
    double contact_time = 0.0;       ///< first step with F_f > 1e-6 M g [s] from release
    double peak_block_force = 0.0;   ///< F_f peak of the 1 ms moving average [N]
    double time_to_peak_block = 0.0; ///< from the contact [s]
    /// The first wave's own peak (dem::read_first_wave_peak on the moving average): below
    /// peak_block_force when a later wave (the strike on the base) is the larger.
    double first_wave_peak_block_force = 0.0; ///< [N]
    double first_wave_time_to_peak = 0.0;     ///< from the contact [s]
    double static_base_force = 0.0;           ///< F_t at the first step [N]
    double peak_base_force = 0.0;             ///< F_t peak of the 1 ms moving average [N]
    double time_to_peak_base = 0.0;           ///< from the contact [s]
    bool arrival_found = false;
    double arrival_time = 0.0;       ///< t_p: contact → F_t = static + 1 kN [s]
    double arrival_wave_speed = 0.0; ///< T / t_p [m/s]
    double max_penetration = 0.0;    ///< contact level − lowest block point [m]
    double final_velocity = 0.0;     ///< at the last sample, downward [m/s]
    /// The base force over static in the rings at the peak of F_t: the radii about the
    /// axis within which 50 % and 90 % of it act (linear within a ring). Static: the first
    /// sample's rings, before the contact; not found if the contact is in that sample.
    bool load_spread_found = false;
    double load_spread_radius_50 = 0.0; ///< [m]
    double load_spread_radius_90 = 0.0; ///< [m]
    /// The same rings' force over static [N] and its mean pressure over the ring's share
    /// of the base [Pa] (ring_area_in_square), ring 0 at the axis; empty if not found.
    std::vector<double> peak_ring_force;
    std::vector<double> peak_ring_pressure;
    double ring_width = 0.0;                  ///< Δr of the rings [m]
    double peak_base_force_over_static = 0.0; ///< peak_base_force − static_base_force [N]
    /// The wave reflected from the base back at the block (seed paper Sect. 5.2.2): a rise
    /// of F_f by 10 % of its peak after a trough (dem::read_second_wave, as in 2D).
    bool second_wave_found = false;
    double second_wave_time = 0.0;       ///< of the second F_f peak, from the contact [s]
    double second_wave_peak_force = 0.0; ///< the moving average there [N]
    /// The largest upward block speed after the deepest sample [m/s], 0 without rebound.
    double rebound_velocity = 0.0;
};
Scene3dReadout read_run(const Scene3dRun& run, const Scene3dDefinition& def);

/// The moving average of read_run (seed paper Sect. 2.3): the mean of the 2h + 1 interval
/// means around each sample, truncated at the ends.
std::vector<double> scene3d_moving_average(const std::vector<double>& x, int h);

} // namespace rockshed::lammps
