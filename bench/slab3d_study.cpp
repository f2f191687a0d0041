// The 3D thickness study of the load on the slab with LAMMPS (docs/slab3d/README.md):
// every scene of lammps::slab3d_study_scenes, one pour per cushion (D, T, seed) shared by
// every block on it, beside the analytical model's Π; writes the scene table, the
// waveforms, the pressure profiles, the tables, the figures and the timing.
//
//   slab3d_study [--plan] [--only ID,...] [-j N] [--ranks R] [--out docs/slab3d]
//                [--doc docs/slab3d/README.md] [--cache-dir DIR] [--cached-only] [--tiny]
//                [--scripts DIR] [--size-ratio X]
//
// -j N runs N cushions (each: its pour, then its impacts) at once, each LAMMPS run on
// --ranks R MPI ranks. The cache (CACHE/lammps3d/): each cushion's restart and settle
// report under its label and its key, each impact's outputs under the scene's id and its
// key; the key is the hash of what determines the run, its scripts' lammps::
// slab3d_cache_text (no comments, no read-outs), chained from the pour through the
// re-settle to the impact, so that a report gaining a line finds the recorded runs again
// (those made before the key, named by the hash of their scripts' whole texts, are found by
// the texts stored beside them); a run found there is not repeated, so the study
// runs again from one command and --cached-only writes the outputs of what has finished
// (a partial study, labelled so in tables.md) while another run goes on. All output files
// of one run are written together or none (files::OutputSet), the cache entries likewise.
#include "rockshed/lammps/slab3d_study.hpp"
#include "bench_common.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/files/output_file.hpp"
#include "rockshed/input/dem_case.hpp"
#include "rockshed/input/speed_error_scenes.hpp"
#include "rockshed/plot/figure.hpp"
#include "rockshed/studies/ensemble.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace rockshed;
namespace fs = std::filesystem;
namespace u = rockshed::units;
using lammps::Slab3dScene;
using lammps::Slab3dSceneResult;

namespace {

struct Options {
    unsigned jobs = 1;
    int ranks = 1;
    std::string cache_dir;
    std::string out = "docs/slab3d";
    std::string doc;
    bool plan = false, tiny = false, cached_only = false;
    double size_ratio = 0.0;       ///< D / d_max; 0 = the study's
    double pour_wave_speed = -1.0; ///< c of the pour [m/s]; < 0 = the study's
    std::string scripts;           ///< write each scene's pour.in and impact.in under this folder
    std::vector<std::string> only;
};

std::string read_text(const fs::path& p) {
    return bench::read_text(p.string());
}

double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// --- the cache of cushions and impacts ----------------------------------------------------

struct CachedRun {
    fs::path dir;
    double wall = 0.0; ///< LAMMPS wall clock of the run when it was made [s]
    bool ran_now = false;
    std::string scripts; ///< the scripts that made it, as stored (a cache made before the key)
    std::string key;     ///< its key: the chain of its scripts' cache texts
};

/// A stage's key: the key of the run it starts from and its script's cache text.
std::string stage_key(const std::string& parent_key, const std::string& script) {
    return lammps::slab3d_cache_hash(parent_key + lammps::slab3d_cache_text(script));
}

/// The files of `out` named in `names`, plus the script and the wall time, as one set.
void store(const fs::path& dir, const lammps::RunOutputs& out,
           const std::vector<std::string>& names, const std::string& script_name,
           const std::string& script, double wall) {
    files::OutputSet set;
    set.add_folder(dir.string());
    for (const std::string& n : names) {
        const auto it = out.files.find(n);
        if (it == out.files.end())
            throw std::runtime_error("LAMMPS wrote no " + n + " (" + dir.string() + ")");
        set.add((dir / n).string(), it->second);
    }
    set.add((dir / script_name).string(), script);
    set.add((dir / "wall_s.txt").string(), fmt::format("{:.3f}\n", wall));
    set.commit();
}

const std::vector<std::string> cushion_files = {"settled.restart", "settle_report.txt", "pour.log"};
const std::vector<std::string> resettle_files = {"settled.restart", "settle_report.txt",
                                                 "resettle.log"};
const std::vector<std::string> impact_files = {
    "samples.txt",       "rings.txt",  "forces_step.txt", "complete.txt",
    "settle_report.txt", "impact.log", "impact_end.txt",  "guards.txt"};
/// Cached runs made before LAMMPS wrote it lack it (read without the guards).
bool optional_impact_file(const std::string& name) {
    return name == lammps::scene3d_guards_file;
}

std::optional<CachedRun> cached(const fs::path& dir) {
    if (!fs::exists(dir / "wall_s.txt"))
        return std::nullopt;
    return CachedRun{dir, std::stod(read_text(dir / "wall_s.txt")), false, {}, {}};
}

/// How a cache made before the key named a stage: the hash of the scripts' whole texts
/// (the run before it stored in `before`, its own, the run before it in `after`).
struct StoredName {
    std::string before, after;
};

/// The run of `script` (key `key`) in `parent`: under `prefix-key`, else under a name of a
/// cache made before the key, `prefix-` and the hash of the stored texts, whose stored
/// `script_name` has the same cache text.
std::optional<CachedRun> find_cached(const fs::path& parent, const std::string& prefix,
                                     const std::string& script_name, const std::string& script,
                                     const std::string& key, const StoredName& old) {
    if (auto c = cached(parent / (prefix + "-" + key))) {
        c->scripts = old.before + script + old.after;
        c->key = key;
        return c;
    }
    if (!fs::is_directory(parent))
        return std::nullopt;
    const std::string text = lammps::slab3d_cache_text(script);
    for (const auto& e : fs::directory_iterator(parent)) {
        const std::string name = e.path().filename().string();
        if (name.size() != prefix.size() + 17 || name.rfind(prefix + "-", 0) != 0 ||
            !fs::exists(e.path() / script_name))
            continue;
        const std::string stored = read_text(e.path() / script_name);
        if (lammps::slab3d_cache_text(stored) != text ||
            name.substr(prefix.size() + 1) !=
                lammps::slab3d_cache_hash(old.before + stored + old.after))
            continue;
        if (auto c = cached(e.path())) {
            c->scripts = old.before + stored + old.after;
            c->key = key;
            return c;
        }
    }
    return std::nullopt;
}

// --- running ------------------------------------------------------------------------------

struct SceneOutcome {
    std::optional<Slab3dSceneResult> result;
    std::string error;
    double impact_wall = 0.0;
    bool impact_ran_now = false;
};
struct CushionOutcome {
    lammps::Slab3dPackingKey key;
    std::optional<CachedRun> run;       ///< the cushion the impacts start from
    std::optional<CachedRun> poured;    ///< its pour, where it was re-settled after
    lammps::SettleReport poured_settle; ///< the pour's settle report (re-settled cushions)
    std::string lammps_version;
    std::string error;
};

struct Study {
    const Options& opt;
    lammps::Slab3dStudySettings settings;
    std::vector<Slab3dScene> scenes;
    std::vector<lammps::Slab3dPackingKey> cushions;
    fs::path cache;
    std::vector<SceneOutcome> outcomes;
    std::vector<CushionOutcome> cushion_outcomes;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    std::mutex print_mutex;

    void say(const std::string& what) {
        const std::lock_guard<std::mutex> lock(print_mutex);
        fmt::print(stderr, "slab3d_study: {:7.1f} s {}\n", since(start), what);
    }
    lammps::RunOptions run_options() const {
        lammps::RunOptions o;
        o.ranks = opt.ranks;
        return o;
    }

    CachedRun pour(const lammps::Slab3dPackingKey& key) {
        const lammps::Scene3dDefinition d = lammps::slab3d_pour_definition(key, settings);
        const std::string script = lammps::pour_script(d);
        const std::string k = stage_key("", script);
        const fs::path dir = cache / "cushions" / (key.label() + "-" + k);
        if (auto c = find_cached(cache / "cushions", key.label(), "pour.in", script, k, {}))
            return *c;
        if (opt.cached_only)
            throw std::runtime_error("cushion " + key.label() + " is not in the cache");
        say(fmt::format("pour {} ({} grains poured)", key.label(),
                        lammps::derive(d).grains_poured));
        const auto t0 = std::chrono::steady_clock::now();
        const lammps::RunOutputs out = lammps::run_slab3d_pour(d, run_options());
        const double wall = since(t0);
        store(dir, out, cushion_files, "pour.in", script, wall);
        say(fmt::format("poured {} in {:.1f} s", key.label(), wall));
        return {dir, wall, true, script, k};
    }

    /// The poured cushion re-settled at the study's stiffness (slab3d_resettles).
    CachedRun resettle(const lammps::Slab3dPackingKey& key, const CachedRun& poured) {
        lammps::Scene3dDefinition d = lammps::slab3d_cushion_definition(key, settings);
        d.settle_time = settings.resettle_time;
        const lammps::ResettleRamp ramp = lammps::slab3d_resettle_ramp(settings);
        const std::string script = lammps::resettle_script(d, ramp);
        const std::string k = stage_key(poured.key, script);
        const std::string prefix = key.label() + "-resettled";
        const fs::path dir = cache / "cushions" / (prefix + "-" + k);
        if (auto c = find_cached(cache / "cushions", prefix, "resettle.in", script, k,
                                 {poured.scripts, ""}))
            return *c;
        if (opt.cached_only)
            throw std::runtime_error("cushion " + key.label() + " is not re-settled in the cache");
        say(fmt::format("re-settle {} (ramp {:.2f} s, hold {:.2f} s, settle {:.2f} s at k_n {:.3g} "
                        "N/m)",
                        key.label(), ramp.time, ramp.hold_time, d.settle_time,
                        lammps::derive(d).normal_stiffness));
        const auto t0 = std::chrono::steady_clock::now();
        const lammps::RunOutputs out = lammps::run_slab3d_resettle(
            d, ramp, read_text(poured.dir / "settled.restart"), run_options());
        const double wall = since(t0);
        store(dir, out, resettle_files, "resettle.in", script, wall);
        say(fmt::format("re-settled {} in {:.1f} s", key.label(), wall));
        return {dir, wall, true, poured.scripts + script, k};
    }

    /// One run of scene `s` (from the cache or LAMMPS) and its read-outs.
    std::pair<Slab3dSceneResult, CachedRun> impact_run(const Slab3dScene& s,
                                                       const CachedRun& cushion) {
        const lammps::Scene3dDefinition d = lammps::slab3d_definition(s, settings);
        const std::string script = lammps::impact_script(d);
        const std::string k = stage_key(cushion.key, script);
        const fs::path dir = cache / "impacts" / (s.id + "-" + k);
        std::optional<CachedRun> run =
            find_cached(cache / "impacts", s.id, "impact.in", script, k, {"", cushion.scripts});
        if (!run) {
            if (opt.cached_only)
                throw std::runtime_error("not in the cache");
            say(fmt::format("impact {} ({:.0f} ms)", s.id, u::to_ms(d.impact_duration)));
            const auto t0 = std::chrono::steady_clock::now();
            const lammps::RunOutputs out = lammps::run_slab3d_impact(
                d, read_text(cushion.dir / "settled.restart"),
                read_text(cushion.dir / "settle_report.txt"), run_options());
            const double wall = since(t0);
            store(dir, out, impact_files, "impact.in", script, wall);
            run = CachedRun{dir, wall, true, {}, k};
        }
        lammps::RunOutputs texts; // from where it was found or stored
        texts.folder = run->dir.string();
        for (const std::string& n : impact_files)
            if (!optional_impact_file(n) || fs::exists(run->dir / n))
                texts.files[n] = read_text(run->dir / n);
        const lammps::Scene3dRun parsed = lammps::parse_slab3d_impact(texts, d);
        return {lammps::slab3d_read_scene(s, settings, parsed, lammps::slab3d_grains_at_end(texts)),
                *run};
    }

    /// The scene's run; a block still sinking at the end (faster than 5 % of v0 downward)
    /// is run again twice as long, up to max_extended_duration. The wall time counts all.
    void impact(std::size_t i, const CachedRun& cushion) {
        Slab3dScene s = scenes[i];
        double wall = 0.0;
        bool ran_now = false;
        for (;;) {
            auto [r, run] = impact_run(s, cushion);
            wall += run.wall;
            ran_now = ran_now || run.ran_now;
            const double longer = 2.0 * r.run_duration;
            if (r.dem.final_velocity <= 0.05 * s.velocity ||
                longer > settings.max_extended_duration + 1e-9) {
                outcomes[i].result = std::move(r);
                break;
            }
            say(fmt::format("{}: the block still sinks at {:.2f} m/s after {:.0f} ms: run again "
                            "for {:.0f} ms",
                            s.id, r.dem.final_velocity, u::to_ms(r.run_duration),
                            u::to_ms(longer)));
            s.run_duration = longer;
        }
        outcomes[i].impact_wall = wall;
        outcomes[i].impact_ran_now = ran_now;
        const Slab3dSceneResult& r = *outcomes[i].result;
        say(fmt::format("{}: F_f {:.0f} kN, F_t over static {:.0f} kN, ratio {:.2f}, S_max {:.2f} "
                        "m{}{}",
                        s.id, u::to_kN(r.dem.peak_block_force),
                        u::to_kN(r.dem.peak_base_force_over_static), r.force_ratio,
                        r.dem.max_penetration, r.reached_base ? ", reaches the base" : "",
                        ran_now ? fmt::format(" ({:.1f} s)", wall) : " (cached)"));
    }

    void cushion_task(std::size_t c) {
        CushionOutcome& co = cushion_outcomes[c];
        try {
            co.run = pour(co.key);
            const std::string log = read_text(co.run->dir / "pour.log");
            co.lammps_version = log.substr(0, log.find('\n'));
            if (lammps::slab3d_resettles(settings)) {
                co.poured = co.run;
                co.poured_settle = lammps::parse_settle_report(
                    {"settle_report.txt", read_text(co.poured->dir / "settle_report.txt")});
                co.run = resettle(co.key, *co.poured);
            }
        } catch (const std::exception& e) {
            co.error = e.what();
            say("cushion " + co.key.label() + ": " + co.error);
        }
        for (std::size_t i = 0; i < scenes.size(); ++i) {
            if (!(lammps::slab3d_packing_key(scenes[i]) == co.key))
                continue;
            if (!co.run) {
                outcomes[i].error = "its cushion " + co.key.label() + ": " + co.error;
                continue;
            }
            try {
                impact(i, *co.run);
            } catch (const std::exception& e) {
                outcomes[i].error = e.what();
                say(scenes[i].id + ": " + outcomes[i].error);
            }
        }
    }

    void run_all() {
        outcomes.assign(scenes.size(), {});
        for (const auto& k : cushions)
            cushion_outcomes.push_back({k, std::nullopt, std::nullopt, {}, {}, {}});
        // The costliest cushions first (grains poured × steps, its impacts' steps): the
        // workers end at about the same time.
        std::vector<std::pair<double, std::size_t>> order;
        for (std::size_t c = 0; c < cushions.size(); ++c) {
            const auto dv =
                lammps::derive(lammps::slab3d_cushion_definition(cushions[c], settings));
            const double resettle_steps =
                (settings.resettle_ramp_time + settings.resettle_time) / dv.time_step;
            double cost = static_cast<double>(dv.grains_poured) *
                          (lammps::slab3d_resettles(settings)
                               ? resettle_steps // the soft pour is usually in the cache
                               : static_cast<double>(dv.deposition_steps + dv.settle_steps));
            for (const Slab3dScene& s : scenes)
                if (lammps::slab3d_packing_key(s) == cushions[c])
                    cost += 1.5 * static_cast<double>(dv.grains_poured) *
                            lammps::slab3d_definition(s, settings).impact_duration / dv.time_step;
            order.emplace_back(-cost, c);
        }
        std::sort(order.begin(), order.end());
        std::atomic<std::size_t> next{0};
        const auto worker = [&] {
            for (std::size_t k; (k = next++) < order.size();)
                cushion_task(order[k].second);
        };
        std::vector<std::thread> pool;
        for (unsigned j = 1; j < std::max(1u, opt.jobs); ++j)
            pool.emplace_back(worker);
        worker();
        for (std::thread& t : pool)
            t.join();
    }
};

// --- formatting ---------------------------------------------------------------------------

std::string kn(double n) {
    return fmt::format("{:.0f}", u::to_kN(n));
}
std::string ms(double s) {
    return fmt::format("{:.1f}", u::to_ms(s));
}
std::string or_dash(bool found, const std::string& text) {
    return found ? text : "–";
}

std::vector<Slab3dSceneResult> finished(const Study& st) {
    std::vector<Slab3dSceneResult> out;
    for (const SceneOutcome& o : st.outcomes)
        if (o.result)
            out.push_back(*o.result);
    lammps::assign_packing_wave_speeds(out);
    return out;
}

std::string scenes_csv(const std::vector<Slab3dSceneResult>& results) {
    std::string csv;
    for (std::size_t k = 0; k < results.size(); ++k) {
        const auto row = lammps::slab3d_scene_row(results[k]);
        if (k == 0) {
            std::vector<std::string> keys;
            for (const auto& [key, value] : row)
                keys.push_back(key);
            csv += fmt::format("{}\n", fmt::join(keys, ","));
        }
        std::vector<std::string> values;
        for (const auto& [key, value] : row)
            values.push_back(value);
        csv += fmt::format("{}\n", fmt::join(values, ","));
    }
    return csv;
}

std::string waveforms_csv(const std::vector<Slab3dSceneResult>& results) {
    std::string csv = "id,t_s,impact_force_avg_N,transmitted_dynamic_avg_N,penetration_m,"
                      "velocity_m_s\n";
    for (const Slab3dSceneResult& r : results)
        for (const lammps::Slab3dWaveformPoint& p : r.waveform)
            csv += fmt::format("{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", r.scene.id, p.time,
                               p.impact_force, p.transmitted_dynamic, p.penetration, p.velocity);
    return csv;
}

std::string pressure_csv(const std::vector<Slab3dSceneResult>& results) {
    std::string csv = "id,r_inner_m,r_outer_m,r_m,ring_force_N,p_Pa\n";
    for (const Slab3dSceneResult& r : results) {
        const double w = r.dem.ring_width;
        for (std::size_t i = 0; i < r.dem.peak_ring_pressure.size(); ++i) {
            const double k = static_cast<double>(i);
            csv += fmt::format("{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", r.scene.id, w * k,
                               w * (k + 1.0), w * (k + 0.5), r.dem.peak_ring_force[i],
                               r.dem.peak_ring_pressure[i]);
        }
    }
    return csv;
}

std::string scene_table_md(const std::vector<Slab3dSceneResult>& results) {
    std::string md =
        "| scene | shape | D [m] | M [t] | v0 [m/s] | T [m] | W [m] | seed | model F_f [kN] | "
        "t_pulse [ms] | Π | S/T model | DEM F_f [kN] | t(F_f) [ms] | 1st wave end [ms] | "
        "F_t over static [kN] | F_t [kN] | t(F_t) [ms] | F_t/F_f | F_t/F_f,model | "
        "2nd wave [kN] | t(2nd) [ms] | r50 [m] | r90 [m] | p_max [kPa] | T/t_p [m/s] | "
        "S_max [m] | base reached [ms] | F_f before [kN] | F_t before [kN] | guards |\n|";
    for (int k = 0; k < 31; ++k)
        md += "---|";
    md += "\n";
    for (const Slab3dSceneResult& r : results) {
        const Slab3dScene& s = r.scene;
        const lammps::Scene3dReadout& d = r.dem;
        double p_max = 0.0;
        for (double p : d.peak_ring_pressure)
            p_max = std::max(p_max, p);
        md += fmt::format("| {} | {} | {:.2f} | {:.1f} | {:.1f} | {:.1f} | {:.1f} | {} | {} | {} | "
                          "{:.2f} | {:.2f} | ",
                          s.id, lammps::slab3d_shape_keyword(s.shape), s.diameter, u::to_t(s.mass),
                          s.velocity, s.thickness, r.width, s.seed, kn(r.model.peak_force),
                          ms(r.model.pulse_duration), r.model.pulse_ratio,
                          r.model.penetration / s.thickness);
        md += fmt::format("{} | {} | {} | {} | {} | {} | {:.2f} | {:.2f} | {} | {} | ",
                          kn(d.peak_block_force), ms(d.time_to_peak_block), ms(r.first_wave_end),
                          kn(d.peak_base_force_over_static), kn(d.peak_base_force),
                          ms(d.time_to_peak_base), r.force_ratio, r.ratio_to_model,
                          or_dash(d.second_wave_found, kn(d.second_wave_peak_force)),
                          or_dash(d.second_wave_found, ms(d.second_wave_time)));
        md += fmt::format(
            "{} | {} | {:.0f} | {} | {:.3f} | {} | {} | {} | {} |\n",
            or_dash(d.load_spread_found, fmt::format("{:.2f}", d.load_spread_radius_50)),
            or_dash(d.load_spread_found, fmt::format("{:.2f}", d.load_spread_radius_90)),
            u::to_kPa(p_max), or_dash(d.arrival_found, fmt::format("{:.0f}", d.arrival_wave_speed)),
            d.max_penetration, or_dash(r.reached_base, ms(r.base_reach_time)),
            kn(r.peak_impact_before_base), kn(r.peak_transmitted_before_base),
            r.guards_measured ? "passed" : "guards not recorded");
    }
    return md;
}

std::string seed_table_md(const std::vector<Slab3dSceneResult>& results,
                          const std::vector<Slab3dScene>& scenes) {
    std::string md;
    for (const Slab3dScene& c : scenes) {
        if (c.seed != 1)
            continue;
        std::vector<const Slab3dSceneResult*> same;
        for (const Slab3dSceneResult& r : results)
            if (lammps::same_but_seed(r.scene, c))
                same.push_back(&r);
        if (same.size() < 2)
            continue;
        std::vector<std::string> ids;
        std::vector<double> ff, ft, ratio;
        for (const Slab3dSceneResult* r : same) {
            ids.push_back(r->scene.id);
            ff.push_back(r->dem.peak_block_force);
            ft.push_back(r->dem.peak_base_force_over_static);
            ratio.push_back(r->force_ratio);
        }
        md += fmt::format("{} over {} packing seeds ({}); sample standard deviation (n − 1), "
                          "95 % Student t interval of the mean.\n\n",
                          c.id, ids.size(), fmt::join(ids, ", "));
        md += "| quantity | mean | sd | sd / mean | 95 % interval of the mean | values |\n"
              "|---|---|---|---|---|---|\n";
        const auto row = [&](const char* name, const std::vector<double>& v, double scale,
                             const char* f) {
            const studies::SeedStatistics st = studies::seed_statistics(v);
            std::vector<std::string> values;
            for (double x : st.values)
                values.push_back(fmt::format(fmt::runtime(f), x * scale));
            md += fmt::format(
                "| {} | {} | {} | {:.1f} % | [{}, {}] | {} |\n", name,
                fmt::format(fmt::runtime(f), st.mean * scale),
                fmt::format(fmt::runtime(f), st.stddev * scale), 100.0 * st.stddev / st.mean,
                fmt::format(fmt::runtime(f), st.interval_low * scale),
                fmt::format(fmt::runtime(f), st.interval_high * scale), fmt::join(values, ", "));
        };
        row("F_t over static [kN]", ft, 1e-3, "{:.0f}");
        row("F_f [kN]", ff, 1e-3, "{:.0f}");
        row("F_t / F_f [-]", ratio, 1.0, "{:.3f}");
        md += "\n";
    }
    return md.empty() ? "Fewer than two seeds of any scene: no scatter.\n" : md;
}

std::string packings_md(const Study& st, const std::vector<Slab3dSceneResult>& results) {
    // A re-settled cushion (slab3d_resettles) also shows its pour's state: the re-settling
    // must leave it at rest (base force = weight) and of about the same density.
    std::string md = "| cushion | D [m] | T [m] | seed | W [m] | d_max [m] | grains | e (interior) "
                     "| ρ_d (interior) [kg/m³] | ρ_d poured [kg/m³] | static base force [kN] | "
                     "base force / weight [-] | fastest grain [m/s] | fastest poured [m/s] | "
                     "Vσ, main front [m/s] (scenes) | pour wall [s] | re-settle wall [s] |\n"
                     "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const CushionOutcome& c : st.cushion_outcomes) {
        const auto it = std::find_if(results.begin(), results.end(),
                                     [&](const auto& r) { return r.packing == c.key.label(); });
        if (it == results.end() || !c.run)
            continue;
        const lammps::SettleReport& s = it->settle;
        const bool re = c.poured.has_value();
        md += fmt::format(
            "| {} | {:.2f} | {:.1f} | {} | {:.1f} | {:.4f} | {} | {:.3f} | {:.0f} | {} | {:.1f} | "
            "{:.4f} | {:.3f} | {} | {:.0f} ({}) | {:.0f} | {} |\n",
            c.key.label(), c.key.diameter, c.key.thickness, c.key.seed, it->width, it->d_max,
            s.sand_spheres, s.window_void_ratio, s.window_dry_density,
            re ? fmt::format("{:.0f}", c.poured_settle.window_dry_density) : "–",
            u::to_kN(s.base_force), s.base_force / (s.sand_mass * u::standard_gravity), s.max_speed,
            re ? fmt::format("{:.3f}", c.poured_settle.max_speed) : "–", it->packing_wave_speed,
            it->packing_wave_speed_scenes, re ? c.poured->wall : c.run->wall,
            re ? fmt::format("{:.0f}", c.run->wall) : "–");
    }
    return md;
}

std::string status_md(const Study& st, std::size_t done) {
    std::vector<std::string> missing;
    for (std::size_t i = 0; i < st.scenes.size(); ++i)
        if (!st.outcomes[i].result)
            missing.push_back(st.scenes[i].id + (st.outcomes[i].error.empty()
                                                     ? ""
                                                     : " (" + st.outcomes[i].error + ")"));
    if (missing.empty())
        return fmt::format("Complete: all {} scenes of the table.\n", st.scenes.size());
    return fmt::format("**PARTIAL: {} of {} scenes.** Missing:\n\n- {}\n", done, st.scenes.size(),
                       fmt::join(missing, "\n- "));
}

// --- figures ------------------------------------------------------------------------------

plot::Series series(std::string label, std::vector<double> x, std::vector<double> y) {
    plot::Series s;
    s.label = std::move(label);
    s.x = std::move(x);
    s.y = std::move(y);
    s.style = plot::Series::Style::Points;
    return s;
}

template <class X>
plot::Figure ratio_figure(const std::vector<Slab3dSceneResult>& results, const char* title,
                          const char* x_label, bool log_x, X x_of) {
    plot::Panel p;
    p.title = title;
    p.x_label = x_label;
    p.y_label = "F_t over static / F_f [-]";
    p.log_x = log_x;
    p.legend_bottom = true;
    for (const auto shape : {lammps::Slab3dShape::Flat, lammps::Slab3dShape::Cap})
        for (const bool base : {false, true}) {
            std::vector<double> x, y;
            for (const Slab3dSceneResult& r : results)
                if (r.scene.shape == shape && r.reached_base == base) {
                    x.push_back(x_of(r));
                    y.push_back(r.force_ratio);
                }
            if (!x.empty())
                p.series.push_back(series(fmt::format("{}{}", lammps::slab3d_shape_keyword(shape),
                                                      base ? ", reaches the base" : ""),
                                          x, y));
        }
    plot::Figure f;
    f.title = "Transmitted against impact force, 3D LAMMPS";
    f.panels.push_back(std::move(p));
    f.panel_height_px = 480;
    return f;
}

// --- timing -------------------------------------------------------------------------------

std::string timing_md(const Study& st, double total) {
    double pours = 0.0, impacts = 0.0, pours_now = 0.0, impacts_now = 0.0;
    double resettles = 0.0, resettles_now = 0.0;
    std::string version;
    for (const CushionOutcome& c : st.cushion_outcomes)
        if (c.run) {
            const CachedRun& pour = c.poured ? *c.poured : *c.run;
            pours += pour.wall;
            pours_now += pour.ran_now ? pour.wall : 0.0;
            if (c.poured) {
                resettles += c.run->wall;
                resettles_now += c.run->ran_now ? c.run->wall : 0.0;
            }
            version = c.lammps_version;
        }
    for (const SceneOutcome& o : st.outcomes)
        if (o.result) {
            impacts += o.impact_wall;
            impacts_now += o.impact_ran_now ? o.impact_wall : 0.0;
        }
    std::string md = "# 3D slab study: timing (bench/slab3d_study.cpp)\n\n";
    md += fmt::format("- machine: {} (2 cores shared with other agents' builds at nice 10)\n",
                      input::machine_description());
    md += fmt::format("- LAMMPS: {} (Debian 12 package lammps 20220106)\n", version);
    md += fmt::format("- LAMMPS runs at once (-j): {}; MPI ranks per run: {}\n", st.opt.jobs,
                      st.opt.ranks);
    const double all = pours + resettles + impacts;
    md += fmt::format("- LAMMPS wall time, summed over the runs as they were made: pours {:.0f} s, "
                      "re-settlings {:.0f} s, impacts {:.0f} s, total {:.0f} s ({:.1f} min)\n",
                      pours, resettles, impacts, all, all / 60.0);
    md +=
        fmt::format("- this invocation: {:.0f} s of pours, {:.0f} s of re-settlings and {:.0f} s "
                    "of impacts run now (the rest from the cache), {:.0f} s wall clock in all\n\n",
                    pours_now, resettles_now, impacts_now, total);
    md += "| cushion | pour wall [s] | re-settle wall [s] |\n|---|---|---|\n";
    for (const CushionOutcome& c : st.cushion_outcomes)
        if (c.run)
            md += fmt::format("| {} | {:.1f} | {} |\n", c.key.label(),
                              c.poured ? c.poured->wall : c.run->wall,
                              c.poured ? fmt::format("{:.1f}", c.run->wall) : "–");
    md += "\n| scene | impact run [ms] | impact wall [s] |\n|---|---|---|\n";
    for (std::size_t i = 0; i < st.scenes.size(); ++i)
        if (st.outcomes[i].result)
            md += fmt::format("| {} | {:.1f} | {:.1f} |\n", st.scenes[i].id,
                              u::to_ms(st.outcomes[i].result->run_duration),
                              st.outcomes[i].impact_wall);
    return md;
}

// --- plan ---------------------------------------------------------------------------------

void print_plan(const Study& st) {
    fmt::print("{:<30} {:<5} {:>5} {:>6} {:>5} {:>4} {:>4} {:>4} {:>7} {:>6} {:>6} {:>5} {:>5} "
               "{:>6}\n",
               "scene", "shape", "D", "M kg", "v0", "T", "W", "seed", "F_f kN", "tp ms", "Pi",
               "S/T", "D/T", "run ms");
    for (const Slab3dScene& s : st.scenes) {
        const lammps::Slab3dModelReadout m = lammps::slab3d_model_readout(s, st.settings);
        const lammps::Scene3dDefinition d = lammps::slab3d_definition(s, st.settings);
        fmt::print("{:<30} {:<5} {:>5.2f} {:>6.0f} {:>5.1f} {:>4.1f} {:>4.1f} {:>4} {:>7.0f} "
                   "{:>6.1f} {:>6.3f} {:>5.2f} {:>5.2f} {:>6.1f}\n",
                   s.id, lammps::slab3d_shape_keyword(s.shape), s.diameter, s.mass, s.velocity,
                   s.thickness, d.cushion_width, s.seed, u::to_kN(m.peak_force),
                   u::to_ms(m.pulse_duration), m.pulse_ratio, m.penetration / s.thickness,
                   s.diameter / s.thickness, u::to_ms(d.impact_duration));
    }
    fmt::print("\n{:<16} {:>8} {:>9} {:>6} {:>8} {:>8}\n", "cushion", "poured", "dt s", "W m",
               "pour st", "scenes");
    for (const auto& k : st.cushions) {
        const lammps::Scene3dDefinition d = lammps::slab3d_cushion_definition(k, st.settings);
        const lammps::Scene3dDerived dv = lammps::derive(d);
        const auto n = std::count_if(st.scenes.begin(), st.scenes.end(), [&](const auto& s) {
            return lammps::slab3d_packing_key(s) == k;
        });
        fmt::print("{:<16} {:>8} {:>9.3g} {:>6.1f} {:>8} {:>8}\n", k.label(), dv.grains_poured,
                   dv.time_step, d.cushion_width, dv.deposition_steps + dv.settle_steps, n);
    }
}

std::vector<Slab3dScene> chosen_scenes(const Options& opt) {
    std::vector<Slab3dScene> all =
        opt.tiny ? lammps::slab3d_tiny_scenes() : lammps::slab3d_study_scenes();
    if (opt.only.empty())
        return all;
    for (const std::string& id : opt.only)
        if (std::none_of(all.begin(), all.end(), [&](const auto& s) { return s.id == id; }))
            throw std::runtime_error("--only: no scene \"" + id + "\" (--plan lists them)");
    std::vector<Slab3dScene> chosen;
    for (Slab3dScene& s : all)
        if (std::find(opt.only.begin(), opt.only.end(), s.id) != opt.only.end())
            chosen.push_back(std::move(s));
    return chosen;
}

int run(const Options& opt) {
    Study st{opt, {}, chosen_scenes(opt), {}, {}, {}, {}, std::chrono::steady_clock::now(), {}};
    if (opt.tiny)
        st.settings.size_ratio = 5.0;
    if (opt.size_ratio > 0.0)
        st.settings.size_ratio = opt.size_ratio;
    if (opt.pour_wave_speed >= 0.0) // 0 or the chain speed: poured at the impact's stiffness
        st.settings.pour_wave_speed = opt.pour_wave_speed;
    st.cushions = lammps::slab3d_packings(st.scenes);
    if (opt.plan) {
        print_plan(st);
        return 0;
    }
    if (!opt.scripts.empty()) { // the LAMMPS inputs of each scene, to run or read by hand
        files::OutputSet set;
        for (const Slab3dScene& s : st.scenes) {
            const lammps::Scene3dDefinition d = lammps::slab3d_definition(s, st.settings);
            const std::string dir = opt.scripts + "/" + s.id;
            set.add_folder(dir);
            set.add(dir + "/pour.in", lammps::pour_script(d));
            set.add(dir + "/impact.in", lammps::impact_script(d));
        }
        set.commit();
        return 0;
    }
    st.cache = fs::path(opt.cache_dir.empty() ? input::default_dem_cache_dir() : opt.cache_dir) /
               "lammps3d";
    st.run_all();
    const std::vector<Slab3dSceneResult> results = finished(st);
    if (results.empty())
        throw std::runtime_error("no scene finished: nothing to write");
    const std::string scene_md = scene_table_md(results),
                      seed_md = seed_table_md(results, st.scenes),
                      packing_md = packings_md(st, results), status = status_md(st, results.size());
    files::OutputSet out; // every file of the study together or none
    out.add_folder(opt.out);
    out.add(opt.out + "/scenes.csv", scenes_csv(results));
    out.add(opt.out + "/waveforms.csv", waveforms_csv(results));
    out.add(opt.out + "/pressure_profiles.csv", pressure_csv(results));
    out.add(opt.out + "/tables.md",
            "# 3D slab study: tables (generated by bench/slab3d_study.cpp)\n\n" + status +
                "\n## Scenes\n\n" + scene_md + "\n## Scatter over seeds\n\n" + seed_md +
                "\n## Cushions\n\n" + packing_md);
    const auto svg = [](const plot::Figure& f) { return plot::render(f, plot::Format::Svg); };
    out.add(opt.out + "/ratio_vs_pulse.svg",
            svg(ratio_figure(results, "F_t / F_f against the pulse ratio",
                             "Π = t_pulse / (2T/Vσ) of the model [-]", true,
                             [](const auto& r) { return r.model.pulse_ratio; })));
    out.add(opt.out + "/ratio_vs_thickness.svg",
            svg(ratio_figure(results, "F_t / F_f against the cushion thickness",
                             "cushion thickness T [m]", false,
                             [](const auto& r) { return r.scene.thickness; })));
    if (!opt.doc.empty()) {
        std::string doc = read_text(opt.doc);
        doc = bench::replace_section(std::move(doc), opt.doc, "status", status);
        doc = bench::replace_section(std::move(doc), opt.doc, "scenes", scene_md);
        doc = bench::replace_section(std::move(doc), opt.doc, "seeds", seed_md);
        doc = bench::replace_section(std::move(doc), opt.doc, "packings", packing_md);
        out.add(opt.doc, doc);
    }
    out.add(opt.out + "/timing.md", timing_md(st, since(st.start)));
    out.commit();
    st.say(fmt::format("{} of {} scenes; wrote {}/", results.size(), st.scenes.size(), opt.out));
    return results.size() == st.scenes.size() ? 0 : 2;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"The 3D thickness study of the load on the slab with LAMMPS "
                 "(docs/slab3d/README.md)"};
    Options opt;
    app.add_option("-j,--jobs", opt.jobs, "cushions run at once (each its pour, then its impacts)")
        ->check(CLI::PositiveNumber);
    app.add_option("--ranks", opt.ranks, "MPI ranks per LAMMPS run")->check(CLI::PositiveNumber);
    app.add_option("--cache-dir", opt.cache_dir,
                   "cache of cushions and impacts (default: $ROCKSHED_CACHE_DIR, else "
                   "~/.cache/rockshed; under lammps3d/)");
    app.add_option("--out", opt.out, "directory of the results")->capture_default_str();
    app.add_option("--doc", opt.doc, "Markdown file whose generated sections get the tables")
        ->check(CLI::ExistingFile);
    app.add_flag("--plan", opt.plan, "print the scene table with the model's Π, run no LAMMPS");
    app.add_flag("--cached-only", opt.cached_only,
                 "run nothing: write the outputs of the scenes already in the cache");
    app.add_option("--scripts", opt.scripts,
                   "write each scene's pour.in and impact.in under DIR/ID/ and run nothing");
    app.add_flag("--tiny", opt.tiny, "two tiny scenes (D = 0.5 m, T = 0.4 m, D/d_max 5)");
    app.add_option("--size-ratio", opt.size_ratio, "D / d_max instead of the study's")
        ->check(CLI::PositiveNumber);
    app.add_option("--pour-wave-speed", opt.pour_wave_speed,
                   "c of the pour [m/s] (then re-settled at the impact's); 0: pour at the "
                   "impact's stiffness")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--only", opt.only, "run only these scenes (ids of --plan, comma-separated)")
        ->delimiter(',');
    CLI11_PARSE(app, argc, argv);
    try {
        return run(opt);
    } catch (const std::exception& e) {
        fmt::print(stderr, "slab3d_study: error: {}\n", e.what());
        return 1;
    }
}
