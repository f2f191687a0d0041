// The read-outs of a block scene on series whose answer is known by construction.
#include "rockshed/dem/scene_samples.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace rockshed;
using namespace rockshed::dem;
using doctest::Approx;

namespace {

// Samples every 0.5 ms from t = 0.5 ms to `end`, filled by f(sample, t).
template <class F> std::vector<DemSample> series(double end, F&& f) {
    std::vector<DemSample> out;
    for (int j = 1; j * 5e-4 <= end + 1e-12; ++j) {
        DemSample s;
        s.time = j * 5e-4;
        f(s, s.time);
        out.push_back(s);
    }
    return out;
}

} // namespace

TEST_SUITE("dem/scene_samples") {
    TEST_CASE("moving average: the mean over [t - w/2, t + w/2] of interval means") {
        const std::vector<double> f{0.0, 2.0, 4.0, 6.0, 8.0};
        const std::vector<double> a = centred_moving_average(f, 1);
        // w = 2 intervals: samples j and j+1 (the last one truncated).
        CHECK(a[0] == Approx(1.0));
        CHECK(a[2] == Approx(5.0));
        CHECK(a[4] == Approx(8.0));
        const std::vector<double> b = centred_moving_average(f, 2); // samples j-1 … j+2
        CHECK(b[0] == Approx(2.0));                                 // (0 + 2 + 4) / 3
        CHECK(b[2] == Approx(5.0));                                 // (2 + 4 + 6 + 8) / 4
    }

    TEST_CASE("the samples' averages, and the transmitted force over its static value") {
        std::vector<DemSample> s = series(2.5e-3, [](DemSample& x, double t) {
            x.impact_force = 4000.0 * t / 5e-4; // 4, 8, 12, 16, 20 kN/m
            x.transmitted_force = 1000.0;
        });
        apply_moving_average(s, 1, 300.0);
        CHECK(s[0].impact_force_avg == Approx(6000.0));
        CHECK(s[3].impact_force_avg == Approx(18000.0));
        CHECK(s[4].impact_force_avg == Approx(20000.0));
        CHECK(s[2].transmitted_dynamic_avg == Approx(700.0));
        apply_moving_average(s, 0, 0.0); // no averaging: the interval means
        CHECK(s[1].impact_force_avg == s[1].impact_force);
    }

    TEST_CASE("peaks of a triangle, the deepest point of a parabola and the rebound after it") {
        // F rises 1 MN/m per ms to 5 ms, then falls; S = v0 t − a t²/2 with v = v0 − a t,
        // deepest at t = v0/a = 10 ms; the rebound speed is −v at the last sample.
        const double v0 = 10.0, a = 1000.0;
        const std::vector<DemSample> s = series(0.015, [&](DemSample& x, double t) {
            x.impact_force_avg = 1e9 * std::min(t, 0.01 - t);
            x.transmitted_force_avg = 200.0 + 0.5e9 * std::min(t - 0.002, 0.012 - t);
            x.transmitted_dynamic_avg = x.transmitted_force_avg - 200.0;
            x.penetration = v0 * t - 0.5 * a * t * t;
            x.velocity = v0 - a * t;
        });
        const PeakReadout r = read_peaks(s);
        CHECK(r.peak_impact_force == Approx(5e6));
        CHECK(r.time_to_peak == Approx(0.005));
        CHECK(r.peak_transmitted_force == Approx(200.0 + 2.5e6));
        CHECK(r.time_to_peak_transmitted == Approx(0.007));
        CHECK(r.peak_transmitted_dynamic == Approx(2.5e6));
        CHECK(r.force_ratio == Approx(0.5));
        CHECK(r.max_penetration == Approx(0.5 * v0 * v0 / a));
        CHECK(r.time_of_max_penetration == Approx(0.01));
        CHECK(r.rebound_velocity == Approx(a * 0.015 - v0));
    }

    TEST_CASE("arrival: a linear rise of the base force crosses the threshold at a known time") {
        // Static 300 N/m; from the contact at 1 ms the base force rises 2 kN/m per ms
        // (from 4 ms on): it is 1 kN/m over the static value at 4.5 ms, t_p = 3.5 ms.
        const double dt = 2e-5;
        std::vector<StepForces> steps;
        for (int k = 1; k <= 400; ++k) {
            const double t = k * dt;
            steps.push_back({t, 0.0, 300.0 + std::max(0.0, 2e6 * (t - 0.004)), 0.0});
        }
        ArrivalSpec spec;
        spec.contact_step = 49;
        spec.contact_time = 0.001;
        spec.threshold = 1000.0;
        const ArrivalReadout r = read_arrival(steps, spec);
        REQUIRE(r.found);
        CHECK(r.time == Approx(0.0035).epsilon(1e-9));
        CHECK(arrival_wave_speed(r, 0.7) == Approx(0.7 / 0.0035));
        // A rise before the first contact does not count; none at all: not found.
        std::vector<StepForces> early = steps;
        early[10].base = 5000.0;
        CHECK(read_arrival(early, spec).time == Approx(0.0035).epsilon(1e-9));
        spec.threshold = 1e9;
        CHECK_FALSE(read_arrival(steps, spec).found);
        CHECK(arrival_wave_speed(read_arrival(steps, spec), 0.7) == 0.0);
    }

    TEST_CASE("loading window: F = ρ Vσ v A' gives Vσ back, inside the window only") {
        // A flat punch (A' = D = 0.5 m for S > 0) at 4 m/s; Vσ = 120 m/s up to 10 ms.
        // The window's bounds lie between samples (every 0.5 ms, S = 4 t).
        const double rho = 2000.0, D = 0.5, v = 4.0;
        const core::BlockProfile punch = core::BlockProfile::flat(D);
        const std::vector<DemSample> s = series(0.02, [&](DemSample& x, double t) {
            x.penetration = v * t;
            x.velocity = v;
            x.impact_force_avg = rho * (t < 0.01025 ? 120.0 : 400.0) * v * D;
        });
        const LoadingWindowMean m = loading_window_mean(s, punch, rho, {0.009, 0.01025, 1.0});
        CHECK(m.wave_speed == Approx(120.0));
        CHECK(m.stress == Approx(rho * 120.0 * v)); // σ = ρ Vσ v
        CHECK(m.start == Approx(0.0025));           // S >= 0.009 m from t = 2.5 ms
        CHECK(m.end == Approx(0.01));
        CHECK(m.count == 16);
        CHECK(loading_window_mean(s, punch, rho, {0.009, 0.01025, 5.0}).count == 0); // too slow
    }

    TEST_CASE("loading read-out: the window closes before the reflected wave, by iteration") {
        // Vσ = 160 m/s until the wave reflected from the base (T = 0.9 m) is back at
        // t_r = 2 T / Vσ − w/2 = 10.75 ms, twice that after: the iteration from 100 m/s
        // (a first window to 18 ms, mean 243 m/s, then to 6.9 ms) must end with the
        // window closed at the last sample before 10.75 ms and Vσ = 160 m/s.
        const double rho = 2145.0, v = 10.0, D = 1.0;
        const core::BlockProfile punch = core::BlockProfile::flat(D);
        const std::vector<DemSample> s = series(0.03, [&](DemSample& x, double t) {
            x.penetration = v * t;
            x.velocity = v;
            x.impact_force_avg = rho * (t < 0.01075 ? 160.0 : 320.0) * v * D;
        });
        LoadingSpec spec;
        spec.density = rho;
        spec.layer_thickness = 0.9;
        spec.full_engagement = 0.037;
        spec.rising_start = 0.017;
        spec.min_velocity = 1e-12;
        const LoadingReadout r = read_loading(s, punch, spec);
        CHECK(r.plateau);
        CHECK(r.mean.wave_speed == Approx(160.0));
        CHECK(r.mean.end == Approx(0.0105));
        CHECK(r.mean.start == Approx(0.004)); // S >= 0.037 m
        // Never fully engaged (S below 1 m throughout): the rising part, S >= 0.017 m.
        spec.full_engagement = 1.0;
        const LoadingReadout rising = read_loading(s, punch, spec);
        CHECK_FALSE(rising.plateau);
        CHECK(rising.mean.wave_speed == Approx(160.0));
        CHECK(rising.mean.start == Approx(0.002));
        CHECK(rising.mean.end == Approx(0.0105));
        // No sample anywhere: nothing.
        spec.rising_start = 1.0;
        CHECK(read_loading(s, punch, spec).mean.count == 0);
    }

    TEST_CASE("observation read-out: linear between the samples around the penetration") {
        // S = 5 t, v = 5 − 100 t, σm = 1e6 S, F = 2e6 S: at S = 0.0123 m, t = 2.46 ms.
        const std::vector<DemSample> s = series(0.01, [](DemSample& x, double t) {
            x.penetration = 5.0 * t;
            x.velocity = 5.0 - 100.0 * t;
            x.cell_mean_stress = 1e6 * x.penetration;
            x.impact_force_avg = 2e6 * x.penetration;
        });
        const ObservationReadout r = read_observation(s, 0.0123, 0.5);
        REQUIRE(r.reached);
        CHECK(r.velocity == Approx(5.0 - 100.0 * 0.00246));
        CHECK(r.mean_stress == Approx(1e6 * 0.0123));
        CHECK(r.impact_stress == Approx(2e6 * 0.0123 / 0.5)); // σf = F / D
        CHECK_FALSE(read_observation(s, 0.1, 0.5).reached);   // never that deep
    }
}
