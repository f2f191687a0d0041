#include "rockshed/studies/model_vs_dem.hpp"

#include "study_fixtures.hpp"

#include "rockshed/core/error.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <optional>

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

    TEST_CASE("the load on the slab: a DEM whose F_t is the model's gives zero errors, half of it "
              "+100 %") {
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
        CHECK(high.transmitted_compared);
        // No transmitted force in the DEM: F_t is not compared (its errors stay 0, not
        // results), the block force with the returning wave still is.
        dem.summary.peak_transmitted_dynamic = 0.0;
        const studies::CheckRun no_ft = studies::check_run(
            CheckRunKind::Case, c.model.wave_speed, c.model, c.solver, dem, m.waveform.back().time);
        REQUIRE(no_ft.slab.has_value());
        CHECK_FALSE(no_ft.transmitted_compared);
        CHECK_FALSE(no_ft.second_wave_compared);
        CHECK(no_ft.transmitted_peak_error == 0.0);
        CHECK(no_ft.transmitted_l2_error == 0.0);
        CHECK(no_ft.return_compared);
    }

    TEST_CASE("with the returning wave: a DEM that is the coupled block force gives zero, the "
              "first wave alone does not") {
        const studies::SceneCase c = test::small_scene_case();
        const core::ImpactResult m = core::simulate_impact(c.model, c.solver);
        const std::optional<core::TransmissionResult> slab = core::slab_load(c.model, m.summary);
        REQUIRE(slab.has_value());
        REQUIRE(slab->valid);
        const std::vector<core::TransmissionSample>& w = slab->waveform;
        // The DEM: the coupled run's F_f at every tenth of its steps, over its whole run
        // (past the return of the reflected wave), the DEM peak its largest F_f there.
        dem::DemRunResult dem = dem_of(m);
        dem.samples.clear();
        double peak = 0.0;
        for (std::size_t i = 0; i < w.size(); i += 10) {
            dem::DemSample s;
            s.time = w[i].time;
            s.impact_force_avg = w[i].block_force;
            dem.samples.push_back(s);
        }
        for (const core::TransmissionSample& s : w)
            if (s.time <= dem.samples.back().time)
                peak = std::max(peak, s.block_force);
        dem.summary.peak_impact_force = peak;
        const double end = dem.samples.back().time;
        REQUIRE(end > 2.0 * slab->travel_time); // the window holds the returning wave
        const studies::CheckRun run =
            studies::check_run(CheckRunKind::Case, c.model.wave_speed, c.model, c.solver, dem, end);
        REQUIRE(run.return_compared);
        // On the coupled run's own sample times: no interpolation, only rounding.
        CHECK(run.first_wave_l2_error_with_return < 1e-12);
        CHECK(run.peak_force_error_with_return == Approx(0.0).scale(1.0).epsilon(1e-12));
        // The first wave has no returning wave: after 2τ it misses the force it adds.
        CHECK(run.first_wave_l2_error > 0.05);
        CHECK(studies::first_wave_l2_error(w, dem.samples, end) ==
              run.first_wave_l2_error_with_return);
        CHECK(studies::peak_block_force(w, end) == peak);
        // A window that ends on the rise, halfway to the peak: its peak is taken over it only.
        double t_peak = 0.0;
        for (const core::TransmissionSample& s : w)
            if (s.block_force == peak)
                t_peak = s.time;
        const double early = 0.5 * t_peak;
        // the window's end is read between samples too (on the rise: above the last sample)
        double early_peak = core::sample_at(w, early).block_force;
        for (const core::TransmissionSample& s : w)
            if (s.time <= early)
                early_peak = std::max(early_peak, s.block_force);
        CHECK(studies::peak_block_force(w, early) == early_peak);
        CHECK(early_peak < peak);
    }

    TEST_CASE("with the returning wave: before the return the L2 and peak error are the first "
              "wave's, within the interpolation error") {
        // A flat base without edge rounding: A' = D from the first contact, so until the
        // returning wave is back (N_u = 0: F_f = Z v) both runs follow the same closed form
        //   v(t) = v_inf + (v0 − v_inf) e^{−t/t_b},  t_b = M/Z,  v_inf = M g/Z,  Z = ρ Vσ D,
        // and F = Z v. Each run is exact at its samples up to a nodal error e (measured
        // below against the closed form; the adaptive solver and the coupled step both
        // solve the constant-coefficient equation exactly, so e is rounding), and linear
        // between them: |F_lin − F| <= h²/8 max|F''| = h²/8 Z (v0 − v_inf)/t_b² on spacing h.
        // So at every DEM sample |F_c − F_m| <= ε = (h_c² + h_m²)/8 Z (v0 − v_inf)/t_b²
        // + e_c + e_m, and by the triangle inequality the two L2 errors differ by at most
        // ‖F_c − F_m‖₂/‖F_DEM‖₂ <= ε √n / ‖F_DEM‖₂ (n samples in the window).
        studies::SceneCase c = test::small_scene_case();
        c.model.block.profile = core::BlockProfile::flat(0.3, 0.0);
        c.solver.output_interval = 1e-5; // the model's samples 10 µs apart (h_m)
        const core::ImpactResult m = core::simulate_impact(c.model, c.solver);
        const std::optional<core::TransmissionResult> slab = core::slab_load(c.model, m.summary);
        REQUIRE(slab.has_value());
        REQUIRE(slab->valid);
        const std::vector<core::TransmissionSample>& w = slab->waveform;
        const double Z = c.model.density * c.model.wave_speed * 0.3;
        const double tb = c.model.mass / Z, v_inf = c.model.mass * c.model.g / Z;
        const double v0 = c.model.impact_velocity;
        const auto exact = [&](double t) { return Z * (v_inf + (v0 - v_inf) * std::exp(-t / tb)); };
        // The return: the travel kernel's pure delay d = τ (1 − 2κ) (mean τ, sd κτ from
        // four lags, core/transmitted_force.hpp), there and back; the window ends two
        // coupled steps before 2d (one for the delay line's interpolation, one for the
        // interpolation between samples).
        const double kappa = core::calibrated_transmission_constants().dispersion;
        const double delay = slab->travel_time * (1.0 - 2.0 * kappa);
        const double h_c = w[1].time - w[0].time;
        const double end = 2.0 * delay - 2.0 * h_c;
        REQUIRE(end > 1e-3);
        REQUIRE(end < m.waveform.back().time);
        // N_u = 0 up to the window's end: F_f is Z v exactly, the closed form at the nodes.
        double e_c = 0.0;
        for (const core::TransmissionSample& s : w) {
            if (s.time > end + h_c)
                break;
            REQUIRE(s.block_force == Approx(Z * s.velocity).epsilon(1e-14));
            e_c = std::max(e_c, std::abs(s.block_force - exact(s.time)));
        }
        double e_m = 0.0, h_m = 0.0;
        for (std::size_t i = 0; i < m.waveform.size() && m.waveform[i].time <= end + h_c; ++i) {
            e_m = std::max(e_m, std::abs(m.waveform[i].force - exact(m.waveform[i].time)));
            if (i > 0)
                h_m = std::max(h_m, m.waveform[i].time - m.waveform[i - 1].time);
        }
        // Rounding only: far below the interpolation term (a scheme that is not exact
        // on a constant area fails here first).
        CHECK(e_c < 1e-10 * Z * v0);
        CHECK(e_m < 1e-10 * Z * v0);
        // The DEM: 0.8 × the closed form plus a bump, at 0.25 ms (not the models' times).
        const auto dem = dem_samples(times(2.5e-4, 200), [&](double t) {
            return 0.8 * exact(t) + 0.2 * Z * v0 * std::exp(-std::pow((t - 2e-3) / 1e-3, 2));
        });
        double norm = 0.0;
        int n = 0;
        for (const dem::DemSample& s : dem.samples)
            if (s.time > 0.0 && s.time <= end)
                norm += s.impact_force_avg * s.impact_force_avg, ++n;
        norm = std::sqrt(norm);
        const double eps = (h_c * h_c + h_m * h_m) / 8.0 * Z * (v0 - v_inf) / (tb * tb) + e_c + e_m;
        const double bound = eps * std::sqrt(static_cast<double>(n)) / norm;
        const studies::CheckRun run =
            studies::check_run(CheckRunKind::Case, c.model.wave_speed, c.model, c.solver, dem, end);
        REQUIRE(run.return_compared);
        REQUIRE(run.first_wave_l2_error > 0.1);        // a DEM the model does not reproduce
        CHECK(bound < 1e-2 * run.first_wave_l2_error); // the comparison below is tight
        CHECK(std::abs(run.first_wave_l2_error_with_return - run.first_wave_l2_error) <= bound);
        // The peak: F at the first contact, Z v0, in both (the coupled run's sample at
        // t = 0 is in the window [0, end]); they differ by the nodal errors only.
        CHECK(std::abs(run.peak_force_error_with_return - run.peak_force_error) <=
              (e_c + e_m) / dem.summary.peak_impact_force);
    }

    TEST_CASE("with the returning wave: not run without a thickness, not compared when the "
              "block reaches the slab") {
        studies::SceneCase c = test::small_scene_case();
        const core::ImpactResult m = core::simulate_impact(c.model, c.solver);
        dem::DemRunResult dem = dem_of(m);
        dem.summary.peak_transmitted_dynamic = 1e5;
        const double end = m.waveform.back().time;
        core::ImpactModel no_t = c.model;
        no_t.thickness = 0.0;
        const studies::CheckRun none =
            studies::check_run(CheckRunKind::Case, no_t.wave_speed, no_t, c.solver, dem, end);
        CHECK_FALSE(none.slab.has_value());
        CHECK_FALSE(none.return_compared);
        CHECK_FALSE(none.transmitted_compared);
        CHECK(none.peak_force_error_with_return == 0.0);
        CHECK(none.first_wave_l2_error_with_return == 0.0);
        // A cushion thinner than the penetration: the slab load is invalid, nothing compared.
        core::ImpactModel thin = c.model;
        thin.thickness = 0.5 * m.summary.penetration_at_end;
        const studies::CheckRun reaches =
            studies::check_run(CheckRunKind::Case, thin.wave_speed, thin, c.solver, dem, end);
        REQUIRE(reaches.slab.has_value());
        CHECK_FALSE(reaches.slab->valid);
        CHECK_FALSE(reaches.return_compared);
        CHECK_FALSE(reaches.transmitted_compared);
        // With the thickness: compared (the contrast that makes the two above meaningful).
        CHECK(
            studies::check_run(CheckRunKind::Case, c.model.wave_speed, c.model, c.solver, dem, end)
                .return_compared);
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
