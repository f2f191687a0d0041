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
#include "rockshed/core/finite_cushion.hpp"
#include "rockshed/core/geometry.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/core/transmitted_force.hpp"

#include <cstddef>
#include <optional>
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

/// Whether a block of this shape can take its size from its mass and rock density
/// ([block] size_from_mass): the hemisphere (the sphere, 2D the circular cylinder, of the
/// block's volume) and the flat base (the face of the cube, 2D the square prism, of that
/// volume). Not the cone (a tip, not a block: its D says nothing of the block above it;
/// posture = "envelope" gives a cube's corner), the cap (D, R and h are three lengths of
/// the lower surface, none follows from the volume alone) nor a profile (its outline is
/// given point by point).
bool sizes_from_mass(ShapeKind kind);

/// `shape` with the diameter of a block of `mass` [kg; 2D kg/m] and `rock_density`
/// [kg/m³], V = M/ρ_r [m³; 2D m²/m]: hemisphere D = (6V/π)^(1/3) (2D √(4V/π)), flat
/// D = 2 V^(1/3)/√π (2D √V); its other keys (edge_radius) kept. Throws ParameterError
/// ("size_from_mass") for a shape that does not size from its mass, ("mass",
/// "rock_density") unless both are > 0.
ShapeParameters shape_from_mass(ShapeParameters shape, double mass, double rock_density,
                                Dimension dim);

/// One posture of a natural block on the case's cushion: the first wave on its
/// equivalent shape, the load on the slab and the finite cushion.
struct PostureOutcome {
    Posture posture = Posture::Sphere;
    ShapeParameters shape;                  ///< the equivalent shape (posture_shape)
    ImpactSummary first_wave;               ///< F_f [N] and the rest of the first wave
    std::optional<TransmissionResult> slab; ///< F_t [N], when the model gives T > 0
    /// The finite cushion on this posture (F_t [N], regime), when T > 0 and the envelope
    /// was asked to run it.
    std::optional<FiniteCushionResult> finite;
    /// The block reaches the slab: no F_t is a result (TransmissionResult::valid false).
    bool reaches_slab() const { return slab && !slab->valid; }
};

/// What chose the governing posture: the model whose load on the slab the design takes
/// (docs/model.md, "Block postures").
enum class PostureRule {
    FiniteCushion,    ///< T given and the finite cushion run: its largest F_t
    TransmittedForce, ///< T given, no finite cushion: the transmitted-force model's largest F_t
    FirstWave,        ///< no T: the largest first-wave peak F_f
};

/// "the largest F_t of the finite cushion" and the like: the rule as a report names it.
std::string_view posture_rule_name(PostureRule rule);

/// Every posture of posture_table(), in its order, and the one that governs.
struct PostureEnvelope {
    std::vector<PostureOutcome> postures;
    std::size_t governing = 0;                 ///< index into postures
    PostureRule rule = PostureRule::FirstWave; ///< what chose `governing`
    const PostureOutcome& governing_posture() const { return postures.at(governing); }
};

/// The postures of a block of `model.mass` [kg] and `rock_density` [kg/m³] on the cushion
/// of `model` (its block profile is replaced by each posture's), each run with `solver`
/// (summary only) and the load on the slab with `settings` (summary only); with `finite`
/// and T > 0, the finite cushion too (with those settings, the waveform not kept). The
/// governing posture is the design's, by the model whose load on the slab the design
/// takes (`rule`): with the finite cushion run, its largest F_t, a posture in its
/// reaches_slab regime before any other (its F_t is a bound, not a prediction); else with
/// T, the transmitted-force model's largest F_t, a posture whose block reaches the slab
/// before any that stays off it (its load is not bounded by that model); without T, the
/// largest first-wave peak F_f. Ties: the first in the table. The worst posture is named
/// only when every posture has its numbers: every posture is run, and if a model refuses
/// any (its equivalent shape past the size bound, its first wave, its load on the slab or
/// its finite cushion) the envelope throws
/// one error naming each refused posture, its model and why ("posture corner (cone, D =
/// 2.07 m): the transmitted-force model: ..."), of the first refusal's kind
/// (ParameterError with its key, or ComputationError); none is dropped.
PostureEnvelope evaluate_envelope(const ImpactModel& model, double rock_density,
                                  const SolverSettings& solver, TransmissionSettings settings = {},
                                  std::optional<FiniteCushionSettings> finite = std::nullopt);

} // namespace rockshed::core
