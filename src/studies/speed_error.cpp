// Speed against error: every method on every scene, timed, against the tight model and
// the finest DEM of the scene.
#include "rockshed/studies/speed_error.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/statistics.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace rockshed::studies {

namespace {

template <class F> double median_runtime(int repeats, F&& f) {
    std::vector<double> t;
    for (int i = 0; i < std::max(1, repeats); ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return core::median(std::move(t));
}

double rel(double a, double b) {
    return std::abs(a - b) / std::abs(b);
}

core::ImpactSummary tight_summary(const core::ImpactModel& model) {
    core::SolverSettings tight;
    tight.rtol = tight_rtol;
    return core::simulate_impact(model, tight).summary;
}

void report(const SpeedErrorSettings& s, const std::string& scene, SpeedErrorProgress::Stage stage,
            DemResolution resolution = DemResolution::Case, const dem::PackingParams* p = nullptr) {
    if (s.progress)
        s.progress({scene, stage, resolution, p ? p->d_min : 0.0, p ? p->d_max : 0.0});
}

// The model rows of one scene: every integrator setting, timed, against the tight
// reference of the same model.
void add_model_rows(const std::string& scene, const core::ImpactModel& model, bool on_dem_scene,
                    const SpeedErrorSettings& settings, SpeedErrorTable& table) {
    const core::ImpactSummary ref = tight_summary(model);
    for (const core::SolverSettings& solver : timed_solvers()) {
        SpeedErrorRow row;
        row.scene = scene;
        row.method = ModelMethod{solver, on_dem_scene, model.density, model.wave_speed};
        try {
            core::ImpactSummary s;
            row.runtime_s = median_runtime(
                settings.repeats, [&] { s = core::simulate_impact(model, solver).summary; });
            row.peak_force = s.peak_force;
            row.time_to_peak = s.time_to_peak;
            row.error_vs_tight = rel(s.peak_force, ref.peak_force);
        } catch (const ComputationError& e) {
            row.outcome = MethodOutcome::Refused;
            row.reason = e.what();
        }
        table.rows.push_back(std::move(row));
    }
}

// The formula rows: one timed call of all formulas, its runtime shared among those it
// evaluated. Against the tight model only in 3D (the formulas give a force, not a force
// per metre).
void add_formula_rows(const SpeedErrorScene& sc, const core::ImpactSummary& tight,
                      const SpeedErrorSettings& settings, SpeedErrorTable& table) {
    std::vector<core::FormulaOutcome> outcomes;
    const double all = median_runtime(settings.repeats, [&] {
        outcomes = core::evaluate_design_formulas(sc.formulas, sc.codes);
    });
    const auto evaluated = static_cast<std::size_t>(
        std::count_if(outcomes.begin(), outcomes.end(),
                      [](const core::FormulaOutcome& o) { return o.evaluated; }));
    const bool comparable = sc.model.block.dimension == core::Dimension::Axisymmetric3D;
    for (const auto& o : outcomes) {
        SpeedErrorRow row;
        row.scene = sc.name;
        row.method = FormulaMethod{o.kind, o.confidence, evaluated};
        if (!o.evaluated) {
            row.outcome = MethodOutcome::NotRun;
            row.reason = "needs " + (o.needs.empty() ? std::string("inputs") : o.needs.front());
        } else {
            row.runtime_s = all / static_cast<double>(std::max<std::size_t>(evaluated, 1));
            row.peak_force = o.peak_force;
            if (comparable)
                row.error_vs_tight = rel(o.peak_force, tight.peak_force);
        }
        table.rows.push_back(std::move(row));
    }
}

// The DEM rows of a scene at each resolution (each on its own packing), against the
// finest; then the model on the DEM's scene against the finest DEM: model error, not
// numerical error.
void add_dem_rows(const SpeedErrorScene& sc, const SpeedErrorSettings& settings,
                  SpeedErrorTable& table) {
    if (!sc.packings)
        throw std::invalid_argument("speed against error: scene " + sc.name +
                                    " has a DEM scene but no packing source");
    std::vector<DemResolution> resolutions{DemResolution::Coarse, DemResolution::Case};
    if (settings.finest_dem)
        resolutions.push_back(DemResolution::Fine);
    std::vector<SpeedErrorRow> rows;
    dem::DemRunResult finest;
    for (const DemResolution res : resolutions) {
        const SceneCase c = at_resolution(*sc.dem, res);
        report(settings, sc.name, SpeedErrorProgress::Stage::DemPacking, res, &c.packing);
        const dem::Packing packing = sc.packings(c.packing);
        report(settings, sc.name, SpeedErrorProgress::Stage::DemRun, res, &c.packing);
        dem::DemRunResult r = dem::run_scene(c.scene, c.envelope, packing, c.world);
        DemMethod m{res, c.packing, r.scene.sand_discs, r.summary.duration, std::nullopt};
        if (c.scene.min_size_ratio < sc.dem->scene.min_size_ratio)
            m.coarse_size_ratio = c.scene.min_size_ratio;
        SpeedErrorRow row;
        row.scene = sc.name;
        row.method = m;
        row.runtime_s = r.summary.runtime_s;
        row.peak_force = r.summary.peak_impact_force;
        row.time_to_peak = r.summary.time_to_peak;
        rows.push_back(std::move(row));
        finest = std::move(r);
    }
    const double reference = finest.summary.peak_impact_force;
    for (auto& row : rows) {
        row.error_vs_finest_dem = rel(row.peak_force, reference);
        table.rows.push_back(std::move(row));
    }
    const std::size_t first = table.rows.size();
    add_model_rows(sc.name, model_on_dem_scene(*sc.dem, finest.scene.density), true, settings,
                   table);
    for (std::size_t i = first; i < table.rows.size(); ++i)
        if (table.rows[i].peak_force > 0.0)
            table.rows[i].error_vs_finest_dem = rel(table.rows[i].peak_force, reference);
}

} // namespace

double resolution_scale(DemResolution r) {
    switch (r) {
    case DemResolution::Coarse:
        return 2.0;
    case DemResolution::Case:
        return 1.0;
    case DemResolution::Fine:
        return 0.5;
    }
    throw std::logic_error("resolution_scale: unknown resolution");
}

std::vector<core::SolverSettings> timed_solvers() {
    std::vector<core::SolverSettings> out;
    for (double rtol : {1e-6, 1e-10}) {
        core::SolverSettings s;
        s.rtol = rtol;
        out.push_back(s);
    }
    for (double dt : {2e-4, 5e-5, 1e-5}) {
        core::SolverSettings s;
        s.integrator = core::Integrator::Paper;
        s.dt = dt;
        s.duration = 0.1; // the paper's 100 ms
        out.push_back(s);
    }
    return out;
}

SceneCase at_resolution(const SceneCase& base, DemResolution r) {
    const double scale = resolution_scale(r);
    SceneCase c = base;
    c.packing.d_min *= scale;
    c.packing.d_max *= scale;
    c.packing.time_step *= scale; // Δt_crit ∝ √(m/k) ∝ d at fixed k (2D discs)
    const double steps_per_sample =
        std::ceil(c.scene.output_interval / (c.world.time_step * scale) - 1e-9);
    c.world.time_step = c.scene.output_interval / steps_per_sample;
    const double block_width = 2.0 * c.envelope.max_radius();
    if (block_width / c.packing.d_max < c.scene.min_size_ratio)
        c.scene.min_size_ratio = block_width / c.packing.d_max;
    return c;
}

SpeedErrorTable run_speed_error(const std::vector<SpeedErrorScene>& scenes,
                                const SpeedErrorSettings& settings) {
    SpeedErrorTable table;
    for (const SpeedErrorScene& sc : scenes) {
        report(settings, sc.name, SpeedErrorProgress::Stage::Analytical);
        const core::ImpactSummary ref = tight_summary(sc.model);
        add_model_rows(sc.name, sc.model, false, settings, table);
        add_formula_rows(sc, ref, settings, table);
        if (settings.dem && sc.dem)
            add_dem_rows(sc, settings, table);
    }
    return table;
}

} // namespace rockshed::studies
