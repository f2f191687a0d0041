// The thickness study of the load on the slab (docs/slab-load.md): every scene of
// studies::slab_study_scenes with the embedded DEM, in parallel, beside the analytical
// model's pulse ratio Π; writes the scene table, the waveforms, the tables and figures.
//
//   slab_study [-j N] [--cache-dir DIR] [--out docs/slab] [--doc docs/slab-load.md]
//              [--quick] [--plan]
//
// Outputs in OUT (SI in the CSV files, kN/m and ms in the Markdown), all written together
// or none: scenes.csv, waveforms.csv, tables.md, the figures ratio_vs_pulse.svg,
// ratio_vs_size.svg, times_vs_thickness.svg, spread_vs_thickness.svg, and timing.md (the
// one file that depends on the machine and on -j). --doc replaces the generated sections
// of that Markdown file (between "<!-- generated: NAME -->" and "<!-- end generated:
// NAME -->") by the same tables. --plan prints the scene table with the model's Π and
// runs no DEM.
#include "rockshed/studies/slab_study.hpp"
#include "bench_common.hpp"
#include "lammps_runs.hpp"
#include "rockshed/core/transmitted_force.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/files/output_file.hpp"
#include "rockshed/files/packing_cache.hpp"
#include "rockshed/input/dem_case.hpp"
#include "rockshed/input/speed_error_scenes.hpp"
#include "rockshed/lammps/run.hpp"
#include "rockshed/plot/figure.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#ifndef ROCKSHED_BENCH_FLAGS
#define ROCKSHED_BENCH_FLAGS "unknown"
#endif

using namespace rockshed;
namespace u = rockshed::units;

namespace {

// --- the transmitted-force model's place -------------------------------------------

/// The transmitted-force model's predictions for one scene, as the last columns of
/// scenes.csv (after the DEM's): the program's model (core::slab_load, the calibrated
/// constants) on the scene's model block (the envelope of its discs, the study's density),
/// as `bench/slab_model_fit` runs it. The same keys on every scene: a quantity the model
/// has not (no second wave, a block reaching the slab) is 0 with its flag 0.
std::vector<studies::SlabColumn> transmitted_force_model_columns(const studies::SceneCase& c,
                                                                 double density) {
    const core::ImpactModel m = studies::model_on_dem_scene(c, density);
    core::SolverSettings solver = c.solver;
    solver.keep_waveform = false;
    const core::ImpactSummary first_wave = core::simulate_impact(m, solver).summary;
    core::TransmissionSettings summary;
    summary.keep_waveform = false;
    const std::optional<core::TransmissionResult> t = core::slab_load(m, first_wave, summary);
    const bool valid = t && t->valid;
    const bool second = valid && t->second_wave_found;
    return {{"model_slab_load_valid", valid ? 1.0 : 0.0},
            {"model_peak_transmitted_N", valid ? t->peak_transmitted_force : 0.0},
            {"model_time_to_peak_transmitted_s", valid ? t->time_to_peak_transmitted : 0.0},
            {"model_load_spread_half_width_90_m", valid ? t->spread.half_width_90 : 0.0},
            {"model_second_wave_found", second ? 1.0 : 0.0},
            {"model_second_wave_time_s", second ? t->second_wave_time : 0.0},
            {"model_second_wave_peak_N", second ? t->second_wave_peak_force : 0.0}};
}

// --- formatting ----------------------------------------------------------------------

// A number for the CSV: round-trip precision, so that two runs compare exactly.
std::string si(double x) {
    return fmt::format("{:.10g}", files::finite_or_throw(x, "slab study value"));
}

std::string optional_si(bool found, double x) {
    return found ? si(x) : std::string();
}

std::string scenes_csv(const studies::SlabStudyResult& study) {
    const std::vector<std::string> keys = {"id",
                                           "group",
                                           "shape",
                                           "D_m",
                                           "M_kg_per_m",
                                           "v0_m_s",
                                           "T_m",
                                           "W_m",
                                           "seed",
                                           "D_over_dmax",
                                           "converged",
                                           "D_over_T",
                                           "run_duration_s",
                                           "model_peak_impact_N",
                                           "model_time_to_peak_s",
                                           "model_impulse_N_s",
                                           "model_first_wave_duration_s",
                                           "model_penetration_m",
                                           "model_penetration_over_T",
                                           "model_pulse_duration_s",
                                           "round_trip_time_s",
                                           "pulse_ratio",
                                           "dem_peak_impact_N",
                                           "dem_time_to_peak_s",
                                           "dem_first_wave_end_s",
                                           "dem_peak_transmitted_dynamic_N",
                                           "dem_peak_transmitted_N",
                                           "dem_static_transmitted_N",
                                           "dem_time_to_peak_transmitted_s",
                                           "force_ratio",
                                           "transmitted_over_model_impact",
                                           "second_wave_found",
                                           "second_wave_time_s",
                                           "second_wave_peak_N",
                                           "load_spread_half_width_50_m",
                                           "load_spread_half_width_90_m",
                                           "peak_line_pressure_Pa",
                                           "peak_line_pressure_dynamic_Pa",
                                           "arrival_time_s",
                                           "wave_speed_arrival_m_s",
                                           "dem_max_penetration_m",
                                           "max_overlap_ratio"};
    std::string csv = fmt::format("{}", fmt::join(keys, ","));
    if (!study.scenes.empty())
        for (const studies::SlabColumn& col : study.scenes.front().columns)
            csv += "," + col.key;
    csv += "\n";
    for (const studies::SlabSceneResult& r : study.scenes) {
        const studies::SlabScene& s = r.scene;
        const studies::SlabModelReadout& m = r.model;
        const dem::DemRunSummary& d = r.dem;
        csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},", s.id, s.group,
                           studies::slab_shape_keyword(s.shape), si(s.diameter), si(s.mass),
                           si(s.velocity), si(s.thickness), si(r.width), s.seed, si(r.size_ratio),
                           r.converged ? 1 : 0, si(r.thickness_ratio), si(r.run_duration));
        csv += fmt::format("{},{},{},{},{},{},{},{},{},", si(m.peak_force), si(m.time_to_peak),
                           si(m.impulse), si(m.first_wave_duration), si(m.penetration),
                           si(r.penetration_ratio), si(m.pulse_duration), si(m.round_trip_time),
                           si(m.pulse_ratio));
        csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},", si(d.peak_impact_force),
                           si(d.time_to_peak), si(d.first_wave_end), si(d.peak_transmitted_dynamic),
                           si(d.peak_transmitted_force), si(d.static_transmitted_force),
                           si(d.time_to_peak_transmitted), si(d.force_ratio), si(r.ratio_to_model),
                           d.second_wave_found ? 1 : 0,
                           optional_si(d.second_wave_found, d.second_wave_time),
                           optional_si(d.second_wave_found, d.second_wave_peak_force));
        csv += fmt::format("{},{},{},{},{},{},{},{}",
                           optional_si(d.load_spread_found, d.load_spread_half_width_50),
                           optional_si(d.load_spread_found, d.load_spread_half_width_90),
                           si(d.peak_line_pressure), si(d.peak_line_pressure_dynamic),
                           optional_si(d.arrival_found, d.arrival_time),
                           optional_si(d.arrival_found, d.wave_speed_arrival),
                           si(d.max_penetration), si(d.max_overlap_ratio));
        for (const studies::SlabColumn& col : r.columns)
            csv += "," + si(col.value);
        csv += "\n";
    }
    return csv;
}

std::string waveforms_csv(const studies::SlabStudyResult& study) {
    std::string csv = "id,t_s,impact_force_avg_N,transmitted_dynamic_avg_N,penetration_m,"
                      "velocity_m_s\n";
    for (const studies::SlabSceneResult& r : study.scenes)
        for (const studies::SlabWaveformPoint& p : r.waveform)
            csv += fmt::format("{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", r.scene.id, p.time,
                               p.impact_force, p.transmitted_dynamic, p.penetration, p.velocity);
    return csv;
}

std::string kn(double newton) {
    return fmt::format("{:.0f}", u::to_kN(newton));
}
std::string ms(double seconds) {
    return fmt::format("{:.1f}", u::to_ms(seconds));
}
std::string or_dash(bool found, const std::string& text) {
    return found ? text : "–";
}

// The scene table in kN/m and ms; a scene outside the DEM's converged range is marked.
std::string scene_table_md(const studies::SlabStudyResult& study) {
    const std::vector<std::string> headers = {"scene",
                                              "shape",
                                              "D [m]",
                                              "M [t/m]",
                                              "v0 [m/s]",
                                              "T [m]",
                                              "W [m]",
                                              "seed",
                                              "model F_f [kN/m]",
                                              "t_pulse [ms]",
                                              "Π",
                                              "D/T",
                                              "DEM F_f [kN/m]",
                                              "t(F_f) [ms]",
                                              "1st wave end [ms]",
                                              "F_t over static [kN/m]",
                                              "F_t [kN/m]",
                                              "t(F_t) [ms]",
                                              "F_t/F_f",
                                              "F_t/F_f,model",
                                              "2nd wave [kN/m]",
                                              "t(2nd) [ms]",
                                              "a50 [m]",
                                              "a90 [m]",
                                              "p_max [kPa]",
                                              "T/t_p [m/s]",
                                              "S_max [m]",
                                              "overlap/r"};
    std::string md = fmt::format("| {} |\n|", fmt::join(headers, " | "));
    for (std::size_t k = 0; k < headers.size(); ++k)
        md += "---|";
    md += "\n";
    for (const studies::SlabSceneResult& r : study.scenes) {
        const studies::SlabScene& s = r.scene;
        const dem::DemRunSummary& d = r.dem;
        md += fmt::format("| {}{}{} | {} | {:.1f} | {:.2f} | {:.1f} | {:.1f} | {:.1f} | {} | {} | "
                          "{} | {:.2f} | {:.2f} | ",
                          s.id, r.converged ? "" : " †", r.penetration_ratio < 0.5 ? "" : " ‡",
                          studies::slab_shape_keyword(s.shape), s.diameter, u::to_t(s.mass),
                          s.velocity, s.thickness, r.width, s.seed, kn(r.model.peak_force),
                          ms(r.model.pulse_duration), r.model.pulse_ratio, r.thickness_ratio);
        md += fmt::format("{} | {} | {} | {} | {} | {} | {:.2f} | {:.2f} | {} | {} | ",
                          kn(d.peak_impact_force), ms(d.time_to_peak), ms(d.first_wave_end),
                          kn(d.peak_transmitted_dynamic), kn(d.peak_transmitted_force),
                          ms(d.time_to_peak_transmitted), d.force_ratio, r.ratio_to_model,
                          or_dash(d.second_wave_found, kn(d.second_wave_peak_force)),
                          or_dash(d.second_wave_found, ms(d.second_wave_time)));
        md += fmt::format(
            "{} | {} | {:.0f} | {} | {:.3f} | {:.2f} |\n",
            or_dash(d.load_spread_found, fmt::format("{:.2f}", d.load_spread_half_width_50)),
            or_dash(d.load_spread_found, fmt::format("{:.2f}", d.load_spread_half_width_90)),
            u::to_kPa(d.peak_line_pressure),
            or_dash(d.arrival_found, fmt::format("{:.0f}", d.wave_speed_arrival)),
            d.max_penetration, d.max_overlap_ratio);
    }
    md += "\n† D / d_max below 20, outside the DEM's converged range (seed paper Sect. 2.4); "
          "run with the size-ratio guard lowered to 12.5. ‡ the model's penetration at the end "
          "of the first wave is T/2 or more.\n";
    return md;
}

// The packings the study ran on: how dense and how settled each is (docs/dem.md).
std::string packings_md(std::vector<dem::Packing> packings) {
    std::sort(packings.begin(), packings.end(), [](const auto& a, const auto& b) {
        const auto key = [](const dem::Packing& p) {
            return std::tuple(p.params.width, p.params.thickness, p.params.seed);
        };
        return key(a) < key(b);
    });
    std::string md =
        "| W [m] | T [m] | seed | clumps | e (interior) | ρ (interior) [kg/m³] | "
        "settled | fastest clump at the end [m/s] |\n|---|---|---|---|---|---|---|---|\n";
    for (const dem::Packing& p : packings) {
        const dem::PackingReport& r = p.report;
        md += fmt::format("| {:.1f} | {:.1f} | {} | {} | {:.3f} | {:.0f} | {} | {:.3f} |\n",
                          p.params.width, p.params.thickness, p.params.seed, r.clumps,
                          r.interior.void_ratio, r.interior.dry_density,
                          r.settled_at_rest ? "yes" : "no (max_settle_time)", r.max_speed);
    }
    return md;
}

// The warnings of the runs (the DEM's, e.g. the overlap of the linear contact), per scene.
std::string warnings_md(const studies::SlabStudyResult& study) {
    std::string md;
    for (const studies::SlabSceneResult& r : study.scenes)
        for (const std::string& w : r.dem.warnings)
            md += fmt::format("- {}: {}\n", r.scene.id, w);
    return md.empty() ? "None.\n" : md;
}

std::string seed_table_md(const studies::SlabStudyResult& study) {
    if (!study.has_seed_scatter)
        return "Fewer than two seeds of the central case: no scatter.\n";
    const studies::SlabSeedScatter& s = study.seeds;
    std::string md =
        fmt::format("Central case {} over {} packing seeds ({}); sample standard "
                    "deviation (n − 1), 95 % Student t interval of the mean.\n\n",
                    studies::slab_central_scene().id, s.ids.size(), fmt::join(s.ids, ", "));
    md += "| quantity | mean | sd | sd / mean | 95 % interval of the mean | values |\n"
          "|---|---|---|---|---|---|\n";
    const auto row = [&](const char* name, const studies::SeedStatistics& st, double scale,
                         const char* format) {
        std::vector<std::string> values;
        for (const double v : st.values)
            values.push_back(fmt::format(fmt::runtime(format), v * scale));
        md += fmt::format(
            "| {} | {} | {} | {:.1f} % | [{}, {}] | {} |\n", name,
            fmt::format(fmt::runtime(format), st.mean * scale),
            fmt::format(fmt::runtime(format), st.stddev * scale), 100.0 * st.stddev / st.mean,
            fmt::format(fmt::runtime(format), st.interval_low * scale),
            fmt::format(fmt::runtime(format), st.interval_high * scale), fmt::join(values, ", "));
    };
    row("F_t over static [kN/m]", s.transmitted, 1e-3, "{:.0f}");
    row("F_f [kN/m]", s.impact, 1e-3, "{:.0f}");
    row("F_t / F_f [-]", s.ratio, 1.0, "{:.3f}");
    return md;
}

// --- figures ---------------------------------------------------------------------------

plot::Series series(std::string label, std::vector<double> x, std::vector<double> y,
                    plot::Series::Style style) {
    plot::Series s;
    s.label = std::move(label);
    s.x = std::move(x);
    s.y = std::move(y);
    s.style = style;
    return s;
}

bool is_seed_of_central(const studies::SlabSceneResult& r) {
    const studies::SlabScene c = studies::slab_central_scene();
    return r.scene.shape == c.shape && r.scene.diameter == c.diameter && r.scene.mass == c.mass &&
           r.scene.velocity == c.velocity && r.scene.thickness == c.thickness;
}

// One marker set per block shape, x and y read from each scene; the central case's
// seeds as their own set with the 95 % interval of the mean as a vertical line.
template <class X, class Y>
std::vector<plot::Series> by_shape(const studies::SlabStudyResult& study, X x_of, Y y_of,
                                   bool with_seeds) {
    std::vector<plot::Series> out;
    for (const auto shape : {studies::SlabBlockShape::Flat, studies::SlabBlockShape::Cap}) {
        std::vector<double> x, y;
        for (const studies::SlabSceneResult& r : study.scenes)
            if (r.scene.shape == shape &&
                !(with_seeds && is_seed_of_central(r) && study.has_seed_scatter)) {
                x.push_back(x_of(r));
                y.push_back(y_of(r));
            }
        if (!x.empty())
            out.push_back(
                series(shape == studies::SlabBlockShape::Flat ? "flat block" : "convex block (cap)",
                       x, y, plot::Series::Style::Points));
    }
    if (with_seeds && study.has_seed_scatter) {
        std::vector<double> x, y;
        for (const studies::SlabSceneResult& r : study.scenes)
            if (is_seed_of_central(r))
                x.push_back(x_of(r)), y.push_back(y_of(r));
        out.push_back(series(fmt::format("central case, {} seeds", x.size()), x, y,
                             plot::Series::Style::Points));
        const double xc = x.front();
        out.push_back(series("95 % interval of the seeds' mean", {xc, xc},
                             {study.seeds.ratio.interval_low, study.seeds.ratio.interval_high},
                             plot::Series::Style::Line));
    }
    return out;
}

plot::Panel panel(std::string title, std::string x_label, std::string y_label) {
    plot::Panel p;
    p.title = std::move(title);
    p.x_label = std::move(x_label);
    p.y_label = std::move(y_label);
    return p;
}

plot::Figure one_panel(std::string title, plot::Panel panel) {
    plot::Figure f;
    f.title = std::move(title);
    panel.legend_bottom = true; // the upper right holds data in every figure of the study
    f.panels.push_back(std::move(panel));
    f.panel_height_px = 480;
    return f;
}

plot::Figure ratio_against_pulse(const studies::SlabStudyResult& study) {
    plot::Panel p = panel("F_t over static / F_f against the pulse ratio (2D DEM)",
                          "Π = t_pulse / (2T/Vσ) of the model [-]", "F_t / F_f [-]");
    p.log_x = true;
    p.series = by_shape(
        study, [](const auto& r) { return r.model.pulse_ratio; },
        [](const auto& r) { return r.dem.force_ratio; }, true);
    return one_panel("Transmitted against impact force: the pulse ratio", p);
}

plot::Figure ratio_against_size(const studies::SlabStudyResult& study) {
    plot::Panel p =
        panel("F_t over static / F_f against the block's width over the thickness (2D DEM)",
              "D / T [-]", "F_t / F_f [-]");
    p.series = by_shape(
        study, [](const auto& r) { return r.thickness_ratio; },
        [](const auto& r) { return r.dem.force_ratio; }, true);
    return one_panel("Transmitted against impact force: the block's width", p);
}

plot::Figure times_against_thickness(const studies::SlabStudyResult& study, double wave_speed) {
    plot::Panel p = panel("time of the F_t peak and of the second wave on the block",
                          "cushion thickness T [m]", "time from first contact [ms]");
    std::vector<double> tt, t_ft, ts, t_sw;
    double t_max = 0.0;
    for (const studies::SlabSceneResult& r : study.scenes) {
        tt.push_back(r.scene.thickness);
        t_ft.push_back(u::to_ms(r.dem.time_to_peak_transmitted));
        if (r.dem.second_wave_found) {
            ts.push_back(r.scene.thickness);
            t_sw.push_back(u::to_ms(r.dem.second_wave_time));
        }
        t_max = std::max(t_max, r.scene.thickness);
    }
    p.series.push_back(series("peak of F_t", tt, t_ft, plot::Series::Style::Points));
    if (!ts.empty())
        p.series.push_back(
            series("second wave on the block", ts, t_sw, plot::Series::Style::Points));
    p.series.push_back(series(fmt::format("T / Vσ (Vσ = {:g} m/s)", wave_speed), {0.0, t_max},
                              {0.0, u::to_ms(t_max / wave_speed)}, plot::Series::Style::Dashed));
    p.series.push_back(series("2T / Vσ", {0.0, t_max}, {0.0, u::to_ms(2.0 * t_max / wave_speed)},
                              plot::Series::Style::Dashed));
    return one_panel("When the slab and the block see the wave", p);
}

plot::Figure spread_against_thickness(const studies::SlabStudyResult& study) {
    plot::Panel p =
        panel("half-width of the base strip holding 90 % of F_t over static, at its peak",
              "cushion thickness T [m]", "a90 [m]");
    // One marker set per block width: the strip starts from the block's own half-width.
    std::vector<double> widths;
    for (const studies::SlabSceneResult& r : study.scenes)
        if (std::find(widths.begin(), widths.end(), r.scene.diameter) == widths.end())
            widths.push_back(r.scene.diameter);
    std::sort(widths.begin(), widths.end());
    for (const double D : widths) {
        std::vector<double> x, y;
        for (const studies::SlabSceneResult& r : study.scenes)
            if (r.scene.diameter == D && r.dem.load_spread_found) {
                x.push_back(r.scene.thickness);
                y.push_back(r.dem.load_spread_half_width_90);
            }
        if (!x.empty())
            p.series.push_back(
                series(fmt::format("D = {:g} m", D), x, y, plot::Series::Style::Points));
    }
    return one_panel("How wide the slab load spreads", p);
}

// --- the run ----------------------------------------------------------------------------------

struct Options {
    unsigned jobs = 0;
    std::string cache_dir;
    std::string out = "docs/slab";
    std::string doc;
    bool quick = false;
    bool plan = false;
    std::vector<std::string> only;   ///< scene ids; empty = all
    std::string engine = "embedded"; ///< the DEM engine of the runs: embedded | lammps
    std::string runs; ///< LAMMPS runs folder (src/cli/lammps_runs.hpp); "" = run here
};

// The engine of every scene: empty (the embedded DEM), LAMMPS on one rank per run
// (docs/dem.md "LAMMPS engine": the same scene exported, run and read back), or the
// scene's folder DIR/<id> of a runs folder.
studies::SlabEngines slab_engines(const Options& opt) {
    if (!opt.runs.empty()) {
        const cli::LammpsRuns runs(opt.runs, "bench/slab_study --runs " + opt.runs);
        return [runs](const studies::SlabScene& s) { return runs.engine_named(s.id); };
    }
    if (opt.engine != "lammps")
        return {};
    return [](const studies::SlabScene&) {
        return [](const studies::SceneCase& c, const dem::Packing& packing) {
            return lammps::run_scene_with_lammps(c.scene, c.envelope, packing, c.world);
        };
    };
}

// --runs: exports the scenes not yet in the folder; true once every one has finished.
bool slab_runs_ready(const Options& opt, const std::vector<studies::SlabScene>& scenes,
                     const studies::SlabStudySettings& settings,
                     const studies::PackingSource& packings) {
    if (opt.runs.empty())
        return true;
    std::string flags = opt.quick ? " --quick" : "";
    for (const std::string& id : opt.only)
        flags += " --only " + id;
    const cli::LammpsRuns runs(opt.runs, "bench/slab_study --runs " + opt.runs + flags);
    std::vector<cli::PlannedRun> planned;
    for (const studies::SlabScene& s : scenes)
        planned.push_back({s.id, studies::slab_run_case(s, settings)});
    return runs.export_missing(planned, packings, "the slab study's scenes") == 0;
}

// The scenes of the table, or those named by --only (in the table's order).
std::vector<studies::SlabScene> chosen_scenes(const Options& opt) {
    std::vector<studies::SlabScene> all = studies::slab_study_scenes(opt.quick);
    if (opt.only.empty())
        return all;
    std::vector<studies::SlabScene> chosen;
    for (const std::string& id : opt.only) {
        const auto it =
            std::find_if(all.begin(), all.end(), [&](const auto& s) { return s.id == id; });
        if (it == all.end())
            throw std::runtime_error("--only: no scene \"" + id +
                                     "\" in the table (--plan lists them)");
    }
    for (studies::SlabScene& s : all)
        if (std::find(opt.only.begin(), opt.only.end(), s.id) != opt.only.end())
            chosen.push_back(std::move(s));
    return chosen;
}

void print_plan(const std::vector<studies::SlabScene>& scenes,
                const studies::SlabStudySettings& settings) {
    fmt::print("{:<20} {:<5} {:>4} {:>7} {:>5} {:>4} {:>4} {:>5} {:>8} {:>7} {:>6} {:>6} {:>5} "
               "{:>7}\n",
               "scene", "shape", "D", "M", "v0", "T", "W", "seed", "F_f kN", "tp ms", "Pi", "S/T",
               "D/T", "run ms");
    for (const studies::SlabScene& s : scenes) {
        const studies::SceneCase c = studies::slab_scene_case(s, settings);
        const studies::SlabModelReadout m = studies::slab_model_readout(c, settings);
        fmt::print("{:<20} {:<5} {:>4.1f} {:>7.0f} {:>5.1f} {:>4.1f} {:>4.1f} {:>5} {:>8.0f} "
                   "{:>7.2f} {:>6.3f} {:>6.3f} {:>5.2f} {:>7.1f}\n",
                   s.id, studies::slab_shape_keyword(s.shape), s.diameter, s.mass, s.velocity,
                   s.thickness, c.packing.width, s.seed, u::to_kN(m.peak_force),
                   u::to_ms(m.pulse_duration), m.pulse_ratio, m.penetration / s.thickness,
                   s.diameter / s.thickness, u::to_ms(studies::slab_run_duration(m, settings)));
    }
}

// How long the phases took and where the packings came from (machine-dependent).
struct Timing {
    std::mutex mutex;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    double first_run = -1.0; ///< [s] from the start: the packings are all there
    std::atomic<int> from_cache{0}, generated{0};
    std::vector<dem::Packing> packings; ///< each packing once (the bodies dropped), under mutex
    double since_start() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
};

std::string timing_md(const studies::SlabStudyResult& study, const Options& opt,
                      const Timing& timing, double total) {
    double run_sum = 0.0;
    for (const auto& r : study.scenes)
        run_sum += r.dem.runtime_s;
    std::string md = "# Slab study: timing of the last run (bench/slab_study.cpp)\n\n";
    md += fmt::format("- machine: {}\n- flags: {}\n- threads (-j): {}\n",
                      input::machine_description(), ROCKSHED_BENCH_FLAGS,
                      opt.jobs == 0 ? std::string("all cores") : std::to_string(opt.jobs));
    md += fmt::format("- DEM engine (--engine): {}\n", opt.engine);
    md += fmt::format("- packings: {} from the cache, {} generated; all there after {:.1f} s\n",
                      timing.from_cache.load(), timing.generated.load(), timing.first_run);
    md += fmt::format("- {} DEM runs: {:.1f} s of run time in all (sum over threads); the "
                      "study {:.1f} s in the program (wall clock)\n\n",
                      study.scenes.size(), run_sum, total);
    md += "| scene | simulated [ms] | steps | run time [s] |\n|---|---|---|---|\n";
    for (const auto& r : study.scenes)
        md += fmt::format("| {} | {:.1f} | {} | {:.2f} |\n", r.scene.id, u::to_ms(r.dem.duration),
                          r.dem.steps, r.dem.runtime_s);
    return md;
}

int run(const Options& opt) {
    const std::vector<studies::SlabScene> scenes = chosen_scenes(opt);
    const studies::SlabStudySettings settings;
    if (opt.plan) {
        print_plan(scenes, settings);
        return 0;
    }
    Timing timing;
    const std::string cache =
        opt.cache_dir.empty() ? input::default_dem_cache_dir() : opt.cache_dir;
    const studies::PackingSource packings = [&](const dem::PackingParams& p) {
        files::CachedPacking pk = files::load_or_generate_packing(p, cache);
        ++(pk.from_cache ? timing.from_cache : timing.generated);
        const std::lock_guard<std::mutex> lock(timing.mutex);
        timing.packings.push_back({pk.packing.params, {}, {}, pk.packing.report});
        return std::move(pk.packing);
    };
    const studies::EnsembleProgress progress = [&](std::size_t i, const std::string& stage) {
        if (stage == "run" && timing.first_run < 0.0)
            timing.first_run = timing.since_start();
        fmt::print(stderr, "slab_study: {:6.1f} s [{}/{}] {}: {}\n", timing.since_start(), i + 1,
                   scenes.size(), scenes[i].id, stage);
    };
    if (!slab_runs_ready(opt, scenes, settings, packings))
        return 0; // exported, to be run elsewhere; no results yet
    const studies::SlabStudyResult study = studies::run_slab_study(
        scenes, settings, packings, opt.jobs, progress,
        [&settings](const studies::SceneCase& c, const studies::SlabSceneResult&) {
            return transmitted_force_model_columns(c, settings.density);
        },
        slab_engines(opt));

    const std::string scene_md = scene_table_md(study), seed_md = seed_table_md(study),
                      packing_md = packings_md(timing.packings);
    files::OutputSet outputs; // every file of the study together or none
    outputs.add_folder(opt.out);
    outputs.add(opt.out + "/scenes.csv", scenes_csv(study));
    outputs.add(opt.out + "/waveforms.csv", waveforms_csv(study));
    outputs.add(opt.out + "/tables.md",
                "# Slab study: tables (generated by bench/slab_study.cpp)\n\n## Scenes\n\n" +
                    scene_md + "\n## Scatter over seeds\n\n" + seed_md + "\n## Packings\n\n" +
                    packing_md + "\n## Warnings of the runs\n\n" + warnings_md(study));
    const auto svg = [](const plot::Figure& f) { return plot::render(f, plot::Format::Svg); };
    outputs.add(opt.out + "/ratio_vs_pulse.svg", svg(ratio_against_pulse(study)));
    outputs.add(opt.out + "/ratio_vs_size.svg", svg(ratio_against_size(study)));
    outputs.add(opt.out + "/times_vs_thickness.svg",
                svg(times_against_thickness(study, settings.wave_speed)));
    outputs.add(opt.out + "/spread_vs_thickness.svg", svg(spread_against_thickness(study)));
    if (!opt.doc.empty()) {
        std::string doc = bench::read_text(opt.doc);
        doc = bench::replace_section(std::move(doc), opt.doc, "scenes", scene_md);
        doc = bench::replace_section(std::move(doc), opt.doc, "seeds", seed_md);
        doc = bench::replace_section(std::move(doc), opt.doc, "packings", packing_md);
        outputs.add(opt.doc, doc);
    }
    outputs.add(opt.out + "/timing.md", timing_md(study, opt, timing, timing.since_start()));
    outputs.commit();
    fmt::print(stderr, "slab_study: {} scenes in {:.1f} s; wrote {}/\n", study.scenes.size(),
               timing.since_start(), opt.out);
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"The load on the slab against the cushion's thickness: the 2D DEM study of "
                 "docs/slab-load.md"};
    Options opt;
    app.add_option("-j,--jobs", opt.jobs, "threads for the packings and the runs (0 = all cores)")
        ->check(CLI::NonNegativeNumber);
    app.add_option(
        "--cache-dir", opt.cache_dir,
        "packing cache directory (default: $ROCKSHED_CACHE_DIR, else ~/.cache/rockshed)");
    app.add_option("--out", opt.out, "directory of the results")->capture_default_str();
    app.add_option("--doc", opt.doc,
                   "Markdown file whose generated sections get the tables (docs/slab-load.md)")
        ->check(CLI::ExistingFile);
    app.add_flag("--quick", opt.quick, "four scenes on the 5 m cushions, to try the program");
    app.add_flag("--plan", opt.plan, "print the scene table with the model's Π, run no DEM");
    app.add_option("--only", opt.only, "run only these scenes (ids of --plan, comma-separated)")
        ->delimiter(',');
    app.add_option("--engine", opt.engine,
                   "the DEM engine of the runs: embedded (default) | lammps (LAMMPS from "
                   "$ROCKSHED_LAMMPS or PATH, one rank per run, the runs on -j threads)")
        ->check(CLI::IsMember({"embedded", "lammps"}));
    app.add_option("--runs", opt.runs,
                   "LAMMPS runs folder: import the scenes finished there (DIR/<id>), export the "
                   "missing ones into it to be run elsewhere (implies --engine lammps; "
                   "docs/dem.md \"Runs elsewhere\")");
    CLI11_PARSE(app, argc, argv);
    if (!opt.runs.empty())
        opt.engine = "lammps";
    try {
        return run(opt);
    } catch (const std::exception& e) {
        fmt::print(stderr, "slab_study: error: {}\n", e.what());
        return 1;
    }
}
