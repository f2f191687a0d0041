// The deterministic parallel-for: every index once, any thread count, and the error
// of the lowest failing index.
#include "rockshed/core/parallel.hpp"

#include <doctest/doctest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

using rockshed::core::parallel_for;

TEST_SUITE("parallel") {

    TEST_CASE("every index runs exactly once, for any thread count and chunk") {
        for (unsigned jobs : {1u, 2u, 3u, 7u}) {
            for (std::size_t chunk : {std::size_t{1}, std::size_t{5}, std::size_t{1000}}) {
                CAPTURE(jobs);
                CAPTURE(chunk);
                std::vector<std::atomic<int>> hits(1001);
                parallel_for(
                    hits.size(), jobs, [&](std::size_t i) { hits[i].fetch_add(1); }, chunk);
                bool once = true;
                for (const auto& h : hits)
                    once = once && h.load() == 1;
                CHECK(once);
            }
        }
        parallel_for(0, 4, [](std::size_t) { FAIL("no item"); });
    }

    TEST_CASE("the exception of the lowest failing index is rethrown, whatever the thread count") {
        for (unsigned jobs : {1u, 2u, 4u}) {
            CAPTURE(jobs);
            try {
                parallel_for(500, jobs, [](std::size_t i) {
                    if (i == 123 || i == 377)
                        throw std::runtime_error("item " + std::to_string(i));
                });
                FAIL("expected an exception");
            } catch (const std::runtime_error& e) {
                CHECK(std::string(e.what()) == "item 123");
            }
        }
    }

} // TEST_SUITE
