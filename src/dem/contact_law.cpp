// The contact material's checks (contact_law.hpp).
#include "rockshed/dem/contact_law.hpp"

#include "message_text.hpp"

#include <cmath>

namespace rockshed::dem {

void validate(const ContactMaterial& m) {
    using detail::require_field;
    require_field(std::isfinite(m.normal_stiffness) && m.normal_stiffness > 0.0, "normal_stiffness",
                  "must be > 0 N/m, got ", m.normal_stiffness);
    require_field(std::isfinite(m.shear_stiffness) && m.shear_stiffness >= 0.0, "shear_stiffness",
                  "must be >= 0 N/m, got ", m.shear_stiffness);
    require_field(std::isfinite(m.normal_damping_ratio) && m.normal_damping_ratio >= 0.0,
                  "normal_damping_ratio", "must be >= 0, got ", m.normal_damping_ratio);
    require_field(std::isfinite(m.shear_damping_ratio) && m.shear_damping_ratio >= 0.0,
                  "shear_damping_ratio", "must be >= 0, got ", m.shear_damping_ratio);
    require_field(std::isfinite(m.friction_coefficient) && m.friction_coefficient >= 0.0,
                  "friction_coefficient", "must be >= 0, got ", m.friction_coefficient);
}

} // namespace rockshed::dem
