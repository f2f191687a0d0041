#pragma once
// Plane polygons for the block of discs (scene_block.cpp): vertices counter-clockwise,
// the last joined to the first. Pure geometry: nothing here knows discs or blocks.
#include <cstddef>
#include <vector>

namespace rockshed::dem::polygon {

struct Point {
    double x = 0.0, y = 0.0; ///< [m]
};
using Polygon = std::vector<Point>;

/// (b − a) × (c − a): > 0 when a → b → c turns left (counter-clockwise).
double cross(Point a, Point b, Point c);

/// Appends p unless it repeats the last point (closer than 1e-12 m).
void push_unique(Polygon& points, Point p);

/// The part of `poly` with n·(p − a) >= d, n = (nx, ny) a unit normal
/// (Sutherland–Hodgman against one half-plane).
Polygon clip_half_plane(const Polygon& poly, Point a, double nx, double ny, double d);

/// A convex polygon shrunk by `distance`: the intersection of its edge half-planes
/// shifted inwards (exact for a convex polygon; the rounded corners of the offset
/// outline are the discs' envelope). Fewer than three vertices: nothing is left.
Polygon erode(const Polygon& convex, double distance);

/// Area, centroid and polar second moment of a simple polygon (Green's theorem).
struct Moments {
    double area = 0.0;  ///< [m²]
    double cx = 0.0;    ///< centroid [m]
    double cy = 0.0;    ///< [m]
    double polar = 0.0; ///< J = ∫ r² dA about the centroid [m⁴]
};
Moments moments(const Polygon& poly);

/// Convex hull, counter-clockwise, collinear points dropped (Andrew's monotone chain).
Polygon convex_hull(Polygon points);

/// p inside or on a convex counter-clockwise polygon.
bool contains(const Polygon& convex, Point p);

/// Distance from p to the nearest edge line of a convex polygon [m] (0 on its boundary):
/// how far a point of an outline lies from its convex hull.
double distance_to_edges(const Polygon& convex, Point p);

/// Indices of the vertices where the boundary turns by more than `min_turn` [rad].
std::vector<std::size_t> corners(const Polygon& poly, double min_turn);

/// The vertices from `from` to `to` (indices, going round), both included.
std::vector<Point> chain(const Polygon& poly, std::size_t from, std::size_t to);

/// Length of an open chain of points [m].
double length(const std::vector<Point>& chain);

/// `count` points evenly spaced by arc length along an open chain, the first at its
/// start, the last one interval before its end (the next chain starts there).
std::vector<Point> points_along(const std::vector<Point>& chain, int count);

} // namespace rockshed::dem::polygon
