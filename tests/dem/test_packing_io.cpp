// The packing as text (docs/dem.md "Packing file"): the exact round trip, the errors
// naming source and line, and the cache key (a hash of every parameter).
#include "rockshed/dem/packing.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/hash.hpp"

#include "packing_fixtures.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace rockshed::dem;
using rockshed::test::small_box;
using rockshed::test::small_packing;
using rockshed::test::with_line;

TEST_SUITE("dem/packing_io") {
    TEST_CASE("text round trip: exact, roles kept, and the same run continues") {
        const Packing& pk = small_packing();
        const Packing back = packing_from_text(packing_to_text(pk), "p.txt");
        REQUIRE(back.bodies.size() == pk.bodies.size());
        REQUIRE(back.contacts.size() == pk.contacts.size());
        for (std::size_t b = 0; b < pk.bodies.size(); ++b) {
            CHECK(back.bodies[b].role == pk.bodies[b].role);
            CHECK(back.bodies[b].motion == pk.bodies[b].motion);
            for (std::size_t d = 0; d < pk.bodies[b].discs.size(); ++d) {
                CHECK(back.bodies[b].discs[d].x == pk.bodies[b].discs[d].x);
                CHECK(back.bodies[b].discs[d].y == pk.bodies[b].discs[d].y);
            }
        }
        CHECK(back.report.interior.void_ratio == pk.report.interior.void_ratio);
        CHECK(packing_to_text(back) == packing_to_text(pk));
        World w1 = make_world(pk, WorldSettings{});
        World w2 = make_world(back, WorldSettings{});
        w1.run(200);
        w2.run(200);
        CHECK(w1.state_hash() == w2.state_hash());
        // The settled cushion stays at rest under the production parameters (the contact
        // history is restored, so there is no jolt from reset shear springs).
        double vmax = 0;
        for (std::uint32_t b = 0; b < w1.body_count(); ++b)
            vmax = std::max(vmax, std::hypot(w1.body_state(b).vx, w1.body_state(b).vy));
        CHECK(vmax < 2 * pk.params.rest_speed);
    }

    TEST_CASE("malformed packing texts are refused naming the source and the line") {
        const Packing& pk = small_packing();
        CHECK_THROWS_WITH_AS(packing_from_text("rockshed-dem-packing 2\nkey 0123\nparam format 2\n"
                                               "param width five\n",
                                               "bad.txt"),
                             "bad.txt:4: packing file: bad value of width",
                             rockshed::ComputationError);
        CHECK_THROWS_WITH_AS(packing_from_text("something else\n", "bad.txt"),
                             "bad.txt:1: packing file: expected 'rockshed-dem-packing', found "
                             "'something'",
                             rockshed::ComputationError);
        CHECK_THROWS_WITH_AS(packing_from_text("", "empty.txt"),
                             "empty.txt:0: packing file: unexpected end of file, expected "
                             "'rockshed-dem-packing'",
                             rockshed::ComputationError);
        // A file of format 1 (bodies without roles) is never read as if it had them.
        CHECK_THROWS_WITH_AS(
            packing_from_text(with_line(pk, 1, "rockshed-dem-packing 1"), "old.txt"),
            doctest::Contains("old.txt:1: packing file: format version 1 is not "
                              "read by this program (it reads 2"),
            rockshed::ComputationError);
        // The first body follows the magic, the key, a line per parameter, 9 reports and
        // the body count.
        const std::string params = packing_key_text({});
        const int first_body =
            2 + static_cast<int>(std::count(params.begin(), params.end(), '\n')) + 9 + 2;
        const std::string bad_role = "p.txt:" + std::to_string(first_body) +
                                     ": packing file: unknown boundary role 'bottom' (none, "
                                     "base, left_wall or right_wall)";
        CHECK_THROWS_WITH_AS(
            packing_from_text(with_line(pk, first_body, "body fixed bottom 1 0 0 0"), "p.txt"),
            bad_role.c_str(), rockshed::ComputationError);
        const std::string bad_key = "p.txt:" + std::to_string(first_body - 11) +
                                    ": packing file: parameters do not match the key (edited "
                                    "or from another version)";
        CHECK_THROWS_WITH_AS(packing_from_text(with_line(pk, 3, "param format 7"), "p.txt"),
                             bad_key.c_str(), rockshed::ComputationError);
    }

    TEST_CASE("the cache key: 16 hex digits of the hash of every parameter") {
        const std::string key = packing_key(small_box());
        CHECK(key.size() == 16);
        CHECK(key.find_first_not_of("0123456789abcdef") == std::string::npos);
        char hex[17];
        std::snprintf(hex, sizeof hex, "%016llx",
                      static_cast<unsigned long long>(rockshed::core::fnv1a(
                          packing_key_text(small_box()), rockshed::core::Fnv1a::dem_basis)));
        CHECK(key == hex);
        PackingParams p = small_box();
        p.material.normal_stiffness *= 1.01; // any parameter changes the key
        CHECK(packing_key(p) != key);
    }

} // TEST_SUITE
