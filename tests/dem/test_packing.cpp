#include "rockshed/dem/packing.hpp"

#include "error_key.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"

#include "packing_fixtures.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

using namespace rockshed::dem;
using doctest::Approx;

using rockshed::test::small_box;
using rockshed::test::small_packing;
using rockshed::test::text_without_runtime;

TEST_SUITE("dem/packing") {
    TEST_CASE("a small packing: trimmed to T, at rest, measures consistent") {
        const Packing& pk = small_packing();
        const PackingReport& r = pk.report;
        CHECK(r.clumps > 30);
        CHECK(r.discs == 3 * r.clumps + r.boundary_discs);
        CHECK(r.deposition_at_rest);
        CHECK(r.settled_at_rest);
        CHECK(r.max_speed < pk.params.rest_speed);
        for (const BodyDef& b : pk.bodies) {
            if (b.motion != Motion::Free)
                continue;
            double cy = 0;
            for (const DiscDef& d : b.discs)
                cy += d.y / 3.0;
            CHECK(cy <= pk.params.thickness); // trimmed at T, then only settled down
            for (const DiscDef& d : b.discs) {
                CHECK(d.x > -d.radius);
                CHECK(d.x < pk.params.width + d.radius);
            }
        }
        // ρ_d = ρ_s / (1 + e) (identity of the two measures).
        CHECK(r.interior.dry_density == Approx(2650.0 / (1.0 + r.interior.void_ratio)));
        CHECK(r.box.dry_density == Approx(2650.0 / (1.0 + r.box.void_ratio)));
        // A window around everything holds the whole solid area Σ π r².
        const World w = make_world(pk, WorldSettings{});
        double total = 0;
        for (const BodyDef& b : pk.bodies)
            if (b.motion == Motion::Free)
                for (const DiscDef& d : b.discs)
                    total += rockshed::units::pi * d.radius * d.radius;
        CHECK(measure_window(w, 2650.0, -1, 1, -1, 1).solid_area == Approx(total));
    }

    TEST_CASE("every boundary body knows whether it is the base or a wall") {
        const Packing& pk = small_packing();
        const double W = pk.params.width, d = pk.params.boundary_disc_diameter;
        std::size_t base = 0, left = 0, right = 0;
        for (const BodyDef& b : pk.bodies) {
            if (b.motion == Motion::Free) {
                CHECK(b.role == BoundaryRole::None);
                continue;
            }
            const DiscDef& c = b.discs.front();
            CAPTURE(c.x);
            CAPTURE(c.y);
            CHECK(b.role != BoundaryRole::None);
            if (b.role == BoundaryRole::Base) {
                ++base;
                CHECK(c.y < 0.0);
            } else {
                ++(b.role == BoundaryRole::LeftWall ? left : right);
                CHECK(c.y > 0.0);
                CHECK((b.role == BoundaryRole::LeftWall ? c.x < 0.0 : c.x > W));
            }
        }
        // The base's centres run from −d/2 to W + d/2, spaced <= d: at least (W + d)/d + 1
        // discs; the walls are alike, trimmed to the same height.
        CHECK(static_cast<double>(base) >= (W + d) / d + 1.0 - 1e-9);
        CHECK(left == right);
        CHECK(left > 0);
        CHECK(base + left + right == pk.report.boundary_discs);
    }

    TEST_CASE("the same seed gives the same packing, another seed another") {
        const Packing again = generate_packing(small_box());
        CHECK(text_without_runtime(small_packing()) == text_without_runtime(again));
        CHECK(packing_key(small_box(1)) != packing_key(small_box(2)));
    }

    TEST_CASE("a cushion that never settled is refused with its cause") {
        PackingParams p = small_box();
        p.max_deposition_time = 0.01; // the grains are still falling when time runs out
        p.max_settle_time = 0.01;
        CHECK_THROWS_WITH_AS(
            generate_packing(p),
            doctest::Contains(": the cushion never settled (the deposition stopped at "
                              "max_deposition_time = 0.01 s before rest; the settling stopped at "
                              "max_settle_time = 0.01 s with the fastest clump at"),
            rockshed::ComputationError);
        PackingReport r = small_packing().report; // settled: e = 0.22
        CHECK_NOTHROW(require_settled(r, small_box()));
        r.interior.void_ratio = 30.0;
        CHECK_THROWS_WITH_AS(require_settled(r, small_box()),
                             doctest::Contains("packing: interior void ratio 30 is past 1: the "
                                               "cushion never settled (raise"),
                             rockshed::ComputationError);
    }

    TEST_CASE("bad packing parameters are refused with the field named") {
        PackingParams p;
        p.d_max = 0.01;
        CHECK_THROWS_WITH_AS(generate_packing(p), "must be >= d_min = 0.02 m, got 0.01",
                             rockshed::ParameterError);
        CHECK(rockshed::test::error_key([&] { generate_packing(p); }) == "d_max");
        p = {};
        p.width = 0.1;
        CHECK_THROWS_WITH_AS(generate_packing(p), doctest::Contains("must hold at least two"),
                             rockshed::ParameterError);
        CHECK(rockshed::test::error_key([&] { generate_packing(p); }) == "width");
        p = {};
        p.time_step = 1e-3;
        CHECK_THROWS_WITH_AS(generate_packing(p), doctest::Contains("exceeds the stability limit"),
                             rockshed::ParameterError);
    }

    TEST_CASE("a cushion past the bound of discs is refused before anything is allocated") {
        PackingParams p;
        CHECK(packing_disc_estimate(p) < max_packing_discs);
        p.width = 1.0e6; // the case: 6e8 discs
        CHECK(packing_disc_estimate(p) > 1.0e8);
        CHECK_THROWS_WITH_AS(validate(p), doctest::Contains("more than the bound of 200000"),
                             rockshed::ParameterError);
        CHECK(rockshed::test::error_key([&] { generate_packing(p); }) == "width");
        // A smaller d_min makes more discs: the bound is on the count, not the size.
        p = {};
        p.d_min = p.d_max = 0.001;
        p.boundary_disc_diameter = 0.001;
        CHECK(rockshed::test::error_key([&] { validate(p); }) == "width");
    }

    TEST_CASE("energy of a small packing, released without damping, friction and gravity") {
        // The settled packing stores elastic energy in its contacts; without gravity,
        // damping and friction (μ = 0 drops the shear springs at the first step, so E0
        // is taken after it) kinetic + elastic energy is conserved to 1e-4 over 1e4
        // steps; ω0 Δt ≈ 0.005 for the lightest pair (ω0 = √(k_n/m_eff)).
        WorldSettings s;
        s.gravity_y = 0.0;
        s.material.normal_damping_ratio = 0.0;
        s.material.shear_damping_ratio = 0.0;
        s.material.friction_coefficient = 0.0;
        s.time_step = 1.0e-6;
        World w = make_world(small_packing(), s);
        w.step();
        const auto energy = [&] { return w.kinetic_energy() + w.elastic_energy(); };
        const double e0 = energy();
        REQUIRE(e0 > 0.0);
        double worst = 0.0;
        for (int k = 0; k < 10000; ++k) {
            w.step();
            worst = std::max(worst, std::abs(energy() - e0) / e0);
        }
        CHECK(w.kinetic_energy() > 0.1 * e0); // the released springs really moved it
        CHECK(worst < 1e-4);
    }

    TEST_CASE("calibration of the deposition friction toward a target void ratio") {
        PackingParams p = small_box(2);
        p.calibrate_deposition_friction = true;
        p.void_ratio_tolerance = 0.01;
        p.target_void_ratio = 0.27; // looser than the default deposition gives
        const Packing pk = generate_packing(p);
        CAPTURE(pk.report.interior.void_ratio);
        CHECK(pk.report.calibration_runs >= 2);
        CHECK(pk.report.deposition_friction_used > p.deposition_friction_coefficient);
        if (pk.report.target_reached)
            CHECK(std::abs(pk.report.interior.void_ratio - 0.27) <= 0.01);
        else
            CHECK(pk.report.calibration_runs == p.max_calibration_runs);
        // Out of reach (denser than frictionless deposition): stops at μ = 0, says so.
        p.target_void_ratio = 0.05;
        const Packing dense = generate_packing(p);
        CHECK_FALSE(dense.report.target_reached);
        CHECK(dense.report.deposition_friction_used == 0.0);
        CHECK(dense.report.calibration_runs < p.max_calibration_runs); // stopped at the bound
    }

    TEST_CASE("lower deposition friction packs denser") {
        PackingParams loose = small_box(3), dense = small_box(3);
        loose.deposition_friction_coefficient = 0.3;
        dense.deposition_friction_coefficient = 0.0;
        CHECK(generate_packing(dense).report.box.void_ratio <
              generate_packing(loose).report.box.void_ratio);
    }
}
