#include "rockshed/dem/world.hpp"

#include "error_key.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <set>

using namespace rockshed::dem;
using doctest::Approx;
using rockshed::units::pi;

namespace {

double uniform(std::mt19937_64& g) {
    return static_cast<double>(g() >> 11) * 0x1.0p-53;
}

double disc_mass(double r) {
    return 2650.0 * pi * r * r;
}

BodyDef disc(double x, double y, double r, Motion motion = Motion::Free) {
    BodyDef b;
    b.discs = {{x, y, r}};
    b.motion = motion;
    return b;
}

// A closed box of fixed discs (bottom, top, sides), inner size w × h from (0, 0).
void add_box(World& w, double width, double height, double d) {
    const double r = 0.5 * d;
    for (const BodyDef& b : make_fixed_line(-r, -r, width + r, -r, d, 2650.0))
        w.add_body(b);
    for (const BodyDef& b : make_fixed_line(-r, height + r, width + r, height + r, d, 2650.0))
        w.add_body(b);
    for (const BodyDef& b : make_fixed_line(-r, r, -r, height, d, 2650.0))
        w.add_body(b);
    for (const BodyDef& b : make_fixed_line(width + r, r, width + r, height, d, 2650.0))
        w.add_body(b);
}

// A small random packing: discs and clumps on a jittered lattice in a closed box, with
// random velocities (a dense granular gas that collides all the time).
void add_random_bodies(World& w, std::uint64_t seed, int nx, int ny, double speed) {
    std::mt19937_64 g(seed);
    const double cell = 0.05;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
            const double cx = cell * (i + 0.5) + 0.004 * (uniform(g) - 0.5);
            const double cy = cell * (j + 0.5) + 0.004 * (uniform(g) - 0.5);
            BodyDef b = (i + j) % 3 == 0 ? make_clump(cx, cy, 0.018 + 0.004 * uniform(g),
                                                      2 * pi * uniform(g), 2650.0)
                                         : disc(cx, cy, 0.015 + 0.008 * uniform(g));
            b.vx = speed * (2 * uniform(g) - 1);
            b.vy = speed * (2 * uniform(g) - 1);
            w.add_body(b);
        }
}

double total_energy(const World& w) {
    return w.kinetic_energy() + w.gravitational_energy() + w.elastic_energy();
}

} // namespace

TEST_SUITE("dem/world") {
    TEST_CASE("a disc resting on a fixed disc: static overlap m g / k_n, force = weight") {
        WorldSettings s; // Table 1 defaults, h = 1
        World w(s);
        const double r = 0.015;
        w.add_body(disc(0.0, 0.0, r, Motion::Fixed));
        const auto b = w.add_body(disc(0.0, 2 * r, r));
        w.run(5000); // 0.1 s: the critically damped contact is at rest
        const double m = disc_mass(r);
        CHECK(w.body_contact_force_y(b) == Approx(m * 9.80665).epsilon(1e-6));
        CHECK(w.body_contact_force_y(0) == Approx(-m * 9.80665).epsilon(1e-6));
        CHECK(2 * r - w.body_state(b).y == Approx(m * 9.80665 / 2e7).epsilon(1e-6));
        CHECK(std::abs(w.body_state(b).vy) < 1e-9);
        int visited = 0;
        w.for_each_contact([&](const ContactView& c) {
            ++visited;
            CHECK(c.normal_force == Approx(m * 9.80665).epsilon(1e-6));
            CHECK(c.point_y == Approx(r - 0.5 * c.overlap).epsilon(1e-9));
            CHECK(c.force_y() == Approx(-m * 9.80665).epsilon(1e-6)); // on the fixed disc i
        });
        CHECK(visited == 1);
    }

    TEST_CASE("friction: a body on an inclined line of fixed discs slides iff tan α > μ") {
        // The incline is modelled by tilting gravity by α over a horizontal line of large
        // fixed discs; the body is a bar of two small discs resting on two disc tops, so
        // the contact normals are perpendicular to the line (R = 2 m: after the test's
        // slip of < 1 mm they tilt by < 5e-4 rad). Sliding: a = g (sin α − μ cos α).
        const double mu = std::tan(25.0 * pi / 180.0);
        const double R = 2.0, r = 0.01;
        for (double alpha_deg : {22.0, 24.0, 26.0, 28.0}) {
            const double a = alpha_deg * pi / 180.0;
            WorldSettings s;
            s.gravity_x = 9.80665 * std::sin(a);
            s.gravity_y = -9.80665 * std::cos(a);
            World w(s);
            w.add_body(disc(0.0, 0.0, R, Motion::Fixed));
            w.add_body(disc(2 * R, 0.0, R, Motion::Fixed));
            BodyDef bar;
            bar.discs = {{0.0, R + r, r}, {2 * R, R + r, r}};
            const auto b = w.add_body(bar);
            w.run(1000); // settle the normal contact (elastic shear creep ~ μm)
            const BodyState s0 = w.body_state(b);
            w.run(2500); // 0.05 s
            const BodyState s1 = w.body_state(b);
            const double dt = 2500 * s.time_step;
            CAPTURE(alpha_deg);
            if (std::tan(a) > mu) {
                const double acc = 9.80665 * (std::sin(a) - mu * std::cos(a));
                CHECK((s1.vx - s0.vx) / dt == Approx(acc).epsilon(0.01));
            } else {
                CHECK(std::abs(s1.vx) < 1e-6);
                CHECK(std::abs(s1.x - s0.x) < 1e-7);
            }
        }
    }

    TEST_CASE("energy is conserved to 1e-4 without damping and friction") {
        // ω0 Δt ≈ 0.005 for the lightest pair (ω0 = √(k_n/m_eff)), so velocity Verlet's O((ω0 Δt)²)
        // energy error on the contact energy stays well under the 1e-4 asserted here.
        WorldSettings s;
        s.gravity_y = 0.0;
        s.material.normal_damping_ratio = 0.0;
        s.material.shear_damping_ratio = 0.0;
        s.material.friction_coefficient = 0.0;
        s.time_step = 1.0e-6;
        World w(s);
        add_box(w, 0.3, 0.3, 0.02);
        add_random_bodies(w, 7, 6, 6, 1.0);
        const double e0 = total_energy(w);
        double worst = 0.0;
        long long contacts = 0;
        for (int k = 0; k < 10000; ++k) {
            w.step();
            contacts += static_cast<long long>(w.stats().contacts);
            worst = std::max(worst, std::abs(total_energy(w) - e0) / e0);
        }
        CHECK(contacts > 10000); // it really collided
        CHECK(worst < 1e-4);
    }

    TEST_CASE("with damping and gravity the total energy decreases monotonically") {
        WorldSettings s;
        s.material.friction_coefficient = 0.0; // the slider is the only non-smooth part
        s.material.normal_damping_ratio = 0.3;
        s.material.shear_damping_ratio = 0.0;
        s.time_step = 2.0e-6;
        World w(s);
        add_box(w, 0.3, 0.4, 0.02);
        add_random_bodies(w, 11, 6, 6, 0.5);
        double e = total_energy(w);
        const double e0 = e;
        int increases = 0;
        for (int k = 0; k < 10000; ++k) {
            w.step();
            const double en = total_energy(w);
            if (en > e + 1e-12 * std::abs(e0))
                ++increases;
            e = en;
        }
        CHECK(increases == 0);
        CHECK(e < e0);
    }

    TEST_CASE("1D chain: the wave front travels at d √(k/m)") {
        WorldSettings s;
        s.gravity_y = 0.0;
        s.material.normal_damping_ratio = 0.0;
        s.material.shear_damping_ratio = 0.0;
        s.time_step = 2.0e-6;
        World w(s);
        const double r = 0.01, d = 2 * r, v0 = 0.01;
        BodyDef piston = disc(0.0, 0.0, r, Motion::Kinematic);
        piston.vx = v0;
        w.add_body(piston);
        const int n = 200;
        for (int k = 1; k <= n; ++k)
            w.add_body(disc(k * d, 0.0, r));
        // Arrival: the first time a disc's velocity exceeds v0/2.
        const std::uint32_t a = 50, b = 150;
        double ta = -1, tb = -1;
        while (tb < 0 && w.time() < 0.05) {
            w.step();
            if (ta < 0 && w.body_state(a).vx > 0.5 * v0)
                ta = w.time();
            if (tb < 0 && w.body_state(b).vx > 0.5 * v0)
                tb = w.time();
        }
        REQUIRE(tb > 0);
        const double c = (b - a) * d / (tb - ta);
        CHECK(c == Approx(d * std::sqrt(2e7 / disc_mass(r))).epsilon(0.02));
    }

    TEST_CASE("determinism: a short run hashed twice gives the same hash") {
        const auto run = [](std::uint64_t seed) {
            World w;
            add_box(w, 0.3, 0.4, 0.02);
            add_random_bodies(w, seed, 6, 7, 0.5);
            w.run(500);
            return w.state_hash();
        };
        const std::uint64_t h1 = run(3), h2 = run(3), h3 = run(4);
        CHECK(h1 == h2);
        CHECK(h1 != h3);
    }

    TEST_CASE("the contacts the world finds are the brute-force touching pairs") {
        // Random overlapping bodies of two discs each (the two overlap: never a
        // contact), some fixed (fixed–fixed pairs are never contacts). Δt is tiny, so
        // the positions of the step are those of the check.
        WorldSettings s;
        s.gravity_y = 0.0;
        s.time_step = 1e-9;
        World w(s);
        std::mt19937_64 g(17);
        for (int k = 0; k < 300; ++k) {
            const double x = uniform(g), y = 0.5 * uniform(g), r = 0.01 + 0.01 * uniform(g);
            BodyDef b;
            b.discs = {{x, y, r}, {x + 0.8 * r, y, r}};
            b.motion = k % 4 == 0 ? Motion::Fixed : Motion::Free;
            w.add_body(b);
        }
        w.step();
        std::set<std::pair<std::uint32_t, std::uint32_t>> found, brute;
        w.for_each_contact([&](const ContactView& c) { found.insert({c.disc_i, c.disc_j}); });
        for (std::uint32_t i = 0; i < w.disc_count(); ++i)
            for (std::uint32_t j = i + 1; j < w.disc_count(); ++j) {
                const std::uint32_t bi = w.disc_body(i), bj = w.disc_body(j);
                if (bi == bj)
                    continue;
                if (w.body_motion(bi) == Motion::Fixed && w.body_motion(bj) == Motion::Fixed)
                    continue;
                const double d = std::hypot(w.disc_x(j) - w.disc_x(i), w.disc_y(j) - w.disc_y(i));
                if (d < w.disc_radius(i) + w.disc_radius(j))
                    brute.insert({i, j});
            }
        CHECK(brute.size() > 50);
        CHECK(found == brute);
    }

    TEST_CASE("the Verlet skin changes the speed, not the results") {
        const auto run = [](double skin) {
            WorldSettings s;
            s.verlet_skin = skin;
            World w(s);
            add_box(w, 0.3, 0.4, 0.02);
            add_random_bodies(w, 9, 6, 7, 1.0);
            w.run(1500);
            return std::pair(w.state_hash(), w.profile().neighbour_rebuilds);
        };
        const auto thin = run(0.0005), thick = run(0.008);
        CHECK(thin.first == thick.first);  // bit-identical states
        CHECK(thin.second > thick.second); // the thin skin rebuilt more often
    }

    TEST_CASE("a time step above the stability limit is refused with the limit") {
        WorldSettings s;
        s.time_step = 1.0e-3;
        World w(s);
        w.add_body(make_clump(0.0, 0.0, 0.02, 0.0, 2650.0));
        const double limit = w.stable_time_step();
        CHECK(limit > 2e-5); // the paper's Δt is allowed
        CHECK(limit < 1e-3);
        CHECK_THROWS_WITH_AS(w.step(),
                             doctest::Contains("time step 0.001 s exceeds the stability limit"),
                             rockshed::ParameterError);
        CHECK(rockshed::test::error_key([&] { w.step(); }) == "time_step");
    }

    TEST_CASE("a blown-up run stops with a clear error") {
        // Three free discs compressed between two fixed ones are stiffer
        // (ω² = (2 + √2) k/m) than the single pair the limit is computed for
        // (ω² = 2k/m): at safety 1 and Δt at the limit, ω Δt ≈ 2.6 > 2 and the explicit
        // scheme diverges.
        WorldSettings s;
        s.gravity_y = 0.0;
        s.material.normal_damping_ratio = 0.0;
        s.material.shear_damping_ratio = 0.0;
        s.time_step_safety = 1.0;
        const double r = 0.01;
        World probe(s);
        probe.add_body(disc(0.0, 0.0, r));
        probe.add_body(disc(1.0, 0.0, r));
        s.time_step = 0.999 * probe.critical_time_step();
        World w(s);
        for (int k = 0; k < 5; ++k) {
            BodyDef b =
                disc(k * (2 * r - 1e-4), 0.0, r, k == 0 || k == 4 ? Motion::Fixed : Motion::Free);
            b.vx = k == 2 ? 1e-3 : 0.0; // excite the (unstable) modes
            w.add_body(b);
        }
        CHECK_THROWS_WITH_AS(w.run(100000), doctest::Contains("DEM run blew up"),
                             rockshed::ComputationError);
    }

    TEST_CASE("hard case: a block driven at 28 m/s overlaps beyond the radius, stays defined") {
        // A kinematic disc (the block) driven down at 28 m/s onto a free disc resting on
        // a fixed one: the free disc is squeezed until the overlaps exceed its radius.
        WorldSettings s;
        s.gravity_y = 0.0;
        World w(s);
        const double r = 0.01;
        w.add_body(disc(0.0, 0.0, r, Motion::Fixed));
        const auto grain = w.add_body(disc(0.0, 2 * r, r));
        BodyDef block = disc(0.0, 4 * r + 1e-4, r, Motion::Kinematic);
        block.vy = -28.0;
        const auto blk = w.add_body(block);
        double prev_force = 0.0;
        bool monotone = true, finite = true, never_pulls = true;
        while (w.stats().max_overlap_ratio < 1.5) {
            w.step();
            const double f = w.body_contact_force_y(blk);
            finite = finite && std::isfinite(f) && std::isfinite(w.body_state(grain).y);
            never_pulls = never_pulls && f >= 0.0;
            // Once past the radius, the force grows with the overlap: no flip, no drop.
            if (w.stats().last_step_max_overlap_ratio > 1.0 && f < prev_force)
                monotone = false;
            prev_force = f;
            REQUIRE(w.time() < 0.01);
        }
        CHECK(finite);
        CHECK(never_pulls);
        CHECK(monotone);
        CHECK(prev_force > 0.0);
        CHECK(w.stats().max_overlap_ratio >= 1.5);
        CHECK(w.stats().overlap_warnings > 0);
    }

    TEST_CASE("kinematic bodies keep their velocity, per-body sums equal the contact sums") {
        World w;
        add_box(w, 0.3, 0.4, 0.02);
        add_random_bodies(w, 5, 6, 4, 0.0);
        BodyDef block;
        for (int k = 0; k < 10; ++k)
            block.discs.push_back({0.03 + 0.025 * k, 0.21, 0.0125});
        block.motion = Motion::Kinematic;
        block.vy = -1.0;
        const auto blk = w.add_body(block);
        w.run(2000);
        CHECK(w.body_state(blk).vy == -1.0);
        CHECK(w.body_state(blk).y == Approx(0.21 - 2000 * 2e-5).epsilon(1e-9));
        double fx = 0, fy = 0;
        w.for_each_contact([&](const ContactView& c) {
            if (c.body_i == blk)
                fx += c.force_x(), fy += c.force_y();
            if (c.body_j == blk)
                fx -= c.force_x(), fy -= c.force_y();
        });
        CHECK(fy > 0.0);
        CHECK(fy == Approx(w.body_contact_force_y(blk)).epsilon(1e-12));
        CHECK(fx == Approx(w.body_contact_force_x(blk)).epsilon(1e-12).scale(1.0));
    }

    TEST_CASE("removing bodies keeps the others and their contacts") {
        WorldSettings s;
        World w(s);
        const double r = 0.015;
        w.add_body(disc(0.0, 0.0, r, Motion::Fixed));
        w.add_body(disc(0.0, 2 * r, r));
        w.add_body(disc(0.5, 2 * r, r));
        w.run(2000);
        const double f = w.body_contact_force_y(1);
        w.remove_bodies({false, false, true});
        CHECK(w.body_count() == 2);
        CHECK(w.disc_count() == 2);
        w.step();
        CHECK(w.body_contact_force_y(1) == Approx(f).epsilon(1e-6));
    }

    TEST_CASE("bad settings are refused with the field named") {
        WorldSettings s;
        s.time_step = -1.0;
        CHECK_THROWS_WITH_AS(World{s}, "must be > 0 s, got -1", rockshed::ParameterError);
        CHECK(rockshed::test::error_key([&] { World{s}; }) == "time_step");
        s = {};
        s.time_step_safety = 2.0;
        CHECK(rockshed::test::error_key([&] { World{s}; }) == "time_step_safety");
    }
}
