#include "rockshed/studies/speed_error.hpp"

#include "rockshed/core/geometry.hpp"
#include "study_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace rockshed;
using doctest::Approx;
using studies::DemResolution;
using studies::MethodOutcome;

namespace {

// A flat block whose time constant M/(ρ Vσ A'max) is 0.1 ms: the paper's scheme at
// δt = 0.2 ms is past its stability limit, at 0.05 and 0.01 ms it runs.
core::ImpactModel light_flat(core::Dimension dim) {
    core::ImpactModel m;
    m.block = {core::BlockProfile::flat(1.0), dim};
    m.density = 2145.0;
    m.wave_speed = 400.0;
    m.mass = 1e-4 * m.density * m.wave_speed * m.block.profile.max_projected_area(dim);
    m.impact_velocity = 28.0;
    return m;
}

studies::SpeedErrorScene analytical_scene(core::Dimension dim) {
    studies::SpeedErrorScene s;
    s.name = dim == core::Dimension::Plane2D ? "flat 2d" : "flat 3d";
    s.model = light_flat(dim);
    s.formulas.mass.value =
        dim == core::Dimension::Plane2D ? std::nullopt : std::optional<double>(s.model.mass);
    s.formulas.impact_velocity.value = s.model.impact_velocity;
    s.formulas.block_diameter.value = 1.0;
    s.formulas.block_radius.value = 0.5;
    s.codes.lame_constant = 1.0e6;
    return s;
}

studies::SpeedErrorSettings quick() {
    studies::SpeedErrorSettings s;
    s.repeats = 1;
    return s;
}

} // namespace

TEST_SUITE("studies/speed_error") {
    TEST_CASE("the timed integrators: adaptive at two tolerances, the paper's scheme at three δt") {
        const auto solvers = studies::timed_solvers();
        REQUIRE(solvers.size() == 5);
        CHECK(solvers[1].rtol == core::SolverSettings{}.rtol); // the default among them
        CHECK(solvers[3].integrator == core::Integrator::Paper);
        CHECK(solvers[3].dt == core::SolverSettings{}.dt); // the paper's 0.05 ms
    }

    TEST_CASE("model rows: a refused scheme carries its status and no number, errors vs tight") {
        const studies::SpeedErrorTable t =
            studies::run_speed_error({analytical_scene(core::Dimension::Plane2D)}, quick());
        REQUIRE(t.rows.size() >= 5);
        core::SolverSettings tight;
        tight.rtol = studies::tight_rtol;
        const double ref =
            core::simulate_impact(light_flat(core::Dimension::Plane2D), tight).summary.peak_force;
        for (std::size_t i = 0; i < 5; ++i) {
            const auto& row = t.rows[i];
            CAPTURE(i);
            REQUIRE(std::holds_alternative<studies::ModelMethod>(row.method));
            CHECK_FALSE(std::get<studies::ModelMethod>(row.method).on_dem_scene);
            if (i == 2) { // paper scheme, δt = 0.2 ms > 0.1 ms
                CHECK(row.outcome == MethodOutcome::Refused);
                CHECK(row.reason.find("unstable") != std::string::npos);
                CHECK(row.peak_force == 0.0);
                CHECK_FALSE(row.error_vs_tight.has_value());
                continue;
            }
            CHECK(row.outcome == MethodOutcome::Ran);
            REQUIRE(row.error_vs_tight.has_value());
            CHECK(*row.error_vs_tight == Approx(std::abs(row.peak_force - ref) / ref));
            CHECK_FALSE(row.error_vs_finest_dem.has_value()); // no DEM scene
        }
        // The adaptive integrator at its default tolerance is within 1e-8 of the tight one.
        CHECK(*t.rows[1].error_vs_tight < 1e-8);
    }

    TEST_CASE("formula rows: 2D leaves out what needs a mass, 3D is measured against the model") {
        const auto t2 =
            studies::run_speed_error({analytical_scene(core::Dimension::Plane2D)}, quick());
        bool not_run = false;
        for (const auto& row : t2.rows)
            if (std::holds_alternative<studies::FormulaMethod>(row.method) &&
                row.outcome == MethodOutcome::NotRun) {
                not_run = true;
                CHECK(row.reason.rfind("needs ", 0) == 0);
                CHECK(row.runtime_s == 0.0);
            }
        CHECK(not_run);
        const auto s3 = analytical_scene(core::Dimension::Axisymmetric3D);
        const auto t3 = studies::run_speed_error({s3}, quick());
        core::SolverSettings tight;
        tight.rtol = studies::tight_rtol;
        const double ref = core::simulate_impact(s3.model, tight).summary.peak_force;
        std::size_t ran = 0;
        for (const auto& row : t3.rows) {
            if (!std::holds_alternative<studies::FormulaMethod>(row.method) ||
                row.outcome != MethodOutcome::Ran)
                continue;
            ++ran;
            REQUIRE(row.error_vs_tight.has_value());
            CHECK(*row.error_vs_tight == Approx(std::abs(row.peak_force - ref) / ref));
        }
        CHECK(ran >= 1);
        for (const auto& row : t3.rows)
            if (const auto* f = std::get_if<studies::FormulaMethod>(&row.method))
                CHECK(f->formulas_evaluated == ran);
    }

    TEST_CASE("a resolution scales the particles and both time steps") {
        const studies::SceneCase c = test::small_scene_case();
        const studies::SceneCase coarse = studies::at_resolution(c, DemResolution::Coarse);
        CHECK(coarse.packing.d_min == 2.0 * c.packing.d_min);
        CHECK(coarse.packing.d_max == 2.0 * c.packing.d_max);
        CHECK(coarse.packing.time_step == 2.0 * c.packing.time_step);
        // Δt a whole fraction of the output interval, not above twice the case's.
        const double k = c.scene.output_interval / coarse.world.time_step;
        CHECK(k == Approx(std::round(k)));
        CHECK(coarse.world.time_step <= 2.0 * c.world.time_step * (1 + 1e-12));
        // D/d_max = 0.3/0.08 = 3.75 is below the case's 5: the guard is lowered to it.
        CHECK(coarse.scene.min_size_ratio == Approx(3.75));
        const studies::SceneCase fine = studies::at_resolution(c, DemResolution::Fine);
        CHECK(fine.packing.d_max == 0.5 * c.packing.d_max);
        CHECK(fine.world.time_step == Approx(0.5 * c.world.time_step));
        CHECK(fine.scene.min_size_ratio == c.scene.min_size_ratio);
    }

    TEST_CASE("DEM rows: each resolution on its own packing, the finest is the reference") {
        studies::SpeedErrorScene s;
        s.name = "small";
        studies::SceneCase c = test::small_scene_case();
        c.packing.thickness = 0.25; // 3 coarse particles (3 × 0.08 m) fit
        c.scene.duration = 0.006;
        s.dem = c;
        s.model = c.model;
        std::vector<double> asked;
        const studies::PackingSource generate = studies::generated_packings();
        s.packings = [&](const dem::PackingParams& p) {
            asked.push_back(p.d_max);
            return generate(p);
        };
        studies::SpeedErrorSettings settings = quick();
        std::vector<studies::SpeedErrorProgress::Stage> stages;
        settings.progress = [&](const studies::SpeedErrorProgress& p) {
            stages.push_back(p.stage);
        };
        const studies::SpeedErrorTable t = studies::run_speed_error({s}, settings);
        CHECK(asked == std::vector<double>{0.08, 0.04, 0.02});
        CHECK(stages.size() == 1 + 2 * 3);
        std::vector<const studies::SpeedErrorRow*> dem_rows, on_dem;
        for (const auto& row : t.rows) {
            if (std::holds_alternative<studies::DemMethod>(row.method))
                dem_rows.push_back(&row);
            const auto* m = std::get_if<studies::ModelMethod>(&row.method);
            if (m && m->on_dem_scene)
                on_dem.push_back(&row);
        }
        REQUIRE(dem_rows.size() == 3);
        const auto& fine = std::get<studies::DemMethod>(dem_rows[2]->method);
        CHECK(fine.resolution == DemResolution::Fine);
        CHECK(*dem_rows[2]->error_vs_finest_dem == 0.0);
        CHECK(*dem_rows[0]->error_vs_finest_dem ==
              Approx(std::abs(dem_rows[0]->peak_force / dem_rows[2]->peak_force - 1.0)));
        CHECK(std::get<studies::DemMethod>(dem_rows[0]->method).coarse_size_ratio.has_value());
        CHECK_FALSE(std::get<studies::DemMethod>(dem_rows[1]->method).coarse_size_ratio);
        CHECK(fine.discs > std::get<studies::DemMethod>(dem_rows[1]->method).discs);
        REQUIRE(on_dem.size() == 5);
        for (const auto* row : on_dem) {
            CHECK(std::get<studies::ModelMethod>(row->method).wave_speed == c.model.wave_speed);
            CHECK(std::get<studies::ModelMethod>(row->method).density != c.model.density);
            if (row->outcome == MethodOutcome::Ran)
                CHECK(row->error_vs_finest_dem.has_value());
        }
    }
}
