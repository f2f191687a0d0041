// `dem calibrate` and `check` mapped to report documents: the three definitions of Vσ
// over packing seeds, the recommendation, the model against the mean DEM, and the
// cross-validation on other scenes.
#include "dem_report_parts.hpp"
#include "rockshed/input/dem_run.hpp"
#include "rockshed/report/dem_run_report.hpp"
#include "rockshed/report/report.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

namespace rockshed::report {

namespace {

using namespace dem_report;
using studies::CalibrationResult;
using studies::check_run_name;
using studies::CheckResult;
using studies::CheckRun;
using studies::DefinitionScore;
using studies::SeedStatistics;

std::string v1(double x) {
    return format_number(x, 1, "Vsigma");
}

std::string percent1(double fraction) {
    return format_number(100.0 * fraction, 1, "error");
}

// "1" or "1–3" (the seeds are consecutive: studies::packing_seeds).
std::string seed_range(const std::vector<std::uint64_t>& seeds) {
    if (seeds.size() == 1)
        return std::to_string(seeds.front());
    return std::to_string(seeds.front()) + "–" + std::to_string(seeds.back());
}

// "97.0 / 99.2 / 101.5".
std::string values_text(const SeedStatistics& s, int decimals, double scale = 1.0) {
    std::string out;
    for (const double v : s.values)
        out += (out.empty() ? "" : " / ") + format_number(v * scale, decimals, "value");
    return out;
}

// Mean, sd, the interval and each seed's value of one quantity, as the record's keys
// KEY_UNIT, KEY_sd_UNIT, KEY_ci_low_UNIT, KEY_ci_high_UNIT.
void add_statistics(report::Record& r, const std::string& label, const std::string& key,
                    const char* unit_key, const char* unit, const SeedStatistics& s, int decimals,
                    report::Conversion to_display = nullptr) {
    const auto col = [&](std::string l, std::string k, report::Show sh = show::all) {
        return quantity(std::move(l), unit, key + k + "_" + unit_key, decimals, to_display, sh);
    };
    r.add(col(label + " (mean over seeds)", ""), Cell::number(s.mean))
        .add(col("  standard deviation", "_sd"), Cell::number(s.stddev))
        .add(col("  95 % interval of the mean, from", "_ci_low"), Cell::number(s.interval_low))
        .add(col("  to", "_ci_high"), Cell::number(s.interval_high));
}

report::Table definitions_table(const CalibrationResult& r) {
    report::Table t{
        "definitions",
        "Vsigma by definition over the seeds, and how the model reproduces the DEM "
        "with each (score = mean over seeds of |peak error| + first-wave L2)",
        {text_column("definition", "definition"),
         quantity("Vsigma mean", "m/s", "wave_speed_m_s", 1),
         quantity("sd", "m/s", "wave_speed_sd_m_s", 1),
         quantity("95 % from", "m/s", "wave_speed_ci_low_m_s", 1),
         quantity("95 % to", "m/s", "wave_speed_ci_high_m_s", 1),
         text_column("seeds' values [m/s]", "", show::human),
         quantity("score", "%", "score", 1, report::percent),
         quantity("peak error vs mean DEM", "%", "peak_force_error", 1, report::percent),
         quantity("L2 vs mean DEM", "%", "first_wave_l2_error", 1, report::percent),
         text_column("recommended", "recommended")}};
    for (std::size_t i = 0; i < r.definitions.size(); ++i) {
        const DefinitionScore& d = r.definitions[i];
        t.add_row(
            {Cell::text(dem::definition_keyword(d.definition)), Cell::number(d.wave_speed.mean),
             Cell::number(d.wave_speed.stddev), Cell::number(d.wave_speed.interval_low),
             Cell::number(d.wave_speed.interval_high), Cell::text(values_text(d.wave_speed, 1)),
             Cell::number(d.score), Cell::number(d.against_mean.peak_force_error),
             Cell::number(d.against_mean.first_wave_l2_error), Cell::flag(i == r.recommended)});
    }
    return t;
}

report::Table seeds_table(const CalibrationResult& r) {
    report::Table t{
        "seeds",
        "Each packing seed",
        {text_column("seed", "seed"), quantity("rho", "kg/m3", "density_kg_m3", 1),
         quantity("DEM peak", "kN/m", "free_fall_peak_impact_force_N", 1, u::to_kN),
         quantity("t_p", "ms", "arrival_time_s", 2, u::to_ms),
         quantity("arrival T/t_p", "m/s", "wave_speed_arrival_m_s", 1),
         quantity("contact level/t_p", "m/s", "wave_speed_arrival_contact_level_m_s", 1),
         quantity("loading", "m/s", "wave_speed_loading_m_s", 1),
         text_column("runs in the fit", "loading_fit_runs"),
         quantity("waveform", "m/s", "wave_speed_waveform_m_s", 1),
         quantity("its L2", "%", "waveform_l2_error", 1, report::percent),
         quantity("its peak error", "%", "waveform_peak_error", 1, report::percent),
         quantity("L2 at -10 %", "%", "waveform_l2_below", 1, report::percent),
         quantity("L2 at +10 %", "%", "waveform_l2_above", 1, report::percent),
         quantity("d2L2/dlnV2", "", "waveform_curvature", 2),
         text_column("model runs", "waveform_evaluations")}};
    for (const studies::SeedCalibration& s : r.runs) {
        const dem::DemRunSummary& ff = s.calibration.free_fall.summary;
        t.add_row({Cell::integer(static_cast<long long>(s.seed)),
                   Cell::number(s.calibration.density), Cell::number(ff.peak_impact_force),
                   Cell::number(ff.arrival_time), Cell::number(s.calibration.wave_speed_arrival),
                   Cell::number(ff.wave_speed_arrival_contact_level),
                   Cell::number(s.calibration.wave_speed_loading),
                   Cell::integer(static_cast<long long>(s.calibration.fit_runs)),
                   Cell::number(s.waveform.wave_speed), Cell::number(s.waveform.l2_error),
                   Cell::number(s.waveform.peak_error), Cell::number(s.waveform.l2_below),
                   Cell::number(s.waveform.l2_above), Cell::number(s.waveform.curvature),
                   Cell::integer(s.waveform.evaluations)});
    }
    return t;
}

std::string shortfall_word(const dem::LoadingPoint& p) {
    switch (p.shortfall) {
    case dem::LoadingShortfall::None:
        return "plateau";
    case dem::LoadingShortfall::NoArrival:
        return "no arrival";
    case dem::LoadingShortfall::EngagedLate:
        return "engaged after the return";
    case dem::LoadingShortfall::NeverEngaged:
        return "never engaged";
    case dem::LoadingShortfall::NoSamples:
        return "no sample";
    }
    return "";
}

report::Table loading_runs_table(const CalibrationResult& r) {
    report::Table t{"loading_runs",
                    "Constant-velocity runs (flat punch of the case's width): the window from full "
                    "engagement to the return of the reflected wave",
                    {text_column("seed", "seed"), quantity("v", "m/s", "velocity_m_s", 2),
                     text_column("window", "window"), text_column("in fit", "in_fit"),
                     quantity("sigma = F/A'", "kPa", "stress_Pa", 1, u::to_kPa),
                     quantity("F/(rho v A')", "m/s", "wave_speed_m_s", 1),
                     quantity("from", "ms", "window_start_s", 1, u::to_ms),
                     quantity("to", "ms", "window_end_s", 1, u::to_ms),
                     quantity("S from", "m", "window_S_start_m", 3),
                     quantity("S to", "m", "window_S_end_m", 3),
                     quantity("return 2T/c - w/2", "ms", "return_time_s", 2, u::to_ms),
                     quantity("c = T/t_p", "m/s", "wave_speed_arrival_m_s", 1),
                     quantity("max overlap/r", "", "max_overlap_ratio", 2),
                     quantity("runtime", "s", "runtime_s", 2)}};
    for (const studies::SeedCalibration& s : r.runs)
        for (const dem::LoadingPoint& p : s.calibration.loading) {
            const auto value = [&](double x) { return p.samples > 0 ? Cell::number(x) : Cell(); };
            t.add_row({Cell::integer(static_cast<long long>(s.seed)), Cell::number(p.velocity),
                       Cell::text(shortfall_word(p)), Cell::flag(p.in_fit), value(p.stress),
                       value(p.wave_speed), value(p.window_start), value(p.window_end),
                       value(p.window_start_penetration), value(p.window_end_penetration),
                       Cell::number(p.return_time), Cell::number(p.wave_speed_arrival),
                       Cell::number(p.max_overlap_ratio), Cell::number(p.runtime_s)});
        }
    return t;
}

report::Object stiffness_search(const dem::StiffnessSearch& s) {
    const std::string definition = dem::definition_keyword(s.definition);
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
    return {"stiffness_search",
            fmt::format("k_n for the target Vsigma = {} m/s ({} definition, on the first seed's "
                        "packing; first guess Vsigma ~ sqrt(k_n))",
                        format_significant(s.target), definition),
            {settings, its, report::Paragraph{outcome}},
            show::all};
}

// The JSON keys of the calibration (the interface of `dem calibrate`): each definition's
// mean and sd, the recommendation, the DEM peak.
report::Record calibration_results(const input::DemRunCase& c, const CalibrationResult& r) {
    report::Record rec{"Results", {}, show::all};
    const char* names[] = {"arrival", "loading", "waveform"};
    const char* labels[] = {"Vsigma, arrival T/t_p (free fall)",
                            "Vsigma, loading: fit sigma = rho Vsigma v on the plateaus",
                            "Vsigma, waveform: the model's first wave closest to the DEM's"};
    for (int i = 0; i < 3; ++i)
        for (const DefinitionScore& d : r.definitions)
            if (dem::definition_keyword(d.definition) == std::string(names[i]))
                add_statistics(rec, labels[i], std::string("wave_speed_") + names[i], "m_s", "m/s",
                               d.wave_speed, 1);
    const DefinitionScore& best = r.recommendation();
    rec.add(quantity("recommended Vsigma for the model", "m/s", "wave_speed_recommended_m_s", 1),
            Cell::number(best.wave_speed.mean))
        .add(text_column("  its definition", "wave_speed_recommended_definition"),
             Cell::text(dem::definition_keyword(best.definition)));
    add_statistics(rec, "DEM: peak impact force (" + dem_smoothing(c.scene) + ")",
                   "free_fall_peak_impact_force", "N", "kN/m", r.peak_force, 1, u::to_kN);
    rec.add(quantity("cushion density rho (DEM, interior window, mean)", "kg/m3", "density_kg_m3",
                     1),
            Cell::number(r.density.mean))
        .add(text_column("packing seeds", "seed_count"),
             Cell::integer(static_cast<long long>(r.seeds.size())))
        .add(quantity("runtime of the calibration", "s", "runtime_s", 1),
             Cell::number(r.runtime_s))
        .add(text_column("DEM engine (--engine)", "dem_engine"), Cell::text(r.engine_name));
    return rec;
}

std::string recommendation_sentence(const CalibrationResult& r) {
    const DefinitionScore& best = r.recommendation();
    std::string others;
    for (const DefinitionScore& d : r.definitions)
        if (&d != &best)
            others += fmt::format("{}{} {} %", others.empty() ? "" : ", ",
                                  dem::definition_keyword(d.definition), percent1(d.score));
    return fmt::format(
        "recommended Vsigma = {} m/s ({} definition): with it the model reproduces the DEM's "
        "free fall best, score {} % (mean over {} seeds of |peak error| + first-wave L2; "
        "{}); against the mean DEM: peak {} %, L2 {} %",
        v1(best.wave_speed.mean), dem::definition_keyword(best.definition), percent1(best.score),
        r.seeds.size(), others, percent1(best.against_mean.peak_force_error),
        percent1(best.against_mean.first_wave_l2_error));
}

std::vector<std::string> calibration_notes(const input::DemRunCase& c, const CalibrationResult& r) {
    return {
        fmt::format("seeds {}: the case's [dem] seed and the next ones; mean, sample sd and the "
                    "95 % Student t interval of the mean over them",
                    seed_range(r.seeds)),
        fmt::format(
            "arrival: Vsigma = T / t_p, T the cushion thickness, t_p from first contact to the "
            "transmitted force {} kN/m over static (seed paper Sect. 2.4, Fig. 5)",
            format_significant(u::to_kN(c.scene.arrival_threshold))),
        "loading: sigma = F/A' averaged from full engagement (S >= profile height + d_max) to "
        "before the wave reflected from the base can return, t < 2T/c - w/2 with c = T/t_p the "
        "run's arrival speed and w the moving-average window; fitted by sigma = rho Vsigma v "
        "through the origin over the runs with a plateau (seed paper Sects. 3-5.1)",
        fmt::format("waveform: the Vsigma minimising the L2 error of the model (on the DEM's "
                    "scene) against the DEM free fall's {} over its first wave; golden section "
                    "on ln Vsigma to 0.01 %; the sensitivity is the L2 at -/+ 10 % Vsigma and the "
                    "curvature d2L2/d(ln Vsigma)2",
                    dem_smoothing(c.scene)),
        "score of a definition: the model with its mean Vsigma against each seed's free fall, "
        "|peak error| + first-wave L2, averaged over the seeds; the lowest is recommended"};
}

} // namespace

report::Document dem_calibration_document(const input::DemRunCase& c, const CalibrationResult& r,
                                          const std::string& version) {
    report::Document doc =
        frame("DEM calibration of the stress-wave velocity", version, calibration_results(c, r));
    doc.add(report::Paragraph{recommendation_sentence(r)});
    doc.add(definitions_table(r));
    doc.add(seeds_table(r));
    doc.add(derived_values(c, r.runs.front().calibration.free_fall.scene));
    doc.add(loading_runs_table(r));
    if (r.search)
        doc.add(stiffness_search(*r.search));
    std::vector<std::string> warnings;
    for (const studies::SeedCalibration& s : r.runs) {
        for (const std::string& w : s.calibration.free_fall.summary.warnings)
            warnings.push_back(fmt::format("seed {}, free fall: {}", s.seed, w));
        for (const std::string& w : s.calibration.warnings)
            warnings.push_back(w.rfind("seed ", 0) == 0 ? w
                                                        : fmt::format("seed {}: {}", s.seed, w));
        if (s.waveform.at_bound)
            warnings.push_back(fmt::format("seed {}: the waveform fit ends at a bound of its range "
                                           "({} m/s): no minimum inside",
                                           s.seed, v1(s.waveform.wave_speed)));
    }
    add_lists(doc, case_and_choices(c), std::move(warnings), calibration_notes(c, r));
    return doc;
}

std::string dem_calibration_report(const input::DemRunCase& c, const CalibrationResult& r,
                                   ReportFormat format, const std::string& version) {
    return report::render(dem_calibration_document(c, r, version), format);
}

std::string calibration_toml(const input::DemRunCase& c, const CalibrationResult& r,
                             const std::string& version) {
    const DefinitionScore& best = r.recommendation();
    const input::Case& m = c.model;
    const double d =
        m.shape.diameter > 0.0 ? m.shape.diameter : 2.0 * m.impact_model.block.profile.max_radius();
    // What the calibration ran: a field case that differs from it is warned (the reader).
    return fmt::format("[cushion]\nwave_speed = {}  # m/s, DEM calibration ({} definition, seeds "
                       "{}, 95 % interval {}–{} m/s), rockshed {}, {}\n\n"
                       "[cushion.dem_calibration]  # the calibration's cushion and block\n"
                       "density = {}  # kg/m³\ndiameter = {}  # m\nthickness = {}  # m\n"
                       "dimension = \"{}\"\n",
                       v1(best.wave_speed.mean), dem::definition_keyword(best.definition),
                       seed_range(r.seeds), v1(best.wave_speed.interval_low),
                       v1(best.wave_speed.interval_high), version, m.file,
                       format_exact(m.impact_model.density, "calibration density"),
                       format_exact(d, "calibration diameter"),
                       format_exact(m.impact_model.thickness, "calibration thickness"),
                       m.impact_model.block.dimension == core::Dimension::Plane2D ? "2d" : "3d");
}

// --- check ----------------------------------------------------------------------------

namespace {

// A value a run may not have (no load on the slab, nothing to compare): "–", JSON null.
report::Column absent_null(report::Column c) {
    c.null_if_absent = true;
    return c;
}

Cell if_present(bool has, double si) {
    return has ? Cell::number(si) : Cell();
}

// The block force with the returning wave (the slab model's coupled run) over the first
// wave's window: its peak error and its L2.
report::Column peak_error_with_return() {
    return absent_null(quantity("peak error with the returning wave", "%",
                                "peak_force_error_with_return", 1, report::percent));
}
report::Column l2_with_return() {
    return absent_null(quantity("L2 with the returning wave", "%",
                                "first_wave_l2_error_with_return", 1, report::percent));
}

report::Table models_table(const CheckResult& r) {
    report::Table t{
        "models",
        "Analytical model against the mean DEM free fall",
        {text_column("model with Vsigma", "name"), quantity("Vsigma", "m/s", "wave_speed_m_s", 1),
         quantity("peak", "kN/m", "peak_force_N", 1, u::to_kN),
         quantity("peak error", "%", "peak_force_error", 1, report::percent),
         quantity("time-to-peak error", "ms", "time_to_peak_error_s", 2, u::to_ms),
         quantity("first-wave L2 error", "%", "first_wave_l2_error", 1, report::percent),
         peak_error_with_return(), l2_with_return(),
         quantity("penetration error", "%", "penetration_error", 1, report::percent),
         quantity("score over seeds", "%", "score", 1, report::percent),
         absent_null(quantity("F_t", "kN/m", "peak_transmitted_force_N", 1, u::to_kN)),
         absent_null(quantity("F_t peak error", "%", "transmitted_peak_error", 1, report::percent)),
         absent_null(quantity("F_t L2 error", "%", "transmitted_l2_error", 1, report::percent)),
         absent_null(
             quantity("2nd wave time error", "%", "second_wave_time_error", 1, report::percent)),
         absent_null(
             quantity("2nd wave peak error", "%", "second_wave_peak_error", 1, report::percent)),
         quantity("runtime", "ms", "runtime_s", 2, u::to_ms),
         text_column("load on the slab", "slab_load_status")}};
    for (const CheckRun& run : r.runs) {
        Cell score;
        for (const DefinitionScore& d : r.calibration.definitions)
            if (d.against_mean.kind == run.kind)
                score = Cell::number(d.score);
        const bool slab = run.slab && run.slab->valid;
        t.add_row({Cell::text(std::string(check_run_name(run.kind))), Cell::number(run.wave_speed),
                   Cell::number(run.model.summary.peak_force), Cell::number(run.peak_force_error),
                   Cell::number(run.time_to_peak_error), Cell::number(run.first_wave_l2_error),
                   if_present(run.return_compared, run.peak_force_error_with_return),
                   if_present(run.return_compared, run.first_wave_l2_error_with_return),
                   Cell::number(run.penetration_error), score,
                   if_present(slab, slab ? run.slab->peak_transmitted_force : 0.0),
                   if_present(run.transmitted_compared, run.transmitted_peak_error),
                   if_present(run.transmitted_compared, run.transmitted_l2_error),
                   if_present(run.second_wave_compared, run.second_wave_time_error),
                   if_present(run.second_wave_compared, run.second_wave_peak_error),
                   Cell::number(run.runtime_s), Cell::text(slab_load_status(run.slab))});
    }
    return t;
}

std::string second_wave_note(const studies::Prediction& p) {
    const auto& slab = p.model.slab;
    const std::string model =
        slab && slab->valid && slab->second_wave_found
            ? fmt::format("model: {} kN/m at {} ms",
                          format_number(u::to_kN(slab->second_wave_peak_force), 0, "second wave"),
                          format_number(u::to_ms(slab->second_wave_time), 1, "second wave time"))
            : "model: none";
    if (p.second_wave_seeds == 0)
        return "DEM: none; " + model;
    return fmt::format("DEM: {} kN/m at {} ms ({}/{} seeds); {}",
                       format_number(u::to_kN(p.second_wave_peak), 0, "second wave"),
                       format_number(u::to_ms(p.second_wave_time), 1, "second wave time"),
                       p.second_wave_seeds, p.dem.runs.size(), model);
}

report::Table cross_validation_table(const CheckResult& r,
                                     const std::vector<NamedPrediction>& against) {
    const DefinitionScore& best = r.calibration.recommendation();
    report::Table t{
        "cross_validation",
        fmt::format("Cross-validation: the model with Vsigma = {} m/s ({}, calibrated on this "
                    "case) against each scene's DEM (mean over {} seeds)",
                    v1(best.wave_speed.mean), dem::definition_keyword(best.definition),
                    r.calibration.seeds.size()),
        {text_column("scene", "scene"),
         quantity("DEM peak mean", "kN/m", "dem_peak_impact_force_N", 1, u::to_kN),
         quantity("sd", "kN/m", "dem_peak_impact_force_sd_N", 1, u::to_kN),
         quantity("model peak", "kN/m", "model_peak_force_N", 1, u::to_kN),
         quantity("peak error", "%", "peak_force_error", 1, report::percent),
         quantity("first-wave L2", "%", "first_wave_l2_error", 1, report::percent),
         peak_error_with_return(), l2_with_return(),
         quantity("time-to-peak error", "ms", "time_to_peak_error_s", 2, u::to_ms),
         quantity("DEM first-wave end", "ms", "dem_first_wave_end_s", 1, u::to_ms),
         text_column("second wave", "second_wave"),
         text_column("load on the slab", "slab_load_status")}};
    for (const NamedPrediction& n : against) {
        const studies::Prediction& p = n.prediction;
        const CheckRun& m = p.model;
        t.add_row({Cell::text(n.scene), Cell::number(p.dem.peak_force.mean),
                   Cell::number(p.dem.peak_force.stddev), Cell::number(m.model.summary.peak_force),
                   Cell::number(m.peak_force_error), Cell::number(m.first_wave_l2_error),
                   if_present(m.return_compared, m.peak_force_error_with_return),
                   if_present(m.return_compared, m.first_wave_l2_error_with_return),
                   Cell::number(m.time_to_peak_error), Cell::number(p.dem.mean_first_wave_end),
                   Cell::text(second_wave_note(p)), Cell::text(slab_load_status(m.slab))});
    }
    return t;
}

report::Record check_results(const input::DemRunCase& c, const CheckResult& r) {
    const CalibrationResult& cal = r.calibration;
    report::Record rec = calibration_results(c, cal);
    rec.caption = "DEM (mean over seeds) and the Vsigma it gives";
    const dem::DemRunSummary& d = r.dem().summary;
    Quantities q("");
    q.time("dem_time_to_peak_s", "DEM: time to peak (mean)", d.time_to_peak)
        .plain("dem_max_penetration_m", "DEM: max penetration (mean)", d.max_penetration, "m", 4)
        .time("dem_first_wave_end_s", "DEM: end of the mean first wave", r.first_wave_end())
        .plain("scene_velocity_m_s", "impact velocity of the scene ([dem.scene] velocity)",
               c.scene.velocity, "m/s", 2);
    for (report::Field& f : q.record().fields)
        rec.fields.push_back(std::move(f));
    return rec;
}

std::vector<std::string> check_findings(const CheckResult& r) {
    const CheckRun& best = r.runs.at(r.best);
    std::vector<std::string> out{recommendation_sentence(r.calibration)};
    const CheckRun* c = r.run(studies::CheckRunKind::Case);
    if (c)
        out.push_back(fmt::format("the case's own Vsigma = {} m/s: peak error {} %, L2 {} % "
                                  "against the recommended {} m/s: peak {} %, L2 {} %",
                                  v1(c->wave_speed), percent1(c->peak_force_error),
                                  percent1(c->first_wave_l2_error), v1(best.wave_speed),
                                  percent1(best.peak_force_error),
                                  percent1(best.first_wave_l2_error)));
    if (best.return_compared)
        out.push_back(fmt::format(
            "with the returning wave (the block force of the load on the slab), the recommended "
            "{} m/s gives: peak error {} %, L2 {} % over the same first-wave window (the first "
            "wave alone: {} %, {} %)",
            v1(best.wave_speed), percent1(best.peak_force_error_with_return),
            percent1(best.first_wave_l2_error_with_return), percent1(best.peak_force_error),
            percent1(best.first_wave_l2_error)));
    return out;
}

} // namespace

report::Document check_document(const input::DemRunCase& c, const CheckResult& r,
                                const std::string& version,
                                const std::vector<NamedPrediction>& against) {
    report::Document doc =
        frame("Analytical model vs DEM on the same scene", version, check_results(c, r));
    doc.add(derived_values(c, r.calibration.runs.front().calibration.free_fall.scene));
    doc.add(definitions_table(r.calibration));
    doc.add(models_table(r));
    doc.add(report::Record{"",
                           {{text_column("", "best"),
                             Cell::text(std::string(check_run_name(r.runs.at(r.best).kind)))}},
                           show::json});
    for (const std::string& finding : check_findings(r))
        doc.add(report::Paragraph{finding});
    if (!against.empty())
        doc.add(cross_validation_table(r, against));
    const std::string samples = format_significant(u::to_ms(c.scene.output_interval));
    std::vector<std::string> notes{
        fmt::format("the DEM is the mean over seeds {}: the mean of the seeds' {} on the first "
                    "seed's sample times; its peak, time to peak and penetration are the means of "
                    "the seeds' (the expected peak)",
                    seed_range(r.calibration.seeds), dem_smoothing(c.scene)),
        fmt::format("errors are (model - DEM) / DEM; L2 over the DEM's first wave (to the trough "
                    "before the second wave, the wave reflected from the base; else until the {} "
                    "falls to 1 % of the peak), on the DEM's {} ms samples; the model's first "
                    "wave has no reflected wave (docs/model.md)",
                    dem_smoothing(c.scene), samples),
        "with the returning wave: the block force F_f of the load-on-the-slab model's coupled "
        "run (docs/model.md, \"The transmitted force\"), the paper's first wave until the wave "
        "reflected from the slab is back and the two together after; its peak error takes its "
        "largest F_f from the first contact to the end of the DEM's first wave, its L2 the same "
        "DEM samples as the first-wave L2 (the coupled run's last value past its end); a dash "
        "where the load on the slab did not run (its status says why); the recommendation "
        "scores the first wave alone",
        "load on the slab (F_t columns): the transmitted-force model (docs/model.md) driven by "
        "each run's first wave, against the mean DEM's transmitted force over static (the mean "
        "of the seeds' peaks); L2 over the DEM's samples up to the end of the model's run; the "
        "second wave's errors where both the model and the mean DEM show one (a dash: not both)",
        "the model uses the DEM cushion's density, the DEM block's edge rounding and the scene's "
        "velocity; penetration error: the model's S at the end of its first wave against the "
        "DEM's largest S",
        "score over seeds: the model with the definition's mean Vsigma against each seed's free "
        "fall, |peak error| + first-wave L2, averaged; the lowest is recommended",
        "peaks: the DEM's from " + dem_smoothing_sentence(c.scene) + " (seed paper Sect. 2.3)"};
    std::vector<std::string> warnings = c.warnings;
    for (const studies::SeedCalibration& s : r.calibration.runs) {
        for (const std::string& w : s.calibration.free_fall.summary.warnings)
            warnings.push_back(fmt::format("seed {}, free fall: {}", s.seed, w));
        for (const std::string& w : s.calibration.warnings)
            warnings.push_back("loading runs: " + w);
    }
    add_lists(doc, case_and_choices(c), std::move(warnings), std::move(notes));
    return doc;
}

std::string check_report(const input::DemRunCase& c, const CheckResult& r, ReportFormat format,
                         const std::string& version, const std::vector<NamedPrediction>& against) {
    return report::render(check_document(c, r, version, against), format);
}

} // namespace rockshed::report
