// `dem calibrate` and `check` mapped to report documents: the three definitions of Vσ
// over packing seeds, the recommendation, the model against the mean DEM, and the
// cross-validation on other scenes.
#include "dem_report_parts.hpp"
#include "rockshed/input/dem_run.hpp"
#include "rockshed/report/column_table.hpp"
#include "rockshed/report/dem_run_report.hpp"
#include "rockshed/report/report.hpp"

#include <fmt/format.h>

#include <functional>
#include <optional>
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
    using D = DefinitionScore;
    report::ColumnTable<D> cols;
    cols.text(text_column("definition", "definition"),
              [](const D& d) { return dem::definition_keyword(d.definition); })
        .number(quantity("Vsigma mean", "m/s", "wave_speed_m_s", 1),
                [](const D& d) { return d.wave_speed.mean; })
        .number(quantity("sd", "m/s", "wave_speed_sd_m_s", 1),
                [](const D& d) { return d.wave_speed.stddev; })
        .number(quantity("95 % from", "m/s", "wave_speed_ci_low_m_s", 1),
                [](const D& d) { return d.wave_speed.interval_low; })
        .number(quantity("95 % to", "m/s", "wave_speed_ci_high_m_s", 1),
                [](const D& d) { return d.wave_speed.interval_high; })
        .text(text_column("seeds' values [m/s]", "", show::human),
              [](const D& d) { return values_text(d.wave_speed, 1); })
        .number(quantity("score", "%", "score", 1, report::percent),
                [](const D& d) { return d.score; })
        .number(quantity("peak error vs mean DEM", "%", "peak_force_error", 1, report::percent),
                [](const D& d) { return d.against_mean.peak_force_error; })
        .number(quantity("L2 vs mean DEM", "%", "first_wave_l2_error", 1, report::percent),
                [](const D& d) { return d.against_mean.first_wave_l2_error; })
        .add(text_column("recommended", "recommended"), [&r](const D& d) {
            return Cell::flag(static_cast<std::size_t>(&d - r.definitions.data()) == r.recommended);
        });
    return cols.table({"definitions",
                       "Vsigma by definition over the seeds, and how the model reproduces the DEM "
                       "with each (score = mean over seeds of |peak error| + first-wave L2)",
                       {}},
                      r.definitions);
}

report::Table seeds_table(const CalibrationResult& r) {
    using S = studies::SeedCalibration;
    auto integer = [](auto n) { return Cell::integer(static_cast<long long>(n)); };
    report::ColumnTable<S> cols;
    cols.add(text_column("seed", "seed"), [integer](const S& s) { return integer(s.seed); })
        .number(quantity("rho", "kg/m3", "density_kg_m3", 1),
                [](const S& s) { return s.calibration.density; })
        .number(quantity("DEM peak", "kN/m", "free_fall_peak_impact_force_N", 1, u::to_kN),
                [](const S& s) { return s.calibration.free_fall.summary.peak_impact_force; })
        .number(quantity("t_p", "ms", "arrival_time_s", 2, u::to_ms),
                [](const S& s) { return s.calibration.free_fall.summary.arrival_time; })
        .number(quantity("arrival T/t_p", "m/s", "wave_speed_arrival_m_s", 1),
                [](const S& s) { return s.calibration.wave_speed_arrival; })
        .number(quantity("contact level/t_p", "m/s", "wave_speed_arrival_contact_level_m_s", 1),
                [](const S& s) {
                    return s.calibration.free_fall.summary.wave_speed_arrival_contact_level;
                })
        .number(quantity("loading", "m/s", "wave_speed_loading_m_s", 1),
                [](const S& s) { return s.calibration.wave_speed_loading; })
        .add(text_column("runs in the fit", "loading_fit_runs"),
             [integer](const S& s) { return integer(s.calibration.fit_runs); })
        .number(quantity("waveform", "m/s", "wave_speed_waveform_m_s", 1),
                [](const S& s) { return s.waveform.wave_speed; })
        .number(quantity("its L2", "%", "waveform_l2_error", 1, report::percent),
                [](const S& s) { return s.waveform.l2_error; })
        .number(quantity("its peak error", "%", "waveform_peak_error", 1, report::percent),
                [](const S& s) { return s.waveform.peak_error; })
        .number(quantity("L2 at -10 %", "%", "waveform_l2_below", 1, report::percent),
                [](const S& s) { return s.waveform.l2_below; })
        .number(quantity("L2 at +10 %", "%", "waveform_l2_above", 1, report::percent),
                [](const S& s) { return s.waveform.l2_above; })
        .number(quantity("d2L2/dlnV2", "", "waveform_curvature", 2),
                [](const S& s) { return s.waveform.curvature; })
        .add(text_column("model runs", "waveform_evaluations"),
             [integer](const S& s) { return integer(s.waveform.evaluations); });
    return cols.table({"seeds", "Each packing seed", {}}, r.runs);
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

// A constant-velocity run of one seed.
struct LoadingRun {
    std::uint64_t seed;
    const dem::LoadingPoint* point;
};

report::Table loading_runs_table(const CalibrationResult& r) {
    using P = dem::LoadingPoint;
    std::vector<LoadingRun> runs;
    for (const studies::SeedCalibration& s : r.runs)
        for (const dem::LoadingPoint& p : s.calibration.loading)
            runs.push_back({s.seed, &p});
    report::ColumnTable<LoadingRun> cols;
    auto point = cols.over<P>([](const LoadingRun& l) { return l.point; });
    // The window's values: none for a run without a sample in its window.
    auto window =
        cols.over<P>([](const LoadingRun& l) { return l.point->samples > 0 ? l.point : nullptr; });
    cols.add(text_column("seed", "seed"),
             [](const LoadingRun& l) { return Cell::integer(static_cast<long long>(l.seed)); });
    point.number(quantity("v", "m/s", "velocity_m_s", 2), [](const P& p) { return p.velocity; })
        .add(text_column("window", "window"),
             [](const P& p) { return Cell::text(shortfall_word(p)); })
        .add(text_column("in fit", "in_fit"), [](const P& p) { return Cell::flag(p.in_fit); });
    window
        .number(quantity("sigma = F/A'", "kPa", "stress_Pa", 1, u::to_kPa),
                [](const P& p) { return p.stress; })
        .number(quantity("F/(rho v A')", "m/s", "wave_speed_m_s", 1),
                [](const P& p) { return p.wave_speed; })
        .number(quantity("from", "ms", "window_start_s", 1, u::to_ms),
                [](const P& p) { return p.window_start; })
        .number(quantity("to", "ms", "window_end_s", 1, u::to_ms),
                [](const P& p) { return p.window_end; })
        .number(quantity("S from", "m", "window_S_start_m", 3),
                [](const P& p) { return p.window_start_penetration; })
        .number(quantity("S to", "m", "window_S_end_m", 3),
                [](const P& p) { return p.window_end_penetration; });
    point
        .number(quantity("return 2T/c - w/2", "ms", "return_time_s", 2, u::to_ms),
                [](const P& p) { return p.return_time; })
        .number(quantity("c = T/t_p", "m/s", "wave_speed_arrival_m_s", 1),
                [](const P& p) { return p.wave_speed_arrival; })
        .number(quantity("max overlap/r", "", "max_overlap_ratio", 2),
                [](const P& p) { return p.max_overlap_ratio; })
        .number(quantity("runtime", "s", "runtime_s", 2), [](const P& p) { return p.runtime_s; });
    return cols.table({"loading_runs",
                       "Constant-velocity runs (flat punch of the case's width): the window from "
                       "full engagement to the return of the reflected wave",
                       {}},
                      runs);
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
    using I = dem::StiffnessIteration;
    report::ColumnTable<I> its;
    its.add(text_column("iteration", "", show::human),
            [first = s.iterations.data()](const I& it) {
                return Cell::integer(static_cast<long long>(&it - first + 1));
            })
        .number(kn, [](const I& it) { return it.normal_stiffness; })
        .number(ks, [](const I& it) { return it.shear_stiffness; })
        .number(quantity("Vsigma", "m/s", "wave_speed_m_s", 1),
                [](const I& it) { return it.wave_speed; })
        .number(quantity("error", "%", "relative_error", 2, report::percent),
                [](const I& it) { return it.relative_error; })
        .number(quantity("runtime", "s", "runtime_s", 1), [](const I& it) { return it.runtime_s; });
    const std::string outcome = s.converged ? fmt::format("converged: k_n = {} N/m, k_s = {} N/m",
                                                          format_significant(s.normal_stiffness, 4),
                                                          format_significant(s.shear_stiffness, 4))
                                            : "NOT converged within max_iterations";
    return {"stiffness_search",
            fmt::format("k_n for the target Vsigma = {} m/s ({} definition, on the first seed's "
                        "packing; first guess Vsigma ~ sqrt(k_n))",
                        format_significant(s.target), definition),
            {settings, its.table({"iterations", "", {}}, s.iterations), report::Paragraph{outcome}},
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
        .add(quantity("runtime of the calibration", "s", "runtime_s", 1), Cell::number(r.runtime_s))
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

// A table or section that the text, Markdown and JSON show and the CSV leaves out: a CSV is
// one table (report_table.cpp csv_document), the document's main one.
template <class Part> Part without_csv(Part part) {
    part.show = show::human | show::json;
    return part;
}

} // namespace

report::Document dem_calibration_document(const input::DemRunCase& c, const CalibrationResult& r,
                                          const std::string& version) {
    report::Document doc =
        frame("DEM calibration of the stress-wave velocity", version, calibration_results(c, r));
    doc.add(report::Paragraph{recommendation_sentence(r)});
    doc.add(definitions_table(r));
    doc.add(without_csv(seeds_table(r))); // the CSV: the definitions table
    doc.add(derived_values(c, r.runs.front().calibration.free_fall.scene));
    doc.add(without_csv(loading_runs_table(r)));
    if (r.search)
        doc.add(without_csv(stiffness_search(*r.search)));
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

// The run where it compared what `flag` says (else its columns have no value).
std::function<const CheckRun*(const CheckRun&)> compared(bool CheckRun::*flag) {
    return [flag](const CheckRun& r) { return r.*flag ? &r : nullptr; };
}

// A valid load on the slab of the run (none: its columns have no value).
const core::TransmissionResult* valid_slab(const CheckRun& r) {
    return r.slab && r.slab->valid ? &*r.slab : nullptr;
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

// The columns with the returning wave (the run's peak error and L2 with it), over the
// model runs of a table (`Over` a CheckRun).
template <class Over> void add_return_columns(Over with_return) {
    with_return
        .number(peak_error_with_return(),
                [](const CheckRun& m) { return m.peak_force_error_with_return; })
        .number(l2_with_return(),
                [](const CheckRun& m) { return m.first_wave_l2_error_with_return; });
}

report::Table models_table(const CheckResult& r) {
    using R = CheckRun;
    report::ColumnTable<R> cols;
    cols.text(text_column("model with Vsigma", "name"),
              [](const R& m) { return std::string(check_run_name(m.kind)); })
        .number(quantity("Vsigma", "m/s", "wave_speed_m_s", 1),
                [](const R& m) { return m.wave_speed; })
        .number(quantity("peak", "kN/m", "peak_force_N", 1, u::to_kN),
                [](const R& m) { return m.model.summary.peak_force; })
        .number(quantity("peak error", "%", "peak_force_error", 1, report::percent),
                [](const R& m) { return m.peak_force_error; })
        .number(quantity("time-to-peak error", "ms", "time_to_peak_error_s", 2, u::to_ms),
                [](const R& m) { return m.time_to_peak_error; })
        .number(quantity("first-wave L2 error", "%", "first_wave_l2_error", 1, report::percent),
                [](const R& m) { return m.first_wave_l2_error; });
    add_return_columns(cols.over<R>(compared(&R::return_compared)));
    cols.number(quantity("penetration error", "%", "penetration_error", 1, report::percent),
                [](const R& m) { return m.penetration_error; })
        .number(quantity("score over seeds", "%", "score", 1, report::percent),
                [&r](const R& m) -> std::optional<double> {
                    for (const DefinitionScore& d : r.calibration.definitions)
                        if (d.against_mean.kind == m.kind)
                            return d.score;
                    return std::nullopt;
                });
    cols.over<core::TransmissionResult>(valid_slab)
        .number(absent_null(quantity("F_t", "kN/m", "peak_transmitted_force_N", 1, u::to_kN)),
                [](const core::TransmissionResult& t) { return t.peak_transmitted_force; });
    cols.over<R>(compared(&R::transmitted_compared))
        .number(absent_null(
                    quantity("F_t peak error", "%", "transmitted_peak_error", 1, report::percent)),
                [](const R& m) { return m.transmitted_peak_error; })
        .number(
            absent_null(quantity("F_t L2 error", "%", "transmitted_l2_error", 1, report::percent)),
            [](const R& m) { return m.transmitted_l2_error; });
    cols.over<R>(compared(&R::second_wave_compared))
        .number(absent_null(quantity("2nd wave time error", "%", "second_wave_time_error", 1,
                                     report::percent)),
                [](const R& m) { return m.second_wave_time_error; })
        .number(absent_null(quantity("2nd wave peak error", "%", "second_wave_peak_error", 1,
                                     report::percent)),
                [](const R& m) { return m.second_wave_peak_error; });
    cols.number(quantity("runtime", "ms", "runtime_s", 2, u::to_ms),
                [](const R& m) { return m.runtime_s; })
        .text(text_column("load on the slab", "slab_load_status"),
              [](const R& m) { return slab_load_status(m.slab); });
    return cols.table({"models", "Analytical model against the mean DEM free fall", {}}, r.runs);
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
    using N = NamedPrediction;
    const DefinitionScore& best = r.calibration.recommendation();
    report::ColumnTable<N> cols;
    cols.text(text_column("scene", "scene"), [](const N& n) { return n.scene; })
        .number(quantity("DEM peak mean", "kN/m", "dem_peak_impact_force_N", 1, u::to_kN),
                [](const N& n) { return n.prediction.dem.peak_force.mean; })
        .number(quantity("sd", "kN/m", "dem_peak_impact_force_sd_N", 1, u::to_kN),
                [](const N& n) { return n.prediction.dem.peak_force.stddev; })
        .number(quantity("model peak", "kN/m", "model_peak_force_N", 1, u::to_kN),
                [](const N& n) { return n.prediction.model.model.summary.peak_force; })
        .number(quantity("peak error", "%", "peak_force_error", 1, report::percent),
                [](const N& n) { return n.prediction.model.peak_force_error; })
        .number(quantity("first-wave L2", "%", "first_wave_l2_error", 1, report::percent),
                [](const N& n) { return n.prediction.model.first_wave_l2_error; });
    add_return_columns(cols.over<CheckRun>([](const N& n) {
        const CheckRun& m = n.prediction.model;
        return m.return_compared ? &m : nullptr;
    }));
    cols.number(quantity("time-to-peak error", "ms", "time_to_peak_error_s", 2, u::to_ms),
                [](const N& n) { return n.prediction.model.time_to_peak_error; })
        .number(quantity("DEM first-wave end", "ms", "dem_first_wave_end_s", 1, u::to_ms),
                [](const N& n) { return n.prediction.dem.mean_first_wave_end; })
        .text(text_column("second wave", "second_wave"),
              [](const N& n) { return second_wave_note(n.prediction); })
        .text(text_column("load on the slab", "slab_load_status"),
              [](const N& n) { return slab_load_status(n.prediction.model.slab); });
    return cols.table(
        {"cross_validation",
         fmt::format("Cross-validation: the model with Vsigma = {} m/s ({}, calibrated on this "
                     "case) against each scene's DEM (mean over {} seeds)",
                     v1(best.wave_speed.mean), dem::definition_keyword(best.definition),
                     r.calibration.seeds.size()),
         {}},
        against);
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
    doc.add(without_csv(definitions_table(r.calibration))); // the CSV: the models table
    doc.add(models_table(r));
    doc.add(report::Record{"",
                           {{text_column("", "best"),
                             Cell::text(std::string(check_run_name(r.runs.at(r.best).kind)))}},
                           show::json});
    for (const std::string& finding : check_findings(r))
        doc.add(report::Paragraph{finding});
    if (!against.empty())
        doc.add(without_csv(cross_validation_table(r, against)));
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
