#include "polygon.hpp"

#include "rockshed/core/units.hpp"

#include <algorithm>
#include <cmath>

namespace rockshed::dem::polygon {

double cross(Point a, Point b, Point c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

void push_unique(Polygon& v, Point p) {
    if (v.empty() || std::hypot(p.x - v.back().x, p.y - v.back().y) > 1e-12)
        v.push_back(p);
}

Polygon clip_half_plane(const Polygon& poly, Point a, double nx, double ny, double d) {
    Polygon out;
    const std::size_t n = poly.size();
    for (std::size_t k = 0; k < n; ++k) {
        const Point p = poly[k], q = poly[(k + 1) % n];
        const double sp = nx * (p.x - a.x) + ny * (p.y - a.y) - d;
        const double sq = nx * (q.x - a.x) + ny * (q.y - a.y) - d;
        if (sp >= 0.0)
            out.push_back(p);
        if ((sp >= 0.0) != (sq >= 0.0)) {
            const double t = sp / (sp - sq);
            out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
        }
    }
    return out;
}

Polygon erode(const Polygon& poly, double distance) {
    Polygon out = poly;
    const std::size_t n = poly.size();
    for (std::size_t k = 0; k < n && out.size() >= 3; ++k) {
        const Point a = poly[k], b = poly[(k + 1) % n];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        // Inwards is the left normal of a counter-clockwise edge.
        out = clip_half_plane(out, a, -(b.y - a.y) / len, (b.x - a.x) / len, distance);
    }
    Polygon clean;
    for (const Point& p : out)
        push_unique(clean, p);
    if (clean.size() > 1 &&
        std::hypot(clean.front().x - clean.back().x, clean.front().y - clean.back().y) < 1e-12)
        clean.pop_back();
    return clean;
}

Moments moments(const Polygon& v) {
    Moments m;
    double a2 = 0.0, sx = 0.0, sy = 0.0, j = 0.0;
    for (std::size_t k = 0; k < v.size(); ++k) {
        const Point p = v[k], q = v[(k + 1) % v.size()];
        const double c = p.x * q.y - q.x * p.y;
        a2 += c;
        sx += (p.x + q.x) * c;
        sy += (p.y + q.y) * c;
        j += c * (p.x * p.x + p.x * q.x + q.x * q.x + p.y * p.y + p.y * q.y + q.y * q.y);
    }
    m.area = 0.5 * a2;
    m.cx = sx / (3.0 * a2);
    m.cy = sy / (3.0 * a2);
    m.polar = j / 12.0 - m.area * (m.cx * m.cx + m.cy * m.cy); // parallel axes to the centroid
    return m;
}

Polygon convex_hull(Polygon pts) {
    std::sort(pts.begin(), pts.end(),
              [](Point a, Point b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    Polygon h(2 * pts.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0.0)
            --k;
        h[k++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
        while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0.0)
            --k;
        h[k++] = pts[i];
    }
    h.resize(k - 1);
    return h;
}

bool contains(const Polygon& convex, Point p) {
    for (std::size_t k = 0; k < convex.size(); ++k)
        if (cross(convex[k], convex[(k + 1) % convex.size()], p) < 0.0)
            return false;
    return true;
}

double distance_to_edges(const Polygon& convex, Point p) {
    double d = 1e300;
    for (std::size_t k = 0; k < convex.size(); ++k) {
        const Point a = convex[k], b = convex[(k + 1) % convex.size()];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        d = std::min(d, std::abs(cross(a, b, p)) / len);
    }
    return d;
}

std::vector<std::size_t> corners(const Polygon& poly, double min_turn) {
    const std::size_t n = poly.size();
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < n; ++k) {
        const Point a = poly[(k + n - 1) % n], b = poly[k], c = poly[(k + 1) % n];
        const double t1 = std::atan2(b.y - a.y, b.x - a.x), t2 = std::atan2(c.y - b.y, c.x - b.x);
        const double turn = std::abs(std::remainder(t2 - t1, 2.0 * units::pi));
        if (turn > min_turn)
            out.push_back(k);
    }
    return out;
}

std::vector<Point> chain(const Polygon& poly, std::size_t from, std::size_t to) {
    const std::size_t n = poly.size();
    std::vector<Point> out{poly[from]};
    for (std::size_t k = (from + 1) % n;; k = (k + 1) % n) {
        out.push_back(poly[k]);
        if (k == to)
            break;
    }
    return out;
}

double length(const std::vector<Point>& c) {
    double l = 0.0;
    for (std::size_t i = 0; i + 1 < c.size(); ++i)
        l += std::hypot(c[i + 1].x - c[i].x, c[i + 1].y - c[i].y);
    return l;
}

std::vector<Point> points_along(const std::vector<Point>& c, int count) {
    const double total = length(c);
    std::vector<Point> out;
    std::size_t i = 0;
    double walked = 0.0;
    const auto segment = [&](std::size_t k) {
        return std::hypot(c[k + 1].x - c[k].x, c[k + 1].y - c[k].y);
    };
    for (int j = 0; j < count; ++j) {
        const double s = total * j / count;
        while (i + 2 < c.size() && walked + segment(i) < s) {
            walked += segment(i);
            ++i;
        }
        const double seg = segment(i);
        const double t = seg > 0.0 ? std::clamp((s - walked) / seg, 0.0, 1.0) : 0.0;
        out.push_back({c[i].x + t * (c[i + 1].x - c[i].x), c[i].y + t * (c[i + 1].y - c[i].y)});
    }
    return out;
}

} // namespace rockshed::dem::polygon
