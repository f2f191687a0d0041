#include "rockshed/dem/packing.hpp"

#include "error_key.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

using namespace rockshed::dem;
using doctest::Approx;

namespace {

// A small box (W = 0.6 m, T = 0.2 m, ~50 clumps) so the suite stays fast.
PackingParams small_box(std::uint64_t seed = 1) {
    PackingParams p;
    p.width = 0.6;
    p.thickness = 0.2;
    p.interior_margin = 0.04;
    p.seed = seed;
    return p;
}

const Packing& small_packing() {
    static const Packing pk = generate_packing(small_box());
    return pk;
}

// The packing's text without its wall-clock line (runtime_s differs from run to run).
std::string text_without_runtime(const Packing& pk) {
    std::istringstream in(packing_to_text(pk));
    std::string out;
    for (std::string line; std::getline(in, line);)
        if (line.rfind("report runtime_s", 0) != 0)
            out += line + "\n";
    return out;
}

// The packing's text with line `n` (1-based) replaced.
std::string with_line(const Packing& pk, int n, const std::string& line) {
    std::istringstream in(packing_to_text(pk));
    std::string out;
    int k = 0;
    for (std::string l; std::getline(in, l);)
        out += (++k == n ? line : l) + "\n";
    return out;
}

} // namespace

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
