#include "rockshed/studies/comparison.hpp"

#include "rockshed/core/design_scenario.hpp"
#include "rockshed/core/geometry.hpp"

#include <doctest/doctest.h>

using namespace rockshed;

namespace {

// A hemisphere of D = 1 m, 2000 kg at 20 m/s on 1.0 m of sand (ρ = 1600 kg/m³, Vσ = 120 m/s).
struct Sphere {
    core::ShapeParameters shape;
    core::ImpactModel model;
    core::DesignInputs codes;
};

Sphere sphere(double thickness) {
    Sphere s;
    s.shape.kind = core::ShapeKind::Hemisphere;
    s.shape.diameter = 1.0;
    s.model.block = {core::make_profile(s.shape), core::Dimension::Axisymmetric3D};
    s.model.mass = 2000.0;
    s.model.impact_velocity = 20.0;
    s.model.density = 1600.0;
    s.model.wave_speed = 120.0;
    s.model.thickness = thickness;
    return s;
}

core::DesignScenario scenario(const Sphere& s) {
    return core::design_scenario(s.model, s.shape, s.codes, "[impact] velocity");
}

} // namespace

TEST_SUITE("studies/comparison") {
    TEST_CASE("every method runs on the model, the slab load and the finite cushion on its "
              "first wave") {
        const Sphere s = sphere(1.0);
        const core::SolverSettings solver;
        const studies::Comparison c =
            studies::run_comparison(s.model, solver, scenario(s), s.codes, std::nullopt);
        REQUIRE(c.model);
        CHECK(c.refusal.empty());
        const core::ImpactResult alone = core::simulate_impact(s.model, solver);
        CHECK(c.model->summary.peak_force == alone.summary.peak_force);
        REQUIRE(c.slab);
        CHECK(c.slab->peak_transmitted_force ==
              core::slab_load(s.model, alone.summary)->peak_transmitted_force);
        CHECK(c.slab->waveform.empty()); // a summary: the comparison shows the peaks
        REQUIRE(c.finite);
        CHECK(c.finite->peak_block_force ==
              core::finite_cushion(s.model, alone.summary).peak_block_force);
        CHECK_FALSE(c.wave_speed_ends);
        REQUIRE(c.formulas.size() == core::design_formula_table().size());
        const auto forces = core::design_formula_forces(scenario(s), s.codes);
        for (std::size_t k = 0; k < forces.size(); ++k) {
            CHECK(c.formulas[k].kind == core::design_formula_table()[k].kind);
            CHECK(c.formulas[k].evaluated == forces[k].has_value());
        }
    }

    TEST_CASE("Vσ's interval: the model at its ends") {
        const Sphere s = sphere(1.0);
        const studies::Comparison c = studies::run_comparison(
            s.model, core::SolverSettings{}, scenario(s), s.codes, std::pair{90.0, 150.0});
        REQUIRE(c.wave_speed_ends);
        CHECK(c.wave_speed_ends->low.wave_speed == 90.0);
        CHECK(c.wave_speed_ends->high.wave_speed == 150.0);
        // A stiffer cushion stops the block harder (seed paper Sect. 5.1: F = ρ Vσ v A').
        CHECK(c.wave_speed_ends->low.peak_force < c.model->summary.peak_force);
        CHECK(c.wave_speed_ends->high.peak_force > c.model->summary.peak_force);
    }

    TEST_CASE("without a cushion thickness: no slab load, no finite cushion") {
        const Sphere s = sphere(0.0);
        const studies::Comparison c = studies::run_comparison(s.model, core::SolverSettings{},
                                                              scenario(s), s.codes, std::nullopt);
        REQUIRE(c.model);
        CHECK_FALSE(c.slab);
        CHECK_FALSE(c.finite);
        CHECK_FALSE(studies::finite_cushion_of(s.model, c.model->summary));
    }

    TEST_CASE("a model that refuses the case: its reason, no first wave, the formulas still") {
        const Sphere s = sphere(1.0);
        core::SolverSettings paper;
        paper.integrator = core::Integrator::Paper;
        paper.dt = 2.0 * core::paper_scheme_step_limit(s.model); // unstable: refused before it runs
        const studies::Comparison c =
            studies::run_comparison(s.model, paper, scenario(s), s.codes, std::pair{90.0, 150.0});
        CHECK_FALSE(c.model);
        CHECK(c.refusal.find("the paper scheme is unstable") != std::string::npos);
        CHECK_FALSE(c.slab);
        CHECK_FALSE(c.finite);
        CHECK_FALSE(c.wave_speed_ends);
        CHECK(c.formulas.size() == core::design_formula_table().size());
    }

    TEST_CASE("the finite cushion keeps its samples when asked") {
        const Sphere s = sphere(1.0);
        const core::ImpactResult r = core::simulate_impact(s.model, core::SolverSettings{});
        CHECK(studies::finite_cushion_of(s.model, r.summary)->waveform.empty());
        CHECK_FALSE(studies::finite_cushion_of(s.model, r.summary, true)->waveform.empty());
    }
}
