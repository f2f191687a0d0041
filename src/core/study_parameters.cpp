#include "rockshed/core/study_parameters.hpp"

#include "rockshed/core/postures.hpp"
#include "rockshed/core/units.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rockshed::core {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double rad_per_deg = units::pi / 180.0;
} // namespace

bool StudyParameterEntry::contains(double x) const {
    if (!std::isfinite(x))
        return false;
    const bool above = lower_inclusive ? x >= lower : x > lower;
    const bool below = upper_inclusive ? x <= upper : x < upper;
    return above && below;
}

const std::vector<StudyParameterEntry>& study_parameter_table() {
    // Ranges are those the case reader enforces for the same keys.
    static const std::vector<StudyParameterEntry> table{
        {StudyParameter::Mass, "mass", "block", "block mass M", "kg", 1.0, 0.0, false, inf, false},
        {StudyParameter::Height, "height", "impact", "fall height H", "m", 1.0, 0.0, true, inf,
         false},
        {StudyParameter::Velocity, "velocity", "impact", "impact velocity v0", "m/s", 1.0, 0.0,
         true, inf, false},
        {StudyParameter::Density, "density", "cushion", "cushion density ρ", "kg/m³", 1.0, 0.0,
         false, inf, false},
        {StudyParameter::WaveSpeed, "wave_speed", "cushion", "stress-wave velocity Vσ", "m/s", 1.0,
         0.0, false, inf, false},
        {StudyParameter::Thickness, "thickness", "cushion", "cushion thickness T", "m", 1.0, 0.0,
         false, 100.0, true}, // a rock shed's cushion is metres: 100 m is no cushion on a roof
        {StudyParameter::Diameter, "diameter", "block", "block diameter (2D: width) D", "m", 1.0,
         0.0, false, inf, false},
        {StudyParameter::EdgeRadius, "edge_radius", "block", "edge rounding radius", "m", 1.0, 0.0,
         true, inf, false},
        {StudyParameter::CapRadius, "cap_radius", "block", "cap radius of curvature R", "m", 1.0,
         0.0, false, inf, false},
        {StudyParameter::CapHeight, "cap_height", "block", "cap height h", "m", 1.0, 0.0, false,
         inf, false},
        {StudyParameter::ApexAngle, "apex_angle", "block", "cone apex angle", "deg", rad_per_deg,
         0.0, false, 180.0, false},
    };
    return table;
}

const StudyParameterEntry& study_parameter_entry(StudyParameter kind) {
    for (const auto& e : study_parameter_table())
        if (e.kind == kind)
            return e;
    throw std::logic_error("parameter missing from study_parameter_table()");
}

bool applies_to(StudyParameter p, ShapeKind shape) {
    const auto& entry = study_parameter_entry(p);
    if (entry.table != "block" || p == StudyParameter::Mass)
        return true;
    const auto& keys = shape_entry(shape).keys;
    return std::find(keys.begin(), keys.end(), entry.keyword) != keys.end();
}

namespace {

// The posture whose equivalent shape has this kind (posture_shape).
Posture posture_of(ShapeKind kind) {
    return kind == ShapeKind::Flat   ? Posture::FlatFace
           : kind == ShapeKind::Cone ? Posture::Corner
                                     : Posture::Sphere;
}

} // namespace

ImpactModel with_parameters(const ImpactModel& base, ShapeParameters& shape,
                            std::span<const ParameterValue> values, const BlockSizing& sizing) {
    ImpactModel m = base;
    bool reshaped = false;
    for (const auto& pv : values) {
        const double x = pv.value;
        switch (pv.parameter) {
        case StudyParameter::Mass:
            m.mass = x;
            break;
        // Free fall without air resistance, as the case reader: v0 = sqrt(2 g H).
        case StudyParameter::Height:
            m.impact_velocity = std::sqrt(2.0 * units::standard_gravity * x);
            break;
        case StudyParameter::Velocity:
            m.impact_velocity = x;
            break;
        case StudyParameter::Density:
            m.density = x;
            break;
        case StudyParameter::WaveSpeed:
            m.wave_speed = x;
            break;
        case StudyParameter::Thickness:
            m.thickness = x;
            break;
        case StudyParameter::Diameter:
            shape.diameter = x;
            reshaped = true;
            break;
        case StudyParameter::EdgeRadius:
            shape.edge_radius = x;
            reshaped = true;
            break;
        case StudyParameter::CapRadius:
            shape.cap_radius = x;
            reshaped = true;
            break;
        case StudyParameter::CapHeight:
            shape.cap_height = x;
            reshaped = true;
            break;
        case StudyParameter::ApexAngle:
            shape.apex_angle = x;
            reshaped = true;
            break;
        }
    }
    // The block's size from its (varied) mass, docs/studies.md.
    if (sizing.rule == BlockSizing::Rule::FromMass) {
        shape = shape_from_mass(shape, m.mass, sizing.rock_density, m.block.dimension);
        reshaped = true;
    } else if (sizing.rule == BlockSizing::Rule::Envelope) {
        shape = posture_shape(posture_of(shape.kind), m.mass, sizing.rock_density);
        reshaped = true;
    }
    if (reshaped)
        m.block.profile = make_profile(shape);
    m.validate();
    return m;
}

} // namespace rockshed::core
