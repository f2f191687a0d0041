#include "rockshed/core/transmitted_force.hpp"

#include "model_fixtures.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/uncertainty.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace rockshed;
using doctest::Approx;

namespace {

constexpr double pi = 3.14159265358979323846;

/// Constants that isolate the 1D column: no damping, almost no dispersion, no spread.
core::TransmissionConstants ideal_column() {
    core::TransmissionConstants k;
    k.travel_speed_ratio = 1.0;
    k.dispersion = 0.001;
    k.damping_length = 1e5;
    k.spread_angle = 1e-6;
    return k;
}

/// A flat block without gravity: F_f = ρ Vσ D v0 e^{−t/τ_b}, τ_b = M/(ρ Vσ D).
core::ImpactModel flat_block(double mass, double thickness) {
    core::ImpactModel m = test::paper_scene(core::BlockProfile::flat(1.0), false);
    m.mass = mass;
    m.thickness = thickness;
    return m;
}

core::ImpactSummary first_wave(const core::ImpactModel& m) {
    return core::simulate_impact(m, test::adaptive()).summary;
}

/// Brute-force midpoint rule for the strip's share within |x| ≤ R (2D), the reference
/// for the closed form.
double strip_share_brute(double b, double s, double R) {
    const int n = 4000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double x = -b + (i + 0.5) * 2.0 * b / n; // a point of the footprint
        sum += 0.5 * (std::erf((R - x) / (s * std::sqrt(2.0))) -
                      std::erf((-R - x) / (s * std::sqrt(2.0))));
    }
    return sum / n;
}

/// The 108 scenes of the step tests: flat and capped blocks, 2D and 3D, 300–8000 kg,
/// 5–28 m/s, T = 0.5–1.5 m.
template <typename F> void for_each_grid_scene(F visit) {
    for (const core::Dimension dim : {core::Dimension::Plane2D, core::Dimension::Axisymmetric3D})
        for (const bool cap : {false, true})
            for (const double mass : {300.0, 2000.0, 8000.0})
                for (const double v0 : {5.0, 14.0, 28.0})
                    for (const double T : {0.5, 0.9, 1.5}) {
                        core::ImpactModel m = test::paper_scene(
                            cap ? core::BlockProfile::capped_cylinder(1.0, 0.8, 0.175)
                                : core::BlockProfile::flat(1.0, 0.025),
                            true);
                        m.block.dimension = dim;
                        m.mass = mass;
                        m.impact_velocity = v0;
                        m.thickness = T;
                        CAPTURE(static_cast<int>(dim));
                        CAPTURE(cap);
                        CAPTURE(mass);
                        CAPTURE(v0);
                        CAPTURE(T);
                        visit(m, first_wave(m));
                    }
}

} // namespace

TEST_SUITE("core/transmitted_force") {
    TEST_CASE(
        "2D returning share: the closed form against a brute-force integral, and its limits") {
        for (double b : {0.1, 0.5, 1.0})
            for (double s : {0.05, 0.5, 2.0})
                CHECK(core::returning_share(b, s, core::Dimension::Plane2D) ==
                      Approx(strip_share_brute(b, s, b)).epsilon(1e-5));
        CHECK(core::returning_share(1.0, 1e-9, core::Dimension::Plane2D) == Approx(1.0));
        // s ≫ b: the share is the footprint 2b times the Gaussian's peak 1/(s√(2π)).
        CHECK(core::returning_share(0.01, 10.0, core::Dimension::Plane2D) ==
              Approx(0.02 / (10.0 * std::sqrt(2.0 * pi))).epsilon(1e-3));
    }

    TEST_CASE(
        "3D returning share: πb² over 2πs² for a small disc, towards 1 for a wide one, monotone") {
        CHECK(core::returning_share(0.1, 1.0, core::Dimension::Axisymmetric3D) ==
              Approx(0.5 * 0.01).epsilon(0.02));
        CHECK(core::returning_share(20.0, 1.0, core::Dimension::Axisymmetric3D) > 0.95);
        double last = 0.0;
        for (double u = 0.25; u < 14.0; u += 0.25) {
            const double phi = core::returning_share(u, 1.0, core::Dimension::Axisymmetric3D);
            CHECK(phi > last);
            CHECK(phi <= 1.0);
            last = phi;
        }
    }

    TEST_CASE(
        "2D load spread: the half-widths hold 50 and 90 percent, the axis pressure closed form") {
        const double b = 0.4, s = 0.5, F = 1.0e6;
        const core::LoadSpread sp = core::load_spread(b, s, F, core::Dimension::Plane2D);
        CHECK(strip_share_brute(b, s, sp.half_width_50) == Approx(0.5).epsilon(1e-4));
        CHECK(strip_share_brute(b, s, sp.half_width_90) == Approx(0.9).epsilon(1e-4));
        // p(0) = (F/2b) P(|x − ξ| ≤ b), ξ ~ N(0, s): F erf(b/(s√2)) / (2b).
        CHECK(sp.axis_pressure == Approx(F * std::erf(b / (s * std::sqrt(2.0))) / (2.0 * b)));
        // No spread: the footprint itself.
        const core::LoadSpread none = core::load_spread(b, 1e-12, F, core::Dimension::Plane2D);
        CHECK(none.half_width_90 == Approx(0.9 * b).epsilon(1e-6));
        CHECK(none.axis_pressure == Approx(F / (2.0 * b)));
    }

    TEST_CASE("3D load spread: the Gaussian of the same second moment") {
        const double b = 0.6, s = 0.8, F = 2.0e6;
        const core::LoadSpread sp = core::load_spread(b, s, F, core::Dimension::Axisymmetric3D);
        const double s_eq2 = s * s + b * b / 4.0;
        CHECK(1.0 - std::exp(-sp.half_width_90 * sp.half_width_90 / (2.0 * s_eq2)) == Approx(0.9));
        CHECK(sp.axis_pressure == Approx(F / (2.0 * pi * s_eq2)));
    }

    TEST_CASE("a pulse short against the round trip arrives doubled after one travel time") {
        // τ_b = M/(ρ Vσ D) = 300/(2145·98.3) = 1.4 ms against τ = T/Vσ = 15 ms.
        const core::ImpactModel m = flat_block(300.0, 1.5);
        const core::ImpactSummary fw = first_wave(m);
        const core::TransmissionResult r = core::simulate_transmission(m, fw, ideal_column());
        CHECK(r.transmitted_to_impact_ratio == Approx(2.0).epsilon(0.03));
        CHECK(r.time_to_peak_transmitted == Approx(1.5 / 98.3).epsilon(0.03));
        CHECK(r.travel_time == Approx(1.5 / 98.3).epsilon(1e-12));
        CHECK(r.valid);
    }

    TEST_CASE("nothing reaches the slab before the kernel's pure delay τ (1 − 2κ)") {
        const core::ImpactModel m = flat_block(2000.0, 0.9);
        core::TransmissionConstants k = core::calibrated_transmission_constants();
        const core::TransmissionResult r = core::simulate_transmission(m, first_wave(m), k);
        const double delay = r.travel_time * (1.0 - 2.0 * k.dispersion);
        bool reached_early = false;
        for (const core::TransmissionSample& s : r.waveform)
            if (s.time < delay * 0.999 && s.transmitted_force > 0.0)
                reached_early = true;
        CHECK_FALSE(reached_early);
        CHECK(r.peak_transmitted_force > 0.0);
    }

    TEST_CASE("a pulse long against the round trip: a mass on a short rod, F_t = F_f") {
        // M ≫ the column's mass m = ρ D T: the longitudinal impact of a mass on a bar fixed
        // at its far end, largest stress σ0 (1 + √(M/m)) with σ0 = ρ c v0 (Timoshenko &
        // Goodier, Theory of Elasticity, longitudinal impact of bars: the approximation for
        // a large M/m); on the slab as on the block.
        const core::ImpactModel m = flat_block(200000.0, 0.5);
        core::TransmissionConstants k = ideal_column();
        k.dispersion = 0.01; // the 1 ms pulse of the short case is not needed here
        const core::TransmissionResult r = core::simulate_transmission(m, first_wave(m), k);
        const double column_mass = m.density * 1.0 * m.thickness;
        const double sigma0_force = m.density * m.wave_speed * m.impact_velocity * 1.0;
        CHECK(r.peak_transmitted_force ==
              Approx(sigma0_force * (1.0 + std::sqrt(m.mass / column_mass))).epsilon(0.02));
        double peak_block = 0.0;
        for (const core::TransmissionSample& s : r.waveform)
            peak_block = std::max(peak_block, s.block_force);
        CHECK(r.peak_transmitted_force / peak_block == Approx(1.0).epsilon(0.05));
        CHECK(r.pulse_ratio > 10.0);
    }

    TEST_CASE("the travel time scales with T, the load spreads with T tan β") {
        const core::TransmissionConstants k = core::calibrated_transmission_constants();
        const core::ImpactModel a = flat_block(2000.0, 0.6), b = flat_block(2000.0, 1.2);
        const core::TransmissionResult ra = core::simulate_transmission(a, first_wave(a), k);
        const core::TransmissionResult rb = core::simulate_transmission(b, first_wave(b), k);
        CHECK(rb.travel_time == Approx(2.0 * ra.travel_time));
        CHECK(rb.spread.spread_sd == Approx(2.0 * ra.spread.spread_sd));
        CHECK(rb.spread.spread_sd == Approx(1.2 * std::tan(k.spread_angle)));
        CHECK(rb.spread.half_width_90 > ra.spread.half_width_90);
        CHECK(rb.time_to_peak_transmitted > ra.time_to_peak_transmitted);
    }

    TEST_CASE("the second wave on the block after the returning wave, about one round trip 2τ") {
        // The seed paper's Sect. 3 flat block: D = 1.5 m, 3000 kg/m from 30 m (24.3 m/s).
        core::ImpactModel m = test::paper_scene(core::BlockProfile::flat(1.5), true);
        m.mass = 3000.0;
        m.impact_velocity = 24.3;
        const core::TransmissionResult r = core::simulate_transmission(
            m, first_wave(m), core::calibrated_transmission_constants());
        REQUIRE(r.second_wave_found);
        CHECK(r.second_wave_time == Approx(2.0 * r.travel_time).epsilon(0.1));
        CHECK(r.second_wave_peak_force > 0.0);
        CHECK(r.second_wave_peak_force < first_wave(m).peak_force);
    }

    TEST_CASE("the extrapolated flag is set exactly when a warning says extrapolated") {
        const core::TransmissionConstants k = core::calibrated_transmission_constants();
        int inside = 0, outside = 0;
        for_each_grid_scene([&](const core::ImpactModel& m, const core::ImpactSummary& fw) {
            const auto r = core::simulate_transmission(m, fw, k);
            const bool warned =
                std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
                    return w.rfind("transmitted force extrapolated", 0) == 0;
                });
            CHECK(r.extrapolated == warned);
            (r.extrapolated ? outside : inside) += 1;
        });
        CHECK(inside > 0); // the grid has scenes on both sides of the calibrated range
        CHECK(outside > 0);
    }

    TEST_CASE("without the warnings' text: the same flags and figures, no text") {
        const core::TransmissionConstants k = core::calibrated_transmission_constants();
        int warned = 0;
        for_each_grid_scene([&](const core::ImpactModel& m, const core::ImpactSummary& fw) {
            core::TransmissionSettings quiet;
            quiet.warning_text = false;
            const auto a = core::simulate_transmission(m, fw, k);
            const auto b = core::simulate_transmission(m, fw, k, quiet);
            CHECK(b.warnings.empty());
            CHECK(b.valid == a.valid);
            CHECK(b.extrapolated == a.extrapolated);
            CHECK(b.peak_transmitted_force == a.peak_transmitted_force);
            CHECK(b.time_to_peak_transmitted == a.time_to_peak_transmitted);
            warned += !a.warnings.empty();
        });
        CHECK(warned > 0); // the grid has scenes whose text is left out
    }

    TEST_CASE("without the waveform, and peak only: the same results as the full run") {
        const core::TransmissionConstants k = core::calibrated_transmission_constants();
        int compared = 0, with_second_wave = 0;
        for_each_grid_scene([&](const core::ImpactModel& m, const core::ImpactSummary& fw) {
            core::TransmissionSettings full, summary, quick;
            summary.keep_waveform = quick.keep_waveform = false;
            quick.peak_only = true;
            const auto a = core::simulate_transmission(m, fw, k, full);
            const auto b = core::simulate_transmission(m, fw, k, summary);
            const auto c = core::simulate_transmission(m, fw, k, quick);
            CHECK(b.peak_transmitted_force == a.peak_transmitted_force);
            CHECK(b.time_to_peak_transmitted == a.time_to_peak_transmitted);
            CHECK(b.second_wave_found == a.second_wave_found);
            CHECK(b.second_wave_time == a.second_wave_time);
            CHECK(b.second_wave_peak_force == a.second_wave_peak_force);
            CHECK(b.spread.half_width_90 == a.spread.half_width_90);
            CHECK(c.peak_transmitted_force == a.peak_transmitted_force);
            CHECK(c.time_to_peak_transmitted == a.time_to_peak_transmitted);
            // the early stops really stop early where the first wave is long
            CHECK(a.steps == static_cast<long>(a.waveform.size()));
            CHECK(c.steps <= b.steps);
            if (fw.first_wave_duration > 8.0 * a.travel_time)
                CHECK(b.steps < a.steps);
            with_second_wave += a.second_wave_found ? 1 : 0;
            ++compared;
        });
        CHECK(compared == 108);
        CHECK(with_second_wave >= 10); // the second wave's comparison is not empty
    }

    TEST_CASE("the program's step: peak F_t and the second wave close to a 50 times finer step") {
        // The coupled run is second order (first-order hold in the lags, midpoint block
        // step); at N = 20 (the program) and 15 (Monte Carlo) the peak of F_t stays within
        // 1 % of N = 1200 on every scene of the grid, the second wave's time within 1.5 %.
        const core::TransmissionConstants k = core::calibrated_transmission_constants();
        double worst_program = 0.0, worst_monte_carlo = 0.0, worst_second = 0.0;
        for_each_grid_scene([&](const core::ImpactModel& m, const core::ImpactSummary& fw) {
            core::TransmissionSettings fine, program, monte_carlo;
            fine.keep_waveform = program.keep_waveform = monte_carlo.keep_waveform = false;
            fine.steps_per_travel = 1200.0;
            monte_carlo.steps_per_travel = core::MonteCarloSettings{}.transmission_steps_per_travel;
            const auto ref = core::simulate_transmission(m, fw, k, fine);
            const auto a = core::simulate_transmission(m, fw, k, program);
            const auto b = core::simulate_transmission(m, fw, k, monte_carlo);
            const auto rel = [](double x, double y) { return std::abs(x / y - 1.0); };
            worst_program =
                std::max(worst_program, rel(a.peak_transmitted_force, ref.peak_transmitted_force));
            worst_monte_carlo = std::max(worst_monte_carlo,
                                         rel(b.peak_transmitted_force, ref.peak_transmitted_force));
            CHECK(a.second_wave_found == ref.second_wave_found);
            if (a.second_wave_found && ref.second_wave_found)
                worst_second =
                    std::max(worst_second, rel(a.second_wave_time, ref.second_wave_time));
        });
        CHECK(core::TransmissionSettings{}.steps_per_travel == 20.0);
        CHECK(worst_program < 0.01);
        CHECK(worst_monte_carlo < 0.01);
        CHECK(worst_second < 0.015);
    }

    TEST_CASE("slab_load: none without T, else the run with the calibrated constants") {
        core::ImpactModel m = flat_block(2000.0, 0.9);
        const core::ImpactSummary fw = first_wave(m);
        const auto with_t = core::slab_load(m, fw);
        REQUIRE(with_t.has_value());
        CHECK(with_t->peak_transmitted_force ==
              core::simulate_transmission(m, fw, core::calibrated_transmission_constants())
                  .peak_transmitted_force);
        m.thickness = 0.0;
        CHECK_FALSE(core::slab_load(m, fw).has_value());
    }

    TEST_CASE("sample_at: linear between samples, the end samples outside") {
        const std::vector<core::TransmissionSample> w = {{0.0, 10.0, 0.0, 0.0, 2.0},
                                                         {1.0, 20.0, 4.0, 1.0, 1.0}};
        const core::TransmissionSample x = core::sample_at(w, 0.25);
        CHECK(x.time == 0.25);
        CHECK(x.block_force == Approx(12.5));
        CHECK(x.transmitted_force == Approx(1.0));
        CHECK(x.penetration == Approx(0.25));
        CHECK(x.velocity == Approx(1.75));
        CHECK(core::sample_at(w, -1.0).block_force == 10.0);
        CHECK(core::sample_at(w, 5.0).transmitted_force == 4.0);
    }

    TEST_CASE("find_second_wave: the DEM's rule on a sampled force") {
        //            peak  trough (confirmed by +10 %)  second peak, then the fall
        const std::vector<double> t = {0, 1, 2, 3, 4, 5, 6, 7, 8};
        const std::vector<double> f = {0, 100, 50, 30, 45, 60, 55, 40, 70};
        const core::SecondWave w = core::find_second_wave(t, f);
        REQUIRE(w.found);
        CHECK(w.trough_time == 3.0);
        CHECK(w.time == 5.0);
        CHECK(w.peak_force == 60.0);
        // A rise below 10 % of the peak is no second wave.
        const core::SecondWave none =
            core::find_second_wave(t, {0, 100, 50, 30, 35, 38, 30, 20, 10});
        CHECK_FALSE(none.found);
    }

    TEST_CASE("bad input: T <= 0 and constants out of range are refused with the range") {
        core::ImpactModel m = flat_block(2000.0, 0.9);
        const core::ImpactSummary fw = first_wave(m);
        m.thickness = 0.0;
        CHECK_THROWS_AS(core::simulate_transmission(m, fw, ideal_column()), ParameterError);
        try {
            core::simulate_transmission(m, fw, ideal_column());
        } catch (const ParameterError& e) {
            CHECK(e.key() == "thickness");
        }
        m.thickness = 0.9;
        core::TransmissionConstants k = ideal_column();
        k.dispersion = 0.5;
        CHECK_THROWS_AS(core::simulate_transmission(m, fw, k), ParameterError);
        k = ideal_column();
        k.damping_length = std::nan("");
        CHECK_THROWS_AS(core::simulate_transmission(m, fw, k), ParameterError);
    }

    TEST_CASE("a block that reaches the slab gives no valid transmitted force") {
        core::ImpactModel m = flat_block(20000.0, 0.3); // heavy on a thin cushion
        m.gravity = true;
        const core::ImpactSummary fw = first_wave(m);
        REQUIRE(fw.penetration_at_end >= m.thickness);
        const core::TransmissionResult r =
            core::simulate_transmission(m, fw, core::calibrated_transmission_constants());
        CHECK_FALSE(r.valid);
        REQUIRE_FALSE(r.warnings.empty());
        CHECK(r.warnings.front().find("reaches the slab") != std::string::npos);
    }

    TEST_CASE("outside the calibrated range a warning says extrapolated") {
        const core::ImpactModel m = flat_block(100.0, 1.5); // Π ≈ 0.02, t_pulse ≈ 0.5 ms
        const core::TransmissionResult r = core::simulate_transmission(
            m, first_wave(m), core::calibrated_transmission_constants());
        bool pulse_warned = false;
        for (const std::string& w : r.warnings)
            if (w.find("extrapolated") != std::string::npos && w.find("Pi") != std::string::npos)
                pulse_warned = true;
        CHECK(pulse_warned);
        CHECK(r.extrapolated); // the flag the reports' regime reads
        CHECK(r.valid);
    }

    TEST_CASE("3D: the axisymmetric form runs and says it is a plausibility estimate") {
        core::ImpactModel m = test::paper_scene(core::BlockProfile::flat(1.0), true);
        m.block.dimension = core::Dimension::Axisymmetric3D;
        m.mass = 2000.0;
        m.impact_velocity = 14.0;
        m.thickness = 0.9;
        const core::TransmissionResult r = core::simulate_transmission(
            m, first_wave(m), core::calibrated_transmission_constants());
        CHECK(r.peak_transmitted_force > 0.0);
        CHECK(r.transmitted_to_impact_ratio > 0.5);
        CHECK(r.transmitted_to_impact_ratio < 2.0);
        bool noted = false;
        for (const std::string& w : r.warnings)
            noted = noted || w.find("3D") != std::string::npos;
        CHECK(noted);
    }
}
