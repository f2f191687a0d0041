#include "rockshed/dem/packing_fields.hpp"

#include "rockshed/core/table_row.hpp"

namespace rockshed::dem {

namespace {

// A real field reached through a member (of PackingParams or of its material).
#define ROCKSHED_REAL(member)                                                                      \
    [](const PackingParams& p) { return static_cast<double>(p.member); },                          \
        [](PackingParams& p, double v) { p.member = v; }

std::vector<PackingField> make_table() {
    using K = PackingFieldKind;
    using T = PackingCaseTable;
    const core::Range positive = core::Range::positive(),
                      non_negative = core::Range::non_negative();
    return {
        {"width", K::Real, "m", positive, T::Packing, "width", false, "box width W",
         ROCKSHED_REAL(width)},
        {"thickness", K::Real, "m", positive, T::Packing, "thickness", false, "cushion thickness T",
         ROCKSHED_REAL(thickness)},
        {"d_min", K::Real, "m", positive, T::Particles, "d_min", false, "smallest disc diameter",
         ROCKSHED_REAL(d_min)},
        {"d_max", K::Real, "m", positive, T::Particles, "d_max", false,
         "largest disc diameter (>= d_min)", ROCKSHED_REAL(d_max)},
        {"density", K::Real, "kg/m^3", positive, T::Particles, "density", false, "grain density",
         ROCKSHED_REAL(density)},
        // The contact law: validated by validate(ContactMaterial), read from [dem.contact].
        {"normal_stiffness", K::Real, "N/m", std::nullopt, T::Contact, "", false, "",
         ROCKSHED_REAL(material.normal_stiffness)},
        {"shear_stiffness", K::Real, "N/m", std::nullopt, T::Contact, "", false, "",
         ROCKSHED_REAL(material.shear_stiffness)},
        {"normal_damping_ratio", K::Real, "", std::nullopt, T::Contact, "", false, "",
         ROCKSHED_REAL(material.normal_damping_ratio)},
        {"shear_damping_ratio", K::Real, "", std::nullopt, T::Contact, "", false, "",
         ROCKSHED_REAL(material.shear_damping_ratio)},
        {"friction_coefficient", K::Real, "", std::nullopt, T::Contact, "", false, "",
         ROCKSHED_REAL(material.friction_coefficient)},
        {"no_tension", K::NoTension, "", std::nullopt, T::Contact, "", false, "", nullptr, nullptr},
        {"deposition_friction_coefficient", K::Real, "", non_negative, T::Packing,
         "deposition_friction_angle", true, "friction during deposition (densifies the packing)",
         ROCKSHED_REAL(deposition_friction_coefficient)},
        {"boundary_disc_diameter", K::Real, "m", positive, T::Packing, "boundary_disc_diameter",
         false, "discs of the base and the walls", ROCKSHED_REAL(boundary_disc_diameter)},
        {"time_step", K::Real, "s", positive, T::Packing, "time_step", false,
         "time step of the packing", ROCKSHED_REAL(time_step)},
        {"target_void_ratio", K::Real, "", core::Range::open(0.0, 10.0), T::Packing,
         "target_void_ratio", false, "void ratio the deposition friction is calibrated to",
         ROCKSHED_REAL(target_void_ratio)},
        {"calibrate_deposition_friction", K::Flag, "", std::nullopt, T::Packing,
         "calibrate_deposition_friction", false, "search the friction for target_void_ratio",
         [](const PackingParams& p) { return p.calibrate_deposition_friction ? 1.0 : 0.0; },
         [](PackingParams& p, double v) { p.calibrate_deposition_friction = v != 0.0; }},
        {"void_ratio_tolerance", K::Real, "", positive, T::Packing, "void_ratio_tolerance", false,
         "tolerance of that search", ROCKSHED_REAL(void_ratio_tolerance)},
        {"max_calibration_runs", K::Count, "", core::Range::closed(1.0, 50.0), T::Packing,
         "max_calibration_runs", false, "packings the search may make",
         [](const PackingParams& p) { return static_cast<double>(p.max_calibration_runs); },
         [](PackingParams& p, double v) { p.max_calibration_runs = static_cast<int>(v); }},
        {"fill_factor", K::Real, "", core::Range::closed(1.0, 3.0), T::Packing, "fill_factor",
         false, "grains generated per grain that fits", ROCKSHED_REAL(fill_factor)},
        {"rest_speed", K::Real, "m/s", positive, T::Packing, "rest_speed", false,
         "at rest below this speed", ROCKSHED_REAL(rest_speed)},
        {"deposition_rest_speed", K::Real, "m/s", positive, T::Packing, "deposition_rest_speed",
         false, "deposition over below this speed", ROCKSHED_REAL(deposition_rest_speed)},
        {"max_deposition_time", K::Real, "s", positive, T::Packing, "max_deposition_time", false,
         "deposition time cap", ROCKSHED_REAL(max_deposition_time)},
        {"max_settle_time", K::Real, "s", positive, T::Packing, "max_settle_time", false,
         "settling time cap", ROCKSHED_REAL(max_settle_time)},
        {"interior_margin", K::Real, "m", non_negative, T::Packing, "interior_margin", false,
         "margin of the window the void ratio is measured in", ROCKSHED_REAL(interior_margin)},
        {"seed", K::Seed, "", std::nullopt, T::None, "", false, "", nullptr, nullptr},
    };
}

#undef ROCKSHED_REAL

} // namespace

const std::vector<PackingField>& packing_field_table() {
    static const std::vector<PackingField> table = make_table();
    return table;
}

const PackingField* find_packing_field(std::string_view name) {
    return core::find_row(packing_field_table(), &PackingField::name, name);
}

} // namespace rockshed::dem
