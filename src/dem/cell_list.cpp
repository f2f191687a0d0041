#include "rockshed/dem/cell_list.hpp"

#include "rockshed/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace rockshed::dem {

void CellList::build(std::span<const double> x, std::span<const double> y, double cell_size) {
    if (!(cell_size > 0.0) || !std::isfinite(cell_size))
        throw ComputationError("cell list: cell size must be finite and > 0, got " +
                               std::to_string(cell_size));
    const std::size_t n = x.size();
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
    double x1 = -x0, y1 = -x0;
    for (std::size_t k = 0; k < n; ++k) {
        if (!std::isfinite(x[k]) || !std::isfinite(y[k]))
            throw ComputationError("cell list: non-finite position of disc " + std::to_string(k));
        x0 = std::min(x0, x[k]);
        x1 = std::max(x1, x[k]);
        y0 = std::min(y0, y[k]);
        y1 = std::max(y1, y[k]);
    }
    if (n == 0)
        x0 = x1 = y0 = y1 = 0.0;
    // Cap the cell count at ~4 per point (+64): cells grow rather than memory.
    const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
    double h = cell_size;
    while (((x1 - x0) / h + 1.0) * ((y1 - y0) / h + 1.0) > max_cells)
        h *= 1.5;
    cell_size_ = h;
    nx_ = static_cast<std::int64_t>((x1 - x0) / h) + 1;
    ny_ = static_cast<std::int64_t>((y1 - y0) / h) + 1;
    const auto ncell = static_cast<std::size_t>(nx_ * ny_);
    cell_of_.resize(n);
    start_.assign(ncell + 1, 0);
    for (std::size_t k = 0; k < n; ++k) {
        const auto cx = std::min<std::int64_t>(static_cast<std::int64_t>((x[k] - x0) / h), nx_ - 1);
        const auto cy = std::min<std::int64_t>(static_cast<std::int64_t>((y[k] - y0) / h), ny_ - 1);
        cell_of_[k] = cy * nx_ + cx;
        ++start_[static_cast<std::size_t>(cell_of_[k]) + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c)
        start_[c + 1] += start_[c];
    sorted_.resize(n);
    fill_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t k = 0; k < n; ++k)
        sorted_[fill_[static_cast<std::size_t>(cell_of_[k])]++] = static_cast<std::uint32_t>(k);
}

} // namespace rockshed::dem
