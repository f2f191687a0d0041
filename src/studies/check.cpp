// The analytical model (seed paper Sect. 5.1) against the DEM on the same scene (Sect.
// 5.2, Fig. 14), with each definition of Vσ.
#include "rockshed/studies/check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace rockshed::studies {

namespace {

// The model's force at time t (linear between its samples; its last value beyond).
double model_force(const core::ImpactResult& m, double t) {
    const auto& w = m.waveform;
    if (w.empty())
        return 0.0;
    if (t <= w.front().time)
        return w.front().force;
    if (t >= w.back().time)
        return w.back().force;
    const auto it = std::lower_bound(
        w.begin(), w.end(), t, [](const core::WaveformSample& s, double x) { return s.time < x; });
    const auto& b = *it;
    const auto& a = *(it - 1);
    const double f = (t - a.time) / (b.time - a.time);
    return a.force + f * (b.force - a.force);
}

} // namespace

std::string_view check_run_name(CheckRunKind kind) {
    switch (kind) {
    case CheckRunKind::Arrival:
        return "arrival (DEM free fall, T/t_p)";
    case CheckRunKind::LoadingFit:
        return "loading (DEM, fit sigma = rho Vsigma v over the velocities)";
    case CheckRunKind::LoadingAtImpact:
        return "loading (DEM, constant velocity at v0 only)";
    case CheckRunKind::Case:
        return "case [cushion] wave_speed";
    }
    throw std::logic_error("check_run_name: unknown kind");
}

const CheckRun* CheckResult::run(CheckRunKind kind) const {
    for (const CheckRun& r : runs)
        if (r.kind == kind)
            return &r;
    return nullptr;
}

double first_wave_end(const dem::DemRunResult& dem) {
    // The trough rule is the DEM's own read-out (dem::read_first_wave), as in the run's summary.
    if (dem.samples.empty())
        return 0.0;
    const dem::DemRunSummary& d = dem.summary;
    return dem::read_first_wave(dem.samples, d.peak_impact_force, d.time_to_peak).end;
}

double first_wave_l2_error(const core::ImpactResult& model, const std::vector<dem::DemSample>& dem,
                           double end) {
    double num = 0.0, den = 0.0;
    for (const dem::DemSample& s : dem) {
        if (s.time <= 0.0 || s.time > end)
            continue;
        const double e = model_force(model, s.time) - s.impact_force_avg;
        num += e * e;
        den += s.impact_force_avg * s.impact_force_avg;
    }
    return den > 0.0 ? std::sqrt(num / den) : 0.0;
}

CheckRun check_run(CheckRunKind kind, double wave_speed, const core::ImpactModel& model,
                   const core::SolverSettings& solver, const dem::DemRunResult& dem,
                   double first_wave_end) {
    const dem::DemRunSummary& d = dem.summary;
    CheckRun run;
    run.kind = kind;
    run.wave_speed = wave_speed;
    core::ImpactModel m = model;
    m.wave_speed = wave_speed;
    const auto t0 = std::chrono::steady_clock::now();
    run.model = core::simulate_impact(m, solver);
    run.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.peak_force_error =
        (run.model.summary.peak_force - d.peak_impact_force) / d.peak_impact_force;
    run.time_to_peak_error = run.model.summary.time_to_peak - d.time_to_peak;
    run.first_wave_l2_error = first_wave_l2_error(run.model, dem.samples, first_wave_end);
    run.penetration_error =
        (run.model.summary.penetration_at_end - d.max_penetration) / d.max_penetration;
    return run;
}

CheckResult run_check(const SceneCase& c, const PackingSource& packings,
                      const dem::RunCallbacks& callbacks) {
    CheckResult r;
    const dem::CalibrationScenes sc = calibration_scenes(c);
    dem::CalibrationCallbacks ccb;
    ccb.run = callbacks;
    r.calibration = dem::calibrate_wave_speed(sc, packings(c.packing), c.world, ccb);
    r.dem = r.calibration.free_fall;
    r.first_wave_end = first_wave_end(r.dem);
    r.model = model_on_dem_scene(c, r.dem.scene.density); // at v0 of the free fall

    const double v0 = sc.free_fall.velocity;
    std::vector<std::pair<CheckRunKind, double>> speeds{
        {CheckRunKind::Arrival, r.dem.summary.wave_speed_arrival},
        {CheckRunKind::LoadingFit, r.calibration.wave_speed_loading},
    };
    for (const dem::LoadingPoint& p : r.calibration.loading)
        if (std::abs(p.velocity - v0) <= 1e-6 * v0)
            speeds.push_back({CheckRunKind::LoadingAtImpact, p.wave_speed});
    speeds.push_back({CheckRunKind::Case, c.model.wave_speed});
    for (const auto& [kind, vs] : speeds) {
        if (!(vs > 0.0))
            continue;
        r.runs.push_back(check_run(kind, vs, r.model, c.solver, r.dem, r.first_wave_end));
        if (r.runs.back().first_wave_l2_error < r.runs[r.best].first_wave_l2_error)
            r.best = r.runs.size() - 1;
    }
    if (r.runs.empty())
        throw std::runtime_error("check: no wave speed to run the model with");
    return r;
}

} // namespace rockshed::studies
