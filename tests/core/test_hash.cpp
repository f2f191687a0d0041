// The one hash: 64-bit FNV-1a against the published test values of its authors.
#include "rockshed/core/hash.hpp"

#include <doctest/doctest.h>

#include <string>

using rockshed::core::Fnv1a;
using rockshed::core::fnv1a;

TEST_SUITE("core/hash") {

    TEST_CASE("FNV-1a 64 of byte strings: the published test vectors") {
        CHECK(fnv1a("") == 0xcbf29ce484222325ull); // the offset basis
        CHECK(fnv1a("a") == 0xaf63dc4c8601ec8cull);
        CHECK(fnv1a("foobar") == 0x85944171f73967e8ull);
    }

    TEST_CASE("the DEM's hashes start from their own basis") {
        CHECK(Fnv1a::dem_basis != Fnv1a::offset_basis);
        CHECK(fnv1a("", Fnv1a::dem_basis) == Fnv1a::dem_basis);
        Fnv1a h(Fnv1a::dem_basis);
        h.add_byte('a');
        // one step by hand: (basis xor 'a') * prime, modulo 2^64
        CHECK(h.value() == ((Fnv1a::dem_basis ^ 0x61u) * Fnv1a::prime));
    }

    TEST_CASE("a double is hashed as its 8 IEEE-754 bytes, least significant first") {
        Fnv1a h;
        h.add(1.0); // 0x3FF0000000000000
        CHECK(h.value() == fnv1a(std::string("\0\0\0\0\0\0\xF0\x3F", 8)));
        Fnv1a split;
        split.add(std::vector<double>{1.0, -2.5});
        Fnv1a one_by_one;
        one_by_one.add(1.0);
        one_by_one.add(-2.5);
        CHECK(split.value() == one_by_one.value());
        Fnv1a swapped;
        swapped.add(std::vector<double>{-2.5, 1.0});
        CHECK(swapped.value() != split.value()); // the order counts
    }

} // TEST_SUITE
