// The read-outs of a block scene on series whose answer is known by construction.
#include "error_key.hpp"
#include "rockshed/dem/scene_samples.hpp"

#include "rockshed/core/error.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <utility>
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
        CHECK(arrival_wave_speed(r, 0.7) == Approx(0.7 / 0.0035)); // T / t_p (Sect. 2.4)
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

    TEST_CASE("loading read-out: from full engagement to the return of the reflected wave") {
        // Vσ = 160 m/s on the block until the wave reflected from the base (T = 0.9 m)
        // crossing at c = 300 m/s (the run's arrival T/t_p) is back: t_r = 2 T / c − w/2
        // = 6 − 0.5 = 5.5 ms; twice that from the next sample. The window must close at the
        // sample at 5.5 ms and give 160 m/s.
        const double rho = 2145.0, v = 10.0, D = 1.0;
        const core::BlockProfile punch = core::BlockProfile::flat(D);
        const std::vector<DemSample> s = series(0.03, [&](DemSample& x, double t) {
            x.penetration = v * t;
            x.velocity = v;
            x.impact_force_avg = rho * (t < 0.00575 ? 160.0 : 320.0) * v * D;
        });
        LoadingSpec spec;
        spec.density = rho;
        spec.layer_thickness = 0.9;
        spec.reflection_speed = 300.0;
        spec.full_engagement = 0.037;
        spec.rising_start = 0.017;
        spec.min_velocity = 1e-12;
        const LoadingReadout r = read_loading(s, punch, spec);
        CHECK(r.plateau);
        CHECK(r.shortfall == LoadingShortfall::None);
        CHECK(r.return_time == Approx(0.0055));
        CHECK(r.mean.wave_speed == Approx(160.0));
        CHECK(r.mean.start == Approx(0.004)); // S >= 0.037 m
        CHECK(r.mean.end == Approx(0.0055));
        CHECK(r.mean.count == 4);
        CHECK(r.mean.start_penetration == Approx(0.04));
        CHECK(r.mean.end_penetration == Approx(0.055));
        CHECK(r.engagement_time == Approx(0.004));
        CHECK_FALSE(r.cut_by_run_end);
        // Engaged only at S = 0.052 m (5.5 ms): one sample before the return, no plateau;
        // the rising part from S = 0.017 m instead.
        spec.full_engagement = 0.052;
        const LoadingReadout late = read_loading(s, punch, spec);
        CHECK_FALSE(late.plateau);
        CHECK(late.shortfall == LoadingShortfall::EngagedLate);
        CHECK(late.mean.start == Approx(0.002));
        CHECK(late.mean.end == Approx(0.0055));
        CHECK(late.mean.wave_speed == Approx(160.0));
        // Never engaged in the run: the rising part, said so.
        spec.full_engagement = 1.0;
        CHECK(read_loading(s, punch, spec).shortfall == LoadingShortfall::NeverEngaged);
        // Not even the rising part before the return: no value.
        spec.rising_start = 0.06;
        const LoadingReadout none = read_loading(s, punch, spec);
        CHECK(none.shortfall == LoadingShortfall::NoSamples);
        CHECK(none.mean.count == 0);
        CHECK(none.return_penetration == Approx(0.055));
        // Without an arrival the window cannot be closed.
        spec.reflection_speed = 0.0;
        CHECK(read_loading(s, punch, spec).shortfall == LoadingShortfall::NoArrival);
        CHECK(read_loading(s, punch, spec).mean.count == 0);
        // A run shorter than the return: the window is cut by its end.
        spec = LoadingSpec{rho, 0.9, 100.0, 0.037, 0.017, 1e-12, 1e-3};    // t_r = 17.5 ms
        const std::vector<DemSample> short_run(s.begin(), s.begin() + 20); // to 10 ms
        CHECK(read_loading(short_run, punch, spec).cut_by_run_end);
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

namespace {

// Piecewise linear through (t, F) knots [s, N/m]: the moving average of the impact force.
std::vector<DemSample> impact_series(double end, const std::vector<std::pair<double, double>>& k) {
    return series(end, [&](DemSample& x, double t) {
        for (std::size_t i = 1; i < k.size(); ++i)
            if (t <= k[i].first + 1e-12) {
                const double a = (t - k[i - 1].first) / (k[i].first - k[i - 1].first);
                x.impact_force_avg = k[i - 1].second + a * (k[i].second - k[i - 1].second);
                return;
            }
    });
}

// Bins of width w on [x0, x0 + n w] holding the exact bin means of a distribution whose
// integral from x0 is `integral(x)`, so that the force held at bin edges is exact.
template <class I> LinePressure binned(double x0, double w, std::size_t n, I&& integral) {
    LinePressure p{x0, w, std::vector<double>(n, 0.0)};
    for (std::size_t i = 0; i < n; ++i) {
        const double a = x0 + static_cast<double>(i) * w;
        p.pressure[i] = (integral(a + w) - integral(a)) / w;
    }
    return p;
}

} // namespace

TEST_SUITE("dem/scene_samples") {
    TEST_CASE("second wave: the trough after the peak, then the second peak and its time") {
        // 10 kN/m at 5 ms, down to 2 at 8 ms, up to 6 at 12 ms, down to 0 at 16 ms: the
        // rise passes 2 + 10 % of 10 after 8 ms, so 8 ms is the trough; after 12 ms the
        // force falls 1 kN/m below 6 by 13 ms, so 12 ms is the second peak.
        const std::vector<DemSample> s = impact_series(
            0.02, {{0.0, 0.0}, {0.005, 1e4}, {0.008, 2e3}, {0.012, 6e3}, {0.016, 0.0}, {1, 0.0}});
        const PeakReadout peaks = read_peaks(s);
        REQUIRE(peaks.time_to_peak == Approx(0.005));
        const FirstWaveReadout first = read_first_wave(s, peaks.peak_impact_force, 0.005);
        CHECK(first.trough_found);
        CHECK(first.trough_time == Approx(0.008));
        CHECK(first.trough_force == Approx(2e3));
        CHECK(first.end == Approx(0.008));
        const SecondWaveReadout second = read_second_wave(s, first, peaks.peak_impact_force);
        CHECK(second.found);
        CHECK(second.time == Approx(0.012));
        CHECK(second.peak_force == Approx(6e3));
        // The run ends while the second wave still rises: its largest value so far.
        const std::vector<DemSample> cut =
            impact_series(0.01, {{0.0, 0.0}, {0.005, 1e4}, {0.008, 2e3}, {0.01, 7e3}});
        const SecondWaveReadout rising =
            read_second_wave(cut, read_first_wave(cut, 1e4, 0.005), 1e4);
        CHECK(rising.found);
        CHECK(rising.time == Approx(0.01));
        CHECK(rising.peak_force == Approx(7e3));
    }

    TEST_CASE("second wave: none after a bump below 10 % of the peak, or a single wave") {
        // 10 kN/m at 5 ms, 5 at 8 ms, back up by 0.8 (< 1) at 10 ms, 0 at 15 ms: no
        // trough; the first wave ends at the first sample at or below 1 % of the peak,
        // 15 ms (0.1 kN/m is crossed at 14.91 ms).
        const std::vector<DemSample> s = impact_series(
            0.02, {{0.0, 0.0}, {0.005, 1e4}, {0.008, 5e3}, {0.01, 5.8e3}, {0.015, 0.0}, {1, 0.0}});
        const FirstWaveReadout first = read_first_wave(s, 1e4, 0.005);
        CHECK_FALSE(first.trough_found);
        CHECK(first.end == Approx(0.015));
        const SecondWaveReadout second = read_second_wave(s, first, 1e4);
        CHECK_FALSE(second.found);
        CHECK(second.time == 0.0);
        CHECK(second.peak_force == 0.0);
        // Never below 1 %: the first wave lasts to the last sample.
        const std::vector<DemSample> held =
            impact_series(0.01, {{0.0, 0.0}, {0.005, 1e4}, {0.01, 5e3}});
        CHECK(read_first_wave(held, 1e4, 0.005).end == Approx(0.01));
        CHECK(read_first_wave({}, 1e4, 0.005).end == 0.0);
    }

    TEST_CASE("first-wave peak: apart from a later, larger wave, else the overall peak") {
        // 6 kN/m at 5 ms, down to 3 at 8 ms, then up to 10 at 14 ms (the strike on the base):
        // the overall peak is 10 at 14 ms. 3 is 3 below the running peak 6 and the rise past
        // 3 + 1 (10 % of 10) comes at 8.86 ms, so the first wave's peak is 6 at 5 ms.
        const std::vector<DemSample> s = impact_series(
            0.02, {{0.0, 0.0}, {0.005, 6e3}, {0.008, 3e3}, {0.014, 1e4}, {0.018, 0.0}, {1, 0.0}});
        const PeakReadout peaks = read_peaks(s);
        REQUIRE(peaks.peak_impact_force == Approx(1e4));
        REQUIRE(peaks.time_to_peak == Approx(0.014));
        const FirstWavePeak first = read_first_wave_peak(s, peaks.peak_impact_force);
        CHECK(first.later_wave);
        CHECK(first.peak_force == Approx(6e3));
        CHECK(first.time_to_peak == Approx(0.005));
        CHECK(first.trough_time == Approx(0.008));
        // The paper's case: one wave, then a smaller reflected one: the overall peak.
        const std::vector<DemSample> one = impact_series(
            0.02, {{0.0, 0.0}, {0.005, 1e4}, {0.008, 2e3}, {0.012, 6e3}, {0.016, 0.0}, {1, 0.0}});
        const FirstWavePeak p = read_first_wave_peak(one, 1e4);
        CHECK(p.peak_force == Approx(1e4));
        CHECK(p.time_to_peak == Approx(0.005));
        // A dip of less than 10 % of the peak (6 to 5.5 and on up to 10) is noise, not a
        // second wave: the first wave is the whole rise.
        const std::vector<DemSample> dip = impact_series(
            0.02, {{0.0, 0.0}, {0.005, 6e3}, {0.007, 5.5e3}, {0.014, 1e4}, {0.018, 0.0}, {1, 0.0}});
        const FirstWavePeak d = read_first_wave_peak(dip, 1e4);
        CHECK_FALSE(d.later_wave);
        CHECK(d.peak_force == Approx(1e4));
        CHECK(d.time_to_peak == Approx(0.014));
        CHECK(read_first_wave_peak({}, 1e4).peak_force == 0.0);
    }

    TEST_CASE("nearest sample to a time") {
        const std::vector<DemSample> s = series(0.005, [](DemSample&, double) {});
        CHECK(nearest_sample(s, 0.0022) == 3); // 2.0 ms
        CHECK(nearest_sample(s, 0.0) == 0);    // 0.5 ms, the first
        CHECK(nearest_sample(s, 1.0) == s.size() - 1);
        CHECK(nearest_sample({}, 1.0) == 0);
    }

    TEST_CASE("base profile: the bins' moving average over the samples' window, per Δx") {
        // 3 bins of 0.5 m, 4 samples, the moving average over w = 2 intervals (h = 1):
        // sample j averages rows j and j+1 (the last one alone).
        BaseForceBins bins;
        bins.bin_width = 0.5;
        bins.count = 3;
        bins.average_half_width = 1;
        bins.static_force = {10.0, 20.0, 30.0};
        bins.interval_force = {10, 20, 30, 12, 40, 30, 14, 60, 30, 16, 80, 30};
        std::vector<DemSample> s = series(0.002, [&](DemSample& x, double t) {
            const auto j = static_cast<std::size_t>(std::lround(t / 5e-4)) - 1;
            for (std::size_t i = 0; i < 3; ++i)
                x.transmitted_force += bins.interval_force[3 * j + i];
        });
        apply_moving_average(s, 1, 60.0);
        const BaseProfile p = base_profile_at(bins, s, 1);
        CHECK(p.time == Approx(0.001));
        CHECK(p.total.pressure[0] == Approx(13.0 / 0.5)); // (12 + 14) / 2 per 0.5 m
        CHECK(p.total.pressure[1] == Approx(50.0 / 0.5));
        CHECK(p.dynamic.pressure[1] == Approx(30.0 / 0.5));
        CHECK(p.dynamic.pressure[2] == Approx(0.0));
        CHECK(p.total.bin_centre(2) == Approx(1.25));
        // Σ p Δx: the sample's transmitted force, with and over static.
        CHECK(p.total.force() == Approx(s[1].transmitted_force_avg).epsilon(1e-14));
        CHECK(p.dynamic.force() == Approx(s[1].transmitted_dynamic_avg).epsilon(1e-14));
        CHECK(base_profile_at(bins, s, 3).total.pressure[1] == Approx(80.0 / 0.5));
        CHECK_THROWS_WITH_AS(base_profile_at(bins, s, 4),
                             "base profile: sample 4 is past the last one (4 samples)",
                             ParameterError);
    }

    TEST_CASE("load spread: half-widths of a uniform strip, a triangle, a two-sided exponential") {
        // Uniform strip of half-width b around c: a = q b.
        const double c = 2.0, b = 0.3;
        const LinePressure strip =
            binned(0.0, 0.1, 40, [&](double x) { return std::clamp(x - (c - b), 0.0, 2.0 * b); });
        CHECK(*spread_half_width(strip, c, 0.5) == Approx(0.5 * b).epsilon(1e-12));
        CHECK(*spread_half_width(strip, c, 0.9) == Approx(0.9 * b).epsilon(1e-12));
        // Triangle p = 1 − |x − c| / b: held 1 − (1 − a/b)², a = b (1 − √(1 − q)).
        // Exact at bin edges; linear in between, off by at most Δx² |F''| / 8 = 2.5e-7.
        const double ct = 1.0, bt = 0.5;
        const auto tri = [&](double x) {
            const double u = std::clamp((x - ct) / bt, -1.0, 1.0);
            return bt * (u < 0.0 ? 0.5 * (1.0 + u) * (1.0 + u) : 1.0 - 0.5 * (1.0 - u) * (1.0 - u));
        };
        const LinePressure triangle = binned(0.0, 5e-4, 4000, tri);
        for (double q : {0.5, 0.9})
            CHECK(*spread_half_width(triangle, ct, q) ==
                  Approx(bt * (1.0 - std::sqrt(1.0 - q))).epsilon(1e-5));
        // Two-sided exponential p = exp(−|x − c| / λ): held 1 − exp(−a/λ), a = −λ ln(1 − q)
        // (λ ln 2 and λ ln 10); cut at 15 λ each side, the tail left out is 3e-7.
        const double ce = 3.0, lambda = 0.2;
        const auto expo = [&](double x) {
            const double u = (x - ce) / lambda;
            return lambda * (u < 0.0 ? std::exp(u) : 2.0 - std::exp(-u));
        };
        const LinePressure exponential = binned(0.0, 2e-4, 30000, expo);
        CHECK(*spread_half_width(exponential, ce, 0.5) ==
              Approx(lambda * std::log(2.0)).epsilon(1e-5));
        CHECK(*spread_half_width(exponential, ce, 0.9) ==
              Approx(lambda * std::log(10.0)).epsilon(1e-5));
    }

    TEST_CASE("load spread: around an impact point inside a bin, cut at the end of the base") {
        // p = 1 on [0, 1] in bins of 0.1 m, centred at 0.35: held 2a while a <= 0.35, then
        // 0.35 + a (the left end reached): 50 % at a = 0.25, 90 % at a = 0.55.
        const LinePressure p{0.0, 0.1, std::vector<double>(10, 1.0)};
        CHECK(*spread_half_width(p, 0.35, 0.5) == Approx(0.25).epsilon(1e-12));
        CHECK(*spread_half_width(p, 0.35, 0.9) == Approx(0.55).epsilon(1e-12));
        // Nothing to spread: no half-width.
        CHECK_FALSE(spread_half_width({0.0, 0.1, {0.0, 0.0}}, 0.1, 0.5));
        CHECK_FALSE(spread_half_width({0.0, 0.1, {1.0, -1.0}}, 0.1, 0.5));
        CHECK_THROWS_WITH_AS(spread_half_width(p, 0.35, 1.0),
                             "the share of the force held must be in (0, 1), got 1",
                             ParameterError);
        CHECK(test::error_key([&] { (void)spread_half_width(p, 0.35, 1.0); }) == "fraction");
        // The read-out: both half-widths of the force over static, both peak pressures.
        BaseProfile profile;
        profile.dynamic = p;
        profile.total = {0.0, 0.1, std::vector<double>(10, 3.0)};
        profile.total.pressure[4] = 5.0;
        const LoadSpreadReadout r = read_load_spread(profile, 0.35);
        CHECK(r.found);
        CHECK(r.half_width_50 == Approx(0.25));
        CHECK(r.half_width_90 == Approx(0.55));
        CHECK(r.peak_pressure == 5.0);
        CHECK(r.peak_pressure_dynamic == 1.0);
        profile.dynamic.pressure.assign(10, 0.0);
        CHECK_FALSE(read_load_spread(profile, 0.35).found);
    }
}
