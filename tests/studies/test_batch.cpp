#include "rockshed/studies/batch.hpp"

#include "rockshed/core/design_formulas.hpp"
#include "rockshed/core/units.hpp"

#include "rockshed/core/geometry.hpp"
#include "rockshed/core/postures.hpp"
#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace rockshed;
using core::StudyParameter;
using doctest::Approx;

namespace {

// The paper's type-2 block (cap R = 0.8 m, h = 0.175 m, D = 1 m), 2000 kg/m at 28 m/s.
studies::BatchCase cap_case(std::string name) {
    studies::BatchCase c;
    c.name = std::move(name);
    c.title = "type 2";
    c.shape.kind = core::ShapeKind::Cap;
    c.shape.diameter = 1.0;
    c.shape.cap_radius = 0.8;
    c.shape.cap_height = 0.175;
    c.model.block = {core::make_profile(c.shape), core::Dimension::Plane2D};
    c.model.mass = 2000.0;
    c.model.impact_velocity = 28.0;
    c.model.density = 2145.0;
    c.model.wave_speed = 98.3;
    return c;
}

studies::BatchCase unreadable(std::string name) {
    studies::BatchCase c;
    c.name = std::move(name);
    c.read_error = c.name + ": no such case file";
    return c;
}

std::vector<studies::BatchCase> three_cases() {
    studies::BatchCase grid = cap_case("grid.toml");
    grid.sweep = studies::Sweep{
        {{StudyParameter::Mass, {1000.0, 2000.0}}, {StudyParameter::Velocity, {10.0, 20.0, 28.0}}}};
    return {cap_case("plain.toml"), unreadable("missing.toml"), grid};
}

} // namespace

TEST_SUITE("studies/batch") {
    TEST_CASE("plan: rows in input order, numbered from 1, a grid with its second axis inner") {
        const auto rows = studies::plan_batch(three_cases());
        REQUIRE(rows.size() == 1 + 1 + 2 * 3);
        for (std::size_t i = 0; i < rows.size(); ++i)
            CHECK(rows[i].index == i + 1);
        CHECK(rows[0].source->name == "plain.toml");
        CHECK(rows[0].varied.empty());
        CHECK(rows[1].source->name == "missing.toml");
        CHECK(rows[1].error == "missing.toml: no such case file");
        CHECK(rows[2].source->name == "grid.toml");
        CHECK(rows[2].varied[0].value == 1000.0);
        CHECK(rows[2].varied[1].value == 10.0);
        CHECK(rows[3].varied[1].value == 20.0); // the second axis innermost
        CHECK(rows[5].varied[0].value == 2000.0);
        CHECK(studies::Sweep{
                  {{StudyParameter::Mass, {1.0, 2.0}}, {StudyParameter::Height, {1.0, 2.0, 3.0}}}}
                  .size() == 6);
        CHECK(studies::Sweep{}.size() == 0);
    }

    TEST_CASE("plan: rows × sweep points are bounded before any row is made") {
        // Two cases with a 1000 × 1000 grid each: 2e6 rows, past the bound of 1e6.
        studies::BatchCase grid = cap_case("grid.toml");
        grid.sweep = studies::Sweep{{{StudyParameter::Mass, std::vector<double>(1000, 2000.0)},
                                     {StudyParameter::Velocity, std::vector<double>(1000, 28.0)}}};
        CHECK(studies::plan_batch({grid}).size() == 1000000); // at the bound
        CHECK_THROWS_WITH_AS(studies::plan_batch({grid, grid}),
                             "batch: 2000000 rows (cases × sweep points), more than the bound of "
                             "1000000; split the cases",
                             std::invalid_argument);
    }

    TEST_CASE("plan: values in case units become SI (the cone's apex angle in degrees)") {
        studies::BatchCase c = cap_case("cone.toml");
        c.sweep = studies::Sweep{{{StudyParameter::ApexAngle, {90.0}}}};
        std::vector<studies::BatchCase> cases;
        cases.push_back(c);
        const auto rows = studies::plan_batch(std::move(cases));
        REQUIRE(rows.size() == 1);
        CHECK(rows[0].varied[0].value == Approx(M_PI / 2.0));
    }

    TEST_CASE("run: the same results on 1 and 3 threads, an unreadable case stays failed") {
        auto serial = studies::plan_batch(three_cases());
        auto parallel = serial;
        studies::run_batch(serial, 1);
        studies::run_batch(parallel, 3);
        REQUIRE(serial.size() == parallel.size());
        for (std::size_t i = 0; i < serial.size(); ++i) {
            CAPTURE(i);
            CHECK(serial[i].ok() == parallel[i].ok());
            CHECK(serial[i].error == parallel[i].error);
            if (serial[i].ok())
                CHECK(serial[i].summary->peak_force == parallel[i].summary->peak_force);
        }
        CHECK_FALSE(serial[1].ok());
        CHECK_FALSE(serial[1].summary.has_value());
        // The grid point with the case's own values equals the case run alone.
        CHECK(serial[7].varied[0].value == 2000.0);
        CHECK(serial[7].varied[1].value == 28.0);
        REQUIRE(serial[7].ok());
        const auto alone = core::simulate_impact(cap_case("x").model, core::SolverSettings{});
        CHECK(serial[7].summary->peak_force == Approx(alone.summary.peak_force).epsilon(1e-12));
        CHECK(serial[0].summary->peak_force == Approx(alone.summary.peak_force).epsilon(1e-12));
        // A lighter block at a lower velocity: a smaller peak force.
        CHECK(serial[2].summary->peak_force < serial[7].summary->peak_force);
    }

    TEST_CASE("run: a row with T carries the finite cushion of its block, a row without none") {
        studies::BatchCase thick = cap_case("thick.toml");
        thick.model.thickness = 0.9;
        thick.sweep = studies::Sweep{{{StudyParameter::Velocity, {10.0, 28.0}}}};
        auto rows = studies::plan_batch({thick, cap_case("no_thickness.toml")});
        studies::run_batch(rows, 2);
        REQUIRE(rows.size() == 3);
        for (std::size_t i = 0; i < 2; ++i) {
            REQUIRE(rows[i].ok());
            REQUIRE(rows[i].finite_cushion.has_value());
            core::ImpactModel m = thick.model;
            m.impact_velocity = rows[i].varied[0].value;
            const auto alone =
                core::finite_cushion(m, core::simulate_impact(m, core::SolverSettings{}).summary);
            CHECK(rows[i].finite_cushion->peak_block_force == alone.peak_block_force);
            CHECK(rows[i].finite_cushion->peak_transmitted_force == alone.peak_transmitted_force);
            CHECK(rows[i].finite_cushion->penetration == alone.penetration);
            CHECK(rows[i].finite_cushion->regime == alone.regime);
        }
        CHECK(rows[0].finite_cushion->peak_block_force < rows[1].finite_cushion->peak_block_force);
        REQUIRE(rows[2].ok());
        CHECK_FALSE(rows[2].finite_cushion.has_value());
    }

    TEST_CASE(
        "run: a point that cannot be built fails in its row, naming the key, the others run") {
        studies::BatchCase c = cap_case("caps.toml");
        c.sweep = studies::Sweep{
            {{StudyParameter::CapRadius, {0.7, 2.0}}, {StudyParameter::CapHeight, {0.175, 0.9}}}};
        std::vector<studies::BatchCase> cases;
        cases.push_back(c);
        auto rows = studies::plan_batch(std::move(cases));
        studies::run_batch(rows, 2);
        REQUIRE(rows.size() == 4);
        CHECK(rows[0].ok());                                // R 0.7, h 0.175
        CHECK(rows[3].error.rfind("cap_height: ", 0) == 0); // R 2.0, h 0.9: taller than wide
        CHECK_FALSE(rows[3].summary.has_value());
    }

    TEST_CASE("run: every row of a case carries the case's input warnings before its own") {
        studies::BatchCase warned = cap_case("warned.toml");
        warned.input_warnings = {"[block] mass 5 kg is unusually small"};
        warned.sweep = studies::Sweep{{{StudyParameter::Mass, {1500.0, 2500.0}}}};
        std::vector<studies::BatchCase> cases{warned, cap_case("plain.toml")};
        auto rows = studies::plan_batch(std::move(cases));
        studies::run_batch(rows, 2);
        REQUIRE(rows.size() == 3);
        for (std::size_t i = 0; i < 2; ++i) {
            REQUIRE(rows[i].ok());
            REQUIRE_FALSE(rows[i].summary->warnings.empty());
            CHECK(rows[i].summary->warnings.front() == "[block] mass 5 kg is unusually small");
        }
        REQUIRE(rows[2].ok());
        for (const auto& w : rows[2].summary->warnings)
            CHECK(w != "[block] mass 5 kg is unusually small");
    }

    TEST_CASE("run: a row carries its design formulas' forces on the row's block and velocity") {
        studies::BatchCase c = cap_case("codes.toml");
        c.codes.block_mass = 2000.0; // the 2D case's 3D mass for the formulas
        c.codes.lame_constant = 1.0e6;
        c.sweep = studies::Sweep{{{StudyParameter::Velocity, {20.0, 28.0}}}};
        std::vector<studies::BatchCase> cases{c};
        auto rows = studies::plan_batch(std::move(cases));
        studies::run_batch(rows, 1);
        REQUIRE(rows.size() == 2);
        REQUIRE(core::design_formula_table()[0].kind == core::DesignFormula::JapanManual);
        for (const auto& [row, v] : {std::pair{&rows[0], 20.0}, std::pair{&rows[1], 28.0}}) {
            REQUIRE(row->ok());
            REQUIRE(row->formula_forces.size() == core::design_formula_table().size());
            REQUIRE(row->formula_forces[0].has_value());
            // Japan manual, H = v²/(2 g), α = 1 (the formulas' own closed form).
            CHECK(*row->formula_forces[0] ==
                  doctest::Approx(core::japan_manual_force(
                      2000.0, v * v / (2.0 * rockshed::units::standard_gravity), 1.0e6, 1.0)));
        }
        CHECK(*rows[1].formula_forces[0] > *rows[0].formula_forces[0]);
    }

    TEST_CASE("run: a row's Dc is its own density over the case's ρ_max, none without ρ_max") {
        studies::BatchCase c = cap_case("dc.toml");
        c.max_dry_density = 1800.0;
        c.sweep = studies::Sweep{{{StudyParameter::Density, {1440.0, 1620.0}}}};
        std::vector<studies::BatchCase> cases{c, cap_case("plain.toml")};
        auto rows = studies::plan_batch(std::move(cases));
        studies::run_batch(rows, 1);
        REQUIRE(rows.size() == 3);
        REQUIRE(rows[0].degree_of_compaction.has_value());
        CHECK(*rows[0].degree_of_compaction == Approx(80.0)); // 1440 / 1800
        CHECK(*rows[1].degree_of_compaction == Approx(90.0)); // 1620 / 1800
        CHECK_FALSE(rows[2].degree_of_compaction.has_value());
    }

    TEST_CASE("Vσ's interval ends: F_f linear in Vσ on a flat base, none with a low end <= v0") {
        // A flat base without gravity: F_f = ρ Vσ v0 A' at the first contact.
        core::ImpactModel m = cap_case("flat").model; // 2000 kg/m, 28 m/s, 2145 kg/m³
        m.block = {core::BlockProfile::flat(1.0), core::Dimension::Plane2D};
        m.thickness = 0.9;
        m.gravity = false;
        const auto ends = studies::wave_speed_ends(m, {}, 60.0, 140.0);
        REQUIRE(ends.has_value());
        CHECK(ends->low.wave_speed == 60.0);
        CHECK(ends->low.peak_force == Approx(2145.0 * 60.0 * 28.0 * 1.0));
        CHECK(ends->high.peak_force == Approx(2145.0 * 140.0 * 28.0 * 1.0));
        CHECK(ends->high.penetration < ends->low.penetration); // a stiffer cushion stops it sooner
        REQUIRE(ends->low.transmitted_force.has_value());      // T given: the load on the slab
        CHECK(*ends->high.transmitted_force > *ends->low.transmitted_force);
        CHECK_FALSE(studies::wave_speed_ends(m, {}, 28.0, 140.0).has_value());
    }

    TEST_CASE("run: a regression's interval ends on every row that does not sweep Vσ") {
        studies::BatchCase c = cap_case("ends.toml");
        c.wave_speed_interval = {{60.0, 140.0}};
        c.sweep = studies::Sweep{{{StudyParameter::Mass, {1500.0, 2500.0}}}};
        studies::BatchCase swept = c;
        swept.sweep = studies::Sweep{{{StudyParameter::WaveSpeed, {80.0, 120.0}}}};
        std::vector<studies::BatchCase> cases{c, swept, cap_case("plain.toml")};
        auto rows = studies::plan_batch(std::move(cases));
        studies::run_batch(rows, 2);
        REQUIRE(rows.size() == 5);
        for (std::size_t i = 0; i < 2; ++i) {
            REQUIRE(rows[i].wave_speed_ends.has_value());
            CHECK(rows[i].wave_speed_ends->low.peak_force < rows[i].summary->peak_force);
            CHECK(rows[i].wave_speed_ends->high.peak_force > rows[i].summary->peak_force);
        }
        CHECK_FALSE(rows[2].wave_speed_ends.has_value()); // Vσ swept
        CHECK_FALSE(rows[4].wave_speed_ends.has_value()); // Vσ given
    }

    TEST_CASE("slices of a batch cover every row once, in order, for any count of slices") {
        const auto rows = studies::plan_batch(three_cases());
        for (std::size_t n = 1; n <= 10; ++n) {
            CAPTURE(n);
            std::vector<std::size_t> seen;
            for (std::size_t k = 0; k < n; ++k)
                for (const auto& r : studies::slice_rows(rows, k, n))
                    seen.push_back(r.index);
            REQUIRE(seen.size() == rows.size());
            for (std::size_t i = 0; i < seen.size(); ++i)
                CHECK(seen[i] == i + 1);
        }
        CHECK_THROWS_WITH_AS(studies::slice_rows(rows, 3, 3),
                             "slice 3/3: need 0 <= K < N (K is the 0-based slice index)",
                             std::invalid_argument);
        CHECK_THROWS_AS(studies::slice_rows(rows, 0, 0), std::invalid_argument);
    }

    // A 3D block on 1 m of gravel whose mass is swept: 2 t and 16 t.
    studies::BatchCase natural_case(core::BlockSizing sizing) {
        studies::BatchCase c;
        c.name = "natural.toml";
        c.shape = core::posture_shape(core::Posture::Sphere, 2000.0, 2700.0);
        c.model.block = {core::make_profile(c.shape), core::Dimension::Axisymmetric3D};
        c.model.mass = 2000.0;
        c.model.impact_velocity = 20.0;
        c.model.density = 1700.0;
        c.model.wave_speed = 350.0;
        c.model.thickness = 1.0;
        c.sizing = sizing;
        c.sweep = studies::Sweep{{{StudyParameter::Mass, {2000.0, 16000.0}}}};
        return c;
    }

    TEST_CASE("a mass sweep of a block sized from its mass re-derives D: twice for 8 times M") {
        auto rows =
            studies::plan_batch({natural_case({core::BlockSizing::Rule::FromMass, 2700.0})});
        studies::run_batch(rows, 1);
        REQUIRE(rows.size() == 2);
        for (const auto& r : rows) {
            REQUIRE(r.ok());
            const double mass = r.varied[0].value;
            CHECK(r.shape->diameter ==
                  Approx(std::cbrt(6.0 * mass / (2700.0 * units::pi))).epsilon(1e-14));
        }
        CHECK(rows[1].shape->diameter / rows[0].shape->diameter == Approx(2.0).epsilon(1e-14));
        // Fixed: the same D in both rows.
        auto fixed = studies::plan_batch({natural_case({})});
        studies::run_batch(fixed, 1);
        CHECK(fixed[1].shape->diameter == fixed[0].shape->diameter);
    }

    TEST_CASE("a mass sweep of a posture envelope runs each mass's governing posture") {
        auto rows =
            studies::plan_batch({natural_case({core::BlockSizing::Rule::Envelope, 2700.0})});
        studies::run_batch(rows, 2);
        for (const auto& r : rows) {
            REQUIRE(r.ok());
            REQUIRE(r.posture.has_value());
            const double mass = r.varied[0].value;
            CHECK(r.shape->diameter == core::posture_shape(*r.posture, mass, 2700.0).diameter);
            // No posture of this mass, run on its own, loads the slab more than the row, by the
            // finite cushion (T is given: its F_t chooses, docs/model.md "Block postures").
            REQUIRE(r.finite_cushion.has_value());
            const bool row_reaches = r.finite_cushion->regime == core::CushionRegime::ReachesSlab;
            for (const auto& e : core::posture_table()) {
                core::ImpactModel m = rows[0].source->model;
                m.mass = mass;
                m.block.profile = core::make_profile(core::posture_shape(e.kind, mass, 2700.0));
                const auto first = core::simulate_impact(m, core::SolverSettings{});
                const auto f = core::finite_cushion(m, first.summary);
                if (e.kind == *r.posture) // the row's finite cushion is its posture's
                    CHECK(f.peak_transmitted_force == r.finite_cushion->peak_transmitted_force);
                if (f.regime == core::CushionRegime::ReachesSlab) // a block on the slab governs
                    CHECK(row_reaches);
                else if (!row_reaches)
                    CHECK(f.peak_transmitted_force <= r.finite_cushion->peak_transmitted_force);
            }
        }
    }

    TEST_CASE("a posture envelope's row carries the warnings of the postures that do not govern") {
        // 2700 kg (V = 1 m³) onto T = 2.5 m: the flat face governs, the sphere's D/T =
        // (6/π)^(1/3)/2.5 = 0.4963 is below the validated 0.5 (test_posture_warnings.cpp);
        // the same mass at 5.4 t (D × 2^(1/3)) is inside it.
        studies::BatchCase c = natural_case({core::BlockSizing::Rule::Envelope, 2700.0});
        c.model.thickness = 2.5;
        c.sweep = studies::Sweep{{{StudyParameter::Mass, {2700.0, 5400.0}}}};
        auto rows = studies::plan_batch({c});
        studies::run_batch(rows, 1);
        REQUIRE(rows.size() == 2);
        REQUIRE(rows[0].ok());
        REQUIRE(rows[1].ok());
        CHECK(*rows[0].posture == core::Posture::FlatFace);
        const auto& w = rows[0].summary->warnings;
        CHECK(std::find(w.begin(), w.end(),
                        "posture sphere (hemisphere, D = 1.241 m), not governing, the finite "
                        "cushion: finite cushion extrapolated: D/T = 0.4963 is outside [0.5, 4]") !=
              w.end());
        for (const std::string& x : rows[1].summary->warnings)
            CHECK(x.find("posture sphere") == std::string::npos);
    }
}
