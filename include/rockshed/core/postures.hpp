#pragma once
// The postures of a natural block: a block of given mass and rock density, of unknown
// shape, landing on a rounded side, a flat face or a corner. Each posture is an
// equivalent shape of the model's shape table (docs/model.md, "Block postures"), all
// derived from the cube of the block's volume V = M / ρ_r, edge a = V^(1/3):
//
//   sphere     "hemisphere", D = (6 V / π)^(1/3)            the sphere of volume V
//   flat-face  "flat",       D = 2 a / √π                    the disc of the cube face's area a²
//   corner     "cone",       apex = 2 atan √(3√3 / (2π)) = 84.57°, D = a √(3√3 / π)
//              the cube's vertex along its body diagonal: the section at depth h is an
//              equilateral triangle of area (3√3/2) h², which the cone matches; D is the
//              disc of the cube's largest diagonal section, the hexagon of area (3√3/4) a².
//
// Axisymmetric (3D) only: a 2D block has no corner. Pure; bad inputs throw ParameterError.
#include "rockshed/core/geometry.hpp"

#include <string_view>
#include <vector>

namespace rockshed::core {

enum class Posture { Sphere, FlatFace, Corner };

struct PostureEntry {
    Posture kind;
    std::string_view keyword;     ///< "sphere" | "flat-face" | "corner"
    std::string_view name;        ///< human name
    std::string_view equivalence; ///< how the equivalent shape is made, for the report
};

/// The one table of postures (the envelope evaluates each, in this order).
const std::vector<PostureEntry>& posture_table();
const PostureEntry& posture_entry(Posture kind);

/// Full apex angle of the cone equivalent to a cube's corner [rad]: 2 atan √(3√3/(2π)).
double cube_corner_apex_angle();

/// The equivalent shape of a block of `mass` [kg] and `rock_density` [kg/m³] landing in
/// `posture`. Throws ParameterError ("mass", "rock_density") unless both are > 0.
ShapeParameters posture_shape(Posture posture, double mass, double rock_density);

} // namespace rockshed::core
