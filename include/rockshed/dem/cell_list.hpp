#pragma once
// A cell list for the neighbour search (it never sees forces). Points are
// binned into square cells of side >= the interaction range; every pair of points
// closer than the range then lies in the same or in adjacent cells. Build is O(N) by a
// counting sort; the cell count is capped at a few per point so that a stray point
// far away cannot blow up memory (the cells just grow).
#include <cstdint>
#include <span>
#include <vector>

namespace rockshed::dem {

class CellList {
  public:
    /// Bins the points (x[k], y[k]); `cell_size` [m] must be > 0 and finite, and the
    /// points finite (throws ComputationError otherwise).
    void build(std::span<const double> x, std::span<const double> y, double cell_size);

    /// Calls f(a, b) once for every unordered pair of points in the same or adjacent
    /// cells (a ≠ b, in no particular but a fixed order: a half stencil, so each pair
    /// is visited once without an index test). The candidates still have to be checked
    /// against the range.
    template <class F> void for_each_candidate_pair(F&& f) const {
        // Own cell (later points only) and the four forward neighbours E, NW, N, NE.
        constexpr std::int64_t off_x[4] = {1, -1, 0, 1};
        constexpr std::int64_t off_y[4] = {0, 1, 1, 1};
        for (std::int64_t cy = 0; cy < ny_; ++cy)
            for (std::int64_t cx = 0; cx < nx_; ++cx) {
                const auto c = static_cast<std::size_t>(cy * nx_ + cx);
                const std::uint32_t s0 = start_[c], s1 = start_[c + 1];
                if (s0 == s1)
                    continue;
                for (std::uint32_t s = s0; s < s1; ++s)
                    for (std::uint32_t t = s + 1; t < s1; ++t)
                        f(sorted_[s], sorted_[t]);
                for (int k = 0; k < 4; ++k) {
                    const std::int64_t xx = cx + off_x[k], yy = cy + off_y[k];
                    if (xx < 0 || xx >= nx_ || yy >= ny_)
                        continue;
                    const auto cc = static_cast<std::size_t>(yy * nx_ + xx);
                    const std::uint32_t t0 = start_[cc], t1 = start_[cc + 1];
                    for (std::uint32_t s = s0; s < s1; ++s)
                        for (std::uint32_t t = t0; t < t1; ++t)
                            f(sorted_[s], sorted_[t]);
                }
            }
    }

    double cell_size() const { return cell_size_; }
    std::int64_t cells_x() const { return nx_; }
    std::int64_t cells_y() const { return ny_; }

  private:
    double cell_size_ = 0.0;
    std::int64_t nx_ = 0, ny_ = 0;
    std::vector<std::int64_t> cell_of_; // cell of each point
    std::vector<std::uint32_t> start_;  // start_[c] .. start_[c+1]: points of cell c in sorted_
    std::vector<std::uint32_t> sorted_; // point indices sorted by cell
    std::vector<std::uint32_t> fill_;   // build scratch (kept: no allocation per build)
};

} // namespace rockshed::dem
