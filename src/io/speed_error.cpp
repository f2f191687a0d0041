#include "rockshed/io/speed_error.hpp"

#include "rockshed/core/design_formulas.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/dem/scene.hpp"
#include "rockshed/io/case.hpp"
#include "rockshed/io/compare_report.hpp"
#include "rockshed/io/dem_run.hpp"
#include "rockshed/io/toml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

namespace rockshed::io {

namespace {

template <class F> double median_runtime(int repeats, F&& f) {
    std::vector<double> t;
    for (int i = 0; i < std::max(1, repeats); ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::nth_element(t.begin(), t.begin() + static_cast<long>(t.size() / 2), t.end());
    return t[t.size() / 2];
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

struct ModelMethod {
    std::string name;
    core::SolverSettings settings;
};

std::vector<ModelMethod> model_methods() {
    std::vector<ModelMethod> out;
    for (double rtol : {1e-6, 1e-10}) {
        core::SolverSettings s;
        s.rtol = rtol;
        out.push_back({fmt::format("adaptive rtol {}{}", format_significant(rtol),
                                   rtol == 1e-10 ? " (default)" : ""),
                       s});
    }
    for (double dt : {2e-4, 5e-5, 1e-5}) {
        core::SolverSettings s;
        s.integrator = core::Integrator::Paper;
        s.dt = dt;
        s.duration = 0.1; // the paper's 100 ms
        out.push_back({fmt::format("paper scheme dt {} ms{}", format_significant(units::to_ms(dt)),
                                   dt == 5e-5 ? " (the paper's)" : ""),
                       s});
    }
    return out;
}

// The model rows of one scene: every method, timed, against the tight reference.
void add_model_rows(const std::string& scene, const core::ImpactModel& model, const std::string& label,
                    const SpeedErrorOptions& opt, SpeedErrorTable& table) {
    core::SolverSettings tight;
    tight.rtol = 1e-13;
    const core::ImpactSummary ref = core::simulate_impact(model, tight).summary;
    for (const auto& m : model_methods()) {
        SpeedErrorRow row{scene, "model",      m.name + label, 0.0, 0.0,
                          0.0,   std::nullopt, std::nullopt,   "",  {}};
        try {
            core::ImpactSummary s;
            row.runtime_s = median_runtime(opt.repeats, [&] { s = core::simulate_impact(model, m.settings).summary; });
            row.peak_force = s.peak_force;
            row.time_to_peak = s.time_to_peak;
            row.error_vs_tight = rel(s.peak_force, ref.peak_force);
        } catch (const ComputationError& e) {
            row.status = {report::Outcome::Refused, e.what()};
        }
        table.rows.push_back(row);
    }
}

void add_formula_rows(const std::string& scene, const Case& c, const core::ImpactSummary& tight,
                      const SpeedErrorOptions& opt, SpeedErrorTable& table) {
    const core::DesignScenario scenario = design_scenario(c);
    std::vector<core::FormulaOutcome> outcomes;
    const double all = median_runtime(opt.repeats, [&] { outcomes = core::evaluate_design_formulas(scenario, c.codes); });
    std::size_t evaluated = 0;
    for (const auto& o : outcomes) evaluated += o.evaluated ? 1 : 0;
    const bool comparable = c.model.block.dimension == core::Dimension::Axisymmetric3D;
    for (const auto& o : outcomes) {
        const auto& entry = core::design_formula_entry(o.kind);
        SpeedErrorRow row{
            scene, "formula", std::string(entry.name), 0.0, 0.0, 0.0, std::nullopt, std::nullopt,
            "",    {}};
        if (!o.evaluated) {
            row.status = {report::Outcome::NotRun,
                          "needs " + (o.needs.empty() ? std::string("inputs") : o.needs.front())};
        } else {
            row.runtime_s = all / static_cast<double>(std::max<std::size_t>(evaluated, 1));
            row.peak_force = o.peak_force;
            if (comparable) row.error_vs_tight = rel(o.peak_force, tight.peak_force);
            row.note = std::string(core::confidence_label(o.confidence)) +
                       "; difference from the model, not a numerical error; runtime = one call of all formulas / " +
                       std::to_string(evaluated);
        }
        table.rows.push_back(row);
    }
}

bool has_dem_tables(const std::string& path) { return TomlDocument::from_file(path).root().contains("dem"); }

struct Resolution {
    std::string name;
    double scale; ///< of the particle diameters and the time steps
};

// The DEM rows of a 2D scene at its own resolution, twice as coarse, and (the
// reference) twice as fine. Each resolution has its own packing (cached).
void add_dem_rows(const std::string& scene, const std::string& path, const SpeedErrorOptions& opt,
                  SpeedErrorTable& table) {
    const DemRunCase base = read_dem_run_case_file(path);
    std::vector<Resolution> resolutions{{"coarse", 2.0}, {"case", 1.0}};
    if (opt.finest_dem) resolutions.push_back({"fine (reference)", 0.5});
    std::vector<SpeedErrorRow> rows;
    dem::DemRunResult finest;
    for (const auto& res : resolutions) {
        DemRunCase c = base;
        c.dem.packing.d_min *= res.scale;
        c.dem.packing.d_max *= res.scale;
        c.dem.packing.time_step *= res.scale; // Δt_crit ∝ √(m/k) ∝ d at fixed k (2D discs)
        // The production step scales too, rounded down to a whole fraction of the output
        // interval (the probes sample every output_interval).
        const double steps_per_sample = std::ceil(c.scene.output_interval / (c.dem.world.time_step * res.scale) - 1e-9);
        c.dem.world.time_step = c.scene.output_interval / steps_per_sample;
        const double block_width = 2.0 * c.envelope.max_radius();
        std::string note;
        if (block_width / c.dem.packing.d_max < c.scene.min_size_ratio) {
            c.scene.min_size_ratio = block_width / c.dem.packing.d_max;
            note = fmt::format("D/d_max = {}, below the converged 10–20 of seed paper Sect. 2.4 "
                               "(deliberately coarse)",
                               format_number(c.scene.min_size_ratio, 1, "D/d_max"));
        }
        if (opt.progress)
            opt.progress(fmt::format("{}: DEM {} (d {}–{} m): packing", scene, res.name,
                                     format_number(c.dem.packing.d_min, 3, "d_min"),
                                     format_number(c.dem.packing.d_max, 3, "d_max")));
        const CachedPacking pk = dem_run_packing(c, opt.cache_dir, false);
        if (opt.progress) opt.progress(fmt::format("{}: DEM {}: impact run", scene, res.name));
        const dem::DemRunResult r = dem::run_scene(c.scene, c.envelope, pk.packing, c.dem.world);
        SpeedErrorRow row{scene,
                          "dem",
                          fmt::format("DEM {}, d {}–{} m, {} discs", res.name,
                                      format_number(c.dem.packing.d_min, 3, "d_min"),
                                      format_number(c.dem.packing.d_max, 3, "d_max"),
                                      r.scene.sand_discs),
                          r.summary.runtime_s,
                          r.summary.peak_impact_force,
                          r.summary.time_to_peak,
                          std::nullopt,
                          std::nullopt,
                          note,
                          {}};
        if (!row.note.empty()) row.note += "; ";
        row.note +=
            fmt::format("{} ms simulated; packing {}",
                        format_number(units::to_ms(r.summary.duration), 0, "simulated time"),
                        pk.from_cache ? "from the cache" : "generated");
        rows.push_back(row);
        finest = r;
    }
    const double reference = finest.summary.peak_impact_force;
    for (auto& row : rows) {
        row.error_vs_finest_dem = rel(row.peak_force, reference);
        table.rows.push_back(row);
    }
    // The model on the DEM's scene (its density, the block of discs' rounding) against
    // the finest DEM: model error, not numerical error.
    core::ImpactModel model = base.model.model;
    model.block.profile = base.envelope;
    model.density = finest.scene.density;
    const std::size_t first = table.rows.size();
    add_model_rows(scene, model,
                   fmt::format(", DEM scene (ρ = {} kg/m³, Vσ = {} m/s)",
                               format_number(model.density, 0, "ρ"),
                               format_number(model.wave_speed, 1, "Vσ")),
                   opt, table);
    for (std::size_t i = first; i < table.rows.size(); ++i)
        if (table.rows[i].peak_force > 0.0) table.rows[i].error_vs_finest_dem = rel(table.rows[i].peak_force, reference);
}

} // namespace

SpeedErrorTable run_speed_error(const std::vector<std::string>& case_files, const SpeedErrorOptions& opt) {
    SpeedErrorTable table;
    for (const auto& path : case_files) {
        const Case c = read_case_file(path);
        const std::string scene = std::filesystem::path(path).stem().string();
        if (opt.progress) opt.progress(scene + ": analytical model and design formulas");
        core::SolverSettings tight;
        tight.rtol = 1e-13;
        const core::ImpactSummary ref = core::simulate_impact(c.model, tight).summary;
        add_model_rows(scene, c.model, "", opt, table);
        add_formula_rows(scene, c, ref, opt, table);
        if (opt.dem && c.model.block.dimension == core::Dimension::Plane2D && has_dem_tables(path))
            add_dem_rows(scene, path, opt, table);
    }
    table.notes.push_back("error_vs_tight: against the adaptive integrator at rtol = 1e-13 on the same model");
    table.notes.push_back(
        "error_vs_finest_dem: against the finest DEM of the scene (peak of its moving average); "
        "for the model rows that is the model's error, for the DEM rows the resolution's");
    table.notes.push_back("one packing per DEM resolution (the case's seed): the differences between resolutions "
                          "include the packing-to-packing scatter of one realisation, which this table does not estimate");
    table.notes.push_back("runtimes: median wall clock of one evaluation in this process (DEM: one run, packing "
                          "from the cache excluded); the machine is shared: compare ratios within one run");
    return table;
}

report::Document speed_error_document(const SpeedErrorTable& t, const std::string& machine) {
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
    report::Table rows{"rows",
                       "",
                       {text_column("scene", "scene"),
                        text_column("family", "family", show::machine),
                        text_column("method", "method"), runtime, peak, time_to_peak, vs_tight,
                        vs_dem, text_column("note", "note", show::human | show::json)},
                       {},
                       report::StatusColumn{"status", "status", "status_reason", ""}};
    for (const auto& r : t.rows)
        rows.add_row({Cell::text(r.scene), Cell::text(r.family), Cell::text(r.method),
                      Cell::number(r.runtime_s), Cell::number(r.peak_force),
                      Cell::number(r.time_to_peak), Cell::number(r.error_vs_tight),
                      Cell::number(r.error_vs_finest_dem), Cell::text(r.note)},
                     r.status);
    doc.add(rows);
    doc.add(report::notes_list(t.notes));
    return doc;
}

std::string format_speed_error(const SpeedErrorTable& t, ReportFormat format,
                               const std::string& machine) {
    return report::render(speed_error_document(t, machine), format);
}

plot::Figure speed_error_figure(const SpeedErrorTable& t) {
    plot::Series model_tight{"model vs tight model", {}, {}, plot::Series::Style::Points};
    plot::Series model_dem{"model vs finest DEM", {}, {}, plot::Series::Style::Points};
    plot::Series dem_dem{"DEM vs finest DEM", {}, {}, plot::Series::Style::Points};
    plot::Series formulas{"formulas vs model (3D)", {}, {}, plot::Series::Style::Points};
    for (const auto& r : t.rows) {
        if (!(r.runtime_s > 0.0)) continue;
        auto add = [&](plot::Series& s, const std::optional<double>& e) {
            if (e && *e > 0.0) {
                s.x.push_back(r.runtime_s);
                s.y.push_back(*e);
            }
        };
        if (r.family == "model") {
            add(model_tight, r.error_vs_tight);
            add(model_dem, r.error_vs_finest_dem);
        } else if (r.family == "dem") {
            add(dem_dem, r.error_vs_finest_dem);
        } else {
            add(formulas, r.error_vs_tight);
        }
    }
    plot::Panel p{"peak force: error against runtime", "runtime [s]", "relative error of the peak force [-]", {}, {}, true, true, true};
    for (auto* s : {&model_tight, &model_dem, &dem_dem, &formulas})
        if (!s->x.empty()) p.series.push_back(*s);
    plot::Figure f;
    f.title = "speed against error";
    f.panels.push_back(p);
    f.panel_height_px = 520;
    return f;
}

std::string machine_description() {
    std::ifstream cpu("/proc/cpuinfo");
    std::string line, model = "unknown CPU";
    while (std::getline(cpu, line))
        if (line.rfind("model name", 0) == 0) {
            model = line.substr(line.find(':') + 2);
            break;
        }
    return fmt::format("{}, {} online cores, {} {}, build type {}", model, std::thread::hardware_concurrency(),
#if defined(__clang__)
                       "clang",
#else
                       "g++",
#endif
                       __VERSION__, ROCKSHED_BUILD_TYPE);
}

} // namespace rockshed::io
