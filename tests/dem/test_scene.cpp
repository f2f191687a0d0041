#include "rockshed/dem/scene.hpp"

#include "error_key.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "scene_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rockshed;
using namespace rockshed::dem;
using doctest::Approx;

TEST_SUITE("dem/scene") {
    TEST_CASE("block of discs: mass as given, inertia of the solid square, envelope = outline") {
        BlockSpec spec;
        spec.profile = core::BlockProfile::flat(1.0);
        spec.mass = 3000.0;
        spec.surface_disc_diameter = 0.05;
        const BlockBody b = build_block(spec, 2.0, 0.5);
        const double H = b.height;
        CHECK(H == Approx(1.0)); // profile height 0 + D: the paper's square block
        CHECK(b.mass == Approx(3000.0).epsilon(1e-12));
        // Closed form: a D × H rectangle of mass M has I = M (D² + H²) / 12.
        CHECK(b.solid_inertia == Approx(3000.0 * (1.0 + H * H) / 12.0).epsilon(1e-12));
        CHECK(b.inertia == Approx(b.solid_inertia).epsilon(1e-6));
        CHECK(b.edge_rounding == Approx(0.025));
        double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
        for (const DiscDef& d : b.def.discs) {
            xmin = std::min(xmin, d.x - d.radius), xmax = std::max(xmax, d.x + d.radius);
            ymin = std::min(ymin, d.y - d.radius), ymax = std::max(ymax, d.y + d.radius);
        }
        CHECK(xmin == Approx(1.5).epsilon(1e-12));
        CHECK(xmax == Approx(2.5).epsilon(1e-12));
        CHECK(ymin == Approx(0.5).epsilon(1e-12));
        CHECK(ymax == Approx(1.5).epsilon(1e-12));
        // Spacing <= radius: the perimeter of the eroded square / r discs at least.
        CHECK(static_cast<double>(b.surface_discs) >= 4.0 * (1.0 - 0.05) / 0.025 - 1e-9);
    }

    TEST_CASE("block of discs: the cap (type 2) keeps its lowest point and width") {
        BlockSpec spec;
        spec.profile = core::BlockProfile::capped_cylinder(1.0, 0.8, 0.175);
        spec.mass = 2000.0;
        const BlockBody b = build_block(spec, 0.0, 0.0);
        double ymin = 1e9, xmax = -1e9;
        for (const DiscDef& d : b.def.discs)
            ymin = std::min(ymin, d.y - d.radius), xmax = std::max(xmax, d.x + d.radius);
        // The cap's arc is sampled at 1°: chords sit inside the arc by ρ(1 − cos 0.5°).
        CHECK(std::abs(ymin) < (0.8 - 0.025) * (1.0 - std::cos(units::deg_to_rad(0.5))) + 1e-12);
        CHECK(xmax == Approx(0.5).epsilon(1e-9));
        CHECK(b.inertia == Approx(b.solid_inertia).epsilon(1e-6));
    }

    TEST_CASE("block of discs: bad input is a clear error") {
        BlockSpec spec;
        spec.mass = -5.0;
        CHECK_THROWS_WITH_AS(build_block(spec, 0, 0), "block mass must be > 0 kg, got -5",
                             ParameterError);
        spec.mass = 100.0;
        spec.profile = core::BlockProfile::polyline({{0.0, 0.0}, {0.1, 0.3}, {0.5, 0.4}});
        CHECK_THROWS_WITH_AS(build_block(spec, 0, 0),
                             doctest::Contains("the DEM block needs a convex outline"),
                             ParameterError);
    }

    TEST_CASE("bad scenes: wider than the box, thinner than 3 particles, negative mass") {
        PackingParams pk = test::small_cushion_params();
        const WorldSettings ws;
        SceneParams s = test::small_scene(LoadingMode::FreeFall, 5.0);
        s.block.profile = core::BlockProfile::flat(1.2);
        CHECK_THROWS_WITH_AS(check_scene(s, pk, ws),
                             "the block (D = 1.2 m) is wider than the box W = 1 m minus two "
                             "particles (0.92 m)",
                             ParameterError);
        CHECK(test::error_key([&] { check_scene(s, pk, ws); }) == "width");
        s = test::small_scene(LoadingMode::FreeFall, 5.0);
        pk.thickness = 0.1;
        CHECK_THROWS_WITH_AS(check_scene(s, pk, ws),
                             "the cushion T = 0.1 m is thinner than 3 particles (3 d_max = 0.12 m)",
                             ParameterError);
        CHECK(test::error_key([&] { check_scene(s, pk, ws); }) == "thickness");
        pk = test::small_cushion_params();
        s.block.mass = -150.0;
        CHECK_THROWS_WITH_AS(check_scene(s, pk, ws),
                             "the block mass must be > 0 kg per metre, got -150", ParameterError);
        CHECK(test::error_key([&] { check_scene(s, pk, ws); }) == "mass");
        s = test::small_scene(LoadingMode::FreeFall, 5.0);
        s.min_size_ratio = 20.0;
        CHECK_THROWS_WITH_AS(check_scene(s, pk, ws),
                             doctest::Contains("D / d_max = 7.5 is below min_size_ratio = 20"),
                             ParameterError);
        CHECK(test::error_key([&] { check_scene(s, pk, ws); }) == "d_max");
        s = test::small_scene(LoadingMode::FreeFall, 5.0);
        const std::vector<std::string> w = check_scene(s, pk, ws); // W = 1.0 m < 4 D = 1.2 m
        REQUIRE(w.size() == 1);
        CHECK(w[0].find("narrower than 4 D = 1.2 m") != std::string::npos);
    }

    TEST_CASE("scene defaults: W = max(5 m, 4 D) in 0.1 m, the end penetration") {
        CHECK(default_cushion_width(1.0) == 5.0);
        CHECK(default_cushion_width(1.26) == Approx(5.1)); // 4 D = 5.04 m, rounded up
        CHECK(default_cushion_width(2.0) == Approx(8.0));  // 4 D exactly: not rounded up
        CHECK_THROWS_WITH_AS(default_cushion_width(0.0), "the block width D must be > 0 m, got 0",
                             ParameterError);
        CHECK(test::error_key([] { default_cushion_width(0.0); }) == "width");
        // Profile height + 0.15 m, at most T/2.
        const core::BlockProfile cap = core::BlockProfile::capped_cylinder(1.0, 0.8, 0.175);
        CHECK(default_end_penetration(cap, 0.9) == Approx(cap.profile_height() + 0.15));
        CHECK(default_end_penetration(cap, 0.4) == Approx(0.2));
        CHECK_THROWS_AS(default_end_penetration(cap, -1.0), ParameterError);
        SceneParams p;
        CHECK(end_penetration(p, cap, 0.9) == default_end_penetration(cap, 0.9));
        p.end_penetration = 0.12;
        CHECK(end_penetration(p, cap, 0.9) == 0.12);
    }

    TEST_CASE("constant-velocity mode holds the velocity exactly") {
        const double v0 = 2.0;
        SceneParams s = test::small_scene(LoadingMode::ConstantVelocity, v0);
        s.duration = 0.02;
        const DemRunResult r =
            run_scene(s, test::small_envelope(), test::small_cushion(), WorldSettings{});
        REQUIRE(r.samples.size() >= 35);
        double f_max = 0.0;
        for (std::size_t j = 0; j < r.samples.size(); ++j) {
            CHECK(r.samples[j].velocity == v0); // exact: prescribed, never integrated
            f_max = std::max(f_max, r.samples[j].impact_force);
            if (j > 0) // the block drifts exactly v0 × interval (round-off of x += v Δt only)
                CHECK(r.samples[j].penetration - r.samples[j - 1].penetration ==
                      Approx(v0 * 5e-4).epsilon(1e-9));
        }
        CHECK(f_max > 1.0e3); // it is loading the cushion
        CHECK(r.summary.final_momentum == r.summary.initial_momentum);
    }

    TEST_CASE("the derived values of a run: time steps, dashpots, the end penetration") {
        const double v0 = 2.0;
        SceneParams s = test::small_scene(LoadingMode::ConstantVelocity, v0);
        const WorldSettings ws;
        const DemRunResult r = run_scene(s, test::small_envelope(), test::small_cushion(), ws);
        const DerivedParameters& d = r.scene.derived;
        CHECK(r.scene.stable_time_step == Approx(ws.time_step_safety * d.critical_time_step));
        CHECK(d.critical_time_step > ws.time_step);
        // The lightest body is a clump of three discs of at least d_min.
        const double d_min = test::small_cushion_params().d_min;
        CHECK(d.lightest_body_mass >= 3.0 * 2650.0 * units::pi * 0.25 * d_min * d_min);
        CHECK(d.normal_dashpot ==
              Approx(2.0 * std::sqrt(0.5 * d.lightest_body_mass * ws.material.normal_stiffness)));
        CHECK(d.shear_dashpot ==
              Approx(2.0 * std::sqrt(0.5 * d.lightest_body_mass * ws.material.shear_stiffness)));
        // Constant velocity without an end penetration: min(profile height + 0.15, T/2).
        CHECK(d.end_penetration_automatic);
        CHECK(d.end_penetration == Approx(0.1)); // T/2 = 0.1 m < 0.15 m
        CHECK(r.summary.end_reason == "the end penetration S = 0.1 m");
        CHECK(r.samples.back().penetration >= d.end_penetration);
    }

    TEST_CASE("momentum: impulse of the impact force = momentum change + weight impulse") {
        SceneParams s = test::small_scene(LoadingMode::FreeFall, 4.0);
        s.duration = 0.03;
        const DemRunResult r =
            run_scene(s, test::small_envelope(), test::small_cushion(), WorldSettings{});
        const DemRunSummary& m = r.summary;
        REQUIRE(m.peak_impact_force > 0.0);
        // ∫F dt = M (v0 − v_end) + M g t (velocity Verlet, trapezoid of the step forces).
        const double rhs = m.initial_momentum - m.final_momentum + m.weight_impulse;
        CHECK(m.impulse == Approx(rhs).epsilon(1e-9));
        // The interval means carry the same impulse.
        double sum = 0.0;
        for (const DemSample& x : r.samples)
            sum += x.impact_force * 5e-4;
        CHECK(sum == Approx(m.impulse).epsilon(1e-9));
        CHECK(m.impulse > 0.3 * m.initial_momentum); // the cushion stopped a good part of it
    }

    TEST_CASE("a block resting on the cushion: at rest, base + walls carry block + sand") {
        SceneParams s = test::small_scene(LoadingMode::FreeFall, 0.05);
        s.duration = 1.0; // the heavy block rocks slowly: its dashpots see the grains' mass
        const dem::Packing& pk = test::small_cushion();
        const DemRunResult r = run_scene(s, test::small_envelope(), pk, WorldSettings{});
        double sand = 0.0;
        for (const BodyDef& b : pk.bodies)
            if (b.motion == Motion::Free)
                for (const DiscDef& d : b.discs)
                    sand += pk.params.density * units::pi * d.radius * d.radius;
        const double total = (sand + 150.0) * units::standard_gravity;
        // The last 10 ms (20 samples).
        double base = 0.0, walls = 0.0, vmax = 0.0;
        for (std::size_t j = r.samples.size() - 20; j < r.samples.size(); ++j) {
            base += r.samples[j].transmitted_force / 20.0;
            walls += r.samples[j].wall_vertical_force / 20.0;
            vmax = std::max(vmax, std::abs(r.samples[j].velocity));
        }
        CHECK(vmax < 1e-3);
        // Vertical equilibrium of block + sand: the boundary carries the total weight.
        CHECK(base + walls == Approx(total).epsilon(0.01));
        // The base alone: the side walls hold a few % by friction (Janssen); printed so
        // that a change is seen.
        MESSAGE("base carries ", base / total, " of the total weight, side walls ", walls / total);
        CHECK(base == Approx(total).epsilon(0.05));
    }
}

TEST_SUITE("dem/scene") {
    TEST_CASE("a run is deterministic: the same scene gives bit-identical samples") {
        SceneParams s = test::small_scene(LoadingMode::FreeFall, 4.0);
        s.duration = 0.01;
        const DemRunResult a =
            run_scene(s, test::small_envelope(), test::small_cushion(), WorldSettings{});
        const DemRunResult b =
            run_scene(s, test::small_envelope(), test::small_cushion(), WorldSettings{});
        REQUIRE(a.samples.size() == b.samples.size());
        for (std::size_t j = 0; j < a.samples.size(); ++j) {
            CHECK(a.samples[j].impact_force == b.samples[j].impact_force);
            CHECK(a.samples[j].transmitted_force == b.samples[j].transmitted_force);
            CHECK(a.samples[j].penetration == b.samples[j].penetration);
        }
        CHECK(a.summary.arrival_time == b.summary.arrival_time);
    }
}

TEST_SUITE("dem/scene") {
    TEST_CASE("block of discs: hemisphere (type 3), cone and a convex user profile") {
        // A tip of slope β (to the horizontal) rounded by a disc of radius ρ tangent to
        // both flanks: the disc's centre is ρ / cos β above the tip, its bottom
        // ρ (1/cos β − 1) above it (hemisphere: β = 0).
        const double rho = 0.025;
        struct Shape {
            core::BlockProfile profile;
            double beta;
        };
        const std::vector<Shape> shapes{
            {core::BlockProfile::hemisphere(1.0), 0.0},
            {core::BlockProfile::cone(0.8, rockshed::units::deg_to_rad(120.0)),
             rockshed::units::deg_to_rad(30.0)},
            {core::BlockProfile::polyline({{0.0, 0.0}, {0.3, 0.05}, {0.45, 0.2}, {0.5, 0.4}}),
             std::atan(0.05 / 0.3)}};
        for (const Shape& sh : shapes) {
            BlockSpec spec;
            spec.profile = sh.profile;
            spec.mass = 1500.0;
            const BlockBody b = build_block(spec, 0.0, 0.0);
            CHECK(b.mass == Approx(1500.0).epsilon(1e-12));
            CHECK(b.inertia == Approx(b.solid_inertia).epsilon(1e-6));
            double xmax = -1e9, ymin = 1e9;
            for (const DiscDef& d : b.def.discs)
                xmax = std::max(xmax, d.x + d.radius), ymin = std::min(ymin, d.y - d.radius);
            CHECK(xmax == Approx(sh.profile.max_radius()).epsilon(1e-9)); // the wall
            // The hemisphere's arc is sampled at 1°: its chords lie inside by at most
            // R (1 − cos 0.5°) = 1.9e-5 m.
            CHECK(std::abs(ymin - rho * (1.0 / std::cos(sh.beta) - 1.0)) < 2e-5);
        }
    }
}

namespace {

// The small scene in free fall at 4 m/s for 20 ms, the block `offset` right of the middle.
SceneParams small_impact(double offset) {
    SceneParams s = test::small_scene(LoadingMode::FreeFall, 4.0);
    s.duration = 0.02;
    s.block_offset = offset;
    return s;
}

DemRunResult run_small(const SceneParams& s) {
    return run_scene(s, test::small_envelope(), test::small_cushion(), WorldSettings{});
}

} // namespace

TEST_SUITE("dem/scene") {
    TEST_CASE("base force along x: the bins add up to the transmitted force at every sample") {
        const DemRunResult r = run_small(small_impact(0.0));
        const BaseForceBins& bins = r.base_force;
        // W = 1 m in bins of 0.1 m; every base body in one bin, read by role.
        REQUIRE(bins.count == 10);
        CHECK(bins.bin_width == Approx(0.1));
        CHECK(r.summary.base_bin_width == bins.bin_width);
        REQUIRE(bins.interval_force.size() == bins.count * r.samples.size());
        double at_rest = 0.0;
        for (double f : bins.static_force)
            at_rest += f;
        CHECK(at_rest == Approx(r.summary.static_transmitted_force).epsilon(1e-12));
        for (std::size_t j = 0; j < r.samples.size(); ++j) {
            double row = 0.0;
            for (std::size_t i = 0; i < bins.count; ++i)
                row += bins.interval_force[j * bins.count + i];
            CHECK(row == Approx(r.samples[j].transmitted_force).epsilon(1e-12));
            // Σ p Δx of the profile = F_t over the same averaging window.
            const BaseProfile p = base_profile_at(bins, r.samples, j);
            CHECK(p.total.force() == Approx(r.samples[j].transmitted_force_avg).epsilon(1e-12));
            CHECK(p.dynamic.force() == Approx(r.samples[j].transmitted_dynamic_avg)
                                           .epsilon(1e-12)
                                           .scale(r.summary.static_transmitted_force));
        }
        // At the peak: the peak line pressures are those of that profile.
        const BaseProfile peak = base_profile_at(
            bins, r.samples, nearest_sample(r.samples, r.summary.time_to_peak_transmitted));
        CHECK(peak.total.force() == Approx(r.summary.peak_transmitted_force).epsilon(1e-12));
        CHECK(r.summary.peak_line_pressure == peak.total.peak());
        CHECK(r.summary.peak_line_pressure_dynamic == peak.dynamic.peak());
        CHECK(r.summary.peak_line_pressure * bins.bin_width <= r.summary.peak_transmitted_force);
        REQUIRE(r.summary.load_spread_found);
        CHECK(r.summary.load_spread_half_width_50 < r.summary.load_spread_half_width_90);
    }

    TEST_CASE("base force along x: a block falling off-centre spreads around its impact point") {
        // The 0.3 m block centred 0.25 m right of the middle of the 1 m box.
        SceneParams s = small_impact(0.25);
        const DemRunResult r = run_small(s);
        const DemRunSummary& m = r.summary;
        CHECK(m.impact_point_x == Approx(0.75).epsilon(1e-9));
        REQUIRE(m.load_spread_found);
        const BaseProfile peak = base_profile_at(
            r.base_force, r.samples, nearest_sample(r.samples, m.time_to_peak_transmitted));
        // The force over static lies under the block: its centroid right of the middle,
        // and an interval around the middle must be wider to hold half of it.
        double moment = 0.0;
        for (std::size_t i = 0; i < peak.dynamic.pressure.size(); ++i)
            moment +=
                peak.dynamic.pressure[i] * peak.dynamic.bin_width * peak.dynamic.bin_centre(i);
        CHECK(moment / peak.dynamic.force() > 0.5);
        CHECK(*spread_half_width(peak.dynamic, 0.5, 0.5) > m.load_spread_half_width_50);
        CHECK(m.load_spread_half_width_50 ==
              *spread_half_width(peak.dynamic, m.impact_point_x, 0.5));
        CHECK(m.load_spread_half_width_90 ==
              *spread_half_width(peak.dynamic, m.impact_point_x, 0.9));
        // Too far right: the block would reach the wall.
        s.block_offset = 0.32;
        CHECK_THROWS_WITH_AS(check_scene(s, test::small_cushion_params(), WorldSettings{}),
                             doctest::Contains("the block (D = 0.3 m) centred 0.32 "
                                               "m from the middle reaches past the box"),
                             ParameterError);
        CHECK(test::error_key([&] {
                  check_scene(s, test::small_cushion_params(), WorldSettings{});
              }) == "block_offset");
    }
}
