// Reports of the DEM runs (issue 5): `dem impact`, `dem calibrate`, `check`. Text and
// Markdown in kN/m and ms, CSV and JSON in SI with unit-suffixed keys; every format
// renders the same rows.
#include "rockshed/io/dem_run.hpp"

#include "report_table.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/io/json_writer.hpp"
#include "rockshed/io/output_file.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace rockshed::io {

namespace {

namespace u = units;
using detail::fixed;

struct Row {
    std::string key;   ///< SI key (JSON, CSV)
    std::string label; ///< human label
    double si = 0.0;
    double eng = 0.0;
    std::string unit; ///< engineering unit
    int decimals = 3;
};

Row force_row(const std::string& key, const std::string& label, double n) {
    return {key, label, n, u::to_kN(n), "kN/m", 1};
}
Row time_row(const std::string& key, const std::string& label, double s) {
    return {key, label, s, u::to_ms(s), "ms", 2};
}
Row plain(const std::string& key, const std::string& label, double v, const std::string& unit,
          int dec) {
    return {key, label, v, v, unit, dec};
}

std::string render(const std::string& title, const std::vector<std::string>& preamble,
                   const std::vector<Row>& rows, const std::vector<std::string>& warnings,
                   const std::vector<std::string>& notes, ReportFormat f,
                   const std::string& version,
                   const std::function<void(JsonWriter&)>& extra_json = {},
                   const std::string& extra_text = "") {
    if (f == ReportFormat::Json) {
        JsonWriter j;
        j.begin_object();
        j.field("rockshed_version", version);
        j.field("title", title);
        for (const Row& r : rows)
            j.field(r.key, r.si);
        if (extra_json)
            extra_json(j);
        j.string_array("choices", preamble);
        j.string_array("warnings", warnings);
        j.string_array("notes", notes);
        j.end_object();
        return j.str();
    }
    detail::ReportTable t;
    if (f == ReportFormat::Csv) {
        t.header = {"key", "value"};
        for (const Row& r : rows)
            t.rows.push_back({r.key, fmt::format("{}", finite_or_throw(r.si, r.key.c_str()))});
        return t.csv();
    }
    t.header = {"quantity", "value", "unit"};
    for (const Row& r : rows)
        t.rows.push_back({r.label, fixed(r.eng, r.decimals, r.key.c_str()), r.unit});
    std::string out;
    const bool md = f == ReportFormat::Markdown;
    out += md ? "# " + title + "\n\n" : title + "\n\n";
    for (const std::string& p : preamble)
        out += (md ? "- " : "  ") + p + "\n";
    out += "\n";
    out += md ? t.markdown() : t.text();
    if (!extra_text.empty())
        out += "\n" + extra_text;
    if (!warnings.empty()) {
        out += md ? "\n## Warnings\n\n" : "\nWarnings\n";
        for (const std::string& w : warnings)
            out += (md ? "- " : "  ! ") + w + "\n";
    }
    if (!notes.empty()) {
        out += md ? "\n## Notes\n\n" : "\nNotes\n";
        for (const std::string& n : notes)
            out += (md ? "- " : "  ") + n + "\n";
    }
    return out;
}

std::vector<std::string> scene_lines(const DemRunCase& c, const dem::SceneInfo& s,
                                     const CachedPacking& pk) {
    std::vector<std::string> l;
    const auto& p = pk.packing.params;
    l.push_back(
        fmt::format("case {}{}", c.model.file, c.model.title.empty() ? "" : " — " + c.model.title));
    l.push_back(fmt::format(
        "2D DEM, per metre of depth; cushion W = {:g} m x T = {:g} m, {} clumps ({} discs), "
        "e = {:.3f}, rho = {:.0f} kg/m3 (interior window); packing {}",
        p.width, p.thickness, s.clumps, s.sand_discs, s.void_ratio, s.density,
        pk.from_cache ? "from the cache " + pk.path
                      : "generated" + (pk.path.empty() ? "" : " and cached in " + pk.path)));
    l.push_back(fmt::format(
        "block of discs: D = {:g} m, height {:g} m, {} surface + {} interior discs, edge rounding "
        "{:g} m, M = {:g} kg/m, I = {:.4g} kg m2 (solid shape {:.4g})",
        s.block_width, s.block.height, s.block.surface_discs, s.block.interior_discs,
        s.block.edge_rounding, s.block.mass, s.block.inertia, s.block.solid_inertia));
    l.push_back(fmt::format("time step {:g} s (stable limit {:.3g} s), {} steps per sample",
                            s.time_step, s.stable_time_step, s.steps_per_sample));
    for (const std::string& ch : c.choices)
        l.push_back(ch);
    return l;
}

} // namespace

std::string dem_waveform_csv(const dem::DemRunResult& r) {
    std::string out =
        "t_s,impact_force_N,impact_force_avg_N,transmitted_force_N,transmitted_force_avg_N,"
        "transmitted_dynamic_avg_N,wall_vertical_force_N,penetration_m,velocity_m_s,cell_mean_"
        "stress_Pa,"
        "max_overlap_ratio\n";
    for (const dem::DemSample& s : r.samples)
        out += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", finite_or_throw(s.time, "t"),
                           finite_or_throw(s.impact_force, "impact force"), s.impact_force_avg,
                           s.transmitted_force, s.transmitted_force_avg, s.transmitted_dynamic_avg,
                           s.wall_vertical_force, finite_or_throw(s.penetration, "penetration"),
                           finite_or_throw(s.velocity, "velocity"), s.cell_mean_stress,
                           s.max_overlap_ratio);
    return out;
}

std::string dem_run_report(const DemRunCase& c, const dem::DemRunResult& r,
                           const CachedPacking& pk, ReportFormat f,
                           const std::string& version) {
    const dem::DemRunSummary& m = r.summary;
    const bool cv = c.scene.mode == dem::LoadingMode::ConstantVelocity;
    std::vector<Row> rows{
        plain("velocity_m_s", cv ? "prescribed velocity" : "impact velocity v0", c.scene.velocity,
              "m/s", 2),
        force_row("peak_impact_force_N", "peak impact force F_f (1 ms moving average)",
                  m.peak_impact_force),
        time_row("time_to_peak_s", "time to peak (from first contact)", m.time_to_peak),
        force_row("peak_transmitted_force_N", "peak transmitted force F_t (static included)",
                  m.peak_transmitted_force),
        force_row("peak_transmitted_dynamic_N", "peak transmitted force over static",
                  m.peak_transmitted_dynamic),
        force_row("static_transmitted_force_N", "static transmitted force (before impact)",
                  m.static_transmitted_force),
        time_row("time_to_peak_transmitted_s", "time to peak transmitted force",
                 m.time_to_peak_transmitted),
        plain("force_ratio", "F_t (over static) / F_f", m.force_ratio, "-", 3),
        plain("max_penetration_m", "max penetration", m.max_penetration, "m", 4),
        time_row("time_of_max_penetration_s", "time of max penetration", m.time_of_max_penetration),
        plain("rebound_velocity_m_s",
              "rebound velocity (largest upward speed after max penetration)", m.rebound_velocity,
              "m/s", 3),
        {"impulse_N_s", "impulse of the impact force", m.impulse, u::to_kNs(m.impulse), "kN s/m",
         3},
        time_row("arrival_time_s", "t_p: first contact to F_t = static + 1 kN/m", m.arrival_time),
        plain("layer_thickness_m", "layer crossed (contact level above the base)",
              m.layer_thickness, "m", 4),
        plain("wave_speed_arrival_m_s", "wave speed, arrival T/t_p (Sect. 2.4)",
              m.wave_speed_arrival, "m/s", 1),
        plain("wave_speed_loading_m_s", "wave speed, loading F/(rho v A') (Sects. 3-4)",
              m.wave_speed_loading, "m/s", 1),
        {"loading_stress_Pa", "loading stress F/A' on the window", m.loading_stress,
         u::to_kPa(m.loading_stress), "kPa", 1},
        plain("observation_velocity_m_s", "velocity at S = observation penetration",
              m.observation_velocity, "m/s", 3),
        {"observation_mean_stress_Pa", "mean principal stress of the cells under the block there",
         m.observation_mean_stress, u::to_kPa(m.observation_mean_stress), "kPa", 1},
        {"observation_impact_stress_Pa", "impact stress F_f / D there", m.observation_impact_stress,
         u::to_kPa(m.observation_impact_stress), "kPa", 1},
        plain("max_overlap_ratio", "largest overlap / smaller radius", m.max_overlap_ratio, "-", 3),
        plain("overlap_warning_steps", "contact-steps past the overlap threshold",
              static_cast<double>(m.overlap_warnings), "-", 0),
        time_row("duration_s", "simulated time", m.duration),
        plain("steps", "time steps", static_cast<double>(m.steps), "-", 0),
        plain("runtime_s", "runtime (wall clock)", m.runtime_s, "s", 2),
    };
    std::vector<std::string> notes = m.notes;
    notes.push_back("peaks are taken from the 1 ms moving average of the 0.5 ms interval means "
                    "(seed paper Sect. 2.3)");
    notes.push_back("stopped at " + m.end_reason);
    notes.push_back(
        "stress: sigma_ij = -(1/V) sum x_i F_j per particle, compression positive; cells of " +
        fmt::format("{:g}", c.scene.cell_size) +
        " m, the uppermost row excluded (seed paper Sect. 2.3)");
    std::vector<std::string> warnings = c.warnings;
    warnings.insert(warnings.end(), m.warnings.begin(), m.warnings.end());
    const std::string title =
        std::string("DEM ") + (cv ? "constant-velocity loading" : "free-fall impact") + " run";
    return render(title, scene_lines(c, r.scene, pk), rows, warnings, notes, f, version,
                  [&](JsonWriter& j) {
                      j.field("mode", cv ? "constant_velocity" : "free_fall");
                      j.field("loading_plateau", m.loading_plateau);
                      j.field("arrival_found", m.arrival_found);
                      j.field("edge_rounding_m", r.scene.block.edge_rounding);
                      j.field("void_ratio", r.scene.void_ratio);
                      j.field("density_kg_m3", r.scene.density);
                      j.field("packing_from_cache", pk.from_cache);
                      j.field("end_reason", m.end_reason);
                  });
}

std::string dem_calibration_report(const DemRunCase& c, const dem::WaveSpeedCalibration& cal,
                                   const std::optional<dem::StiffnessSearch>& search,
                                   ReportFormat f, const std::string& version) {
    const dem::DemRunSummary& ff = cal.free_fall.summary;
    std::vector<Row> rows{
        plain("density_kg_m3", "cushion density rho (DEM, interior window)", cal.density, "kg/m3",
              1),
        plain("wave_speed_arrival_m_s", "Vsigma, arrival T/t_p (free fall)", cal.wave_speed_arrival,
              "m/s", 1),
        time_row("arrival_time_s", "t_p of the free-fall run", ff.arrival_time),
        plain("wave_speed_loading_m_s", "Vsigma, loading: fit sigma = rho Vsigma v",
              cal.wave_speed_loading, "m/s", 1),
        {"fit_slope_Pa_s_m", "fitted slope rho Vsigma (through the origin)", cal.fit.slope_origin,
         cal.fit.slope_origin / 1e3, "kPa s/m", 1},
        {"fit_rms_residual_Pa", "rms residual of the fit", cal.fit.rms_residual_origin,
         u::to_kPa(cal.fit.rms_residual_origin), "kPa", 1},
        {"line_intercept_Pa", "line with intercept: intercept", cal.fit.intercept,
         u::to_kPa(cal.fit.intercept), "kPa", 1},
        plain("line_wave_speed_m_s", "line with intercept: slope / rho",
              cal.fit.slope / cal.density, "m/s", 1),
        plain("line_r_squared", "line with intercept: R^2", cal.fit.r_squared, "-", 4),
        force_row("free_fall_peak_impact_force_N", "free fall: peak impact force",
                  ff.peak_impact_force),
        plain("runtime_s", "runtime of all runs", cal.runtime_s, "s", 1),
    };
    detail::ReportTable pts;
    pts.header = {"v [m/s]",    "sigma = F/A' [kPa]", "F/(rho v A') [m/s]", "residual [kPa]",
                  "plateau",    "window [ms]",        "T/t_p [m/s]",        "max overlap/r",
                  "runtime [s]"};
    for (std::size_t i = 0; i < cal.loading.size(); ++i) {
        const dem::LoadingPoint& p = cal.loading[i];
        pts.rows.push_back(
            {fixed(p.velocity, 2, "v"), fixed(u::to_kPa(p.stress), 1, "stress"),
             fixed(p.wave_speed, 1, "Vs"),
             fixed(u::to_kPa(cal.fit.residuals_origin[i]), 1, "residual"),
             p.plateau ? "yes" : "no (rising part)",
             fmt::format("{:.1f}-{:.1f}", u::to_ms(p.window_start), u::to_ms(p.window_end)),
             fixed(p.wave_speed_arrival, 1, "arrival"), fixed(p.max_overlap_ratio, 2, "overlap"),
             fixed(p.runtime_s, 1, "runtime")});
    }
    detail::ReportTable its;
    if (search) {
        its.header = {"iteration",    "k_n [N/m]", "k_s [N/m]",
                      "Vsigma [m/s]", "error [%]", "runtime [s]"};
        for (std::size_t i = 0; i < search->iterations.size(); ++i) {
            const auto& it = search->iterations[i];
            its.rows.push_back(
                {std::to_string(i + 1), fmt::format("{:.4g}", it.normal_stiffness),
                 fmt::format("{:.4g}", it.shear_stiffness), fixed(it.wave_speed, 1, "Vs"),
                 fixed(100.0 * it.relative_error, 2, "error"), fixed(it.runtime_s, 1, "runtime")});
        }
    }
    const bool md = f == ReportFormat::Markdown;
    std::string extra = (md ? "## Constant-velocity runs (flat punch of the case's width)\n\n"
                            : "Constant-velocity runs (flat punch of the case's width)\n");
    extra += md ? pts.markdown() : pts.text();
    if (search) {
        extra +=
            md ? fmt::format("\n## k_n for the target Vsigma = {:g} m/s ({})\n\n", search->target,
                             search->definition == dem::WaveSpeedDefinition::Arrival ? "arrival"
                                                                                     : "loading")
               : fmt::format("\nk_n for the target Vsigma = {:g} m/s ({} definition; first guess "
                             "Vsigma ~ sqrt(k_n))\n",
                             search->target,
                             search->definition == dem::WaveSpeedDefinition::Arrival ? "arrival"
                                                                                     : "loading");
        extra += md ? its.markdown() : its.text();
        extra += fmt::format("{}{}\n", md ? "\n" : "  ",
                             search->converged
                                 ? fmt::format("converged: k_n = {:.4g} N/m, k_s = {:.4g} N/m",
                                               search->normal_stiffness, search->shear_stiffness)
                                 : "NOT converged within max_iterations");
    }
    std::vector<std::string> pre{fmt::format("case {}", c.model.file)};
    for (const std::string& ch : c.choices)
        pre.push_back(ch);
    std::vector<std::string> notes{
        "arrival: Vsigma = T / t_p, t_p from first contact to the transmitted force 1 kN/m over "
        "static (seed paper Sect. 2.4, Fig. 5)",
        "loading: sigma = F/A' averaged from full engagement (S >= profile height + d_max) to the "
        "return of the wave reflected from the base (2T/Vsigma_loading, iterated), "
        "fitted by sigma = rho Vsigma v through the origin (seed paper Sects. 3-5.1)",
        "the two definitions need not agree (design.md); the model uses Vsigma in sigma = rho "
        "Vsigma v, so the loading "
        "one is the calibration for the model"};
    std::vector<std::string> warnings = cal.warnings;
    return render(
        "DEM calibration of the stress-wave velocity", pre, rows, warnings, notes, f, version,
        [&](JsonWriter& j) {
            j.key("loading_runs").begin_array();
            for (std::size_t i = 0; i < cal.loading.size(); ++i) {
                const auto& p = cal.loading[i];
                j.begin_object();
                j.field("velocity_m_s", p.velocity).field("stress_Pa", p.stress);
                j.field("wave_speed_m_s", p.wave_speed)
                    .field("residual_Pa", cal.fit.residuals_origin[i]);
                j.field("plateau", p.plateau).field("window_start_s", p.window_start);
                j.field("window_end_s", p.window_end)
                    .field("wave_speed_arrival_m_s", p.wave_speed_arrival);
                j.field("max_overlap_ratio", p.max_overlap_ratio).field("runtime_s", p.runtime_s);
                j.end_object();
            }
            j.end_array();
            if (search) {
                j.key("stiffness_search").begin_object();
                j.field("target_wave_speed_m_s", search->target);
                j.field("definition", search->definition == dem::WaveSpeedDefinition::Arrival
                                          ? "arrival"
                                          : "loading");
                j.field("converged", search->converged);
                j.field("normal_stiffness_N_m", search->normal_stiffness);
                j.field("shear_stiffness_N_m", search->shear_stiffness);
                j.key("iterations").begin_array();
                for (const auto& it : search->iterations) {
                    j.begin_object();
                    j.field("normal_stiffness_N_m", it.normal_stiffness);
                    j.field("shear_stiffness_N_m", it.shear_stiffness);
                    j.field("wave_speed_m_s", it.wave_speed);
                    j.field("relative_error", it.relative_error);
                    j.field("runtime_s", it.runtime_s);
                    j.end_object();
                }
                j.end_array();
                j.end_object();
            }
        },
        extra);
}

std::string check_report(const DemRunCase& c, const CheckResult& r, ReportFormat f,
                         const std::string& version) {
    const dem::DemRunSummary& d = r.dem.summary;
    std::vector<Row> rows{
        force_row("dem_peak_impact_force_N", "DEM: peak impact force (1 ms moving average)",
                  d.peak_impact_force),
        time_row("dem_time_to_peak_s", "DEM: time to peak", d.time_to_peak),
        plain("dem_max_penetration_m", "DEM: max penetration", d.max_penetration, "m", 4),
        time_row("dem_first_wave_end_s", "DEM: end of the first wave", r.first_wave_end),
        plain("dem_free_fall_runtime_s", "DEM: runtime of the free-fall run", d.runtime_s, "s", 2),
        plain("dem_runtime_s", "DEM: runtime of all runs (free fall + loading runs)",
              r.calibration.runtime_s, "s", 2),
        plain("wave_speed_arrival_m_s", "Vsigma arrival (DEM free fall)", d.wave_speed_arrival,
              "m/s", 1),
        plain("wave_speed_loading_m_s", "Vsigma loading (DEM, fit over the loading velocities)",
              r.calibration.wave_speed_loading, "m/s", 1),
        plain("density_kg_m3", "rho (DEM cushion)", r.model.density, "kg/m3", 1),
    };
    detail::ReportTable t;
    t.header = {"model with Vsigma",
                "Vsigma [m/s]",
                "peak [kN/m]",
                "peak error [%]",
                "time-to-peak error [ms]",
                "first-wave L2 error [%]",
                "penetration error [%]",
                "runtime [ms]"};
    for (const CheckRun& run : r.runs)
        t.rows.push_back({run.name, fixed(run.wave_speed, 1, "Vs"),
                          fixed(u::to_kN(run.model.summary.peak_force), 1, "peak"),
                          fixed(100.0 * run.peak_force_error, 1, "peak error"),
                          fixed(u::to_ms(run.time_to_peak_error), 2, "t error"),
                          fixed(100.0 * run.first_wave_l2_error, 1, "L2"),
                          fixed(100.0 * run.penetration_error, 1, "S error"),
                          fixed(u::to_ms(run.runtime_s), 2, "runtime")});
    const bool md = f == ReportFormat::Markdown;
    std::string extra = md ? "## Analytical model against the DEM\n\n" + t.markdown()
                           : "Analytical model against the DEM\n" + t.text();
    const CheckRun& best = r.runs[r.best];
    extra +=
        fmt::format("{}the DEM's first wave is reproduced best by Vsigma = {:.1f} m/s ({}): "
                    "first-wave L2 error {:.1f} %\n",
                    md ? "\n" : "  ", best.wave_speed, best.name, 100.0 * best.first_wave_l2_error);
    // Of the two DEM definitions, which one reproduces the DEM (design.md)?
    const CheckRun* arrival = nullptr;
    const CheckRun* loading = nullptr;
    for (const CheckRun& run : r.runs) {
        if (run.name.rfind("arrival", 0) == 0)
            arrival = &run;
        if (run.name.rfind("loading (DEM, fit", 0) == 0)
            loading = &run;
    }
    if (arrival && loading) {
        const CheckRun* w =
            loading->first_wave_l2_error <= arrival->first_wave_l2_error ? loading : arrival;
        extra += fmt::format("{}of the two DEM definitions, the {} one reproduces the DEM better: "
                             "L2 {:.1f} % against {:.1f} %\n",
                             md ? "\n" : "  ", w == loading ? "loading" : "arrival",
                             100.0 * w->first_wave_l2_error,
                             100.0 * (w == loading ? arrival : loading)->first_wave_l2_error);
    }
    std::vector<std::string> pre{fmt::format("case {}", c.model.file)};
    for (const std::string& ch : c.choices)
        pre.push_back(ch);
    std::vector<std::string> notes{
        "errors are (model - DEM) / DEM; L2 over the DEM's first wave (to the trough before the "
        "second wave, the "
        "wave reflected from the base; else until the 1 ms average falls to 1 % of the peak), on "
        "the DEM's 0.5 ms samples; the model has no reflected wave (design.md)",
        "the model uses the DEM cushion's density and the DEM block's edge rounding; penetration "
        "error: the model's S at "
        "the end of its first wave against the DEM's largest S",
        "peaks: the DEM's from the 1 ms moving average of 0.5 ms interval means (seed paper Sect. "
        "2.3)"};
    std::vector<std::string> warnings = c.warnings;
    warnings.insert(warnings.end(), d.warnings.begin(), d.warnings.end());
    for (const std::string& w : r.calibration.warnings)
        warnings.push_back("loading runs: " + w);
    return render(
        "Analytical model vs DEM on the same scene", pre, rows, warnings, notes, f, version,
        [&](JsonWriter& j) {
            j.key("models").begin_array();
            for (const CheckRun& run : r.runs) {
                j.begin_object();
                j.field("name", run.name).field("wave_speed_m_s", run.wave_speed);
                j.field("peak_force_N", run.model.summary.peak_force);
                j.field("peak_force_error", run.peak_force_error);
                j.field("time_to_peak_error_s", run.time_to_peak_error);
                j.field("first_wave_l2_error", run.first_wave_l2_error);
                j.field("penetration_error", run.penetration_error);
                j.field("runtime_s", run.runtime_s);
                j.end_object();
            }
            j.end_array();
            j.field("best", r.runs[r.best].name);
        },
        extra);
}

} // namespace rockshed::io
