#pragma once
// A cell list for the neighbour search (style.md §3: it never sees forces). Points are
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

    /// Calls f(i, j) once for every pair i < j of points in the same or adjacent cells,
    /// in increasing (i, j) order. The candidates still have to be checked against
    /// the range.
    template <class F> void for_each_candidate_pair(F&& f) const {
        const std::uint32_t n = static_cast<std::uint32_t>(cell_of_.size());
        for (std::uint32_t i = 0; i < n; ++i) {
            const std::int64_t c = cell_of_[i];
            const std::int64_t cx = c % nx_, cy = c / nx_;
            scratch_.clear();
            for (std::int64_t oy = -1; oy <= 1; ++oy) {
                const std::int64_t yy = cy + oy;
                if (yy < 0 || yy >= ny_) continue;
                for (std::int64_t ox = -1; ox <= 1; ++ox) {
                    const std::int64_t xx = cx + ox;
                    if (xx < 0 || xx >= nx_) continue;
                    const std::int64_t cc = yy * nx_ + xx;
                    for (std::uint32_t s = start_[static_cast<std::size_t>(cc)];
                         s < start_[static_cast<std::size_t>(cc) + 1]; ++s) {
                        const std::uint32_t j = sorted_[s];
                        if (j > i) scratch_.push_back(j);
                    }
                }
            }
            insertion_sort(scratch_);
            for (std::uint32_t j : scratch_) f(i, j);
        }
    }

    double cell_size() const { return cell_size_; }
    std::int64_t cells_x() const { return nx_; }
    std::int64_t cells_y() const { return ny_; }

private:
    static void insertion_sort(std::vector<std::uint32_t>& v);

    double cell_size_ = 0.0;
    std::int64_t nx_ = 0, ny_ = 0;
    std::vector<std::int64_t> cell_of_;   // cell of each point
    std::vector<std::uint32_t> start_;    // start_[c] .. start_[c+1]: points of cell c in sorted_
    std::vector<std::uint32_t> sorted_;   // point indices sorted by cell
    std::vector<std::uint32_t> fill_;     // build scratch (kept: no allocation per build)
    mutable std::vector<std::uint32_t> scratch_;
};

} // namespace rockshed::dem
