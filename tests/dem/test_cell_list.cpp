#include "rockshed/dem/cell_list.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace rockshed::dem;

namespace {

// Portable uniform in [0, 1): the top 53 bits of mt19937_64 (std distributions are not
// portable across standard libraries).
double uniform(std::mt19937_64& g) {
    return static_cast<double>(g() >> 11) * 0x1.0p-53;
}

} // namespace

TEST_SUITE("dem/cell_list") {
    TEST_CASE("cell-list pairs equal brute-force pairs on random discs") {
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            std::mt19937_64 g(seed);
            const std::size_t n = 600;
            std::vector<double> x(n), y(n), r(n);
            for (std::size_t k = 0; k < n; ++k) {
                x[k] = 2.0 * uniform(g) - 0.3;
                y[k] = 0.7 * uniform(g);
                r[k] = 0.01 + 0.01 * uniform(g);
            }
            const double skin = 0.002, rmax = 0.02;
            CellList cells;
            cells.build(x, y, 2 * rmax + skin);
            std::set<std::pair<std::uint32_t, std::uint32_t>> found;
            bool once = true;
            std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
            cells.for_each_candidate_pair([&](std::uint32_t a, std::uint32_t b) {
                const std::uint32_t i = std::min(a, b), j = std::max(a, b);
                if (a == b || !seen.insert({i, j}).second)
                    once = false; // each pair once
                const double dx = x[j] - x[i], dy = y[j] - y[i], reach = r[i] + r[j] + skin;
                if (dx * dx + dy * dy < reach * reach)
                    found.insert({i, j});
            });
            std::set<std::pair<std::uint32_t, std::uint32_t>> brute;
            for (std::uint32_t i = 0; i < n; ++i)
                for (std::uint32_t j = i + 1; j < n; ++j) {
                    const double dx = x[j] - x[i], dy = y[j] - y[i], reach = r[i] + r[j] + skin;
                    if (dx * dx + dy * dy < reach * reach)
                        brute.insert({i, j});
                }
            CAPTURE(seed);
            CHECK(once);
            CHECK(brute.size() > 100);
            CHECK(found == brute);
        }
    }

    TEST_CASE("a far stray point does not blow up the cell count") {
        std::vector<double> x{0.0, 0.01, 1.0e6}, y{0.0, 0.0, 1.0e6};
        CellList cells;
        cells.build(x, y, 0.05);
        CHECK(cells.cells_x() * cells.cells_y() <= 4 * 3 + 64);
        int pairs = 0;
        cells.for_each_candidate_pair([&](std::uint32_t, std::uint32_t) { ++pairs; });
        CHECK(pairs >= 1); // (0, 1) is still a candidate
    }
}
