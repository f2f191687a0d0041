// The packing's field table: every field of PackingParams once, in the key text, with
// the range that validate() enforces.
#include "rockshed/dem/packing_fields.hpp"

#include "rockshed/core/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <string>

using namespace rockshed::dem;

TEST_SUITE("dem/packing_fields") {

    TEST_CASE("the key text has a line per field of the table, in its order, after format and "
              "generator") {
        const std::string text = packing_key_text(PackingParams{});
        std::istringstream in(text);
        std::string line;
        std::getline(in, line);
        CHECK(line.rfind("format ", 0) == 0);
        std::getline(in, line);
        CHECK(line.rfind("generator ", 0) == 0);
        std::set<std::string> names;
        for (const PackingField& f : packing_field_table()) {
            REQUIRE(std::getline(in, line));
            CHECK(line.rfind(std::string(f.name) + " ", 0) == 0);
            names.insert(std::string(f.name));
        }
        CHECK_FALSE(std::getline(in, line));                 // nothing after the last field
        CHECK(names.size() == packing_field_table().size()); // each name once
    }

    TEST_CASE("a field set through the table changes its line of the key text and the key") {
        for (const PackingField& f : packing_field_table()) {
            if (!f.set || f.kind != PackingFieldKind::Real)
                continue;
            PackingParams p;
            f.set(p, f.get(p) * 1.5 + 0.25);
            CHECK(f.get(p) == doctest::Approx(f.get(PackingParams{}) * 1.5 + 0.25));
            CHECK(packing_key(p) != packing_key(PackingParams{}));
        }
    }

    TEST_CASE(
        "validate() refuses a value outside a field's range, naming the field and the range") {
        for (const PackingField& f : packing_field_table()) {
            if (!f.range)
                continue;
            PackingParams p;
            const double below = std::isinf(f.range->lo) ? f.range->hi + 1.0 : f.range->lo - 1.0;
            f.set(p, f.range->lo_inclusive ? below : f.range->lo);
            CAPTURE(f.name);
            const std::string expected = "must be " + f.range->describe(f.unit);
            CHECK_THROWS_WITH_AS(validate(p), doctest::Contains(expected.c_str()),
                                 rockshed::ParameterError);
        }
    }

    TEST_CASE("ranges (core::Range, the schema's too) described as the schema writes them") {
        CHECK(rockshed::core::Range::positive().describe("m") == "> 0 m");
        CHECK(rockshed::core::Range::non_negative().describe("") == ">= 0");
        CHECK(rockshed::core::Range::closed(1.0, 3.0).describe("") == "in [1, 3]");
        CHECK(rockshed::core::Range::open(0.0, 10.0).describe("") == "in (0, 10)");
        // The same range the case schema holds (input::Range): an upper bound alone, none.
        CHECK(rockshed::core::Range{-std::numeric_limits<double>::infinity(), 90.0, true, false}
                  .describe("deg") == "< 90 deg");
        CHECK(rockshed::core::Range::any().describe("m") == "a finite number m");
        CHECK(rockshed::core::Range::closed(0.5, 1.0e6).describe("Pa") == "in [0.5, 1e+06] Pa");
        CHECK(rockshed::core::Range::open(0.0, 10.0).contains(5.0));
        CHECK_FALSE(rockshed::core::Range::open(0.0, 10.0).contains(10.0));
        CHECK(rockshed::core::Range::closed(1.0, 3.0).contains(3.0));
    }
}
