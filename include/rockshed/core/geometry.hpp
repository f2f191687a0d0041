#pragma once
// Block geometry for the analytical model (seed paper Sect. 5.1, Figs. 11–13).
//
// A block is an axial profile: its half-width (2D) or radius (3D) r as a function of
// the height z above its lowest point, made of straight segments, circular arcs and
// horizontal steps, with a vertical wall above the last point. At penetration S (m,
// initial cushion surface to the lowest point of the block) the cushion wets the part
// of the block with z <= S:
//   A(S)   true contact surface: the wetted block surface, vertical walls included
//   A'(S)  its horizontal projection: 2 r(S) per metre (2D), π r(S)² (3D)
//   θ(S)   contact angle: slope of the block surface to the horizontal at the contact
//          edge z = S (0 on a flat base, 90° on a vertical wall; Fig. 11)
//   Vd(S)  displaced area (2D, m² per metre) or volume (3D, m³): ∫₀^S A'(s) ds
// All are closed form on every segment kind, so they are exact for every shape.
#include "rockshed/core/units.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rockshed::core {

enum class Dimension {
    Plane2D,        ///< plane strain, per metre of depth (like the paper's DEM)
    Axisymmetric3D, ///< a body of revolution (like the real test weights)
};

/// What the cushion sees of the block at one penetration. SI units.
struct ContactGeometry {
    double contact_area = 0.0;         ///< A [m² (3D) or m²/m = m (2D)]
    double projected_area = 0.0;       ///< A' [m² (3D) or m (2D)]
    double contact_angle = 0.0;        ///< θ [rad], in [0, π/2]
    double displaced_volume = 0.0;     ///< Vd = ∫A' dS [m³ (3D) or m² (2D)]
    double projected_area_slope = 0.0; ///< dA'/dS [m (3D) or 1 (2D)], right derivative
};

/// A' and its slope dA'/dS at one penetration.
struct AreaSlope {
    double area = 0.0;  ///< A' [m² (3D) or m (2D)]
    double slope = 0.0; ///< dA'/dS [m (3D) or 1 (2D)]
};

/// One point of a user profile: radius (half-width in 2D) at a height above the
/// lowest point of the block.
/// The bounds of a block's outline (README "What happens on bad input"). Size: 100 m of
/// radius or height, past any rockfall block (the largest design blocks are a few metres)
/// and small enough that the integrator's steps resolve it. Points: 10 000, a profile of
/// them runs in about 0.2 s; the run's time grows with the count (100 000: ~10 s).
inline constexpr double max_block_extent = 100.0; // [m]
inline constexpr std::size_t max_profile_points = 10'000;

struct ProfilePoint {
    double radius = 0.0; ///< [m], >= 0
    double height = 0.0; ///< [m], >= 0, measured up from the lowest point
};

/// A segment of the profile between heights z_lo and z_hi.
struct ProfileSegment {
    enum class Kind { Line, Arc };
    Kind kind = Kind::Line;
    double z_lo = 0.0, z_hi = 0.0; ///< [m] height range of the segment
    double r_lo = 0.0, r_hi = 0.0; ///< [m] radius at z_lo and z_hi
    // Arc only: circle centre (r_c, z_c) and radius rho; the point at polar angle φ
    // (measured from the downward vertical) is (r_c + ρ sin φ, z_c − ρ cos φ), and the
    // surface slope there is θ = φ.
    double centre_r = 0.0, centre_z = 0.0, arc_radius = 0.0; ///< [m]
    double phi_lo = 0.0, phi_hi = 0.0;                       ///< [rad]
};

class BlockProfile {
  public:
    /// Flat base of width/diameter D, its edge rounded with radius r (0 <= r <= D/2):
    /// the contact grows along the rounding up to S = r (seed paper Sect. 5.2.1).
    static BlockProfile flat(double diameter, double edge_radius = 0.0);
    /// Cylinder of diameter D with a spherical-cap bottom of radius of curvature R and
    /// height h (seed paper Fig. 3, type 2: D = 1.0, R = 0.8, h = 0.175 m). The cap base
    /// radius sqrt(2Rh − h²) may not exceed D/2; a narrower cap leaves a flat shoulder.
    static BlockProfile capped_cylinder(double diameter, double cap_radius, double cap_height);
    /// A cylinder with a hemispherical bottom (cap of radius D/2 and height D/2).
    static BlockProfile hemisphere(double diameter);
    /// A cylinder with a conical bottom of full apex angle (rad, in (0, π)).
    static BlockProfile cone(double diameter, double apex_angle);
    /// A user profile: points with radius and height non-decreasing, the first at
    /// height 0; equal heights make a horizontal step. Exact between the points.
    static BlockProfile polyline(std::vector<ProfilePoint> points);

    /// A, A', θ, Vd and dA'/dS at penetration S >= 0 (the right limit at a step).
    ContactGeometry at(double penetration, Dimension dim) const;
    /// The same on segment `index` only, with S clamped to that segment's range: the
    /// integrator evaluates one smooth piece per step.
    ContactGeometry at_segment(double penetration, std::size_t index, Dimension dim) const;

    /// A' only (no trigonometry): the integrator's right-hand side.
    double projected_area_on_segment(double penetration, std::size_t index, Dimension dim) const {
        const double r = radius_on_segment(penetration, index);
        return dim == Dimension::Plane2D ? 2.0 * r : units::pi * r * r;
    }
    /// A' and dA'/dS only (no trigonometry), the same numbers as at_segment: dF/dt.
    AreaSlope projected_area_and_slope_on_segment(double penetration, std::size_t index,
                                                  Dimension dim) const;
    /// The contact's radius r (2D: half-width) there, A' = 2r (2D) or πr² (3D) [m]. Inline
    /// (the integrators' inner loops), from terms kept per segment: the same numbers as
    /// at_segment.
    double radius_on_segment(double penetration, std::size_t index) const {
        const RadiusTerms& k = radius_terms_[index];
        const double z = std::clamp(penetration, k.z_lo, k.z_hi);
        if (!k.arc)
            return k.r_lo + k.slope * (z - k.z_lo); // r linear in z
        // Arc: ρ sin φ = √(u (2ρ − u)), u the height above the circle's lowest point.
        const double u = std::clamp(z - k.z_bottom, 0.0, k.rho);
        return k.r_lo + std::sqrt(u * (2.0 * k.rho - u));
    }

    /// Index of the segment containing S (the last one for S above the profile).
    std::size_t segment_index(double penetration) const {
        std::size_t i = 0;
        while (i + 1 < segments_.size() && penetration >= segments_[i + 1].z_lo)
            ++i;
        return i;
    }
    const std::vector<ProfileSegment>& segments() const { return segments_; }
    /// Depths where A' or dA'/dS is discontinuous, ascending (ends of segments).
    std::vector<double> kinks() const;
    /// Largest radius (half-width): the wall above the profile.
    double max_radius() const { return segments_.back().r_hi; }
    /// Height of the profile's last point (above it the block is a vertical wall).
    double profile_height() const;
    /// Vd(S) = ∫₀^S A' dS only [m³ (3D) or m² (2D)]: at(S, dim).displaced_volume, without the
    /// contact area and angle (one inverse tangent on an arc, none on a line).
    double displaced_volume(double penetration, Dimension dim) const;
    /// A', A at full engagement (on the wall).
    double max_projected_area(Dimension dim) const;

  private:
    explicit BlockProfile(std::vector<ProfileSegment> segments);
    struct Accumulated {
        double contact_area_2d = 0.0, contact_area_3d = 0.0;
        double displaced_2d = 0.0, displaced_3d = 0.0;
    };
    ContactGeometry evaluate(const ProfileSegment& seg, const Accumulated& base, double z,
                             Dimension dim) const;
    std::vector<ProfileSegment> segments_; // the last one is the vertical wall
    std::vector<Accumulated> base_; // accumulated A and Vd at each segment's z_lo (steps included)
    /// What radius_on_segment needs of a segment, computed once: the line's dr/dz, the
    /// arc's lowest point z_c − ρ, its radius ρ and centre radius (in r_lo) [m | -].
    struct RadiusTerms {
        bool arc = false;
        double z_lo = 0.0, z_hi = 0.0, r_lo = 0.0; ///< [m] (arc: r_lo is the centre's r_c)
        double slope = 0.0;                        ///< line: dr/dz [-]
        double z_bottom = 0.0, rho = 0.0;          ///< arc: z_c − ρ, ρ [m]
    };
    std::vector<RadiusTerms> radius_terms_;
};

/// The block shapes a case may name: one table, read by the TOML reader and `list`.
enum class ShapeKind { Flat, Cap, Hemisphere, Cone, Profile };

struct ShapeParameters {
    ShapeKind kind = ShapeKind::Flat;
    double diameter = 0.0;            ///< [m] width (2D) or diameter (3D)
    double edge_radius = 0.0;         ///< [m] flat: rounding of the base edge
    double cap_radius = 0.0;          ///< [m] cap: radius of curvature R
    double cap_height = 0.0;          ///< [m] cap: height h
    double apex_angle = 0.0;          ///< [rad] cone: full apex angle
    std::vector<ProfilePoint> points; ///< profile: (radius, height) points
};

struct ShapeEntry {
    ShapeKind kind;
    std::string_view keyword;
    std::string_view name;
    std::string_view source;
    std::vector<std::string_view> keys; ///< case-file keys of [block] this shape reads
};

const std::vector<ShapeEntry>& shape_table();
const ShapeEntry& shape_entry(ShapeKind kind);
/// Builds the profile; throws ParameterError naming the offending key.
BlockProfile make_profile(const ShapeParameters& params);

/// The block of a case: profile plus dimension.
struct BlockGeometry {
    BlockProfile profile = BlockProfile::flat(1.0); ///< default: a 1 m flat base
    Dimension dimension = Dimension::Plane2D;
    ContactGeometry at(double penetration) const { return profile.at(penetration, dimension); }
};

} // namespace rockshed::core
