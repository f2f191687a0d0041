// Order statistics: the median of odd and even samples, whatever their order.
#include "rockshed/core/statistics.hpp"

#include "rockshed/core/error.hpp"

#include <doctest/doctest.h>

#include <limits>

using rockshed::core::median;

TEST_SUITE("core/statistics") {

    TEST_CASE("the median is the middle value, or the mean of the two middle values") {
        CHECK(median({7.0}) == 7.0);
        CHECK(median({3.0, 1.0, 2.0}) == 2.0);
        CHECK(median({4.0, 1.0, 3.0, 2.0}) == doctest::Approx(2.5));
        CHECK(median({5.0, 5.0, 1.0, 9.0}) == 5.0);
        CHECK(median({-1.0, 10.0, 0.0, 1e9, 2.0}) == 2.0); // one outlier does not move it
    }

    TEST_CASE("an empty sample or a NaN has no median") {
        CHECK_THROWS_WITH_AS(median({}), "the median of an empty sample is undefined",
                             rockshed::ParameterError);
        CHECK_THROWS_AS(median({1.0, std::numeric_limits<double>::quiet_NaN()}),
                        rockshed::ParameterError);
    }

} // TEST_SUITE
