#pragma once
// The stability limit of the explicit scheme, derived in one place from the contact
// material and the body that makes the stiffest oscillator (docs/dem.md "Time step").
// The world checks its Δt with it; case readers and the calibration call it before any
// world exists.
#include "rockshed/dem/body.hpp"
#include "rockshed/dem/contact_law.hpp"

namespace rockshed::dem {

/// The masses a contact at a body's discs sees. The normal's line of action passes
/// through the disc centre, at distance ρ from the body centre; the shear acts at the
/// disc rim, ρ + r from it: 1/m_n = 1/m + ρ²/I, 1/m_t = 1/m + (ρ + r)²/I.
struct ContactMass {
    double normal = 0.0; ///< m_n [kg]
    double shear = 0.0;  ///< m_t [kg]
};

/// From the body's mass m [kg], inertia I [kg·m²], the largest distance of a disc
/// centre from its centre of mass ρ [m] and the largest distance of a disc rim [m].
ContactMass contact_mass(double mass, double inertia, double centre_distance, double rim_distance);
/// The same for a body definition (mass properties from its discs and density).
ContactMass contact_mass(const BodyDef& body);

/// Critical time step of a contact between two bodies of contact mass `body` [s]:
/// m_eff = m/2 for the pair, ω² = max(k_n/(m_n/2), k_s/(m_t/2)), and with the damping
/// ratio h = max(h_n, h_s) the central-difference limit Δt_crit = (2/ω)(√(1+h²) − h)
/// (Belytschko, Liu & Moran 2000, Nonlinear Finite Elements for Continua and
/// Structures, Sect. 6.2). Throws ParameterError for an invalid material or a
/// non-positive mass.
double critical_time_step(const ContactMaterial& material, const ContactMass& body);

/// The allowed time step [s]: safety × Δt_crit, safety in (0, 1] (a body with several
/// contacts is stiffer than one spring; docs/dem.md "Time step").
double stable_time_step(const ContactMaterial& material, const ContactMass& body, double safety);

/// The dashpots of a pair of two bodies of mass m each (m_eff = m/2), c = 2 h √(m_eff k)
/// (seed paper Table 1 note): the derived damping of the lightest pair of a cushion.
ContactCoefficients pair_coefficients(const ContactMaterial& material, double body_mass);

} // namespace rockshed::dem
