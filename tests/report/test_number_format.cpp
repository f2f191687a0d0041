// The one number formatter: decimals, significant digits, shortest round trip, and
// NaN/infinity refused naming the quantity.
#include "rockshed/report/number_format.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <stdexcept>
#include <string>

using namespace rockshed::report;

TEST_SUITE("report/number_format") {

    TEST_CASE("fixed decimals, significant digits, scientific") {
        CHECK(format_number(3707.12, 1, "peak force") == "3707.1");
        CHECK(format_number(0.0045338 * 1e3, 3, "time") == "4.534");
        CHECK(format_number(-2.0, 0, "x") == "-2");
        CHECK(format_number(0.000123456, Precision::significant(3), "x") == "0.000123");
        CHECK(format_number(2.0e7, Precision::significant(6), "k_n") == "2e+07");
        CHECK(format_number(0.000125, Precision::scientific(2), "error") == "1.25e-04");
    }

    TEST_CASE("NaN and infinity are refused, naming the quantity") {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        CHECK_THROWS_WITH_AS(format_number(nan, 1, "peak force"),
                             "peak force is not a finite number (nan): no report is written",
                             std::runtime_error);
        CHECK_THROWS_WITH_AS(format_number(-inf, Precision::significant(3), "runtime"),
                             "runtime is not a finite number (-inf): no report is written",
                             std::runtime_error);
        CHECK_THROWS_WITH_AS(format_exact(inf, "force_N"), doctest::Contains("force_N"),
                             std::runtime_error);
        CHECK_THROWS_AS(require_finite(nan, "x"), std::runtime_error);
        CHECK(require_finite(1.5, "x") == 1.5);
    }

    TEST_CASE("SI values: the shortest text that reads back to the same double") {
        CHECK(format_exact(5.9e6, "f") == "5900000");
        CHECK(format_exact(0.1, "x") == "0.1");
        for (const double x : {1.0 / 3.0, 2.0 / 7.0 * 1e-12, 98.3, 3707120.9414938176})
            CHECK(std::stod(format_exact(x, "x")) == x);
    }

    TEST_CASE("messages: %g, and non-finite numbers printed, not refused") {
        CHECK(format_significant(0.5) == "0.5");
        CHECK(format_significant(1e-10) == "1e-10");
        CHECK(format_significant(7.875e-5, 4) == "7.875e-05");
        CHECK(format_significant(std::numeric_limits<double>::quiet_NaN()) == "nan");
        CHECK(format_significant(std::numeric_limits<double>::infinity()) == "inf");
    }

} // TEST_SUITE
