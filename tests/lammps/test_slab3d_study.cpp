// The 3D thickness study (src/lammps/slab3d_study.cpp): the scene table's coverage, the
// cushions shared between scenes, the model's Π against its closed form, the CSV row's
// keys, the cache key's stability (the recorded runs of tests/data/slab3d_cache found
// again), and one tiny cushion with two blocks run by LAMMPS (skipped without `lmp`).
#include "rockshed/core/hash.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/lammps/slab3d_study.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

using namespace rockshed;
using namespace rockshed::lammps;

namespace {

bool lmp_on_path() {
    return std::system("command -v lmp > /dev/null 2>&1") == 0;
}

bool has(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

} // namespace

TEST_SUITE("lammps/slab3d_study") {

    TEST_CASE("slab3d: the table covers Π 0.2–5, the thicknesses, shapes and the full-scale "
              "set-ups") {
        const Slab3dStudySettings st;
        const std::vector<Slab3dScene> scenes = slab3d_study_scenes();
        std::set<std::string> ids;
        double pi_min = 1e9, pi_max = 0.0;
        std::set<double> flat_T, cap_T;
        for (const Slab3dScene& s : scenes) {
            CHECK(ids.insert(s.id).second); // unique ids
            const Slab3dModelReadout m = slab3d_model_readout(s, st);
            pi_min = std::min(pi_min, m.pulse_ratio);
            pi_max = std::max(pi_max, m.pulse_ratio);
            (s.shape == Slab3dShape::Flat ? flat_T : cap_T).insert(s.thickness);
            // The ranges: D 1.0–1.5 m, 2–10 t, v0 10–25 m/s.
            CHECK(s.diameter >= 1.0);
            CHECK(s.diameter <= 1.5);
            CHECK(s.mass >= 2000.0);
            CHECK(s.mass <= 10000.0);
            CHECK(s.velocity >= 10.0 - 1e-9);
            CHECK(s.velocity <= 25.0 + 1e-9);
            if (s.drop_height > 0.0) // v0 = √(2 g H)
                CHECK(s.velocity ==
                      doctest::Approx(std::sqrt(2.0 * units::standard_gravity * s.drop_height)));
        }
        CHECK(pi_min <= 0.25);
        CHECK(pi_max >= 5.0);
        const std::set<double> all_T = {0.5, 0.7, 0.9, 1.2, 1.5};
        CHECK(flat_T == all_T);
        CHECK(cap_T == all_T);
        // The full-scale set-ups: 2 and 3 t on 0.9 m, 5 t on 0.7 m and thinner.
        const auto has = [&](double M, double T) {
            return std::any_of(scenes.begin(), scenes.end(), [&](const Slab3dScene& s) {
                return s.mass == M && s.thickness == T && s.drop_height > 0.0;
            });
        };
        CHECK(has(2000.0, 0.9));
        CHECK(has(3000.0, 0.9));
        CHECK(has(5000.0, 0.7));
        CHECK(has(5000.0, 0.5));
        // At least 3 seeds of the central case, on 3 different cushions.
        const Slab3dScene c = slab3d_central_scene();
        std::set<std::string> central_packings;
        for (const Slab3dScene& s : scenes)
            if (same_but_seed(s, c))
                central_packings.insert(slab3d_packing_key(s).label());
        CHECK(central_packings.size() >= 3);
    }

    TEST_CASE("slab3d: every scene runs on its cushion's pour, and its block fits that box") {
        const Slab3dStudySettings st;
        const std::vector<Slab3dScene> scenes = slab3d_study_scenes();
        const std::vector<Slab3dPackingKey> keys = slab3d_packings(scenes);
        std::set<std::string> pours;
        for (const Slab3dPackingKey& k : keys)
            CHECK(pours.insert(pour_script(slab3d_cushion_definition(k, st))).second);
        CHECK(pours.size() == keys.size()); // distinct cushions have distinct pours
        for (const Slab3dScene& s : scenes) {
            CAPTURE(s.id);
            const Scene3dDefinition d = slab3d_definition(s, st);
            const Scene3dDefinition cushion = slab3d_cushion_definition(slab3d_packing_key(s), st);
            // The scene's definition is its cushion's but for the block and the impact run:
            // with those put back, it writes the cushion's pour (so the impact script reads
            // the restart of exactly the cushion it was made for).
            Scene3dDefinition e = d;
            e.block = cushion.block;
            e.impact_duration = cushion.impact_duration;
            e.ignore_lost_grains = cushion.ignore_lost_grains;
            CHECK(pour_script(e) == pour_script(cushion));
            CHECK(derive(d).time_step == derive(cushion).time_step);
            CHECK(d.ignore_lost_grains);
            // The block is created inside the restart's box (the cushion's box top).
            CHECK(derive(d).box_top <= derive(cushion).box_top + 1e-12);
            CHECK(d.cushion_width == doctest::Approx(std::ceil(30.0 * s.diameter - 1e-9) / 10.0));
            CHECK(s.diameter / d.d_max == doctest::Approx(st.size_ratio));
            // The run: the model's peak and two round trips, unless capped.
            const Slab3dModelReadout m = slab3d_model_readout(s, st);
            CHECK(d.impact_duration <= st.max_run_duration + 1e-12);
            CHECK((d.impact_duration >= m.time_to_peak + 2.0 * m.round_trip_time ||
                   d.impact_duration == doctest::Approx(st.max_run_duration)));
            CHECK_NOTHROW(impact_script(d));
            CHECK(s.run_duration == 0.0); // the table never sets a run length
            // A run length set on the scene (the program's extension of a block still
            // sinking) is the impact's, and changes nothing else of the definition.
            Slab3dScene longer = s;
            longer.run_duration = 2.0 * d.impact_duration;
            Scene3dDefinition f = slab3d_definition(longer, st);
            CHECK(f.impact_duration == 2.0 * d.impact_duration);
            f.impact_duration = d.impact_duration;
            CHECK(impact_script(f) == impact_script(d));
        }
        // The pour of the stiffer study: the cushion at pour_wave_speed, the rest the same.
        REQUIRE(slab3d_resettles(st));
        for (const Slab3dPackingKey& k : keys) {
            Scene3dDefinition soft = slab3d_pour_definition(k, st);
            CHECK(soft.wave_speed == st.pour_wave_speed);
            soft.wave_speed = st.chain_wave_speed;
            CHECK(pour_script(soft) == pour_script(slab3d_cushion_definition(k, st)));
        }
        Slab3dStudySettings same = st;
        same.pour_wave_speed = same.chain_wave_speed;
        CHECK_FALSE(slab3d_resettles(same));
        same.pour_wave_speed = 0.0;
        CHECK_FALSE(slab3d_resettles(same));
        CHECK(slab3d_pour_definition(keys[0], same).wave_speed == same.chain_wave_speed);
    }

    TEST_CASE("slab3d: the study's cushions are poured as recorded (their scripts' hashes)") {
        // FNV-1a of each cushion's pour script as written by commit d4229e0, before the
        // aimed pour existed (the study's cache key, bench/slab3d_study.cpp): the study's
        // cushions pin Deposition::Free, whose script must not change.
        const std::set<std::string> recorded = {
            "D1.0_T0.5_s1-0c91a0e04f9953fe",  "D1.0_T0.7_s1-7f801acf6e82a576",
            "D1.0_T0.9_s1-5832f9337da8220b",  "D1.0_T1.2_s1-5bb1dc48cda1c2f8",
            "D1.0_T1.5_s1-e0e6e96ab51f698a",  "D1.25_T0.5_s1-569a527bad264e2d",
            "D1.25_T0.7_s1-cd72cfaa69462486", "D1.25_T0.9_s1-662ae7ebde7f5b51",
            "D1.25_T0.7_s2-9ff55b136222efa3", "D1.25_T0.7_s3-a56868a6d1fdcaf0",
            "D1.5_T0.9_s1-27c1915be097fa32",  "D1.5_T1.5_s1-9da4f3a06846586f",
        };
        const Slab3dStudySettings st;
        std::set<std::string> now;
        for (const Slab3dPackingKey& key : slab3d_packings(slab3d_study_scenes())) {
            const Scene3dDefinition d = slab3d_pour_definition(key, st);
            CHECK(d.deposition == Deposition::Free);
            now.insert(key.label() + "-" + fmt::format("{:016x}", core::fnv1a(pour_script(d))));
        }
        CHECK(now == recorded);
    }

    std::string recorded_text(const char* name) {
        std::ifstream in(std::string(ROCKSHED_SOURCE_DIR) + "/tests/data/slab3d_cache/" + name);
        REQUIRE(in.good());
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }

    TEST_CASE("slab3d cache key: the recorded pour, re-settle and impact are found again") {
        // tests/data/slab3d_cache: the pour and re-settle of cushion D1.0_T0.9_s1 as the
        // stiffer study ran them (cached 2026-12-23 as D1.0_T0.9_s1-10c9aa5ed601b9ea and
        // D1.0_T0.9_s1-resettled-2a0219069308b2ae, named by the FNV-1a of their whole texts),
        // before settle_report.txt gained kinetic_energy_J.
        const std::string pour = recorded_text("pour.in"), resettle = recorded_text("resettle.in");
        CHECK(slab3d_cache_hash(pour) == "10c9aa5ed601b9ea");
        CHECK(slab3d_cache_hash(pour + resettle) == "2a0219069308b2ae");
        const Slab3dStudySettings st;
        const Slab3dPackingKey key{1.0, 0.9, 1};
        const std::string pour_now = pour_script(slab3d_pour_definition(key, st));
        Scene3dDefinition re = slab3d_cushion_definition(key, st);
        re.settle_time = st.resettle_time;
        const std::string resettle_now = resettle_script(re, slab3d_resettle_ramp(st));
        // The scripts' texts moved on (the report's new line), what makes the run did not.
        CHECK(pour_now != pour);
        CHECK(has(pour_now, "kinetic_energy_J"));
        CHECK_FALSE(has(pour, "kinetic_energy_J"));
        CHECK(resettle_now != resettle);
        CHECK(slab3d_cache_text(pour_now) == slab3d_cache_text(pour));
        CHECK(slab3d_cache_text(resettle_now) == slab3d_cache_text(resettle));
        // The impact of cap_D1.0_M2t_H10_T0.9_s1 on it, recorded before the guards (its
        // stored impact.in, 643 076 bytes, is not in the repository): the key of its cache
        // text, 684442b1290fe638, is the key of today's script, which writes guards.txt.
        for (const Slab3dScene& s : slab3d_study_scenes())
            if (s.id == "cap_D1.0_M2t_H10_T0.9_s1") {
                const std::string impact = impact_script(slab3d_definition(s, st));
                CHECK(has(impact, scene3d_guards_file));
                CHECK(slab3d_cache_hash(slab3d_cache_text(impact)) == "684442b1290fe638");
            }
    }

    TEST_CASE("slab3d cache key: read-outs and comments leave it, what drives the run changes it") {
        const std::string base = "# a comment\nunits           si\n"
                                 "compute         fzbase base reduce sum fz\n"
                                 "variable        Ft equal -c_fzbase\n"
                                 "compute         rad sand property/atom radius\n"
                                 "variable        lift equal 0.5\n"
                                 "displace_atoms  block move 0 0 v_lift units box\n"
                                 "timestep        1e-05\nrun             100\n";
        const std::string text = slab3d_cache_text(base);
        // Kept: the commands and the variable a command uses; not the unused read-outs.
        CHECK(text == "units si\nvariable lift equal 0.5\ndisplace_atoms block move 0 0 v_lift "
                      "units box\ntimestep 1e-05\nrun 100\n");
        for (const std::string& same :
             {base + "print           \"end\" append settle_report.txt screen no\n",
              base + "thermo_style    custom step time c_fzbase\nthermo          10\n",
              base + "fix             fmean all ave/time 1 10 10 v_Ft\n",
              base + "fix             guards all print 10 \"${Ft}\" file guards.txt\n",
              base + "compute         kesand sand ke\n\n# more\n",
              "units si\n" + base.substr(base.find("compute"))}) {
            CAPTURE(same);
            CHECK(slab3d_cache_text(same) == text);
        }
        std::string step = base, lift = base, used = base;
        step.replace(step.find("1e-05"), 5, "2e-05");
        lift.replace(lift.find("0.5"), 3, "0.6");
        used += "fix             push block addforce 0 0 v_Ft\n"; // the read-out drives now
        CHECK(slab3d_cache_text(step) != text);
        CHECK(slab3d_cache_text(lift) != text);
        CHECK(has(slab3d_cache_text(used), "compute fzbase base reduce sum fz\n"
                                           "variable Ft equal -c_fzbase\n"));
        CHECK(slab3d_cache_hash(text).size() == 16);
    }

    TEST_CASE("slab3d: the model's Π of a flat block without gravity is M / (2 ρ A T)") {
        // τ = M / (ρ Vσ A) and F = ρ Vσ v0 A e^(−t/τ): t_pulse = I / F_max = τ, Π = τ / (2T/Vσ).
        Slab3dStudySettings st;
        Slab3dScene s;
        s.shape = Slab3dShape::Flat;
        s.diameter = 1.0;
        s.mass = 2000.0;
        s.velocity = 20.0;
        s.thickness = 0.9;
        core::ImpactModel m = slab3d_model(s, st);
        m.gravity = false;
        CHECK(m.block.dimension == core::Dimension::Axisymmetric3D);
        core::SolverSettings solver;
        const core::ImpactSummary r = core::simulate_impact(m, solver).summary;
        const double A = units::pi * 0.25; // πD²/4
        const double pi_closed = s.mass / (2.0 * st.model_density * A * s.thickness);
        const double pi_model =
            r.impulse / r.peak_force / (2.0 * s.thickness / st.model_wave_speed);
        // The edge rounding (0.025 m) delays the full contact by a few per cent of τ.
        CHECK(pi_model == doctest::Approx(pi_closed).epsilon(0.05));
    }

    TEST_CASE("slab3d: the CSV row's keys are unique, SI with units, and the 2D study's") {
        Slab3dSceneResult r;
        r.scene = slab3d_central_scene();
        r.d_max = r.scene.diameter / r.settings.size_ratio;
        const auto row = slab3d_scene_row(r);
        std::set<std::string> keys;
        const std::set<std::string> unitless = {"id",
                                                "group",
                                                "shape",
                                                "seed",
                                                "packing",
                                                "D_over_dmax",
                                                "D_over_T",
                                                "damping_ratio",
                                                "friction",
                                                "grains",
                                                "void_ratio",
                                                "model_penetration_over_T",
                                                "pulse_ratio",
                                                "force_ratio",
                                                "second_wave_found",
                                                "transmitted_over_model_impact",
                                                "reached_base",
                                                "dem_max_penetration_over_T",
                                                "grains_lost",
                                                "wave_speed_scenes"};
        const std::vector<std::string> units = {"_m",   "_s",   "_N",   "_Pa",   "_kg",
                                                "_m_s", "_N_m", "_N_s", "_kg_m3"};
        for (const auto& [key, value] : row) {
            CAPTURE(key);
            CHECK(keys.insert(key).second);
            const bool has_unit =
                std::any_of(units.begin(), units.end(),
                            [&](const std::string& u) { return ends_with(key, u); });
            CHECK((has_unit || unitless.count(key) == 1));
        }
        // The keys the 2D study's docs/slab/scenes.csv has for the same quantities, and
        // the 3D ones the finite-cushion model needs.
        for (const char* k : {"id",
                              "group",
                              "shape",
                              "D_m",
                              "M_kg",
                              "v0_m_s",
                              "T_m",
                              "W_m",
                              "seed",
                              "D_over_dmax",
                              "D_over_T",
                              "model_peak_impact_N",
                              "model_pulse_duration_s",
                              "round_trip_time_s",
                              "pulse_ratio",
                              "model_penetration_m",
                              "dem_peak_impact_N",
                              "dem_time_to_peak_s",
                              "dem_first_wave_end_s",
                              "dem_peak_transmitted_dynamic_N",
                              "dem_peak_transmitted_N",
                              "dem_static_transmitted_N",
                              "dem_time_to_peak_transmitted_s",
                              "force_ratio",
                              "second_wave_found",
                              "second_wave_time_s",
                              "second_wave_peak_N",
                              "dem_max_penetration_m",
                              "slab_pressure_radius_50_m",
                              "slab_pressure_radius_90_m",
                              "peak_slab_pressure_Pa",
                              "reached_base",
                              "void_ratio",
                              "density_kg_m3",
                              "wave_speed_m_s",
                              "cap_radius_m",
                              "cap_height_m",
                              "normal_stiffness_N_m"}) {
            CAPTURE(k);
            CHECK(keys.count(k) == 1);
        }
    }

    TEST_CASE("slab3d: a tiny cushion poured once and hit by two blocks with LAMMPS") {
        if (!lmp_on_path()) {
            MESSAGE("skipped: `lmp` (LAMMPS with GRANULAR and RIGID) is not on PATH");
            return;
        }
        Slab3dStudySettings st;
        st.size_ratio = 5.0;
        const std::vector<Slab3dScene> scenes = slab3d_tiny_scenes();
        REQUIRE(slab3d_packings(scenes).size() == 1);
        const Slab3dPackingKey key = slab3d_packings(scenes)[0];
        // Poured at the soft pour_wave_speed, re-settled at chain_wave_speed (the study's way).
        REQUIRE(slab3d_resettles(st));
        const Scene3dDefinition soft = slab3d_pour_definition(key, st);
        CHECK(soft.wave_speed == st.pour_wave_speed);
        const RunOutputs poured = run_slab3d_pour(soft, {});
        REQUIRE(poured.files.count("settled.restart") == 1);
        Scene3dDefinition cushion = slab3d_cushion_definition(key, st);
        CHECK(cushion.wave_speed == st.chain_wave_speed);
        cushion.settle_time = st.resettle_time;
        const RunOutputs pour = run_slab3d_resettle(cushion, slab3d_resettle_ramp(st),
                                                    poured.files.at("settled.restart"), {});
        REQUIRE(pour.files.count("settled.restart") == 1);
        REQUIRE(pour.files.count("settle_report.txt") == 1);
        CHECK(pour.files.count("soft.restart") == 0); // the input, not read back
        {
            const SettleReport a = parse_settle_report({"a", poured.files.at("settle_report.txt")});
            const SettleReport b = parse_settle_report({"b", pour.files.at("settle_report.txt")});
            // The same grains, at rest on the base (its force the weight within 2 %), of
            // nearly the same density: the stiffer contacts give back their extra overlap
            // (the study's cushions: 0.9–2.7 % less dense), nothing is thrown up.
            CHECK(b.sand_spheres == a.sand_spheres);
            CHECK(b.base_force ==
                  doctest::Approx(b.sand_mass * units::standard_gravity).epsilon(0.02));
            CHECK(b.window_dry_density < a.window_dry_density);
            CHECK(b.window_dry_density > 0.96 * a.window_dry_density);
            CHECK(b.surface_height < a.surface_height + 0.5 * cushion.d_max);
        }
        std::vector<Slab3dSceneResult> results;
        for (const Slab3dScene& s : scenes) {
            const Scene3dDefinition d = slab3d_definition(s, st);
            const RunOutputs out = run_slab3d_impact(d, pour.files.at("settled.restart"),
                                                     pour.files.at("settle_report.txt"), {});
            CHECK(out.files.count("settled.restart") == 0); // not read back
            results.push_back(
                slab3d_read_scene(s, st, parse_slab3d_impact(out, d), slab3d_grains_at_end(out)));
        }
        assign_packing_wave_speeds(results);
        for (const Slab3dSceneResult& r : results) {
            CAPTURE(r.scene.id);
            // Both blocks ran on the same cushion: the same settled state and static force.
            CHECK(r.settle.sand_spheres == results[0].settle.sand_spheres);
            CHECK(r.dem.static_base_force == results[0].dem.static_base_force);
            // The base carries the cushion's weight (periodic sides) within 2 %.
            CHECK(r.dem.static_base_force ==
                  doctest::Approx(r.settle.sand_mass * units::standard_gravity).epsilon(0.02));
            CHECK(r.dem.peak_block_force > 10.0 * r.scene.mass * units::standard_gravity);
            CHECK(r.dem.peak_base_force_over_static > 0.0);
            CHECK(r.first_wave_end > r.dem.time_to_peak_block);
            REQUIRE(r.dem.load_spread_found);
            CHECK(r.dem.load_spread_radius_50 < r.dem.load_spread_radius_90);
            CHECK(r.force_ratio ==
                  doctest::Approx(r.dem.peak_base_force_over_static / r.dem.peak_block_force));
            // The block stayed clear of the base, so the peaks before the base are the peaks.
            CHECK_FALSE(r.reached_base);
            CHECK(r.grains_lost == 0);
            CHECK(r.peak_impact_before_base == doctest::Approx(r.dem.peak_block_force));
            // Waveform points 1 ms apart from the contact.
            REQUIRE(r.waveform.size() > 10);
            for (std::size_t i = 1; i < r.waveform.size(); ++i)
                CHECK(r.waveform[i].time - r.waveform[i - 1].time ==
                      doctest::Approx(1e-3).epsilon(0.01));
            // The cushion's Vσ is the mean of its two scenes' main-front speeds, each T over
            // the time between the half-rises of F_f and of F_t.
            // Both are near the chain speed c behind k_n (measured at c = 33: 38 and 40 m/s).
            CHECK(r.front_wave_speed >= 0.5 * st.chain_wave_speed);
            CHECK(r.front_wave_speed <= 3.0 * st.chain_wave_speed);
            CHECK(r.front_wave_speed == doctest::Approx(r.scene.thickness / r.front_travel_time));
            CHECK(r.packing_wave_speed_scenes == 2);
            CHECK(r.packing_wave_speed == doctest::Approx(0.5 * (results[0].front_wave_speed +
                                                                 results[1].front_wave_speed)));
        }
    }

} // TEST_SUITE
