#include "rockshed/dem/time_step.hpp"

#include "message_text.hpp"
#include "rockshed/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace rockshed::dem {

using detail::num;

ContactMass contact_mass(double mass, double inertia, double centre_distance, double rim_distance) {
    if (!(mass > 0.0) || !(inertia > 0.0) || !std::isfinite(mass) || !std::isfinite(inertia))
        throw ParameterError(
            "mass", "a body needs a mass and an inertia > 0, got m = " + num(mass) + " kg");
    ContactMass c;
    c.normal = 1.0 / (1.0 / mass + centre_distance * centre_distance / inertia);
    c.shear = 1.0 / (1.0 / mass + rim_distance * rim_distance / inertia);
    return c;
}

ContactMass contact_mass(const BodyDef& body) {
    const MassProperties p = mass_properties(body.discs, body.density);
    double rho = 0.0, rim = 0.0;
    for (const DiscDef& d : body.discs) {
        const double l = std::hypot(d.x - p.cx, d.y - p.cy);
        rho = std::max(rho, l);
        rim = std::max(rim, l + d.radius);
    }
    return contact_mass(p.mass, p.inertia, rho, rim);
}

double critical_time_step(const ContactMaterial& m, const ContactMass& body) {
    validate(m);
    if (!(body.normal > 0.0) || !(body.shear > 0.0))
        throw ParameterError("mass", "the contact masses must be > 0 kg");
    // Two such bodies in contact: m_eff = m/2.
    const double omega2 =
        std::max(m.normal_stiffness / (0.5 * body.normal), m.shear_stiffness / (0.5 * body.shear));
    const double h = std::max(m.normal_damping_ratio, m.shear_damping_ratio);
    // Central difference with damping ratio ξ: Δt_crit = (2/ω)(√(1+ξ²) − ξ)
    // (Belytschko, Liu & Moran 2000, Sect. 6.2: stability of the central difference
    // method with damping).
    return 2.0 / std::sqrt(omega2) * (std::sqrt(1.0 + h * h) - h);
}

double stable_time_step(const ContactMaterial& m, const ContactMass& body, double safety) {
    if (!(safety > 0.0 && safety <= 1.0))
        throw ParameterError("time_step_safety", "must be in (0, 1], got " + num(safety));
    return safety * critical_time_step(m, body);
}

ContactCoefficients pair_coefficients(const ContactMaterial& m, double body_mass) {
    if (!(body_mass > 0.0) || !std::isfinite(body_mass))
        throw ParameterError("mass", "a body mass must be > 0 kg");
    return make_coefficients(m, effective_mass(1.0 / body_mass, 1.0 / body_mass));
}

} // namespace rockshed::dem
