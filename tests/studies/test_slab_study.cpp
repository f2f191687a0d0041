#include "rockshed/studies/slab_study.hpp"

#include "rockshed/core/error.hpp"
#include "study_fixtures.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>

using namespace rockshed;
using doctest::Approx;

namespace {

bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// The study's settings on the small cushion of the DEM tests (1.0 m × 0.2 m), whose
// 0.3 m blocks are below the converged D / d_max (hence the lowered guard).
studies::SlabStudySettings small_settings() {
    studies::SlabStudySettings s;
    s.packing = test::small_cushion_params();
    s.width = 1.0;
    s.scene = test::small_scene(dem::LoadingMode::FreeFall, 20.0);
    s.surface_disc_diameter = 0.03;
    s.lowest_size_ratio = 5.0;
    return s;
}

std::vector<studies::SlabScene> two_small_scenes() {
    const double T = test::small_cushion_params().thickness;
    return {{"small_flat", "test", studies::SlabBlockShape::Flat, 0.3, 150.0, 20.0, T, 5},
            {"small_cap", "test", studies::SlabBlockShape::Cap, 0.3, 150.0, 20.0, T, 5}};
}

} // namespace

TEST_SUITE("studies/slab_study") {
    TEST_CASE("the scene table: unique ids, the thickness sweep, the seeds of the central case") {
        const std::vector<studies::SlabScene> scenes = studies::slab_study_scenes();
        CHECK(scenes.size() >= 30);
        CHECK(scenes.size() <= 40);
        std::set<std::string> ids;
        std::set<double> thicknesses;
        int central_seeds = 0;
        const studies::SlabScene c = studies::slab_central_scene();
        for (const auto& s : scenes) {
            ids.insert(s.id);
            thicknesses.insert(s.thickness);
            if (s.shape == c.shape && s.diameter == c.diameter && s.mass == c.mass &&
                s.velocity == c.velocity && s.thickness == c.thickness)
                ++central_seeds;
        }
        CHECK(ids.size() == scenes.size());
        CHECK(thicknesses == std::set<double>{0.5, 0.7, 0.9, 1.2, 1.5});
        CHECK(central_seeds >= 3);
        CHECK(ids.count(c.id) == 1);
        CHECK(studies::slab_study_scenes(true).size() == 4);
    }

    TEST_CASE("the pulse ratio spans short to long, and the added blocks penetrate less than T/2") {
        const studies::SlabStudySettings settings;
        double lowest = 1e9, highest = 0.0;
        for (const auto& s : studies::slab_study_scenes()) {
            const studies::SlabModelReadout m =
                studies::slab_model_readout(studies::slab_scene_case(s, settings), settings);
            lowest = std::min(lowest, m.pulse_ratio);
            highest = std::max(highest, m.pulse_ratio);
            if (s.group == "short pulse" || s.group == "long pulse")
                CHECK_MESSAGE(m.penetration < 0.5 * s.thickness, s.id);
        }
        CHECK(lowest <= 0.12);
        CHECK(highest >= 4.5);
    }

    TEST_CASE("a scene's cushion and block: W from D, the cap scaled with D, the size guard") {
        const studies::SlabStudySettings settings;
        studies::SlabScene s = studies::slab_central_scene();
        s.diameter = 2.0;
        s.thickness = 1.5;
        s.seed = 3;
        const studies::SceneCase c = studies::slab_scene_case(s, settings);
        CHECK(c.packing.width == dem::default_cushion_width(2.0));
        CHECK(c.packing.thickness == 1.5);
        CHECK(c.packing.seed == 3);
        CHECK(c.scene.min_size_ratio == 20.0);
        CHECK(c.scene.mode == dem::LoadingMode::FreeFall);
        // The cap of the paper's type 2 (R = 0.8 m, h = 0.175 m at D = 1 m) twice as large.
        const core::BlockProfile cap = core::BlockProfile::capped_cylinder(2.0, 1.6, 0.35);
        CHECK(c.scene.block.profile.profile_height() == Approx(0.35));
        CHECK(c.scene.block.profile.at(0.1, core::Dimension::Plane2D).projected_area ==
              Approx(cap.at(0.1, core::Dimension::Plane2D).projected_area));
        // D = 0.5 m: D / d_max = 12.5, run with the guard lowered; below it, refused.
        s = studies::slab_central_scene();
        s.shape = studies::SlabBlockShape::Flat;
        s.diameter = 0.5;
        const studies::SceneCase small = studies::slab_scene_case(s, settings);
        CHECK(small.scene.min_size_ratio == 12.5);
        // The discs round the flat base's edge with their radius: A' grows up to S = 0.025 m.
        CHECK(small.envelope.profile_height() == Approx(0.025));
        CHECK(small.envelope.max_radius() == Approx(0.25));
        s.diameter = 0.4;
        CHECK_THROWS_AS(studies::slab_scene_case(s, settings), ParameterError);
    }

    TEST_CASE("Π of a flat block without gravity: M / (2 ρ D T) times the impulse's share") {
        // A' = D from S = 0 and no weight: F = ρ Vσ D v decays as e^(−t/τ), τ = M/(ρ Vσ D);
        // the first wave ends at F = 1 % of the peak, when M (v0 − v) = 0.99 M v0. So
        // t_pulse = 0.99 τ and Π = 0.99 τ Vσ / (2T) = 0.99 M / (2 ρ D T).
        const studies::SlabStudySettings settings;
        studies::SceneCase c;
        c.envelope = core::BlockProfile::flat(1.0);
        c.model.block = {c.envelope, core::Dimension::Plane2D};
        c.model.mass = 2000.0;
        c.model.impact_velocity = 28.0;
        c.scene.velocity = 28.0; // the model runs at the DEM scene's velocity
        c.model.density = settings.density;
        c.model.wave_speed = settings.wave_speed;
        c.model.thickness = 0.9;
        c.model.gravity = false;
        const studies::SlabModelReadout m = studies::slab_model_readout(c, settings);
        const double tau = 2000.0 / (settings.density * settings.wave_speed * 1.0);
        CHECK(m.peak_force == Approx(settings.density * settings.wave_speed * 28.0).epsilon(1e-6));
        CHECK(m.round_trip_time == Approx(2.0 * 0.9 / settings.wave_speed).epsilon(1e-12));
        CHECK(m.pulse_duration == Approx(0.99 * tau).epsilon(1e-4));
        CHECK(m.pulse_ratio ==
              Approx(0.99 * 2000.0 / (2.0 * settings.density * 0.9)).epsilon(1e-4));
    }

    TEST_CASE("run length: peak time, two round trips and a pulse, in whole samples, capped") {
        studies::SlabStudySettings settings;
        studies::SlabModelReadout m;
        m.time_to_peak = 0.0061;
        m.round_trip_time = 0.0183;
        m.pulse_duration = 0.0152;
        // 6.1 + 36.6 + 15.2 = 57.9 ms, up to the next 0.5 ms sample: 58.0 ms.
        CHECK(studies::slab_run_duration(m, settings) == Approx(0.058).epsilon(1e-12));
        settings.max_run_duration = 0.05;
        CHECK(studies::slab_run_duration(m, settings) == 0.05);
    }

    TEST_CASE("waveforms every 1 ms from samples every 0.5 ms: every second sample, once") {
        std::vector<dem::DemSample> samples(9);
        for (std::size_t j = 0; j < samples.size(); ++j) {
            samples[j].time = 0.0005 * static_cast<double>(j + 1);
            samples[j].impact_force_avg = 10.0 * static_cast<double>(j);
            samples[j].transmitted_dynamic_avg = 1.0 * static_cast<double>(j);
        }
        const auto w = studies::waveform_every(samples, 1e-3);
        REQUIRE(w.size() == 5); // 1, 2, 3, 4 ms and the last, 4.5 ms (nearest to 5 ms)
        CHECK(w[0].time == Approx(0.001));
        CHECK(w[0].impact_force == 10.0);
        CHECK(w[3].time == Approx(0.004));
        CHECK(w[3].transmitted_dynamic == 7.0);
        CHECK(w[4].time == Approx(0.0045));
        // Coarser samples than the interval: each sample once.
        CHECK(studies::waveform_every(samples, 1e-4).size() == samples.size());
        CHECK(studies::waveform_every({}, 1e-3).empty());
    }

    TEST_CASE("the scatter over seeds: the scenes equal to the central one but for the seed") {
        std::vector<studies::SlabSceneResult> results(4);
        const double ft[] = {6.0e6, 6.2e6, 5.8e6, 9.9e6};
        for (std::size_t i = 0; i < results.size(); ++i) {
            results[i].scene = studies::slab_central_scene();
            results[i].scene.seed = i + 1;
            results[i].scene.id = "s" + std::to_string(i + 1);
            results[i].dem.peak_transmitted_dynamic = ft[i];
            results[i].dem.peak_impact_force = 4.0e6;
            results[i].dem.force_ratio = ft[i] / 4.0e6;
        }
        results[3].scene.thickness = 1.5; // another scene: left out
        const studies::SlabSeedScatter s =
            studies::seed_scatter(results, studies::slab_central_scene());
        CHECK(s.ids == std::vector<std::string>{"s1", "s2", "s3"});
        CHECK(s.transmitted.mean == Approx(6.0e6));
        CHECK(s.transmitted.stddev == Approx(0.2e6)); // (0, 0.2, −0.2): s = 0.2
        CHECK(s.ratio.mean == Approx(1.5));
        CHECK(s.impact.stddev == 0.0);
        results.resize(1);
        CHECK_THROWS_AS(studies::seed_scatter(results, studies::slab_central_scene()),
                        ParameterError);
    }

    TEST_CASE("two small scenes: identical for any -j, the model's columns joined to the rows") {
        const studies::SlabStudySettings settings = small_settings();
        const auto scenes = two_small_scenes();
        const studies::PackingSource packings = studies::generated_packings();
        const studies::SlabColumns columns = [](const studies::SceneCase& c,
                                                const studies::SlabSceneResult& r) {
            return std::vector<studies::SlabColumn>{{"model_mass_kg", c.model.mass},
                                                    {"twice_ratio", 2.0 * r.dem.force_ratio}};
        };
        const studies::SlabStudyResult one =
            studies::run_slab_study(scenes, settings, packings, 1, {}, columns);
        const studies::SlabStudyResult two =
            studies::run_slab_study(scenes, settings, packings, 2, {}, columns);
        REQUIRE(one.scenes.size() == 2);
        REQUIRE(two.scenes.size() == 2);
        CHECK_FALSE(one.has_seed_scatter);
        for (std::size_t i = 0; i < 2; ++i) {
            const studies::SlabSceneResult& a = one.scenes[i];
            const studies::SlabSceneResult& b = two.scenes[i];
            CHECK(a.scene.id == scenes[i].id);
            CHECK_FALSE(a.converged); // D / d_max = 7.5
            CHECK(a.width == 1.0);
            CHECK(a.dem.duration == Approx(a.run_duration).epsilon(1e-3));
            CHECK(same_bits(a.dem.peak_transmitted_dynamic, b.dem.peak_transmitted_dynamic));
            CHECK(same_bits(a.dem.second_wave_time, b.dem.second_wave_time));
            CHECK(same_bits(a.dem.load_spread_half_width_90, b.dem.load_spread_half_width_90));
            REQUIRE(a.waveform.size() == b.waveform.size());
            CHECK_FALSE(a.waveform.empty());
            for (std::size_t k = 0; k < a.waveform.size(); ++k)
                CHECK(same_bits(a.waveform[k].transmitted_dynamic,
                                b.waveform[k].transmitted_dynamic));
            CHECK(a.ratio_to_model == Approx(a.dem.peak_transmitted_dynamic / a.model.peak_force));
            REQUIRE(a.columns.size() == 2);
            CHECK(a.columns[0].key == "model_mass_kg");
            CHECK(a.columns[0].value == 150.0);
            CHECK(a.columns[1].value == Approx(2.0 * a.dem.force_ratio));
        }
        // A callback that changes its keys from one scene to the next is refused.
        int calls = 0;
        const studies::SlabColumns unstable = [&](const auto&, const auto&) {
            return std::vector<studies::SlabColumn>{{calls++ == 0 ? "a" : "b", 1.0}};
        };
        CHECK_THROWS_AS(studies::run_slab_study(scenes, settings, packings, 1, {}, unstable),
                        std::invalid_argument);
    }
}
