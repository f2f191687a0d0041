#pragma once
// Rigid bodies made of discs. 2D discs of unit thickness: a disc of radius r and
// density ρ has mass ρ π r² · 1 m and inertia m r²/2 about its centre;
// a body's mass, centre and inertia come from its discs (parallel-axis theorem).
#include <vector>

namespace rockshed::dem {

/// Out-of-plane thickness of every disc [m]: 2D, per metre of depth.
inline constexpr double disc_thickness = 1.0;

/// Which part of the box a fixed boundary body belongs to (seed paper Sect. 2.2, Fig. 3a):
/// the transmitted force is the force on the base, the wall force that on the sides.
/// The world carries it with the body and never uses it.
enum class BoundaryRole : unsigned char {
    None,      ///< not a boundary body (a grain, the block)
    Base,      ///< the bottom line of fixed discs
    LeftWall,  ///< the line at x = 0
    RightWall, ///< the line at x = W
};

/// How a body moves.
enum class Motion {
    Free,      ///< integrated under contact forces and gravity
    Fixed,     ///< immovable (infinite mass in m_eff): boundary discs
    Kinematic, ///< velocity prescribed (infinite mass in m_eff); forces still summed
};

struct DiscDef {
    double x = 0.0;      ///< centre, world frame at creation [m]
    double y = 0.0;      ///< [m]
    double radius = 0.0; ///< [m], > 0
};

struct BodyDef {
    std::vector<DiscDef> discs;   ///< at least one; discs of a body never interact
    double density = 2650.0;      ///< ρ_s of the discs [kg/m³] (seed paper Table 1)
    Motion motion = Motion::Free; ///< free, fixed or kinematic
    double vx = 0.0;              ///< initial (or prescribed) velocity of the centre [m/s]
    double vy = 0.0;              ///< [m/s]
    double omega = 0.0;           ///< initial (or prescribed) angular velocity [rad/s]
    BoundaryRole role = BoundaryRole::None; ///< base or wall of the box, for fixed bodies
};

struct MassProperties {
    double mass = 0.0;    ///< [kg] (of the 1 m thick body)
    double cx = 0.0;      ///< centre of mass [m]
    double cy = 0.0;      ///< [m]
    double inertia = 0.0; ///< about the centre of mass [kg·m²]
};

/// m = Σ ρ π r_k² t, c = Σ m_k x_k / m, I = Σ (m_k r_k²/2 + m_k |x_k − c|²) (parallel
/// axes). Overlapping discs of one body are counted twice (clumps here only touch).
/// Throws ParameterError on an empty body, a non-positive radius or density.
MassProperties mass_properties(const std::vector<DiscDef>& discs, double density);

/// A sand grain (seed paper Sect. 2.1, Fig. 2c): three equal discs of diameter
/// `disc_diameter` touching pairwise, centres on an equilateral triangle of side d
/// centred at (cx, cy), one vertex at angle `angle` [rad] from +x.
BodyDef make_clump(double cx, double cy, double disc_diameter, double angle, double density);

/// Radius of the circle through the outer edges of the clump: d/√3 + d/2 [m].
double clump_circumradius(double disc_diameter);

/// A straight line of discs without gap from (x0, y0) to (x1, y1), both ends included:
/// centres spaced L/n <= `diameter` (touching, or overlapping slightly when L is not a
/// multiple of d); each disc is one fixed body with the given role (boundary, seed paper
/// Sect. 2.2, Fig. 3a).
std::vector<BodyDef> make_fixed_line(double x0, double y0, double x1, double y1, double diameter,
                                     double density, BoundaryRole role = BoundaryRole::None);

} // namespace rockshed::dem
