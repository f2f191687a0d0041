#include "rockshed/studies/check.hpp"

#include "study_fixtures.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

using namespace rockshed;
using doctest::Approx;
using studies::CheckRunKind;

namespace {

studies::SceneCase one_seed_case() {
    studies::SceneCase c = test::small_scene_case();
    c.calibration.seeds = 1; // the fixed packing is of the case's seed only
    return c;
}

// The check of the small scene, run once for the test cases that read it.
const studies::CheckResult& small_check() {
    static const studies::CheckResult r =
        studies::run_check(one_seed_case(), studies::fixed_packing(test::small_cushion()));
    return r;
}

} // namespace

TEST_SUITE("studies/check") {
    TEST_CASE("the check of a small scene: every Vσ run, the best is the recommended one") {
        const studies::CheckResult& r = small_check();
        REQUIRE(!r.runs.empty());
        for (std::size_t i = 1; i < r.runs.size(); ++i)
            CHECK(static_cast<int>(r.runs[i - 1].kind) < static_cast<int>(r.runs[i].kind));
        // The recommended definition has the lowest score, and it is the check's best.
        const studies::CalibrationResult& cal = r.calibration;
        for (const studies::DefinitionScore& d : cal.definitions)
            CHECK(cal.recommendation().score <= d.score);
        CHECK(r.runs.at(r.best).kind == cal.recommendation().against_mean.kind);
        CHECK(r.runs.at(r.best).wave_speed == cal.recommendation().wave_speed.mean);
        // The loading run at v0 = 20 m/s is among the velocities: its Vσ (one seed).
        const studies::CheckRun* at_v0 = r.run(CheckRunKind::LoadingAtImpact);
        const dem::WaveSpeedCalibration& seed1 = cal.runs.front().calibration;
        REQUIRE(seed1.loading.size() == 2);
        if (seed1.loading[1].samples > 0) {
            REQUIRE(at_v0 != nullptr);
            CHECK(at_v0->wave_speed == seed1.loading[1].wave_speed);
        }
        const studies::CheckRun* given = r.run(CheckRunKind::Case);
        REQUIRE(given != nullptr);
        CHECK(given->wave_speed == 40.0);
        // On the 0.2 m cushion the reflected wave is back before any punch is engaged: no
        // loading definition, hence no run with it.
        CHECK(seed1.wave_speed_loading == 0.0);
        CHECK(r.run(CheckRunKind::LoadingFit) == nullptr);
        CHECK(r.run(CheckRunKind::Waveform) != nullptr);
        for (const studies::CheckRun& run : r.runs)
            CHECK(run.peak_force_error ==
                  Approx(run.model.summary.peak_force / r.dem().summary.peak_impact_force - 1.0));
    }

    TEST_CASE("the check's model: the DEM's density, the disc envelope, the scene's velocity") {
        const studies::CheckResult& r = small_check();
        CHECK(r.calibration.model.density == r.dem().scene.density);
        CHECK(r.calibration.model.density != 2145.0); // the case's is replaced
        CHECK(r.calibration.model.impact_velocity == 20.0);
        CHECK(r.first_wave_end() > r.dem().summary.time_to_peak);
        CHECK(r.first_wave_end() <= r.dem().samples.back().time);
    }

    TEST_CASE("[dem.scene] velocity: the DEM free fall and the model both run at it") {
        studies::SceneCase c = one_seed_case();
        c.scene.velocity = 15.0; // the model's impact velocity stays 20 m/s
        const studies::CheckResult r =
            studies::run_check(c, studies::fixed_packing(test::small_cushion()));
        CHECK(r.calibration.model.impact_velocity == 15.0);
        const dem::DemRunSummary& ff = r.calibration.runs.front().calibration.free_fall.summary;
        CHECK(ff.initial_momentum == Approx(c.scene.block.mass * 15.0)); // M v0 of the DEM
    }

    TEST_CASE("without the impact velocity among the loading velocities: no run at v0 alone") {
        studies::SceneCase c = one_seed_case();
        c.calibration.velocities = {15.0};
        const studies::CheckResult r =
            studies::run_check(c, studies::fixed_packing(test::small_cushion()));
        CHECK(r.run(CheckRunKind::LoadingAtImpact) == nullptr);
        CHECK(r.run(CheckRunKind::Case) != nullptr);
        CHECK(r.dem().summary.peak_impact_force == small_check().dem().summary.peak_impact_force);
    }

    TEST_CASE("cross-validation: the scene itself, predicted by its own Vσ, as in the check") {
        const studies::CheckResult& r = small_check();
        const double vs = r.calibration.recommendation().wave_speed.mean;
        const std::vector<studies::Prediction> p = studies::predict_scenes(
            {one_seed_case()}, vs, 1, studies::fixed_packing(test::small_cushion()), 2);
        REQUIRE(p.size() == 1);
        CHECK(p[0].model.kind == CheckRunKind::Calibrated);
        CHECK(p[0].model.wave_speed == vs);
        CHECK(p[0].dem.peak_force.mean == r.dem().summary.peak_impact_force);
        CHECK(p[0].model.peak_force_error == r.runs.at(r.best).peak_force_error);
        CHECK(p[0].model.first_wave_l2_error == r.runs.at(r.best).first_wave_l2_error);
    }

    TEST_CASE("run names for the reports") {
        CHECK(studies::check_run_name(CheckRunKind::Arrival) == "arrival (DEM free fall, T/t_p)");
        CHECK(studies::check_run_name(CheckRunKind::Case) == "case [cushion] wave_speed");
        CHECK(studies::check_run_name(CheckRunKind::LoadingFit) !=
              studies::check_run_name(CheckRunKind::LoadingAtImpact));
    }
}
