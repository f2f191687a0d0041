#pragma once
// What the calibration programs (slab_model_fit, finite_cushion_fit) share: a CSV table
// read into rows keyed by column, and the Nelder–Mead simplex search.
#include "rockshed/core/impact_model.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace rockshed::bench {

/// One row of a CSV table: cell text by column key.
using CsvRow = std::map<std::string, std::string>;

/// Every row of a comma-separated table with a header line (no quoting: the studies'
/// tables have none); a row with another number of cells than the header is an error
/// naming the file and line. Blank lines are skipped.
inline std::vector<CsvRow> read_csv_rows(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error(path + ": cannot be read");
    const auto split = [](const std::string& line) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ','))
            cells.push_back(cell);
        if (!line.empty() && line.back() == ',')
            cells.emplace_back();
        return cells;
    };
    std::string line;
    std::getline(in, line);
    const std::vector<std::string> header = split(line);
    std::vector<CsvRow> rows;
    for (int n = 2; std::getline(in, line); ++n) {
        if (line.empty())
            continue;
        const std::vector<std::string> c = split(line);
        if (c.size() != header.size())
            throw std::runtime_error(fmt::format("{}:{}: {} cells, the header has {}", path, n,
                                                 c.size(), header.size()));
        CsvRow r;
        for (std::size_t i = 0; i < c.size(); ++i)
            r[header[i]] = c[i];
        rows.push_back(std::move(r));
    }
    return rows;
}

/// The number in column `key` of row `r` (an error naming the file, the row's id and the
/// key when it is absent or empty).
inline double csv_number(const CsvRow& r, const std::string& key, const std::string& path) {
    const auto it = r.find(key);
    if (it == r.end() || it->second.empty()) {
        const auto id = r.find("id");
        throw std::runtime_error(path + ": row " + (id == r.end() ? "?" : id->second) + " has no " +
                                 key);
    }
    return std::stod(it->second);
}

/// A point of a search: the fitted coordinates.
using Point = std::vector<double>;

/// Nelder–Mead (Nelder & Mead 1965; coefficients 1, 2, 0.5, 0.5) from x0, the initial
/// simplex x0 + step e_i, until the spread of the simplex's values is below `tolerance`
/// or after `iterations`. Returns the best point (x0 itself when it has no coordinate).
template <typename F>
Point nelder_mead(F f, const Point& x0, double step, int iterations, double tolerance) {
    const std::size_t D = x0.size();
    if (D == 0)
        return x0;
    std::vector<Point> x(D + 1, x0);
    std::vector<double> fx(D + 1);
    for (std::size_t i = 0; i <= D; ++i) {
        if (i > 0)
            x[i][i - 1] += step;
        fx[i] = f(x[i]);
    }
    std::vector<std::size_t> order(D + 1);
    for (int iter = 0; iter < iterations; ++iter) {
        for (std::size_t i = 0; i <= D; ++i)
            order[i] = i;
        std::sort(order.begin(), order.end(),
                  [&](std::size_t a, std::size_t b) { return fx[a] < fx[b]; });
        const auto xs = x;
        const auto fs = fx;
        for (std::size_t i = 0; i <= D; ++i)
            x[i] = xs[order[i]], fx[i] = fs[order[i]];
        if (fx[D] - fx[0] < tolerance)
            break;
        Point centre(D, 0.0);
        for (std::size_t i = 0; i < D; ++i)
            for (std::size_t j = 0; j < D; ++j)
                centre[j] += x[i][j] / static_cast<double>(D);
        const auto along = [&](double t) {
            Point p(D);
            for (std::size_t j = 0; j < D; ++j)
                p[j] = centre[j] + t * (x[D][j] - centre[j]);
            return p;
        };
        const Point r = along(-1.0);
        const double fr = f(r);
        if (fr < fx[0]) {
            const Point e = along(-2.0);
            const double fe = f(e);
            x[D] = fe < fr ? e : r, fx[D] = std::min(fe, fr);
        } else if (fr < fx[D - 1]) {
            x[D] = r, fx[D] = fr;
        } else {
            const Point c = along(0.5);
            const double fc = f(c);
            if (fc < fx[D]) {
                x[D] = c, fx[D] = fc;
            } else {
                for (std::size_t i = 1; i <= D; ++i) {
                    for (std::size_t j = 0; j < D; ++j)
                        x[i][j] = x[0][j] + 0.5 * (x[i][j] - x[0][j]);
                    fx[i] = f(x[i]);
                }
            }
        }
    }
    return x[static_cast<std::size_t>(std::min_element(fx.begin(), fx.end()) - fx.begin())];
}

/// The full-scale drop-weight set-ups (coarse evidence,
/// ../shared/reference/slab-load-observations.md): a weight of mass M [kg] and diameter D
/// [m] with a spherical-cap base (assumed R = 0.8 D, h = 0.175 D, the paper's type 2
/// scaled), dropped from H [m] on sand (assumed ρ = 1600 kg/m³, Vσ = 100 m/s) T [m] thick.
struct FullScaleWeight {
    double mass = 0.0;     ///< [kg]
    double diameter = 0.0; ///< [m]
};
inline const std::vector<FullScaleWeight>& full_scale_weights() {
    static const std::vector<FullScaleWeight> w = {{2000.0, 1.0}, {3000.0, 1.0}, {5000.0, 1.25}};
    return w;
}
inline core::ImpactModel full_scale_model(const FullScaleWeight& w, double H, double T) {
    core::ShapeParameters p;
    p.kind = core::ShapeKind::Cap;
    p.diameter = w.diameter;
    p.cap_radius = 0.8 * w.diameter;
    p.cap_height = 0.175 * w.diameter;
    core::ImpactModel m;
    m.block = {core::make_profile(p), core::Dimension::Axisymmetric3D};
    m.mass = w.mass;
    m.impact_velocity = std::sqrt(2.0 * m.g * H);
    m.density = 1600.0;
    m.wave_speed = 100.0;
    m.thickness = T;
    return m;
}

} // namespace rockshed::bench
