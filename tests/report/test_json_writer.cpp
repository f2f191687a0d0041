#include "rockshed/report/json_writer.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <stdexcept>

using rockshed::report::JsonWriter;

TEST_SUITE("report/json_writer") {

    TEST_CASE("nested objects and arrays, round-trip doubles") {
        JsonWriter j;
        j.begin_object().field("peak_force_N", 5.9e6).field("steps", 42).field("ok", true);
        j.key("list").begin_array().value(0.1).value("a\"b").end_array();
        j.key("empty").begin_object().end_object();
        j.end_object();
        CHECK(j.str() == "{\n  \"peak_force_N\": 5900000,\n  \"steps\": 42,\n  \"ok\": true,\n"
                         "  \"list\": [\n    0.1,\n    \"a\\\"b\"\n  ],\n  \"empty\": {}\n}\n");
    }

    TEST_CASE("non-finite numbers never reach a report") {
        JsonWriter j;
        j.begin_object();
        CHECK_THROWS_AS(j.field("x", std::numeric_limits<double>::quiet_NaN()), std::runtime_error);
        CHECK_THROWS_AS(j.field("y", std::numeric_limits<double>::infinity()), std::runtime_error);
    }

    TEST_CASE("unclosed containers are a logic error") {
        JsonWriter j;
        j.begin_object();
        CHECK_THROWS_AS((void)j.str(), std::logic_error);
    }

} // TEST_SUITE
