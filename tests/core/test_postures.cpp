// The postures of a natural block: each equivalent shape against the cube (or sphere) of
// the block's volume it stands for, checked on the built profile's areas.
#include "rockshed/core/error.hpp"
#include "rockshed/core/postures.hpp"
#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rockshed::core;
using doctest::Approx;
namespace units = rockshed::units;

TEST_SUITE("postures") {

    TEST_CASE("the sphere has the block's volume") {
        const ShapeParameters s = posture_shape(Posture::Sphere, 5000.0, 2650.0);
        CHECK(s.kind == ShapeKind::Hemisphere);
        CHECK(units::pi * s.diameter * s.diameter * s.diameter / 6.0 ==
              Approx(5000.0 / 2650.0).epsilon(1e-14));
    }

    TEST_CASE("the flat face has the area of a face of the cube of the block's volume") {
        const ShapeParameters s = posture_shape(Posture::FlatFace, 10000.0, 2700.0);
        CHECK(s.kind == ShapeKind::Flat);
        CHECK(s.edge_radius == 0.0);
        const double a = std::cbrt(10000.0 / 2700.0);
        const BlockProfile p = make_profile(s);
        CHECK(p.max_projected_area(Dimension::Axisymmetric3D) == Approx(a * a).epsilon(1e-12));
    }

    TEST_CASE("the corner's section grows as the cube's vertex and ends at its largest section") {
        const double a = std::cbrt(10000.0 / 2700.0);
        const ShapeParameters s = posture_shape(Posture::Corner, 10000.0, 2700.0);
        CHECK(s.kind == ShapeKind::Cone);
        CHECK(std::fabs(units::rad_to_deg(s.apex_angle) - 84.57) <
              0.005); // as docs/model.md prints it
        const BlockProfile p = make_profile(s);
        // The plane x + y + z = t cuts the cube's octant corner in an equilateral triangle
        // of side t√2; at depth h = t/√3 along the diagonal, before the far vertices.
        for (const double h : {0.05 * a, 0.2 * a, 0.5 * a}) {
            const double t = std::sqrt(3.0) * h;
            const double triangle = std::sqrt(3.0) / 4.0 * 2.0 * t * t;
            CHECK(p.at(h, Dimension::Axisymmetric3D).projected_area ==
                  Approx(triangle).epsilon(1e-12));
        }
        // The largest section perpendicular to the diagonal: the hexagon of side a/√2.
        const double hexagon = 3.0 * std::sqrt(3.0) / 2.0 * (a * a / 2.0);
        CHECK(p.max_projected_area(Dimension::Axisymmetric3D) == Approx(hexagon).epsilon(1e-12));
    }

    TEST_CASE("one table, and bad inputs name their key") {
        CHECK(posture_table().size() == 3);
        CHECK(posture_entry(Posture::Corner).keyword == "corner");
        CHECK_THROWS_WITH_AS(posture_shape(Posture::Sphere, 0.0, 2650.0),
                             "a natural block needs a mass > 0 kg", rockshed::ParameterError);
        CHECK_THROWS_WITH_AS(posture_shape(Posture::Sphere, 10.0, -1.0),
                             "a natural block needs a rock density > 0 kg/m³",
                             rockshed::ParameterError);
    }

    // A cushion under a 10 t granite block (the envelope example's, T = 1.0 m).
    ImpactModel natural_block_model(double mass, bool gravity) {
        ImpactModel m;
        m.mass = mass;
        m.block.dimension = Dimension::Axisymmetric3D;
        m.block.profile = make_profile(posture_shape(Posture::Sphere, mass, 2700.0));
        m.impact_velocity = std::sqrt(2.0 * units::standard_gravity * 20.0);
        m.density = 1700.0;
        m.wave_speed = 350.0;
        m.thickness = 1.0;
        m.gravity = gravity;
        return m;
    }

    TEST_CASE("envelope: the flat face's first wave is ρ Vσ v0 a², the cube face's whole area") {
        // Without gravity a flat base engages its whole area at the first contact, where v
        // is largest: F_f = ρ Vσ v0 A with A = a² (the disc of the cube's face).
        const ImpactModel m = natural_block_model(10000.0, false);
        const PostureEnvelope env = evaluate_envelope(m, 2700.0, SolverSettings{});
        REQUIRE(env.postures.size() == 3);
        const double a = std::cbrt(10000.0 / 2700.0);
        CHECK(env.postures[1].posture == Posture::FlatFace);
        CHECK(env.postures[1].first_wave.peak_force ==
              Approx(1700.0 * 350.0 * m.impact_velocity * a * a).epsilon(1e-9));
    }

    TEST_CASE("envelope: the governing posture is the one with the largest load on the slab") {
        const ImpactModel m = natural_block_model(10000.0, true);
        const PostureEnvelope env = evaluate_envelope(m, 2700.0, SolverSettings{});
        // Each posture run on its own, by the rule written out: the largest F_t governs, a
        // block that reaches the slab before any.
        std::size_t expected = 0;
        double best = -1.0;
        bool best_reaches = false;
        for (std::size_t i = 0; i < posture_table().size(); ++i) {
            ImpactModel mi = m;
            mi.block.profile = make_profile(posture_shape(posture_table()[i].kind, m.mass, 2700.0));
            const ImpactResult r = simulate_impact(mi, SolverSettings{});
            const auto t = slab_load(mi, r.summary);
            REQUIRE(t.has_value());
            CHECK(env.postures[i].first_wave.peak_force == r.summary.peak_force);
            CHECK(env.postures[i].reaches_slab() == !t->valid);
            const bool reaches = !t->valid;
            const double load = t->valid ? t->peak_transmitted_force : 0.0;
            if ((reaches && !best_reaches) || (reaches == best_reaches && load > best)) {
                expected = i;
                best = load;
                best_reaches = reaches;
            }
        }
        CHECK(env.governing == expected);
        // The flat face engages its whole face at once: it governs the 10 t block on 1 m.
        CHECK(env.governing_posture().posture == Posture::FlatFace);
        CHECK(env.governing_posture().posture != Posture::Sphere);
    }

    TEST_CASE("a block reaching the slab governs: its load is not bounded by the model") {
        ImpactModel m = natural_block_model(10000.0, true);
        m.thickness = 0.5; // the corner goes deeper than 0.5 m
        const PostureEnvelope env = evaluate_envelope(m, 2700.0, SolverSettings{});
        REQUIRE(env.postures[2].reaches_slab());
        CHECK(env.governing_posture().reaches_slab());
    }

    TEST_CASE("with the finite cushion run, its F_t chooses the governing posture") {
        // 20 m onto 0.7 m: the transmitted-force model has the corner through the cushion (it
        // governs by that model), the finite cushion stops it in the layer (quasi_static) and
        // loads the slab most under the flat face. (On 0.5 m the finite cushion's corner, its
        // cone slowed by the subsonic edge's share, reaches the slab too.)
        ImpactModel m = natural_block_model(10000.0, true);
        m.thickness = 0.7;
        const PostureEnvelope old_rule = evaluate_envelope(m, 2700.0, SolverSettings{});
        CHECK(old_rule.rule == PostureRule::TransmittedForce);
        CHECK(old_rule.governing_posture().posture == Posture::Corner);
        CHECK_FALSE(old_rule.governing_posture().finite.has_value());
        const PostureEnvelope env =
            evaluate_envelope(m, 2700.0, SolverSettings{}, {}, FiniteCushionSettings{});
        CHECK(env.rule == PostureRule::FiniteCushion);
        // Each posture's finite cushion is the model run on its own; the rule written out:
        // reaches_slab before any other, then the largest F_t.
        std::size_t expected = 0;
        for (std::size_t i = 0; i < posture_table().size(); ++i) {
            ImpactModel mi = m;
            mi.block.profile = make_profile(posture_shape(posture_table()[i].kind, m.mass, 2700.0));
            const ImpactResult r = simulate_impact(mi, SolverSettings{});
            const FiniteCushionResult f = finite_cushion(mi, r.summary);
            REQUIRE(env.postures[i].finite.has_value());
            CHECK(env.postures[i].finite->peak_transmitted_force == f.peak_transmitted_force);
            CHECK(env.postures[i].finite->regime == f.regime);
            const FiniteCushionResult& best = *env.postures[expected].finite;
            const bool reaches = f.regime == CushionRegime::ReachesSlab;
            const bool best_reaches = best.regime == CushionRegime::ReachesSlab;
            if ((reaches && !best_reaches) ||
                (reaches == best_reaches && f.peak_transmitted_force > best.peak_transmitted_force))
                expected = i;
        }
        CHECK(env.governing == expected);
        CHECK(env.postures[2].reaches_slab()); // the transmitted-force model's view unchanged
        CHECK(env.postures[2].finite->regime != CushionRegime::ReachesSlab);
        CHECK(env.governing_posture().posture == Posture::FlatFace);
        CHECK(posture_rule_name(env.rule) == "the largest F_t of the finite cushion");
        // Without T the finite cushion cannot run: the first wave's F_f chooses.
        m.thickness = 0.0;
        const PostureEnvelope no_t =
            evaluate_envelope(m, 2700.0, SolverSettings{}, {}, FiniteCushionSettings{});
        CHECK(no_t.rule == PostureRule::FirstWave);
        CHECK_FALSE(no_t.postures[0].finite.has_value());
        CHECK(no_t.governing_posture().posture == Posture::FlatFace); // the largest F_f
    }

    TEST_CASE("envelope: a refused posture fails the envelope, naming it, its model and why") {
        // 10 t at 3 m/s onto 1 mm: the sphere and the flat face have their numbers, the
        // corner's transmitted-force run would pass its step bound. The governing posture
        // cannot be named without the corner's numbers: the envelope throws, naming it.
        ImpactModel m = natural_block_model(10000.0, true);
        m.impact_velocity = 3.0;
        m.thickness = 0.001;
        ImpactModel alone = m;
        for (const Posture p : {Posture::Sphere, Posture::FlatFace}) {
            alone.block.profile = make_profile(posture_shape(p, m.mass, 2700.0));
            CHECK_NOTHROW(slab_load(alone, simulate_impact(alone, SolverSettings{}).summary));
        }
        std::string what;
        try {
            (void)evaluate_envelope(m, 2700.0, SolverSettings{}, {}, FiniteCushionSettings{});
        } catch (const rockshed::ComputationError& e) {
            what = e.what();
        }
        const double D = posture_shape(Posture::Corner, m.mass, 2700.0).diameter;
        CHECK(what.find("posture corner (cone, D = " + rockshed::message_number(D, 4) +
                        " m): the transmitted-force model: the transmitted-force run would take") ==
              0);
        CHECK(what.find("posture sphere") == std::string::npos);
        CHECK(what.find("flat-face") == std::string::npos);
        // Every posture refused (no impact: v0 = 0 without gravity, no first-wave peak):
        // each is named, in the table's order, and the kind and key are kept.
        m = natural_block_model(10000.0, false);
        m.impact_velocity = 0.0;
        try {
            (void)evaluate_envelope(m, 2700.0, SolverSettings{});
            FAIL("the envelope without an impact was not refused");
        } catch (const rockshed::ParameterError& e) {
            CHECK(e.key() == "mass");
            const std::string all = e.what();
            const auto sphere = all.find("posture sphere (hemisphere, D = ");
            const auto flat = all.find("; posture flat-face (flat, D = ");
            const auto corner = all.find("; posture corner (cone, D = ");
            CHECK(sphere == 0);
            CHECK(flat != std::string::npos);
            CHECK(corner > flat);
            CHECK(corner != std::string::npos);
            CHECK(all.find("the transmitted-force model: the transmitted force needs a first "
                           "wave with a peak > 0") != std::string::npos);
        }
    }

    TEST_CASE("size from mass: the sphere and the cube of the block's volume, 3D and 2D") {
        ShapeParameters h;
        h.kind = ShapeKind::Hemisphere;
        const double v = 5000.0 / 2650.0;
        CHECK(shape_from_mass(h, 5000.0, 2650.0, Dimension::Axisymmetric3D).diameter ==
              Approx(std::cbrt(6.0 * v / units::pi)).epsilon(1e-14));
        CHECK(shape_from_mass(h, 5000.0, 2650.0, Dimension::Plane2D).diameter ==
              Approx(std::sqrt(4.0 * v / units::pi)).epsilon(1e-14));
        ShapeParameters f;
        f.kind = ShapeKind::Flat;
        f.edge_radius = 0.05;
        const ShapeParameters f3 = shape_from_mass(f, 5000.0, 2650.0, Dimension::Axisymmetric3D);
        CHECK(units::pi * f3.diameter * f3.diameter / 4.0 ==
              Approx(std::cbrt(v) * std::cbrt(v)).epsilon(1e-14));
        CHECK(f3.edge_radius == 0.05);
        CHECK(shape_from_mass(f, 5000.0, 2650.0, Dimension::Plane2D).diameter ==
              Approx(std::sqrt(v)).epsilon(1e-14));
        ShapeParameters c;
        c.kind = ShapeKind::Cone;
        CHECK_FALSE(sizes_from_mass(ShapeKind::Cone));
        CHECK_FALSE(sizes_from_mass(ShapeKind::Cap));
        CHECK_FALSE(sizes_from_mass(ShapeKind::Profile));
        CHECK_THROWS_AS(shape_from_mass(c, 5000.0, 2650.0, Dimension::Axisymmetric3D),
                        rockshed::ParameterError);
    }
}
