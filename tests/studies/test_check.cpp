#include "rockshed/studies/check.hpp"

#include "study_fixtures.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

using namespace rockshed;
using doctest::Approx;
using studies::CheckRunKind;

namespace {

// A DEM result whose moving average follows `force(t)` at the given sample times.
template <class F> dem::DemRunResult dem_samples(const std::vector<double>& times, F&& force) {
    dem::DemRunResult r;
    for (const double t : times) {
        dem::DemSample s;
        s.time = t;
        s.impact_force_avg = force(t);
        r.samples.push_back(s);
    }
    const auto peak = std::max_element(r.samples.begin(), r.samples.end(), [](auto& a, auto& b) {
        return a.impact_force_avg < b.impact_force_avg;
    });
    r.summary.peak_impact_force = peak->impact_force_avg;
    r.summary.time_to_peak = peak->time;
    return r;
}

std::vector<double> times(double dt, int n) {
    std::vector<double> t;
    for (int i = 0; i < n; ++i)
        t.push_back(dt * i);
    return t;
}

// The check of the small scene, run once for the test cases that read it.
const studies::CheckResult& small_check() {
    static const studies::CheckResult r = [] {
        const studies::SceneCase c = test::small_scene_case();
        return studies::run_check(c, studies::fixed_packing(test::small_cushion()));
    }();
    return r;
}

} // namespace

TEST_SUITE("studies/check") {
    TEST_CASE("first wave: to the trough before the second wave rises by 10 % of the peak") {
        // A first wave peaking at 2 ms, a trough at 6 ms, a second wave after it.
        const auto r = dem_samples(times(5e-4, 30), [](double t) {
            return t <= 6e-3 ? 100.0 * std::sin(M_PI * t / 4e-3) * std::sin(M_PI * t / 4e-3) + 10.0
                             : 10.0 + 5e3 * (t - 6e-3);
        });
        CHECK(studies::first_wave_end(r) == Approx(4e-3)); // the first minimum, sin² = 0
    }

    TEST_CASE("first wave: else until it falls to 1 % of the peak; else to the run's end") {
        const auto falls =
            dem_samples(times(1e-3, 20), [](double t) { return std::exp(-t / 2e-3); });
        // The peak at t = 0; exp(−t/τ) <= 0.01 first at t >= τ ln 100 = 9.2 ms.
        CHECK(studies::first_wave_end(falls) == Approx(10e-3));
        const auto flat =
            dem_samples(times(1e-3, 5), [](double t) { return t < 1e-3 ? 1.0 : 0.5; });
        CHECK(studies::first_wave_end(flat) == Approx(4e-3));
    }

    TEST_CASE("L2 error: 0 for the same force, 1 for twice it, samples past the end ignored") {
        core::ImpactResult model;
        for (const double t : times(1e-3, 11))
            model.waveform.push_back({t, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1e3 * t});
        // The DEM's samples fall between the model's: the model is interpolated.
        const auto same = dem_samples(times(2.5e-4, 40), [](double t) { return 1e3 * t; });
        CHECK(studies::first_wave_l2_error(model, same.samples, 5e-3) == Approx(0.0).scale(1.0));
        const auto half = dem_samples(times(2.5e-4, 40), [](double t) {
            return t <= 5e-3 ? 0.5e3 * t : 1e9; // past the end: ignored
        });
        CHECK(studies::first_wave_l2_error(model, half.samples, 5e-3) == Approx(1.0));
    }

    TEST_CASE("a DEM that is the model itself: every error of the check run is zero") {
        const studies::SceneCase c = test::small_scene_case();
        const core::ImpactResult m = core::simulate_impact(c.model, c.solver);
        dem::DemRunResult dem;
        for (const core::WaveformSample& w : m.waveform) {
            dem::DemSample s;
            s.time = w.time;
            s.impact_force_avg = w.force;
            dem.samples.push_back(s);
        }
        dem.summary.peak_impact_force = m.summary.peak_force;
        dem.summary.time_to_peak = m.summary.time_to_peak;
        dem.summary.max_penetration = m.summary.penetration_at_end;
        const studies::CheckRun run = studies::check_run(
            CheckRunKind::Case, c.model.wave_speed, c.model, c.solver, dem, m.waveform.back().time);
        CHECK(run.wave_speed == c.model.wave_speed);
        CHECK(run.peak_force_error == Approx(0.0).scale(1.0));
        CHECK(run.time_to_peak_error == Approx(0.0).scale(1.0));
        CHECK(run.first_wave_l2_error == Approx(0.0).scale(1.0));
        CHECK(run.penetration_error == Approx(0.0).scale(1.0));
        // Twice the Vσ: the model's force rises faster, so the errors are no longer zero.
        const studies::CheckRun stiff =
            studies::check_run(CheckRunKind::Case, 2.0 * c.model.wave_speed, c.model, c.solver, dem,
                               m.waveform.back().time);
        CHECK(stiff.peak_force_error > 0.05);
        CHECK(stiff.first_wave_l2_error > 0.05);
    }

    TEST_CASE("the check of a small scene: every Vσ run, the best is the smallest L2") {
        const studies::CheckResult& r = small_check();
        REQUIRE(!r.runs.empty());
        const auto smallest = std::min_element(r.runs.begin(), r.runs.end(), [](auto& a, auto& b) {
            return a.first_wave_l2_error < b.first_wave_l2_error;
        });
        CHECK(r.best == static_cast<std::size_t>(smallest - r.runs.begin()));
        // Runs in the order of the kinds; the loading run at v0 = 20 m/s is among the
        // velocities, so it is there, with the Vσ of that loading point.
        for (std::size_t i = 1; i < r.runs.size(); ++i)
            CHECK(static_cast<int>(r.runs[i - 1].kind) < static_cast<int>(r.runs[i].kind));
        const studies::CheckRun* at_v0 = r.run(CheckRunKind::LoadingAtImpact);
        REQUIRE(at_v0 != nullptr);
        REQUIRE(r.calibration.loading.size() == 2);
        CHECK(at_v0->wave_speed == r.calibration.loading[1].wave_speed);
        const studies::CheckRun* given = r.run(CheckRunKind::Case);
        REQUIRE(given != nullptr);
        CHECK(given->wave_speed == 40.0);
        const studies::CheckRun* fit = r.run(CheckRunKind::LoadingFit);
        REQUIRE(fit != nullptr);
        CHECK(fit->wave_speed == r.calibration.wave_speed_loading);
        for (const studies::CheckRun& run : r.runs) {
            CHECK(run.wave_speed > 0.0);
            CHECK(run.peak_force_error ==
                  Approx(run.model.summary.peak_force / r.dem.summary.peak_impact_force - 1.0));
        }
    }

    TEST_CASE("the check's model: the DEM's density, the disc envelope, the free fall's v0") {
        const studies::CheckResult& r = small_check();
        CHECK(r.model.density == r.dem.scene.density);
        CHECK(r.model.density != 2145.0); // the case's is replaced
        CHECK(r.model.impact_velocity == 20.0);
        CHECK(r.dem.summary.peak_impact_force > 0.0);
        CHECK(r.first_wave_end > r.dem.summary.time_to_peak);
        CHECK(r.first_wave_end <= r.dem.samples.back().time);
    }

    TEST_CASE("without the impact velocity among the loading velocities: no run at v0 alone") {
        studies::SceneCase c = test::small_scene_case();
        c.calibration.velocities = {15.0};
        const studies::CheckResult r =
            studies::run_check(c, studies::fixed_packing(test::small_cushion()));
        CHECK(r.run(CheckRunKind::LoadingAtImpact) == nullptr);
        CHECK(r.run(CheckRunKind::Case) != nullptr);
        CHECK(r.dem.summary.peak_impact_force == small_check().dem.summary.peak_impact_force);
    }

    TEST_CASE("run names for the reports") {
        CHECK(studies::check_run_name(CheckRunKind::Arrival) == "arrival (DEM free fall, T/t_p)");
        CHECK(studies::check_run_name(CheckRunKind::Case) == "case [cushion] wave_speed");
        CHECK(studies::check_run_name(CheckRunKind::LoadingFit) !=
              studies::check_run_name(CheckRunKind::LoadingAtImpact));
    }
}
