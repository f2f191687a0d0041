// The scene's field table: every number of [dem.scene] once, reaching its member of
// SceneParams, with the range check_scene() enforces.
#include "rockshed/dem/scene_fields.hpp"

#include "error_key.hpp"
#include "scene_fixtures.hpp"

#include "rockshed/core/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

using namespace rockshed::dem;
namespace test = rockshed::test;

namespace {

// A value just outside a range: below its lower end (the end itself when open), else
// above its upper end.
double outside(const rockshed::core::Range& r) {
    if (std::isfinite(r.lo))
        return r.lo_inclusive ? r.lo - 1.0 : r.lo;
    return r.hi_inclusive ? r.hi + 1.0 : r.hi;
}

} // namespace

TEST_SUITE("dem/scene_fields") {

    TEST_CASE("each field reaches its own member: set through the table, read back, others kept") {
        std::set<std::string> keys;
        for (const SceneField& f : scene_field_table()) {
            CAPTURE(f.key);
            CHECK(keys.insert(std::string(f.key)).second); // each key once
            CHECK_FALSE(f.meaning.empty());
            SceneParams p = test::small_scene(LoadingMode::FreeFall, 4.0);
            const SceneParams before = p;
            const double v = f.get(p) * 1.5 + 0.25;
            f.set(p, v);
            CHECK(f.get(p) == v);
            for (const SceneField& g : scene_field_table())
                if (g.key != f.key)
                    CHECK(g.get(p) == g.get(before));
        }
        CHECK(scene_field("cell_size").get(test::small_scene(LoadingMode::FreeFall, 4.0)) == 0.05);
        CHECK(scene_field("velocity").get(test::small_scene(LoadingMode::FreeFall, 4.0)) == 4.0);
        CHECK_THROWS_AS(scene_field("mode"), std::logic_error); // a choice, not a number
    }

    TEST_CASE("the defaults of SceneParams lie in their ranges (the velocity is the case's)") {
        for (const SceneField& f : scene_field_table()) {
            CAPTURE(f.key);
            if (f.key != "velocity")
                CHECK(f.range.contains(f.get(SceneParams{})));
        }
    }

    TEST_CASE("check_scene() refuses a value outside a field's range, at its key, with the range") {
        const PackingParams pk = test::small_cushion_params();
        const WorldSettings ws;
        REQUIRE_NOTHROW(check_scene(test::small_scene(LoadingMode::FreeFall, 4.0), pk, ws));
        for (const SceneField& f : scene_field_table()) {
            CAPTURE(f.key);
            SceneParams p = test::small_scene(LoadingMode::FreeFall, 4.0);
            f.set(p, outside(f.range));
            CHECK(test::error_key([&] { check_scene(p, pk, ws); }) == std::string(f.key));
            f.set(p, std::numeric_limits<double>::infinity());
            CHECK(test::error_key([&] { check_scene(p, pk, ws); }) == std::string(f.key));
        }
        SceneParams p = test::small_scene(LoadingMode::FreeFall, 4.0);
        p.max_duration = 0.0;
        CHECK_THROWS_WITH_AS(check_scene(p, pk, ws), "must be > 0 s", rockshed::ParameterError);
        p = test::small_scene(LoadingMode::FreeFall, 4.0);
        p.arrival_threshold = -1.0;
        CHECK_THROWS_WITH_AS(check_scene(p, pk, ws), "must be > 0 N/m", rockshed::ParameterError);
        p = test::small_scene(LoadingMode::FreeFall, -2.0);
        CHECK_THROWS_WITH_AS(check_scene(p, pk, ws),
                             "the impact (or loading) velocity must be > 0 m/s, got -2",
                             rockshed::ParameterError);
        CHECK(scene_field_requirement(scene_field("surface_spacing_ratio")) == "must be in (0, 2]");
    }
}
