#include "rockshed/studies/model_vs_dem.hpp"

#include "study_fixtures.hpp"

#include "rockshed/core/error.hpp"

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

// A DEM result that is the model's own waveform, with the model's peak and penetration.
dem::DemRunResult dem_of(const core::ImpactResult& m) {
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
    return dem;
}

} // namespace

TEST_SUITE("studies/model_vs_dem") {
    TEST_CASE("first wave: to the trough before the second wave rises by 10 % of the peak") {
        // A first wave peaking at 2 ms, a trough at 6 ms, a second wave after it.
        const auto r = dem_samples(times(5e-4, 30), [](double t) {
            return t <= 6e-3 ? 100.0 * std::sin(M_PI * t / 4e-3) * std::sin(M_PI * t / 4e-3) + 10.0
                             : 10.0 + 5e3 * (t - 6e-3);
        });
        CHECK(studies::first_wave_end(r) == Approx(4e-3)); // the first minimum, sin² = 0
    }

    TEST_CASE("first wave: else until it falls to 1 % of the peak, else to the run's end") {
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
        const dem::DemRunResult dem = dem_of(m);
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

    TEST_CASE("the load on the slab: a DEM whose F_t is the model's gives zero errors, half of it +100 %") {
        studies::SceneCase c = test::small_scene_case();
        REQUIRE(c.model.thickness > 0.0);
        const core::ImpactResult m = core::simulate_impact(c.model, c.solver);
        const core::TransmissionResult slab = core::simulate_transmission(
            c.model, m.summary, core::calibrated_transmission_constants());
        REQUIRE(slab.valid);
        // The DEM's samples: the model's F_t at every tenth step of its coupled run.
        dem::DemRunResult dem = dem_of(m);
        dem.samples.clear();
        for (std::size_t i = 0; i < slab.waveform.size(); i += 10) {
            dem::DemSample s;
            s.time = slab.waveform[i].time;
            s.impact_force_avg = slab.waveform[i].block_force;
            s.transmitted_dynamic_avg = slab.waveform[i].transmitted_force;
            dem.samples.push_back(s);
        }
        dem.summary.peak_transmitted_dynamic = slab.peak_transmitted_force;
        const studies::CheckRun run = studies::check_run(
            CheckRunKind::Case, c.model.wave_speed, c.model, c.solver, dem, m.waveform.back().time);
        REQUIRE(run.slab.has_value());
        CHECK(run.transmitted_peak_error == Approx(0.0).scale(1.0));
        CHECK(run.transmitted_l2_error < 1e-9);
        // The DEM's F_t halved: the model is 100 % high, and the L2 error is 1.
        for (dem::DemSample& s : dem.samples)
            s.transmitted_dynamic_avg *= 0.5;
        dem.summary.peak_transmitted_dynamic *= 0.5;
        const studies::CheckRun high = studies::check_run(
            CheckRunKind::Case, c.model.wave_speed, c.model, c.solver, dem, m.waveform.back().time);
        CHECK(high.transmitted_peak_error == Approx(1.0));
        CHECK(high.transmitted_l2_error == Approx(1.0).epsilon(1e-9));
        // No transmitted force in the DEM: nothing is compared.
        dem.summary.peak_transmitted_dynamic = 0.0;
        CHECK_FALSE(studies::check_run(CheckRunKind::Case, c.model.wave_speed, c.model, c.solver,
                                       dem, m.waveform.back().time)
                        .slab.has_value());
    }

    TEST_CASE("waveform fit: a DEM that is the model at Vsigma = 55 m/s gives 55 m/s back") {
        studies::SceneCase c = test::small_scene_case();
        core::ImpactModel m = c.model;
        m.wave_speed = 55.0;
        const core::ImpactResult truth = core::simulate_impact(m, c.solver);
        const dem::DemRunResult dem = dem_of(truth);
        const double end = studies::first_wave_end(dem);
        for (const double start : {20.0, 55.0, 300.0}) { // from below, at, from above
            studies::WaveformFitSettings set;
            set.start = start;
            const studies::WaveformFit f =
                studies::fit_waveform_wave_speed(c.model, c.solver, dem, end, set);
            CHECK(f.wave_speed == Approx(55.0).epsilon(2e-4)); // the tolerance: 1e-4 in ln Vσ
            CHECK(f.l2_error == Approx(0.0).scale(1.0).epsilon(1e-3));
            CHECK(f.peak_error == Approx(0.0).scale(1.0).epsilon(1e-3));
            CHECK_FALSE(f.at_bound);
            CHECK(f.l2_below > 0.01); // 10 % off the optimum the error grows
            CHECK(f.l2_above > 0.01);
            CHECK(f.curvature > 0.0);
        }
        studies::WaveformFitSettings bad;
        bad.start = 5.0; // below `low`
        CHECK_THROWS_AS(studies::fit_waveform_wave_speed(c.model, c.solver, dem, end, bad),
                        ParameterError);
    }

    TEST_CASE("mean free fall: the mean of the seeds' curves and of their peaks") {
        // Two runs: F = 1 and F = 3 (× t on the first's times); the second sampled at
        // the half times, so it is interpolated.
        dem::DemRunResult a = dem_samples(times(1e-3, 6), [](double t) { return 1e3 * t; });
        dem::DemRunResult b = dem_samples(times(0.5e-3, 13), [](double t) { return 3e3 * t; });
        for (auto& s : b.samples)
            s.penetration = 2.0 * s.time;
        a.summary.max_penetration = 1.0, b.summary.max_penetration = 3.0;
        const dem::DemRunResult m = studies::mean_free_fall({a, b});
        REQUIRE(m.samples.size() == 6);
        CHECK(m.samples[3].time == Approx(3e-3));
        CHECK(m.samples[3].impact_force_avg == Approx(2e3 * 3e-3)); // (1 + 3)/2 × t
        CHECK(m.samples[3].penetration == Approx(3e-3));            // (0 + 2 t)/2
        CHECK(m.summary.peak_impact_force == Approx(0.5 * (5e-3 * 1e3 + 6e-3 * 3e3)));
        CHECK(m.summary.max_penetration == Approx(2.0));
        CHECK_THROWS_AS(studies::mean_free_fall({}), ParameterError);
    }

    TEST_CASE("score: |peak error| + first-wave L2") {
        studies::CheckRun r;
        r.peak_force_error = -0.05;
        r.first_wave_l2_error = 0.1;
        CHECK(r.score() == Approx(0.15));
    }
}
