#pragma once
// The inputs a parameter study may vary: one table, read by the [sweep] and
// [uncertainty] readers, the batch report and the Monte Carlo. Each parameter is a
// value of the case in SI (the apex angle in rad); the table gives the unit the case
// file uses and the physical range the value must stay in.
#include "rockshed/core/geometry.hpp"
#include "rockshed/core/impact_model.hpp"

#include <limits>
#include <span>
#include <string_view>
#include <vector>

namespace rockshed::core {

enum class StudyParameter {
    Mass,       ///< [block] mass M [kg]
    Height,     ///< [impact] fall height H [m]; sets v0 = sqrt(2 g H)
    Velocity,   ///< [impact] velocity v0 [m/s]
    Density,    ///< [cushion] density ρ [kg/m³]
    WaveSpeed,  ///< [cushion] wave_speed Vσ [m/s]
    Thickness,  ///< [cushion] thickness T [m]
    Diameter,   ///< [block] diameter D [m] (every shape but "profile")
    EdgeRadius, ///< [block] edge_radius [m] (shape "flat")
    CapRadius,  ///< [block] cap_radius R [m] (shape "cap")
    CapHeight,  ///< [block] cap_height h [m] (shape "cap")
    ApexAngle,  ///< [block] apex_angle [rad] (shape "cone"; deg in the case file)
};

struct StudyParameterEntry {
    StudyParameter kind;
    std::string_view keyword;   ///< case-file key, e.g. "cap_radius"
    std::string_view table;     ///< case-file table it belongs to: "block" | "impact" | "cushion"
    std::string_view name;      ///< human name with symbol, e.g. "cap radius R"
    std::string_view case_unit; ///< unit in the case file, e.g. "m", "deg"
    double si_per_case_unit = 1.0; ///< SI value = case value × this (deg → rad)
    double lower = 0.0;            ///< physical range in case units
    bool lower_inclusive = false;
    double upper = std::numeric_limits<double>::infinity();
    bool upper_inclusive = false;

    bool contains(double case_value) const; ///< within the physical range
};

const std::vector<StudyParameterEntry>& study_parameter_table();
const StudyParameterEntry& study_parameter_entry(StudyParameter kind);
/// Whether the parameter exists for a block of this shape (shape_table() keys).
bool applies_to(StudyParameter p, ShapeKind shape);

/// One varied input, in SI.
struct ParameterValue {
    StudyParameter parameter = StudyParameter::Mass;
    double value = 0.0; ///< SI (kg, m, m/s, kg/m³, rad)
};

/// How the block's size follows its mass when a study varies the mass.
struct BlockSizing {
    enum class Rule {
        Fixed,    ///< the shape as given: a varied mass keeps D (a denser or lighter block)
        FromMass, ///< [block] size_from_mass: D from M and ρ_r (core::shape_from_mass)
        Envelope, ///< [block] posture = "envelope": every posture from M and ρ_r
    };
    Rule rule = Rule::Fixed;
    double rock_density = 0.0; ///< ρ_r [kg/m³] (FromMass, Envelope)
};

/// The model with `values` set (in order) on `base`; the block profile is rebuilt
/// from `shape` once if a shape parameter changed, or, by `sizing`, from the mass
/// (FromMass: core::shape_from_mass; Envelope: the same posture as `shape`, resized; the
/// caller evaluates the envelope). `shape` is updated in place, so a caller can report
/// the shape it ran. Throws ParameterError (naming the key) for a shape that cannot be
/// built or a model that does not validate.
ImpactModel with_parameters(const ImpactModel& base, ShapeParameters& shape,
                            std::span<const ParameterValue> values, const BlockSizing& sizing = {});

} // namespace rockshed::core
