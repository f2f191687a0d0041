// `rockshed check`: the analytical model (seed paper Sect. 5.1) against the DEM on the
// same scene (Sect. 5.2, Fig. 14), with each definition of Vσ.
#include "rockshed/io/dem_check.hpp"

#include "rockshed/io/dem_run.hpp"

#include "rockshed/core/impact_model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace rockshed::io {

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

CheckResult run_check(const DemRunCase& c, const dem::Packing& packing,
                      const dem::RunCallbacks& cb) {
    CheckResult r;
    const dem::CalibrationScenes sc = calibration_scenes(c);
    dem::CalibrationCallbacks ccb;
    ccb.run = cb;
    r.calibration = dem::calibrate_wave_speed(sc, packing, c.dem.world, ccb);
    r.dem = r.calibration.free_fall;

    // The DEM's first wave: from the contact to the trough before the second wave (the
    // wave reflected from the base, seed paper Sect. 5.2.2; dem::read_first_wave).
    const dem::DemRunSummary& d = r.dem.summary;
    r.first_wave_end = d.first_wave_end;

    r.model = c.model.model;
    r.model.block.profile = c.envelope;    // the disc envelope's A'(S)
    r.model.density = r.dem.scene.density; // the DEM cushion's ρ
    r.model.impact_velocity = sc.free_fall.velocity;
    core::SolverSettings solver = c.model.solver;
    std::vector<std::pair<CheckRunKind, double>> speeds{
        {CheckRunKind::Arrival, d.wave_speed_arrival},
        {CheckRunKind::LoadingFit, r.calibration.wave_speed_loading},
    };
    for (const dem::LoadingPoint& p : r.calibration.loading)
        if (std::abs(p.velocity - sc.free_fall.velocity) <= 1e-6 * sc.free_fall.velocity)
            speeds.push_back({CheckRunKind::LoadingAtImpact, p.wave_speed});
    speeds.push_back({CheckRunKind::Case, c.model.model.wave_speed});
    double best = 1e300;
    for (const auto& [kind, vs] : speeds) {
        if (!(vs > 0.0))
            continue;
        CheckRun run;
        run.kind = kind;
        run.wave_speed = vs;
        core::ImpactModel m = r.model;
        m.wave_speed = vs;
        const auto t0 = std::chrono::steady_clock::now();
        run.model = core::simulate_impact(m, solver);
        run.runtime_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        run.peak_force_error =
            (run.model.summary.peak_force - d.peak_impact_force) / d.peak_impact_force;
        run.time_to_peak_error = run.model.summary.time_to_peak - d.time_to_peak;
        double num = 0.0, den = 0.0;
        for (const dem::DemSample& s : r.dem.samples) {
            if (s.time <= 0.0 || s.time > r.first_wave_end)
                continue;
            const double e = model_force(run.model, s.time) - s.impact_force_avg;
            num += e * e;
            den += s.impact_force_avg * s.impact_force_avg;
        }
        run.first_wave_l2_error = den > 0.0 ? std::sqrt(num / den) : 0.0;
        run.penetration_error =
            (run.model.summary.penetration_at_end - d.max_penetration) / d.max_penetration;
        if (run.first_wave_l2_error < best) {
            best = run.first_wave_l2_error;
            r.best = r.runs.size();
        }
        r.runs.push_back(std::move(run));
    }
    if (r.runs.empty())
        throw std::runtime_error("check: no wave speed to run the model with");
    return r;
}

} // namespace rockshed::io
