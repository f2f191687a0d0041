#pragma once
// The DEM world: rigid bodies of discs, a Verlet neighbour list built from a cell
// list, the contact law, and an explicit integrator. `step()` reads as named, timed
// stages:
//
//   integrate_positions  half kick v += a Δt/2, drift x += v Δt (bodies), disc positions;
//                        stops on a non-finite position or a runaway step (a body moving
//                        more than max_step_displacement_ratio × r_min in one step)
//   find_pairs           rebuild the neighbour list if a disc moved more than skin/2
//   evaluate_contacts    geometry → kinematics → contact law → forces on bodies, and the
//                        overlap statistics (the hard case)
//   integrate_velocities second half kick v += a Δt/2 with the new forces
//   check                the optional kinetic-energy cap
//
// The integrator is velocity Verlet (kick–drift–kick), i.e. the centred-difference
// scheme of Cundall & Strack (1979) with velocities also kept at full steps. With
// forces F_n at x_n: v_{n+½} = v_n + Δt F_n/(2m); x_{n+1} = x_n + Δt v_{n+½};
// v_{n+1} = v_{n+½} + Δt F_{n+1}/(2m). The dashpots and the incremental shear spring
// use the mid-step velocity v_{n+½}, so the shear increment v_slip Δt is exactly the
// relative displacement of the contact points from x_n to x_{n+1}. Rotation is the
// same scheme on (θ, ω) with the torque; in 2D it needs no quaternion.
#include "rockshed/dem/body.hpp"
#include "rockshed/dem/cell_list.hpp"
#include "rockshed/dem/contact_law.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rockshed::dem {

struct WorldSettings {
    double time_step = 2.0e-5;   ///< Δt [s] (seed paper Sect. 2.4)
    double gravity_x = 0.0;      ///< [m/s²]
    double gravity_y = -9.80665; ///< [m/s²] (standard gravity, downwards)
    ContactMaterial material;    ///< contact law parameters (seed paper Table 1)
    /// Fraction of the single-contact stability limit allowed [-], in (0, 1]: a body
    /// with several contacts is stiffer than one spring (docs/dem.md "Time step").
    double time_step_safety = 0.5;
    /// Verlet skin [m]: pairs closer than r_i + r_j + skin are listed; the list is
    /// rebuilt when a disc has moved more than skin/2 since the last build. 0 = auto
    /// (0.5 × the smallest disc radius: 5 mm for Table 1, a rebuild every ~5 steps at
    /// 28 m/s; the skin changes the speed, never the results).
    double verlet_skin = 0.0;
    /// Overlap / smaller radius above which a contact counts as an overlap warning [-]
    /// (docs/dem.md "Geometry and the hard case").
    double overlap_warning_ratio = 0.5;
    /// A free body moving more than this fraction of the smallest disc radius in one
    /// step stops the run as unstable (runaway motion) [-].
    double max_step_displacement_ratio = 0.5;
    /// Optional cap on the total kinetic energy [J]; exceeding it stops the run. 0 = off.
    double max_kinetic_energy = 0.0;
};

/// Throws ParameterError (key = field name) for non-physical settings.
void validate(const WorldSettings& settings);

/// The stages of World::step, in the order they run; each is timed into StepProfile.
enum class StepStage : unsigned char {
    IntegratePositions,  ///< half kick, drift, disc positions, runaway check
    FindPairs,           ///< Verlet list rebuild when a disc moved more than skin/2
    EvaluateContacts,    ///< geometry → kinematics → contact law → body sums
    IntegrateVelocities, ///< second half kick
    Check,               ///< the optional kinetic-energy cap
};

/// Wall-clock seconds spent in each stage, accumulated over steps.
struct StepProfile {
    static constexpr int stage_count = 5;
    /// Every stage, in step order (for tables of the profile).
    static constexpr std::array<StepStage, stage_count> stages{
        StepStage::IntegratePositions, StepStage::FindPairs, StepStage::EvaluateContacts,
        StepStage::IntegrateVelocities, StepStage::Check};
    /// Names in StepStage order, as the benchmark and `dem bench` print them.
    static constexpr std::array<const char*, stage_count> stage_names{
        "integrate_positions", "find_pairs", "evaluate_contacts", "integrate_velocities", "check"};
    std::array<double, stage_count> seconds{}; ///< [s] per stage, in StepStage order
    long long steps = 0;                       ///< steps profiled
    long long neighbour_rebuilds = 0;          ///< Verlet list rebuilds
    long long contact_evaluations = 0;         ///< Σ over steps of contacts in touch

    double& operator[](StepStage s) { return seconds[static_cast<std::size_t>(s)]; }
    double operator[](StepStage s) const { return seconds[static_cast<std::size_t>(s)]; }
    static const char* name(StepStage s) { return stage_names[static_cast<std::size_t>(s)]; }
    double total() const;
};

/// Running statistics of the run (the hard case is reported from here).
struct WorldStats {
    double max_overlap_ratio = 0.0;           ///< largest δ / min(r_i, r_j) seen [-]
    double max_overlap_ratio_time = 0.0;      ///< when [s]
    double last_step_max_overlap_ratio = 0.0; ///< largest δ / min(r_i, r_j) this step [-]
    long long overlap_warnings = 0;           ///< contact-steps above overlap_warning_ratio
    long long crossed_centres = 0;            ///< contact-steps whose centres had crossed
    std::size_t contacts = 0;                 ///< contacts in touch at the last step
};

/// One contact, as the visitor sees it (forces from the last evaluated step).
struct ContactView {
    std::uint32_t disc_i = 0, disc_j = 0; ///< disc indices
    std::uint32_t body_i = 0, body_j = 0; ///< body indices
    double nx = 0.0, ny = 0.0;            ///< unit normal from i to j [-]
    double point_x = 0.0, point_y = 0.0;  ///< contact point [m]
    double overlap = 0.0;                 ///< δ [m]
    double normal_force = 0.0;            ///< F_n [N], >= 0 compressive
    double shear_force = 0.0;             ///< F_s along t = (−n_y, n_x) [N]
    bool sliding = false;                 ///< Coulomb slider active
    /// Force on disc i: F = −F_n n + F_s t [N]; the force on disc j is −F.
    double force_x() const { return -normal_force * nx - shear_force * ny; }
    double force_y() const { return -normal_force * ny + shear_force * nx; }
};

/// One body's kinematic state, as a value (the world keeps it as arrays).
struct BodyState {
    double x = 0.0, y = 0.0, angle = 0.0;   ///< centre of mass [m], rotation [rad]
    double vx = 0.0, vy = 0.0, omega = 0.0; ///< [m/s], [rad/s]
};

class World {
  public:
    explicit World(const WorldSettings& settings = {});

    /// Adds a rigid body; returns its index. Mass, centre and inertia from its discs.
    std::uint32_t add_body(const BodyDef& def);
    /// Removes the bodies flagged in `remove` (size body_count()); indices of the
    /// remaining bodies and discs are compacted in order. Contact history is kept.
    void remove_bodies(const std::vector<bool>& remove);

    /// One time step. Throws ComputationError on an unstable or non-finite state, and
    /// ParameterError if Δt is above the stability limit (checked at the first step
    /// after bodies were added or the settings changed).
    void step();
    void run(long long steps) {
        for (long long s = 0; s < steps; ++s)
            step();
    }

    // --- settings ---------------------------------------------------------------
    const WorldSettings& settings() const { return settings_; }
    /// Changes the friction coefficient of every contact (packing deposition).
    void set_friction_coefficient(double mu);
    void set_gravity(double gx, double gy);
    /// Stability limit of Δt for the current bodies and material [s]: safety × the
    /// critical time step of the stiffest free body (time_step.hpp, docs/dem.md
    /// "Time step"). +inf without free bodies.
    double stable_time_step() const;
    /// The same without the safety factor [s].
    double critical_time_step() const;

    // --- bodies -----------------------------------------------------------------
    std::size_t body_count() const { return bodies_.mass.size(); }
    std::size_t disc_count() const { return discs_.x.size(); }
    BodyState body_state(std::uint32_t b) const;
    void set_body_velocity(std::uint32_t b, double vx, double vy, double omega);
    Motion body_motion(std::uint32_t b) const { return bodies_.motion[b]; }
    BoundaryRole body_role(std::uint32_t b) const { return bodies_.role[b]; }
    double body_mass(std::uint32_t b) const { return bodies_.mass[b]; }
    /// Sum of the contact forces on body b at the last step [N] and their torque about
    /// its centre [N·m] (gravity excluded).
    double body_contact_force_x(std::uint32_t b) const { return bodies_.force_x[b]; }
    double body_contact_force_y(std::uint32_t b) const { return bodies_.force_y[b]; }
    double body_contact_torque(std::uint32_t b) const { return bodies_.torque[b]; }
    std::uint32_t body_first_disc(std::uint32_t b) const { return bodies_.first_disc[b]; }
    std::uint32_t body_disc_count(std::uint32_t b) const {
        return bodies_.first_disc[b + 1] - bodies_.first_disc[b];
    }
    /// Body b as a definition: its discs at their current positions, its motion, role
    /// and velocity (`density` is the caller's: the world keeps masses, not densities).
    BodyDef body_def(std::uint32_t b, double density) const;

    // --- discs ------------------------------------------------------------------
    double disc_x(std::uint32_t d) const { return discs_.x[d]; }
    double disc_y(std::uint32_t d) const { return discs_.y[d]; }
    double disc_radius(std::uint32_t d) const { return discs_.r[d]; }
    std::uint32_t disc_body(std::uint32_t d) const { return discs_.body[d]; }

    // --- contacts ---------------------------------------------------------------
    /// Visits every contact in touch at the last step, in a fixed order.
    template <class F> void for_each_contact(F&& f) const {
        for (std::size_t k = 0; k < pairs_.size(); ++k)
            if (pairs_[k].touch)
                f(contact_view(k));
    }
    /// Pairs in the Verlet neighbour list (touching or within the skin).
    std::size_t neighbour_pair_count() const { return pairs_.size(); }
    /// Shear spring history of the contact between discs i < j (0 if none) [N].
    double shear_history(std::uint32_t disc_i, std::uint32_t disc_j) const;
    /// Restores a contact's history (normal and shear spring) for load/save.
    void set_contact_history(std::uint32_t disc_i, std::uint32_t disc_j, double nx, double ny,
                             double shear_spring_force);

    // --- energies and state -----------------------------------------------------
    double time() const { return time_; }
    long long step_count() const { return steps_; }
    double kinetic_energy() const;       ///< Σ ½ m v² + ½ I ω² of free bodies [J]
    double gravitational_energy() const; ///< Σ −m g·x of free bodies [J]
    double elastic_energy() const;       ///< Σ ½ F_n,spring²/k_n + ½ F_s²/k_s [J]
    /// FNV-1a hash of the bit patterns of all body states and contact shear springs
    /// (determinism checks; independent of the neighbour list's skin).
    std::uint64_t state_hash() const;

    const StepProfile& profile() const { return profile_; }
    void reset_profile() { profile_ = {}; }
    const WorldStats& stats() const { return stats_; }
    void reset_stats() { stats_ = {}; }

  private:
    void ensure_ready();
    void prepare_pairs();
    void integrate_positions();
    [[noreturn]] void throw_runaway() const;
    void update_disc_positions();
    bool needs_rebuild() const;
    void rebuild_pairs();
    void evaluate_contacts(double shear_time_step);
    struct Pair;
    static void forget_contact(Pair& p);
    void integrate_velocities();
    void check_state();
    ContactView contact_view(std::size_t k) const;
    std::size_t find_pair(std::uint32_t i, std::uint32_t j) const;

    WorldSettings settings_;
    double time_ = 0.0;
    long long steps_ = 0;
    bool ready_ = false;          // Δt checked, pairs and forces valid
    bool pairs_built_ = false;    // neighbour list matches the bodies
    double max_step_disp2_ = 0.0; // largest squared disc displacement this step [m²]
    double max_ref_disp2_ = 0.0;  // largest squared displacement since the last build [m²]
    double min_radius_ = 0.0;
    double max_radius_ = 0.0;
    double skin_ = 0.0;

    // The bodies as a structure of arrays: the integration loops stream through a few
    // arrays of all bodies. Every array is listed once, in for_each_array, which is
    // what removing bodies (and any future whole-array operation) walks.
    struct BodyArrays {
        std::vector<double> x, y, angle;   // centre of mass [m], rotation [rad]
        std::vector<double> vx, vy, omega; // [m/s], [rad/s]
        std::vector<double> rot_c, rot_s;  // cos, sin of angle, advanced incrementally
        std::vector<double> mass, inertia, inv_mass, inv_inertia; // inverse 0: immovable
        std::vector<double> force_x, force_y, torque;             // contact sums of the last step
        std::vector<Motion> motion;
        std::vector<BoundaryRole> role;
        std::vector<std::uint32_t> first_disc{0}; // discs of b: [first_disc[b], first_disc[b+1])

        template <class F> void for_each_array(F&& f) {
            f(x), f(y), f(angle), f(vx), f(vy), f(omega), f(rot_c), f(rot_s);
            f(mass), f(inertia), f(inv_mass), f(inv_inertia), f(force_x), f(force_y), f(torque);
            f(motion), f(role); // first_disc: one longer, rebuilt by remove_bodies
        }
    };
    // The discs of all bodies, in body order (the discs of body b are contiguous).
    struct DiscArrays {
        std::vector<double> x, y, r;          // world position [m], radius [m]
        std::vector<double> local_x, local_y; // offset from the body centre at angle 0 [m]
        std::vector<double> ref_x, ref_y;     // positions at the last neighbour build [m]
        std::vector<std::uint32_t> body;

        template <class F> void for_each_array(F&& f) {
            f(x), f(y), f(r), f(local_x), f(local_y), f(ref_x), f(ref_y), f(body);
        }
    };
    BodyArrays bodies_;
    DiscArrays discs_;

    // Neighbour pairs (sorted by (i, j)), with per-contact history and last forces.
    // One record per listed pair (a cache line or so: the contact loop touches all of
    // it), sorted by (i, j); the scratch list is reused by rebuilds (no allocation).
    struct Pair {
        std::uint32_t i = 0, j = 0; // disc indices, i < j
        double cn = 0.0, cs = 0.0;  // dashpots for the pair's m_eff [N·s/m]
        double shear = 0.0;         // shear spring history [N]
        double nx = 0.0, ny = 0.0;  // last normal (0, 0: not touching)
        double normal_force = 0.0, shear_force = 0.0, overlap = 0.0; // last step
        std::uint8_t touch = 0, sliding = 0;
    };
    std::vector<Pair> pairs_, new_pairs_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> candidates_; // rebuild scratch
    std::vector<std::uint32_t> group_start_, group_fill_;             // rebuild scratch
    CellList cells_;

    StepProfile profile_;
    WorldStats stats_;
};

} // namespace rockshed::dem
