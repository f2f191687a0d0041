// The DEM runs (`dem impact`, `dem calibrate`, `check`) mapped to report documents.
#include "rockshed/report/dem_run_report.hpp"

#include "dem_report_parts.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/files/file_name.hpp"
#include "rockshed/input/dem_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rockshed::report {

namespace dem_report {

// What the run derived rather than took from the case (docs/dem.md "Time step"): the
// stability limit and the dashpots of the lightest pair of bodies, where a
// constant-velocity run stops, and the cushion's size. `s` is the run's scene (the
// free-fall run of a check or a calibration).
report::Record derived_values(const input::DemRunCase& c, const dem::SceneInfo& s) {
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
        .add(
            significant("normal dashpot c_n of the lightest pair", "N s/m", "normal_dashpot_N_s_m"),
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

std::vector<std::string> case_and_choices(const input::DemRunCase& c) {
    std::vector<std::string> l{fmt::format("case {}", c.model.file)};
    l.insert(l.end(), c.choices.begin(), c.choices.end());
    return l;
}

} // namespace dem_report

namespace {

using namespace dem_report;
namespace u = units;
namespace show = report::show;
using report::Cell;
using report::quantity;
using report::text_column;

std::vector<std::string> scene_lines(const input::DemRunCase& c, const dem::SceneInfo& s,
                                     const files::CachedPacking& pk) {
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
        pk.from_cache
            ? "from the cache " + files::printable(pk.path)
            : "generated" +
                  (pk.path.empty() ? "" : " and cached in " + files::printable(pk.path))));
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

report::Record dem_run_results(const input::DemRunCase& c, const dem::DemRunResult& r) {
    const dem::DemRunSummary& m = r.summary;
    const dem::SceneParams& sc = c.scene;
    const bool cv = sc.mode == dem::LoadingMode::ConstantVelocity;
    const bool has_window = m.loading_samples > 0;
    Quantities q("Results");
    q.plain("velocity_m_s", cv ? "prescribed velocity" : "impact velocity v0", sc.velocity, "m/s",
            2)
        .force("peak_impact_force_N", "peak impact force F_f (" + dem_smoothing(sc) + ")",
               m.peak_impact_force)
        .time("time_to_peak_s", "time to peak (from first contact)", m.time_to_peak)
        .force("first_wave_peak_impact_force_N",
               "first-wave peak of F_f (before a later, larger wave; else the peak)",
               m.first_wave_peak_force)
        .time("first_wave_time_to_peak_s", "time to the first-wave peak", m.first_wave_time_to_peak)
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
        .plain("layer_thickness_m", "T: cushion thickness (of T/t_p, Sect. 2.4)", m.layer_thickness,
               "m", 4)
        .plain("wave_speed_arrival_m_s", "wave speed, arrival T/t_p (Sect. 2.4)",
               m.wave_speed_arrival, "m/s", 1)
        .plain("contact_level_m", "contact level above the base", m.contact_level, "m", 4)
        .plain("wave_speed_arrival_contact_level_m_s",
               "variant: contact level / t_p (not the paper's)", m.wave_speed_arrival_contact_level,
               "m/s", 1)
        .add_if(has_window,
                quantity("wave speed, loading F/(rho v A') (Sects. 3-4)", "m/s",
                         "wave_speed_loading_m_s", 1),
                m.wave_speed_loading)
        .add_if(
            has_window,
            quantity("loading stress F/A' on the window", "kPa", "loading_stress_Pa", 1, u::to_kPa),
            m.loading_stress)
        .add_if(has_window,
                quantity("loading window from", "ms", "loading_window_start_s", 2, u::to_ms),
                m.loading_window_start)
        .add_if(has_window,
                quantity("loading window to", "ms", "loading_window_end_s", 2, u::to_ms),
                m.loading_window_end)
        .add_if(has_window, quantity("loading window from S", "m", "loading_window_S_start_m", 3),
                m.loading_window_start_penetration)
        .add_if(has_window, quantity("loading window to S", "m", "loading_window_S_end_m", 3),
                m.loading_window_end_penetration)
        .add_if(m.arrival_found,
                quantity("return of the reflected wave, 2T/(T/t_p) - w/2", "ms",
                         "loading_return_time_s", 2, u::to_ms),
                m.loading_return_time)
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

report::Document dem_run_document(const input::DemRunCase& c, const dem::DemRunResult& r,
                                  const files::CachedPacking& pk, const std::string& version) {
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
    // The run repeats the scene's checks the reader made (check_scene): each warning once.
    std::vector<std::string> warnings = c.warnings;
    for (const std::string& w : m.warnings)
        if (std::find(warnings.begin(), warnings.end(), w) == warnings.end())
            warnings.push_back(w);
    add_lists(doc, scene_lines(c, r.scene, pk), std::move(warnings), std::move(notes));
    return doc;
}

std::string dem_run_report(const input::DemRunCase& c, const dem::DemRunResult& r,
                           const files::CachedPacking& pk, ReportFormat format,
                           const std::string& version) {
    return report::render(dem_run_document(c, r, pk, version), format);
}

} // namespace rockshed::report
