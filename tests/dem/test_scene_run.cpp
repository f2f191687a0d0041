// The stages of a block scene: cells, boundary, placing the block, the probe, the stop rule.
#include "dem/scene_run.hpp"

#include "error_key.hpp"
#include "rockshed/core/error.hpp"
#include "scene_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rockshed;
using namespace rockshed::dem;
using namespace rockshed::dem::detail;
using doctest::Approx;

namespace {

DemSample sample(double t, double S, double v, double force = 1e4) {
    DemSample s;
    s.time = t;
    s.penetration = S;
    s.velocity = v;
    s.impact_force = force;
    return s;
}

} // namespace

TEST_SUITE("dem/scene_run") {
    TEST_CASE("observation cells: the row under the top row, the cells wholly under the block") {
        // T = 0.2 m in cells of 0.05 m: rows 0…3, the top one excluded, so y in [0.1, 0.15];
        // a 0.3 m block centred at 0.5 m covers [0.35, 0.65]: six whole cells.
        const ObservationCells c = observation_cells(0.05, 1.0, 0.2, 0.5, 0.3);
        CHECK(c.y0 == Approx(0.1));
        CHECK(c.y1 == Approx(0.15));
        REQUIRE(c.x.size() == 6);
        CHECK(c.x.front().first == Approx(0.35));
        CHECK(c.x.back().second == Approx(0.65));
        // Narrower than a cell: the cell under its centre.
        const ObservationCells n = observation_cells(0.05, 1.0, 0.2, 0.52, 0.03);
        REQUIRE(n.x.size() == 1);
        CHECK(n.x[0].first == Approx(0.5));
        CHECK_THROWS_WITH_AS(observation_cells(0.15, 1.0, 0.2, 0.5, 0.3),
                             "the cushion holds fewer than two rows of cells", ParameterError);
        CHECK(test::error_key([] { observation_cells(0.15, 1.0, 0.2, 0.5, 0.3); }) == "cell_size");
    }

    TEST_CASE("the boundary is found by role, whatever the positions") {
        World w;
        BodyDef base, wall, grain;
        base.discs = {{0.0, 5.0, 0.01}}; // above everything: the role decides, not y
        base.motion = Motion::Fixed;
        base.role = BoundaryRole::Base;
        wall.discs = {{0.0, -5.0, 0.01}};
        wall.motion = Motion::Fixed;
        wall.role = BoundaryRole::RightWall;
        grain.discs = {{1.0, 0.0, 0.01}};
        w.add_body(grain);
        w.add_body(base);
        w.add_body(wall);
        SceneLayout layout;
        find_boundary(w, layout);
        CHECK(layout.base == std::vector<std::uint32_t>{1});
        CHECK(layout.walls == std::vector<std::uint32_t>{2});
        World none;
        none.add_body(grain);
        SceneLayout empty;
        CHECK_THROWS_WITH_AS(find_boundary(none, empty), "no base (no body with the role base)",
                             ParameterError);
        CHECK(test::error_key([&] { find_boundary(none, empty); }) == "packing");
    }

    TEST_CASE("the base bins: W in equal bins, each base body in the bin of its centre") {
        // Base discs at x = -0.01 … 1.01 (the corners outside [0, W] = [0, 1]); bins of
        // 0.3 m asked: round(1 / 0.3) = 3 bins of 1/3 m.
        World w;
        for (const BodyDef& b :
             make_fixed_line(-0.01, -0.01, 1.01, -0.01, 0.02, 2650.0, BoundaryRole::Base))
            w.add_body(b);
        SceneLayout layout;
        find_boundary(w, layout);
        bin_base(w, 1.0, 0.3, layout);
        CHECK(layout.base_bins == 3);
        CHECK(layout.base_bin_width == Approx(1.0 / 3.0));
        REQUIRE(layout.base_bin.size() == 52);
        CHECK(layout.base_bin.front() == 0); // the corner disc at x = -0.01
        CHECK(layout.base_bin[17] == 0);     // x = 0.33 < 1/3
        CHECK(layout.base_bin[18] == 1);     // x = 0.35
        CHECK(layout.base_bin.back() == 2);  // the corner disc at x = 1.01
        for (std::size_t k = 1; k + 1 < layout.base.size(); ++k) {
            const double x = w.body_state(layout.base[k]).x;
            CHECK(x >= layout.base_bin[k] / 3.0);
            CHECK(x < (layout.base_bin[k] + 1) / 3.0);
        }
        CHECK_THROWS_WITH_AS(bin_base(w, 1.0, 0.0, layout),
                             "the bins of the base force must be in (0, W] m, got 0",
                             ParameterError);
        CHECK(test::error_key([&] { bin_base(w, 1.0, 0.0, layout); }) == "base_bin_width");
    }

    TEST_CASE("the block is placed `gap` above the highest grain under it, without overlap") {
        const Packing& pk = test::small_cushion();
        const World w = make_world(pk, WorldSettings{});
        const SceneParams p = test::small_scene(LoadingMode::FreeFall, 4.0);
        const PlacedBlock placed = place_block(w, p.block, 0.5, p.gap);
        double clearance = 1e9, lowest = 1e9;
        for (const DiscDef& b : placed.block.def.discs) {
            lowest = std::min(lowest, b.y - b.radius);
            for (std::uint32_t d = 0; d < w.disc_count(); ++d)
                if (w.body_motion(w.disc_body(d)) == Motion::Free)
                    clearance =
                        std::min(clearance, std::hypot(w.disc_x(d) - b.x, w.disc_y(d) - b.y) -
                                                b.radius - w.disc_radius(d));
        }
        // Lifted vertically by the gap from touching: the closest pair is gap apart
        // along y, slightly less along their line of centres.
        CHECK(clearance > 0.0);
        CHECK(clearance <= p.gap + 1e-12);
        CHECK(lowest == Approx(placed.contact_level + p.gap).epsilon(1e-12));
    }

    TEST_CASE("the probe: trapezoid interval means and impulse, contact from the first step") {
        // A disc pressing a fixed base disc with overlap δ, so heavy (ρ = 1e15 kg/m³) that
        // it moves by 1e-17 m in the test: the block force is k δ from the first step, and
        // 0 before it. Over intervals of 5 steps the trapezoid gives (F/2 + 4 F)/5 = 0.9 F
        // first (from 0 before the first step), then F; the base (its force before the
        // first step taken as its first) F.
        WorldSettings ws;
        ws.gravity_y = 0.0;
        ws.material.normal_damping_ratio = 0.0; // its dashpot would see its huge mass
        World w(ws);
        const double r = 0.01, delta = 1e-5, F = ws.material.normal_stiffness * delta;
        BodyDef base, block;
        base.discs = {{0.0, 0.0, r}};
        base.motion = Motion::Fixed;
        base.role = BoundaryRole::Base;
        block.discs = {{0.0, 2 * r - delta, r}};
        block.density = 1e15;
        w.add_body(base);
        SceneLayout layout;
        find_boundary(w, layout);
        layout.block = w.add_body(block);
        layout.block_first_disc = 1;
        layout.block_discs = 1;
        layout.contact_level = r - delta; // the block's lowest point: S = 0 at rest
        layout.cells = observation_cells(0.01, 0.1, 0.05, 0.0, 0.02);
        SceneProbe probe(layout, 5, ws.time_step);
        for (int k = 0; k < 10; ++k) {
            w.step();
            CHECK(probe.after_step(w) == (k == 0));
            if (k % 5 == 4)
                probe.close_interval(w);
        }
        const SteppedRun& run = probe.run();
        CHECK(run.contact_step == 0);
        CHECK(run.contact_time == 0.0);
        REQUIRE(run.samples.size() == 2);
        CHECK(run.samples[0].impact_force == Approx(0.9 * F).epsilon(1e-9));
        CHECK(run.samples[1].impact_force == Approx(F).epsilon(1e-9));
        CHECK(run.samples[0].transmitted_force == Approx(F).epsilon(1e-9));
        CHECK(run.samples[1].time == Approx(10 * ws.time_step));
        CHECK(std::abs(run.samples[1].penetration) < 1e-15);
        CHECK(run.impulse == Approx(9.5 * F * ws.time_step).epsilon(1e-9));
        CHECK(run.steps.size() == 10);
    }

    TEST_CASE("stop rule: a given duration, the cap, the end penetration") {
        SceneParams p;
        p.velocity = 10.0;
        p.duration = 0.01;
        StopState st;
        CHECK(stop_rule(sample(0.004, 0.04, 10.0), 0.005, p, 0.2, st) == EndReason::None);
        CHECK(stop_rule(sample(0.009, 0.09, 10.0), 0.01, p, 0.2, st) == EndReason::Duration);
        p.duration = 0.0;
        p.max_duration = 0.02;
        CHECK(stop_rule(sample(0.019, 0.1, 1.0), 0.02, p, 0.2, st) == EndReason::MaxDuration);
        p.mode = LoadingMode::ConstantVelocity;
        st = {};
        CHECK(stop_rule(sample(0.0199, 0.199, 10.0), 0.01, p, 0.2, st) == EndReason::None);
        CHECK(stop_rule(sample(0.02, 0.2, 10.0), 0.0101, p, 0.2, st) == EndReason::EndPenetration);
        CHECK(end_reason_text(EndReason::EndPenetration, 0.2) == "the end penetration S = 0.2 m");
    }

    TEST_CASE("stop rule in free fall: rebound over, left the cushion, at rest") {
        SceneParams p;
        p.velocity = 10.0;
        p.max_duration = 1.0;
        // Down to S = 0.1 m at 10 ms (v = 0), up, and down again after 20 ms.
        StopState st;
        CHECK(stop_rule(sample(0.005, 0.07, 5.0), 0.005, p, 0.0, st) == EndReason::None);
        CHECK(stop_rule(sample(0.010, 0.10, 0.0), 0.010, p, 0.0, st) == EndReason::None);
        CHECK(st.reached_max);
        CHECK(stop_rule(sample(0.015, 0.09, -2.0), 0.015, p, 0.0, st) == EndReason::None);
        CHECK(st.moved_up);
        CHECK(st.time_of_max == 0.010);
        // Moving down again before 2 × 10 ms does not end it; after, it does.
        CHECK(stop_rule(sample(0.018, 0.085, 0.5), 0.018, p, 0.0, st) == EndReason::None);
        CHECK(stop_rule(sample(0.021, 0.086, 0.5), 0.021, p, 0.0, st) == EndReason::ReboundOver);
        // Still moving up but no force on the block: it left the cushion.
        StopState up = st;
        CHECK(stop_rule(sample(0.021, 0.08, -1.0, 0.0), 0.021, p, 0.0, up) ==
              EndReason::LeftCushion);
        // Never moved up, nearly still: at rest (|v| < 1 % of v0).
        StopState rest;
        CHECK(stop_rule(sample(0.010, 0.10, 0.0), 0.01, p, 0.0, rest) == EndReason::None);
        CHECK(stop_rule(sample(0.020, 0.10, 0.05), 0.02, p, 0.0, rest) == EndReason::AtRest);
        CHECK(end_reason_text(EndReason::AtRest, 0.0) == "the block is at rest");
    }
}
