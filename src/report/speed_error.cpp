// The report of speed against error (the table run by rockshed::studies).
#include "rockshed/report/speed_error.hpp"

#include "rockshed/core/design_formulas.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/report/column_table.hpp"

#include <fmt/format.h>

namespace rockshed::report {

namespace {

using studies::DemMethod;
using studies::DemResolution;
using studies::FormulaMethod;
using studies::ModelMethod;
using studies::SpeedErrorRow;

std::string resolution_name(DemResolution r) {
    switch (r) {
    case DemResolution::Coarse:
        return "coarse";
    case DemResolution::Case:
        return "case";
    case DemResolution::Fine:
        return "fine (reference)";
    }
    return "";
}

std::string particle_range(const dem::PackingParams& p) {
    return fmt::format("d {}–{} m", format_number(p.d_min, 3, "d_min"),
                       format_number(p.d_max, 3, "d_max"));
}

} // namespace

std::string speed_error_progress_line(const studies::SpeedErrorProgress& p) {
    using Stage = studies::SpeedErrorProgress::Stage;
    switch (p.stage) {
    case Stage::Analytical:
        return p.scene + ": analytical model and design formulas";
    case Stage::DemPacking: {
        dem::PackingParams d;
        d.d_min = p.d_min, d.d_max = p.d_max;
        return fmt::format("{}: DEM {} ({}): packing", p.scene, resolution_name(p.resolution),
                           particle_range(d));
    }
    case Stage::DemRun:
        return fmt::format("{}: DEM {}: impact run", p.scene, resolution_name(p.resolution));
    }
    return p.scene;
}

namespace {

std::string family_keyword(const SpeedErrorRow& r) {
    if (std::holds_alternative<FormulaMethod>(r.method))
        return "formula";
    return std::holds_alternative<DemMethod>(r.method) ? "dem" : "model";
}

// "adaptive rtol 1e-10 (default)", "paper scheme dt 0.05 ms (the paper's)", and on the
// DEM's scene the ρ and Vσ the model ran with.
std::string model_label(const ModelMethod& m) {
    const core::SolverSettings defaults;
    std::string label =
        m.solver.integrator == core::Integrator::Adaptive
            ? fmt::format("adaptive rtol {}{}", format_significant(m.solver.rtol),
                          m.solver.rtol == defaults.rtol ? " (default)" : "")
            : fmt::format("paper scheme dt {} ms{}", format_significant(units::to_ms(m.solver.dt)),
                          m.solver.dt == defaults.dt ? " (the paper's)" : "");
    if (m.on_dem_scene)
        label +=
            fmt::format(", DEM scene (ρ = {} kg/m³, Vσ = {} m/s)", format_number(m.density, 0, "ρ"),
                        format_number(m.wave_speed, 1, "Vσ"));
    return label;
}

struct Labels {
    std::string method, note;
};

Labels labels(const SpeedErrorRow& r, const std::set<std::string>& from_cache) {
    if (const auto* m = std::get_if<ModelMethod>(&r.method))
        return {model_label(*m), ""};
    if (const auto* f = std::get_if<FormulaMethod>(&r.method)) {
        Labels l{std::string(core::design_formula_entry(f->formula).name), ""};
        if (r.outcome == studies::MethodOutcome::Ran)
            l.note = std::string(core::confidence_label(f->confidence)) +
                     "; difference from the model, not a numerical error; runtime = one call of "
                     "all formulas / " +
                     std::to_string(f->formulas_evaluated);
        return l;
    }
    const auto& d = std::get<DemMethod>(r.method);
    Labels l{fmt::format("DEM {}, {}, {} discs", resolution_name(d.resolution),
                         particle_range(d.packing), d.discs),
             ""};
    if (d.coarse_size_ratio)
        l.note = fmt::format("D/d_max = {}, below the converged 10–20 of seed paper Sect. 2.4 "
                             "(deliberately coarse); ",
                             format_number(*d.coarse_size_ratio, 1, "D/d_max"));
    l.note +=
        fmt::format("{} ms simulated; packing {}",
                    format_number(units::to_ms(d.simulated_time), 0, "simulated time"),
                    from_cache.count(dem::packing_key(d.packing)) ? "from the cache" : "generated");
    return l;
}

report::Status status(const SpeedErrorRow& r) {
    switch (r.outcome) {
    case studies::MethodOutcome::Ran:
        return {};
    case studies::MethodOutcome::Refused:
        return {report::Outcome::Refused, r.reason};
    case studies::MethodOutcome::NotRun:
        return {report::Outcome::NotRun, r.reason};
    }
    return {};
}

} // namespace

report::Document speed_error_document(const SpeedErrorReport& result, const std::string& machine) {
    using report::Cell;
    using report::quantity;
    using report::text_column;
    namespace show = report::show;
    report::Document doc;
    doc.title = "Speed against error";
    doc.meta = {"machine: " + machine};
    doc.add(report::Record{"", {{text_column("", "machine"), Cell::text(machine)}}, show::json});
    // A method that did not run has null numbers in JSON, never 0.
    report::Column runtime = quantity("runtime", "s", "runtime_s", 0);
    runtime.precision = Precision::significant(3);
    runtime.null_if_absent = true;
    report::Column peak = quantity("peak force", "kN or kN/m", "peak_force_N", 1, units::to_kN);
    peak.null_if_absent = true;
    report::Column time_to_peak =
        quantity("time to peak", "ms", "time_to_peak_s", 3, units::to_ms, show::machine);
    time_to_peak.null_if_absent = true;
    report::Column vs_tight = quantity("error vs tight model", "", "error_vs_tight", 0);
    vs_tight.precision = Precision::scientific(2);
    vs_tight.null_if_absent = true;
    report::Column vs_dem = vs_tight;
    vs_dem.label = "error vs finest DEM", vs_dem.key = "error_vs_finest_dem";
    // A row with its labels, computed once for its cells.
    struct Line {
        const SpeedErrorRow* row;
        Labels labels;
    };
    std::vector<Line> lines;
    for (const auto& r : result.table.rows)
        lines.push_back({&r, labels(r, result.packings_from_cache)});
    report::ColumnTable<Line> cols;
    cols.text(text_column("scene", "scene"), [](const Line& l) { return l.row->scene; })
        .text(text_column("family", "family", show::machine),
              [](const Line& l) { return family_keyword(*l.row); })
        .text(text_column("method", "method"), [](const Line& l) { return l.labels.method; })
        .number(runtime, [](const Line& l) { return l.row->runtime_s; })
        .number(peak, [](const Line& l) { return l.row->peak_force; })
        .number(time_to_peak, [](const Line& l) { return l.row->time_to_peak; })
        .number(vs_tight, [](const Line& l) { return l.row->error_vs_tight; })
        .number(vs_dem, [](const Line& l) { return l.row->error_vs_finest_dem; })
        .text(text_column("note", "note", show::human | show::json),
              [](const Line& l) { return l.labels.note; });
    const report::Table rows = cols.table(
        {"rows", "", {}, {}, report::StatusColumn{"status", "status", "status_reason", ""}}, lines,
        [](const Line& l) { return status(*l.row); });
    doc.add(rows);
    doc.add(report::notes_list(
        {"error_vs_tight: against the adaptive integrator at rtol = " +
             format_significant(studies::tight_rtol) + " on the same model",
         "error_vs_finest_dem: against the finest DEM of the scene (peak of its moving average); "
         "for the model rows that is the model's error, for the DEM rows the resolution's",
         "one packing per DEM resolution (the case's seed): the differences between resolutions "
         "include the packing-to-packing scatter of one realisation, which this table does not "
         "estimate",
         "runtimes: median wall clock of one evaluation in this process (DEM: one run, packing "
         "from the cache excluded); the machine is shared: compare ratios within one run"}));
    return doc;
}

std::string format_speed_error(const SpeedErrorReport& result, ReportFormat format,
                               const std::string& machine) {
    return report::render(speed_error_document(result, machine), format);
}

plot::Figure speed_error_figure(const studies::SpeedErrorTable& t) {
    plot::Series model_tight{"model vs tight model", {}, {}, plot::Series::Style::Points};
    plot::Series model_dem{"model vs finest DEM", {}, {}, plot::Series::Style::Points};
    plot::Series dem_dem{"DEM vs finest DEM", {}, {}, plot::Series::Style::Points};
    plot::Series formulas{"formulas vs model (3D)", {}, {}, plot::Series::Style::Points};
    for (const auto& r : t.rows) {
        if (!(r.runtime_s > 0.0))
            continue;
        auto add = [&](plot::Series& s, const std::optional<double>& e) {
            if (e && *e > 0.0) {
                s.x.push_back(r.runtime_s);
                s.y.push_back(*e);
            }
        };
        if (std::holds_alternative<ModelMethod>(r.method)) {
            add(model_tight, r.error_vs_tight);
            add(model_dem, r.error_vs_finest_dem);
        } else if (std::holds_alternative<DemMethod>(r.method)) {
            add(dem_dem, r.error_vs_finest_dem);
        } else {
            add(formulas, r.error_vs_tight);
        }
    }
    plot::Panel p{"peak force: error against runtime",
                  "runtime [s]",
                  "relative error of the peak force [-]",
                  {},
                  {},
                  true,
                  true,
                  true};
    for (auto* s : {&model_tight, &model_dem, &dem_dem, &formulas})
        if (!s->x.empty())
            p.series.push_back(*s);
    plot::Figure f;
    f.title = "speed against error";
    f.panels.push_back(p);
    f.panel_height_px = 520;
    return f;
}

} // namespace rockshed::report
