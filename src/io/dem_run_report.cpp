// The DEM runs (`dem impact`, `dem calibrate`, `check`) mapped to report documents.
#include "rockshed/io/dem_run_report.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/io/dem_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rockshed::io {

namespace {

using studies::check_run_name;
using studies::CheckResult;
using studies::CheckRun;
using studies::CheckRunKind;
namespace u = units;
namespace show = report::show;
using report::Cell;
using report::quantity;
using report::text_column;

// The quantities of one DEM run, as label, SI key and display unit (2D: per metre).
class Quantities {
  public:
    explicit Quantities(std::string caption) : record_{std::move(caption), {}, show::all} {}
    Quantities& force(const char* key, const std::string& label, double n) {
        return add(quantity(label, "kN/m", key, 1, u::to_kN), n);
    }
    Quantities& time(const char* key, const std::string& label, double s) {
        return add(quantity(label, "ms", key, 2, u::to_ms), s);
    }
    Quantities& stress(const char* key, const std::string& label, double pa) {
        return add(quantity(label, "kPa", key, 1, u::to_kPa), pa);
    }
    Quantities& plain(const char* key, const std::string& label, double v, const char* unit,
                      int decimals) {
        return add(quantity(label, unit, key, decimals), v);
    }
    Quantities& add(report::Column c, double si) {
        record_.add(std::move(c), Cell::number(si));
        return *this;
    }
    report::Record record() const { return record_; }

  private:
    report::Record record_;
};

std::string ms_text(double seconds) {
    return format_significant(u::to_ms(seconds));
}

// "static + 1 kN/m": the transmitted force that marks the wave's arrival.
std::string arrival_level(const dem::SceneParams& s) {
    return fmt::format("static + {} kN/m", format_significant(u::to_kN(s.arrival_threshold)));
}

std::string definition_keyword(dem::WaveSpeedDefinition d) {
    return d == dem::WaveSpeedDefinition::Arrival ? "arrival" : "loading";
}

report::Record version_and_title(const std::string& version, const std::string& title) {
    report::Record r{"", {}, show::json};
    r.add(text_column("", "rockshed_version"), Cell::text(version))
        .add(text_column("", "title"), Cell::text(title));
    return r;
}

// The common frame of the DEM reports: title, version, the run's results first.
report::Document frame(const std::string& title, const std::string& version,
                       report::Record results) {
    report::Document doc;
    doc.title = title;
    doc.meta = {"rockshed " + version};
    doc.csv_fields = report::CsvFields::KeyValueRows;
    doc.add(version_and_title(version, title));
    doc.add(std::move(results));
    return doc;
}

void add_lists(report::Document& doc, std::vector<std::string> choices,
               std::vector<std::string> warnings, std::vector<std::string> notes) {
    doc.add(report::List{"choices", "Scene and choices", std::move(choices), show::all});
    doc.add(report::warnings_list(std::move(warnings)));
    doc.add(report::notes_list(std::move(notes)));
}

// What the run derived rather than took from the case (docs/dem.md "Time step"): the
// stability limit and the dashpots of the lightest pair of bodies, where a
// constant-velocity run stops, and the cushion's size. `s` is the run's scene (the
// free-fall run of a check or a calibration).
report::Record derived_values(const DemRunCase& c, const dem::SceneInfo& s) {
    const dem::DerivedParameters& d = s.derived;
    auto significant = [](std::string label, const char* unit, const char* key) {
        report::Column col = quantity(std::move(label), unit, key, 0);
        col.precision = Precision::significant(4);
        return col;
    };
    report::Record r{"Derived values", {}, show::all};
    r.add(significant("critical time step of the lightest pair", "s", "critical_time_step_s"),
          Cell::number(d.critical_time_step))
        .add(significant("allowed time step (safety x critical)", "s", "stable_time_step_s"),
             Cell::number(s.stable_time_step))
        .add(significant("lightest free body", "kg", "lightest_body_mass_kg"),
             Cell::number(d.lightest_body_mass))
        .add(significant("normal dashpot c_n of the lightest pair", "N s/m",
                         "normal_dashpot_N_s_m"),
             Cell::number(d.normal_dashpot))
        .add(significant("shear dashpot c_s of the lightest pair", "N s/m", "shear_dashpot_N_s_m"),
             Cell::number(d.shear_dashpot));
    if (d.end_penetration > 0.0)
        r.add(quantity("end penetration of the constant-velocity run", "m", "end_penetration_m", 4),
              Cell::number(d.end_penetration))
            .add(text_column("end penetration automatic", "end_penetration_automatic"),
                 Cell::flag(d.end_penetration_automatic));
    r.add(quantity("cushion width W", "m", "cushion_width_m", 2), Cell::number(s.cushion_width))
        .add(text_column("cushion width derived from D", "cushion_width_derived"),
             Cell::flag(c.dem.width_derived))
        .add(quantity("cushion thickness T", "m", "cushion_thickness_m", 3),
             Cell::number(s.cushion_thickness))
        .add(text_column("cushion thickness from [cushion]", "cushion_thickness_from_cushion"),
             Cell::flag(c.dem.thickness_from_cushion));
    return r;
}

std::vector<std::string> case_and_choices(const DemRunCase& c) {
    std::vector<std::string> l{fmt::format("case {}", c.model.file)};
    l.insert(l.end(), c.choices.begin(), c.choices.end());
    return l;
}

std::vector<std::string> scene_lines(const DemRunCase& c, const dem::SceneInfo& s,
                                     const CachedPacking& pk) {
    const auto& p = pk.packing.params;
    auto g = [](double x) { return format_significant(x); };
    std::vector<std::string> l;
    l.push_back(
        fmt::format("case {}{}", c.model.file, c.model.title.empty() ? "" : " — " + c.model.title));
    l.push_back(fmt::format(
        "2D DEM, per metre of depth; cushion W = {} m x T = {} m, {} clumps ({} discs), "
        "e = {}, rho = {} kg/m3 (interior window); packing {}",
        g(p.width), g(p.thickness), s.clumps, s.sand_discs,
        format_number(s.void_ratio, 3, "void ratio"), format_number(s.density, 0, "density"),
        pk.from_cache ? "from the cache " + pk.path
                      : "generated" + (pk.path.empty() ? "" : " and cached in " + pk.path)));
    l.push_back(fmt::format(
        "block of discs: D = {} m, height {} m, {} surface + {} interior discs, edge rounding "
        "{} m, M = {} kg/m, I = {} kg m2 (solid shape {})",
        g(s.block_width), g(s.block.height), s.block.surface_discs, s.block.interior_discs,
        g(s.block.edge_rounding), g(s.block.mass), format_significant(s.block.inertia, 4),
        format_significant(s.block.solid_inertia, 4)));
    l.push_back(fmt::format("time step {} s (stable limit {} s), {} steps per sample",
                            g(s.time_step), format_significant(s.stable_time_step, 3),
                            s.steps_per_sample));
    l.insert(l.end(), c.choices.begin(), c.choices.end());
    return l;
}

report::Record dem_run_results(const DemRunCase& c, const dem::DemRunResult& r) {
    const dem::DemRunSummary& m = r.summary;
    const dem::SceneParams& sc = c.scene;
    const bool cv = sc.mode == dem::LoadingMode::ConstantVelocity;
    Quantities q("Results");
    q.plain("velocity_m_s", cv ? "prescribed velocity" : "impact velocity v0", sc.velocity, "m/s",
            2)
        .force("peak_impact_force_N", "peak impact force F_f (" + dem_smoothing(sc) + ")",
               m.peak_impact_force)
        .time("time_to_peak_s", "time to peak (from first contact)", m.time_to_peak)
        .force("peak_transmitted_force_N", "peak transmitted force F_t (static included)",
               m.peak_transmitted_force)
        .force("peak_transmitted_dynamic_N", "peak transmitted force over static",
               m.peak_transmitted_dynamic)
        .force("static_transmitted_force_N", "static transmitted force (before impact)",
               m.static_transmitted_force)
        .time("time_to_peak_transmitted_s", "time to peak transmitted force",
              m.time_to_peak_transmitted)
        .plain("force_ratio", "F_t (over static) / F_f", m.force_ratio, "", 3)
        .plain("max_penetration_m", "max penetration", m.max_penetration, "m", 4)
        .time("time_of_max_penetration_s", "time of max penetration", m.time_of_max_penetration)
        .plain("rebound_velocity_m_s",
               "rebound velocity (largest upward speed after max penetration)", m.rebound_velocity,
               "m/s", 3)
        .add(quantity("impulse of the impact force", "kN s/m", "impulse_N_s", 3, u::to_kNs),
             m.impulse)
        .time("arrival_time_s", "t_p: first contact to F_t = " + arrival_level(sc), m.arrival_time)
        .plain("layer_thickness_m", "layer crossed (contact level above the base)",
               m.layer_thickness, "m", 4)
        .plain("wave_speed_arrival_m_s", "wave speed, arrival T/t_p (Sect. 2.4)",
               m.wave_speed_arrival, "m/s", 1)
        .plain("wave_speed_loading_m_s", "wave speed, loading F/(rho v A') (Sects. 3-4)",
               m.wave_speed_loading, "m/s", 1)
        .stress("loading_stress_Pa", "loading stress F/A' on the window", m.loading_stress)
        .plain("observation_velocity_m_s", "velocity at S = observation penetration",
               m.observation_velocity, "m/s", 3)
        .stress("observation_mean_stress_Pa",
                "mean principal stress of the cells under the block there",
                m.observation_mean_stress)
        .stress("observation_impact_stress_Pa", "impact stress F_f / D there",
                m.observation_impact_stress)
        .plain("max_overlap_ratio", "largest overlap / smaller radius", m.max_overlap_ratio, "", 3)
        .plain("overlap_warning_steps", "contact-steps past the overlap threshold",
               static_cast<double>(m.overlap_warnings), "", 0)
        .time("duration_s", "simulated time", m.duration)
        .plain("steps", "time steps", static_cast<double>(m.steps), "", 0)
        .plain("runtime_s", "runtime (wall clock)", m.runtime_s, "s", 2);
    return q.record();
}

// The load on the slab: the second wave on the block and the spread of the transmitted
// force along the base at its peak (docs/dem.md "Base force and its spread"). A value
// that was not found is null in JSON and "–" in text, never a 0.
report::Record base_force_results(const dem::DemRunSummary& m) {
    const auto found = [](bool ok, double si) { return ok ? Cell::number(si) : Cell(); };
    const auto or_null = [](report::Column c) {
        c.null_if_absent = true;
        return c;
    };
    report::Record r{"Base force and its spread", {}, show::all};
    r.add(text_column("second wave on the block (a rise after the first trough)",
                      "second_wave_found"),
          Cell::flag(m.second_wave_found))
        .add(or_null(quantity("time of the second impact-force peak", "ms", "second_wave_time_s", 2,
                              u::to_ms)),
             found(m.second_wave_found, m.second_wave_time))
        .add(or_null(quantity("second impact-force peak", "kN/m", "second_wave_peak_force_N", 1,
                              u::to_kN)),
             found(m.second_wave_found, m.second_wave_peak_force))
        .add(quantity("impact point x (block centre at first contact)", "m", "impact_point_x_m", 3),
             Cell::number(m.impact_point_x))
        .add(or_null(quantity("half-width around it holding 50 % of F_t over static at its peak",
                              "m", "load_spread_half_width_50_m", 3)),
             found(m.load_spread_found, m.load_spread_half_width_50))
        .add(or_null(quantity("half-width around it holding 90 % of F_t over static at its peak",
                              "m", "load_spread_half_width_m", 3)),
             found(m.load_spread_found, m.load_spread_half_width_90))
        .add(quantity("peak line pressure on the base at the peak of F_t (static included)", "kPa",
                      "peak_line_pressure_Pa", 1, u::to_kPa),
             Cell::number(m.peak_line_pressure))
        .add(quantity("peak line pressure on the base over static", "kPa",
                      "peak_line_pressure_dynamic_Pa", 1, u::to_kPa),
             Cell::number(m.peak_line_pressure_dynamic))
        .add(quantity("bins of the base force along x", "m", "base_profile_bin_width_m", 3),
             Cell::number(m.base_bin_width));
    return r;
}

report::Table loading_runs_table(const dem::WaveSpeedCalibration& cal) {
    report::Table t{"loading_runs",
                    "Constant-velocity runs (flat punch of the case's width)",
                    {quantity("v", "m/s", "velocity_m_s", 2),
                     quantity("sigma = F/A'", "kPa", "stress_Pa", 1, u::to_kPa),
                     quantity("F/(rho v A')", "m/s", "wave_speed_m_s", 1),
                     quantity("residual", "kPa", "residual_Pa", 1, u::to_kPa),
                     text_column("plateau (else the rising part)", "plateau"),
                     quantity("window from", "ms", "window_start_s", 1, u::to_ms),
                     quantity("window to", "ms", "window_end_s", 1, u::to_ms),
                     quantity("T/t_p", "m/s", "wave_speed_arrival_m_s", 1),
                     quantity("max overlap/r", "", "max_overlap_ratio", 2),
                     quantity("runtime", "s", "runtime_s", 1)}};
    for (std::size_t i = 0; i < cal.loading.size(); ++i) {
        const dem::LoadingPoint& p = cal.loading[i];
        t.add_row({Cell::number(p.velocity), Cell::number(p.stress), Cell::number(p.wave_speed),
                   Cell::number(cal.fit.residuals_origin[i]), Cell::flag(p.plateau),
                   Cell::number(p.window_start), Cell::number(p.window_end),
                   Cell::number(p.wave_speed_arrival), Cell::number(p.max_overlap_ratio),
                   Cell::number(p.runtime_s)});
    }
    return t;
}

report::Object stiffness_search(const dem::StiffnessSearch& s) {
    const std::string definition = definition_keyword(s.definition);
    report::Column kn = quantity("k_n", "N/m", "normal_stiffness_N_m", 0);
    kn.precision = Precision::significant(4);
    report::Column ks = kn;
    ks.label = "k_s", ks.key = "shear_stiffness_N_m";
    report::Record settings{"", {}, show::all};
    settings
        .add(quantity("target Vsigma", "m/s", "target_wave_speed_m_s", 1), Cell::number(s.target))
        .add(text_column("definition", "definition"), Cell::text(definition))
        .add(text_column("converged", "converged"), Cell::flag(s.converged))
        .add(kn, Cell::number(s.normal_stiffness))
        .add(ks, Cell::number(s.shear_stiffness));
    report::Table its{"iterations",
                      "",
                      {text_column("iteration", "", show::human), kn, ks,
                       quantity("Vsigma", "m/s", "wave_speed_m_s", 1),
                       quantity("error", "%", "relative_error", 2, report::percent),
                       quantity("runtime", "s", "runtime_s", 1)}};
    for (std::size_t i = 0; i < s.iterations.size(); ++i) {
        const auto& it = s.iterations[i];
        its.add_row({Cell::integer(static_cast<long long>(i + 1)),
                     Cell::number(it.normal_stiffness), Cell::number(it.shear_stiffness),
                     Cell::number(it.wave_speed), Cell::number(it.relative_error),
                     Cell::number(it.runtime_s)});
    }
    const std::string outcome = s.converged ? fmt::format("converged: k_n = {} N/m, k_s = {} N/m",
                                                          format_significant(s.normal_stiffness, 4),
                                                          format_significant(s.shear_stiffness, 4))
                                            : "NOT converged within max_iterations";
    return {
        "stiffness_search",
        fmt::format(
            "k_n for the target Vsigma = {} m/s ({} definition; first guess Vsigma ~ sqrt(k_n))",
            format_significant(s.target), definition),
        {settings, its, report::Paragraph{outcome}},
        show::all};
}

report::Table models_table(const CheckResult& r) {
    report::Table t{
        "models",
        "Analytical model against the DEM",
        {text_column("model with Vsigma", "name"), quantity("Vsigma", "m/s", "wave_speed_m_s", 1),
         quantity("peak", "kN/m", "peak_force_N", 1, u::to_kN),
         quantity("peak error", "%", "peak_force_error", 1, report::percent),
         quantity("time-to-peak error", "ms", "time_to_peak_error_s", 2, u::to_ms),
         quantity("first-wave L2 error", "%", "first_wave_l2_error", 1, report::percent),
         quantity("penetration error", "%", "penetration_error", 1, report::percent),
         quantity("runtime", "ms", "runtime_s", 2, u::to_ms)}};
    for (const CheckRun& run : r.runs)
        t.add_row({Cell::text(std::string(check_run_name(run.kind))), Cell::number(run.wave_speed),
                   Cell::number(run.model.summary.peak_force), Cell::number(run.peak_force_error),
                   Cell::number(run.time_to_peak_error), Cell::number(run.first_wave_l2_error),
                   Cell::number(run.penetration_error), Cell::number(run.runtime_s)});
    return t;
}

std::string l2_percent(const CheckRun& run) {
    return format_number(100.0 * run.first_wave_l2_error, 1, "first-wave L2 error");
}

// Which DEM definition of Vσ reproduces the DEM's force (docs/validation.md, "Stress-wave
// velocity: the two definitions do not agree").
std::vector<std::string> check_findings(const CheckResult& r) {
    const CheckRun& best = r.runs.at(r.best);
    std::vector<std::string> out{fmt::format(
        "the DEM's first wave is reproduced best by Vsigma = {} m/s ({}): first-wave L2 error {} %",
        format_number(best.wave_speed, 1, "Vsigma"), check_run_name(best.kind), l2_percent(best))};
    const CheckRun* arrival = r.run(CheckRunKind::Arrival);
    const CheckRun* loading = r.run(CheckRunKind::LoadingFit);
    if (arrival && loading) {
        const bool loading_wins = loading->first_wave_l2_error <= arrival->first_wave_l2_error;
        out.push_back(fmt::format("of the two DEM definitions, the {} one reproduces the DEM "
                                  "better: L2 {} % against {} %",
                                  loading_wins ? "loading" : "arrival",
                                  l2_percent(loading_wins ? *loading : *arrival),
                                  l2_percent(loading_wins ? *arrival : *loading)));
    }
    return out;
}

} // namespace

std::string dem_smoothing(const dem::SceneParams& s) {
    if (s.average_window > 0.0)
        return ms_text(s.average_window) + " ms moving average";
    return ms_text(s.output_interval) + " ms interval means";
}

std::string dem_smoothing_sentence(const dem::SceneParams& s) {
    if (s.average_window > 0.0)
        return fmt::format("the {} ms moving average of the {} ms interval means",
                           ms_text(s.average_window), ms_text(s.output_interval));
    return fmt::format("the {} ms interval means (no moving average)", ms_text(s.output_interval));
}

std::string dem_waveform_csv(const dem::DemRunResult& r) {
    std::string out =
        "t_s,impact_force_N,impact_force_avg_N,transmitted_force_N,transmitted_force_avg_N,"
        "transmitted_dynamic_avg_N,wall_vertical_force_N,penetration_m,velocity_m_s,"
        "cell_mean_stress_Pa,max_overlap_ratio\n";
    for (const dem::DemSample& s : r.samples)
        out += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", format_exact(s.time, "t"),
                           format_exact(s.impact_force, "impact force"),
                           format_exact(s.impact_force_avg, "impact force average"),
                           format_exact(s.transmitted_force, "transmitted force"),
                           format_exact(s.transmitted_force_avg, "transmitted force average"),
                           format_exact(s.transmitted_dynamic_avg, "transmitted force over static"),
                           format_exact(s.wall_vertical_force, "wall force"),
                           format_exact(s.penetration, "penetration"),
                           format_exact(s.velocity, "velocity"),
                           format_exact(s.cell_mean_stress, "cell mean stress"),
                           format_exact(s.max_overlap_ratio, "overlap ratio"));
    return out;
}

std::vector<double> default_base_profile_times(const dem::DemRunResult& r) {
    std::vector<double> times{r.summary.time_to_peak_transmitted};
    const double end = r.samples.empty() ? 0.0 : r.samples.back().time;
    for (int k = 0; k * base_profile_step <= end + 1e-12; ++k)
        times.push_back(k * base_profile_step);
    return times;
}

std::string dem_base_profile_csv(const dem::DemRunResult& r, const std::vector<double>& times) {
    if (r.samples.empty())
        throw std::runtime_error("base profile: the run has no samples");
    const double last = r.samples.back().time;
    std::vector<std::size_t> picked;
    for (double t : times) {
        if (!(std::isfinite(t) && t >= 0.0 && t <= last + 1e-12))
            throw std::invalid_argument(fmt::format(
                "base profile time {} ms is outside the run: times from the first contact in "
                "[0, {}] ms",
                format_significant(u::to_ms(t)), format_significant(u::to_ms(last))));
        picked.push_back(dem::nearest_sample(r.samples, t));
    }
    std::sort(picked.begin(), picked.end());
    picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
    std::string out = "t_s,x_m,p_Pa,p_dynamic_Pa\n";
    for (std::size_t j : picked) {
        const dem::BaseProfile p = dem::base_profile_at(r.base_force, r.samples, j);
        for (std::size_t i = 0; i < p.total.pressure.size(); ++i)
            out += fmt::format("{},{},{},{}\n", format_exact(p.time, "t"),
                               format_exact(p.total.bin_centre(i), "x"),
                               format_exact(p.total.pressure[i], "line pressure"),
                               format_exact(p.dynamic.pressure[i], "line pressure over static"));
    }
    return out;
}

report::Document dem_run_document(const DemRunCase& c, const dem::DemRunResult& r,
                                  const CachedPacking& pk, const std::string& version) {
    const dem::DemRunSummary& m = r.summary;
    const bool cv = c.scene.mode == dem::LoadingMode::ConstantVelocity;
    report::Document doc = frame(
        std::string("DEM ") + (cv ? "constant-velocity loading" : "free-fall impact") + " run",
        version, dem_run_results(c, r));
    doc.add(base_force_results(m));
    report::Record extra{"", {}, show::json};
    extra.add(text_column("", "mode"), Cell::text(cv ? "constant_velocity" : "free_fall"))
        .add(text_column("", "loading_plateau"), Cell::flag(m.loading_plateau))
        .add(text_column("", "arrival_found"), Cell::flag(m.arrival_found))
        .add(quantity("", "m", "edge_rounding_m", 3), Cell::number(r.scene.block.edge_rounding))
        .add(quantity("", "", "void_ratio", 3), Cell::number(r.scene.void_ratio))
        .add(quantity("", "kg/m3", "density_kg_m3", 0), Cell::number(r.scene.density))
        .add(text_column("", "packing_from_cache"), Cell::flag(pk.from_cache))
        .add(text_column("", "end_reason"), Cell::text(m.end_reason));
    doc.add(extra);
    doc.add(derived_values(c, r.scene));
    std::vector<std::string> notes = m.notes;
    notes.push_back("peaks are taken from " + dem_smoothing_sentence(c.scene) +
                    " (seed paper Sect. 2.3)");
    notes.push_back("stopped at " + m.end_reason);
    notes.push_back(
        "stress: sigma_ij = -(1/V) sum x_i F_j per particle, compression positive; cells of " +
        format_significant(c.scene.cell_size) +
        " m, the uppermost row excluded (seed paper Sect. 2.3)");
    std::vector<std::string> warnings = c.warnings;
    warnings.insert(warnings.end(), m.warnings.begin(), m.warnings.end());
    add_lists(doc, scene_lines(c, r.scene, pk), std::move(warnings), std::move(notes));
    return doc;
}

std::string dem_run_report(const DemRunCase& c, const dem::DemRunResult& r, const CachedPacking& pk,
                           ReportFormat format, const std::string& version) {
    return report::render(dem_run_document(c, r, pk, version), format);
}

report::Document dem_calibration_document(const DemRunCase& c, const dem::WaveSpeedCalibration& cal,
                                          const std::optional<dem::StiffnessSearch>& search,
                                          const std::string& version) {
    const dem::DemRunSummary& ff = cal.free_fall.summary;
    Quantities q("Results");
    q.plain("density_kg_m3", "cushion density rho (DEM, interior window)", cal.density, "kg/m3", 1)
        .plain("wave_speed_arrival_m_s", "Vsigma, arrival T/t_p (free fall)",
               cal.wave_speed_arrival, "m/s", 1)
        .time("arrival_time_s", "t_p of the free-fall run", ff.arrival_time)
        .plain("wave_speed_loading_m_s", "Vsigma, loading: fit sigma = rho Vsigma v",
               cal.wave_speed_loading, "m/s", 1)
        .add(quantity("fitted slope rho Vsigma (through the origin)", "kPa s/m", "fit_slope_Pa_s_m",
                      1, u::to_kPa),
             cal.fit.slope_origin)
        .stress("fit_rms_residual_Pa", "rms residual of the fit", cal.fit.rms_residual_origin)
        .stress("line_intercept_Pa", "line with intercept: intercept", cal.fit.intercept)
        .plain("line_wave_speed_m_s", "line with intercept: slope / rho",
               cal.fit.slope / cal.density, "m/s", 1)
        .plain("line_r_squared", "line with intercept: R^2", cal.fit.r_squared, "", 4)
        .force("free_fall_peak_impact_force_N", "free fall: peak impact force",
               ff.peak_impact_force)
        .plain("runtime_s", "runtime of all runs", cal.runtime_s, "s", 1);
    report::Document doc =
        frame("DEM calibration of the stress-wave velocity", version, q.record());
    doc.add(derived_values(c, cal.free_fall.scene));
    doc.add(loading_runs_table(cal));
    if (search)
        doc.add(stiffness_search(*search));
    std::vector<std::string> notes{
        fmt::format(
            "arrival: Vsigma = T / t_p, t_p from first contact to the transmitted force {} kN/m "
            "over static (seed paper Sect. 2.4, Fig. 5)",
            format_significant(u::to_kN(c.scene.arrival_threshold))),
        "loading: sigma = F/A' averaged from full engagement (S >= profile height + d_max) to the "
        "return of the "
        "wave reflected from the base (2T/Vsigma_loading, iterated), fitted by sigma = rho Vsigma "
        "v through the "
        "origin (seed paper Sects. 3-5.1)",
        "the two definitions need not agree (docs/validation.md); the model uses Vsigma in sigma = "
        "rho Vsigma v, "
        "so the loading one is the calibration for the model"};
    add_lists(doc, case_and_choices(c), cal.warnings, std::move(notes));
    return doc;
}

std::string dem_calibration_report(const DemRunCase& c, const dem::WaveSpeedCalibration& cal,
                                   const std::optional<dem::StiffnessSearch>& search,
                                   ReportFormat format, const std::string& version) {
    return report::render(dem_calibration_document(c, cal, search, version), format);
}

report::Document check_document(const DemRunCase& c, const studies::CheckResult& r,
                                const std::string& version) {
    const dem::DemRunSummary& d = r.dem.summary;
    Quantities q("DEM and the Vsigma it gives");
    q.force("dem_peak_impact_force_N", "DEM: peak impact force (" + dem_smoothing(c.scene) + ")",
            d.peak_impact_force)
        .time("dem_time_to_peak_s", "DEM: time to peak", d.time_to_peak)
        .plain("dem_max_penetration_m", "DEM: max penetration", d.max_penetration, "m", 4)
        .time("dem_first_wave_end_s", "DEM: end of the first wave", r.first_wave_end)
        .plain("dem_free_fall_runtime_s", "DEM: runtime of the free-fall run", d.runtime_s, "s", 2)
        .plain("dem_runtime_s", "DEM: runtime of all runs (free fall + loading runs)",
               r.calibration.runtime_s, "s", 2)
        .plain("wave_speed_arrival_m_s", "Vsigma arrival (DEM free fall)", d.wave_speed_arrival,
               "m/s", 1)
        .plain("wave_speed_loading_m_s", "Vsigma loading (DEM, fit over the loading velocities)",
               r.calibration.wave_speed_loading, "m/s", 1)
        .plain("density_kg_m3", "rho (DEM cushion)", r.model.density, "kg/m3", 1);
    report::Document doc = frame("Analytical model vs DEM on the same scene", version, q.record());
    doc.add(derived_values(c, r.dem.scene));
    doc.add(models_table(r));
    doc.add(report::Record{"",
                           {{text_column("", "best"),
                             Cell::text(std::string(check_run_name(r.runs.at(r.best).kind)))}},
                           show::json});
    for (const std::string& finding : check_findings(r))
        doc.add(report::Paragraph{finding});
    const std::string samples = format_significant(u::to_ms(c.scene.output_interval));
    std::vector<std::string> notes{
        fmt::format("errors are (model - DEM) / DEM; L2 over the DEM's first wave (to the trough "
                    "before the second "
                    "wave, the wave reflected from the base; else until the {} falls to 1 % of the "
                    "peak), on the "
                    "DEM's {} ms samples; the model has no reflected wave (docs/model.md)",
                    dem_smoothing(c.scene), samples),
        "the model uses the DEM cushion's density and the DEM block's edge rounding; penetration "
        "error: the "
        "model's S at the end of its first wave against the DEM's largest S",
        "peaks: the DEM's from " + dem_smoothing_sentence(c.scene) + " (seed paper Sect. 2.3)"};
    std::vector<std::string> warnings = c.warnings;
    warnings.insert(warnings.end(), d.warnings.begin(), d.warnings.end());
    for (const std::string& w : r.calibration.warnings)
        warnings.push_back("loading runs: " + w);
    add_lists(doc, case_and_choices(c), std::move(warnings), std::move(notes));
    return doc;
}

std::string check_report(const DemRunCase& c, const studies::CheckResult& r, ReportFormat format,
                         const std::string& version) {
    return report::render(check_document(c, r, version), format);
}

} // namespace rockshed::io
