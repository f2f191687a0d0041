// Physics guards on tiny boxes: a run that leaves the physics it models stops with an
// error naming the likely cause, instead of being reported (docs/dem.md "Physics guards").
#include "rockshed/dem/guards.hpp"

#include "packing_fixtures.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/dem/body.hpp"
#include "rockshed/dem/packing.hpp"

#include <doctest/doctest.h>

using namespace rockshed::dem;
using rockshed::ComputationError;

namespace {

// A base of fixed discs from x = 0 to 0.2 m at y = 0, and one clump above it.
World base_and_clump(double clump_y) {
    World w;
    for (const BodyDef& b : make_fixed_line(0.0, 0.0, 0.2, 0.0, 0.02, 2650.0, BoundaryRole::Base))
        w.add_body(b);
    w.add_body(make_clump(0.1, clump_y, 0.02, 0.0, 2650.0));
    return w;
}

} // namespace

TEST_SUITE("dem/guards") {

    TEST_CASE("a clump resting on the base passes, one below it has left the box") {
        const World above = base_and_clump(0.05);
        const PhysicsGuard guard(above);
        CHECK_NOTHROW(guard.check(above, "test"));
        const World below = base_and_clump(-0.2); // 0.2 m under the base: > 2 d_max
        CHECK_THROWS_WITH_AS(guard.check(below, "test"),
                             doctest::Contains("test: a body left the box (through the base"),
                             ComputationError);
        CHECK_THROWS_WITH_AS(guard.check(below, "test"), doctest::Contains("normal_stiffness"),
                             ComputationError);
    }

    TEST_CASE("energy that grows without a source is refused, energy that stays passes") {
        World w = base_and_clump(0.05);
        const PhysicsGuard guard(w);
        const auto clump = static_cast<std::uint32_t>(w.body_count() - 1);
        w.set_body_velocity(clump, 0.1, 0.0, 0.0); // m v²/2 small against m g h
        CHECK_NOTHROW(guard.check(w, "test"));
        w.set_body_velocity(clump, 10.0, 0.0, 0.0); // 50 J/kg against ~1 J/kg
        CHECK_THROWS_WITH_AS(guard.check(w, "test"),
                             doctest::Contains("test: the energy of the free bodies grew"),
                             ComputationError);
    }

    TEST_CASE("grains through a soft base: the packing is refused, naming the stiffness") {
        PackingParams p = rockshed::test::small_box();
        p.material.normal_stiffness = 1e-3; // the case: every grain falls through
        p.time_step = 5e-5;
        CHECK_THROWS_WITH_AS(generate_packing(p), doctest::Contains("normal_stiffness k_n = 0.001"),
                             ComputationError);
    }

    TEST_CASE("very heavy grains: overlaps past crossed centres refuse the packing") {
        PackingParams p = rockshed::test::small_box();
        p.density = 1e12; // the case
        CHECK_THROWS_WITH_AS(generate_packing(p), doctest::Contains("past crossed centres"),
                             ComputationError);
    }

    TEST_CASE("the paper's small box passes every guard") {
        CHECK(rockshed::test::small_packing().report.interior.dry_density > 0.0);
    }
}
