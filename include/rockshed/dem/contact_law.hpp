#pragma once
// The contact law of the embedded DEM: linear spring–dashpot with a Coulomb slider
// (Cundall & Strack 1979, "A discrete numerical model for granular assemblies",
// Géotechnique 29(1):47–65; seed paper Sect. 2.1, Fig. 2a–b).
//
// A pure function of (coefficients, kinematics, history&): it knows nothing of discs,
// bodies or indices. The world's step computes the geometry (overlap, normal) and the
// relative velocities, calls the law, and applies the forces.
//
// Sign conventions (2D): n is the unit normal from disc i to disc j, t = ẑ × n =
// (−n_y, n_x). The law returns the force magnitudes acting on disc i:
//   F_i = −F_n n + F_s t,   F_j = −F_i.
// F_n >= 0 is compressive (pushes the discs apart).
#include <algorithm>
#include <cmath>
#include <string>

namespace rockshed::dem {

/// How the no-tension divider of Fig. 2a acts (a choice the paper leaves open; see
/// docs/dem.md "No tension").
enum class NoTension {
    TotalForce, ///< spring + dashpot clamped at >= 0 (divider in series with both)
    SpringOnly, ///< only the spring is clamped (contact exists while overlap > 0);
                ///< the normal dashpot may pull while the discs separate
};

/// The contact material: what the user gives (seed paper Table 1 defaults).
struct ContactMaterial {
    double normal_stiffness = 2.0e7;   ///< k_n [N/m] (seed paper Table 1)
    double shear_stiffness = 5.0e6;    ///< k_s [N/m] (seed paper Table 1)
    double normal_damping_ratio = 1.0; ///< h_n [-], c_n = 2 h_n √(m_eff k_n) (Table 1)
    double shear_damping_ratio = 1.0;  ///< h_s [-], c_s = 2 h_s √(m_eff k_s) (Table 1)
    double friction_coefficient = 0.46630765815499858; ///< μ = tan 25° [-] (Table 1, Sect. 2.4)
    NoTension no_tension = NoTension::TotalForce;      ///< see docs/dem.md
};

/// Throws rockshed::ParameterError (key = the field name) if a field is not physical.
void validate(const ContactMaterial& material);

/// Run constants of one contact: the material with the dashpots made dimensional for
/// the pair's effective mass. Computed once when a pair enters the neighbour list.
struct ContactCoefficients {
    double kn = 0.0;         ///< normal stiffness [N/m]
    double ks = 0.0;         ///< shear stiffness [N/m]
    double cn = 0.0;         ///< normal dashpot [N·s/m]
    double cs = 0.0;         ///< shear dashpot [N·s/m]
    double mu = 0.0;         ///< Coulomb friction coefficient [-]
    bool clamp_total = true; ///< NoTension::TotalForce
};

/// Effective mass of a pair, m_eff = m_i m_j / (m_i + m_j); an immovable body enters
/// with inverse mass 0 (infinite mass), so m_eff is the other body's mass.
/// Both inverse masses 0 gives 0 (two immovable bodies never interact).
inline double effective_mass(double inv_mass_i, double inv_mass_j) {
    const double s = inv_mass_i + inv_mass_j;
    return s > 0.0 ? 1.0 / s : 0.0;
}

/// c = 2 h √(m_eff k): h = 1 is critical damping of the pair's normal (or shear)
/// oscillator (seed paper Table 1 note; Cundall & Strack 1979).
inline double dashpot_coefficient(double damping_ratio, double effective_mass_kg,
                                  double stiffness) {
    return 2.0 * damping_ratio * std::sqrt(effective_mass_kg * stiffness);
}

/// The coefficients of a pair of effective mass m_eff [kg] (0: the material's constants
/// with no dashpots).
inline ContactCoefficients make_coefficients(const ContactMaterial& m, double effective_mass_kg) {
    ContactCoefficients c;
    c.kn = m.normal_stiffness;
    c.ks = m.shear_stiffness;
    c.cn = dashpot_coefficient(m.normal_damping_ratio, effective_mass_kg, m.normal_stiffness);
    c.cs = dashpot_coefficient(m.shear_damping_ratio, effective_mass_kg, m.shear_stiffness);
    c.mu = m.friction_coefficient;
    c.clamp_total = m.no_tension == NoTension::TotalForce;
    return c;
}

/// Per-contact inputs at this step.
struct ContactKinematics {
    double overlap = 0.0;           ///< δ = r_i + r_j − |x_j − x_i| > 0 [m]
    double approach_velocity = 0.0; ///< dδ/dt = −(v_j − v_i)·n at the contact [m/s]
    double slip_velocity = 0.0;     ///< (v_j − v_i)·t at the contact point [m/s]
    double time_step = 0.0;         ///< Δt [s]
};

/// What a contact remembers between steps.
struct ContactHistory {
    /// Elastic shear force of the incremental tangential spring [N], as a component
    /// along the current t. In 2D the stored vector F_s t rotated by the rotation of
    /// the normal is F_s t_new, so keeping the component *is* the rotation of the
    /// spring into the current contact frame (Cundall & Strack 1979, force–displacement
    /// law: the shear force is incremental and follows the rotating contact).
    double shear_spring_force = 0.0;
};

/// Forces on disc i, and whether the slider is active.
struct ContactForce {
    double normal = 0.0;  ///< F_n >= 0 (TotalForce) [N], compressive
    double shear = 0.0;   ///< F_s along t [N]
    bool sliding = false; ///< Coulomb slider active this step
};

/// One step of the linear contact. `history` is updated in place.
inline ContactForce linear_spring_dashpot(const ContactCoefficients& c, const ContactKinematics& k,
                                          ContactHistory& history) {
    ContactForce f;
    // Normal: linear spring + dashpot, F_n = k_n δ + c_n dδ/dt (C&S 1979 force–displacement law;
    // seed paper Fig. 2a).
    const double spring_n = c.kn * k.overlap;
    const double total_n = spring_n + c.cn * k.approach_velocity;
    // No-tension divider (seed paper Fig. 2a): the contact never pulls.
    f.normal = c.clamp_total ? std::max(total_n, 0.0) : total_n;
    const double coulomb_normal = std::max(f.normal, 0.0);

    // Shear: incremental spring, ΔF_s = k_s Δu_s with Δu_s = v_slip Δt (C&S 1979 force–displacement
    // law; seed paper Fig. 2b).
    double spring_s = history.shear_spring_force + c.ks * k.slip_velocity * k.time_step;
    const double cap = c.mu * coulomb_normal; // Coulomb slider: |F_s| <= μ F_n (C&S 1979 slip
                                              // condition; seed paper Fig. 2b)
    if (std::abs(spring_s) > cap) {
        // Sliding: the stored spring is rescaled to the cap (not just the returned
        // force), so the history stays consistent with the slider: once sliding
        // stops, the spring unloads from μ F_n, not from a fictitious larger force.
        spring_s = std::copysign(cap, spring_s);
        f.sliding = true;
        f.shear = spring_s; // no shear dashpot while sliding: the slider dissipates (C&S 1979)
    } else {
        f.shear = spring_s + c.cs * k.slip_velocity;
    }
    history.shear_spring_force = spring_s;
    return f;
}

} // namespace rockshed::dem
