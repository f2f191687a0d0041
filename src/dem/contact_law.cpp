// The contact material's checks and its coefficients for a pair (contact_law.hpp).
#include "rockshed/dem/contact_law.hpp"

#include "message_text.hpp"

#include <cmath>

namespace rockshed::dem {

namespace {

using detail::num;

void require(bool ok, const char* key, const std::string& what) {
    detail::require_field(ok, key, what);
}

} // namespace

void validate(const ContactMaterial& m) {
    require(std::isfinite(m.normal_stiffness) && m.normal_stiffness > 0.0, "normal_stiffness",
            "must be > 0 N/m, got " + num(m.normal_stiffness));
    require(std::isfinite(m.shear_stiffness) && m.shear_stiffness >= 0.0, "shear_stiffness",
            "must be >= 0 N/m, got " + num(m.shear_stiffness));
    require(std::isfinite(m.normal_damping_ratio) && m.normal_damping_ratio >= 0.0,
            "normal_damping_ratio", "must be >= 0, got " + num(m.normal_damping_ratio));
    require(std::isfinite(m.shear_damping_ratio) && m.shear_damping_ratio >= 0.0,
            "shear_damping_ratio", "must be >= 0, got " + num(m.shear_damping_ratio));
    require(std::isfinite(m.friction_coefficient) && m.friction_coefficient >= 0.0,
            "friction_coefficient", "must be >= 0, got " + num(m.friction_coefficient));
}

} // namespace rockshed::dem
