// The analytical model (seed paper Sect. 5.1) against the DEM on the same scene (Sect.
// 5.2, Fig. 14), with each definition of Vσ, and the cross-validation on other scenes.
#include "rockshed/studies/check.hpp"

#include <cmath>
#include <utility>

namespace rockshed::studies {

const CheckRun* CheckResult::run(CheckRunKind kind) const {
    for (const CheckRun& r : runs)
        if (r.kind == kind)
            return &r;
    return nullptr;
}

CheckResult run_check(const SceneCase& c, const PackingSource& packings, unsigned jobs,
                      const StudyProgress& progress) {
    SceneCase without_search = c;
    without_search.calibration.target_wave_speed.reset();
    CheckResult r;
    r.calibration = run_calibration(without_search, packings, jobs, progress);
    const CalibrationResult& cal = r.calibration;
    for (const DefinitionScore& d : cal.definitions)
        if (d.wave_speed.mean > 0.0)
            r.runs.push_back(d.against_mean);
    // The loading run at the impact velocity alone, its mean over the seeds.
    const double v0 = c.scene.velocity;
    double at_v0 = 0.0;
    for (const SeedCalibration& s : cal.runs)
        for (const dem::LoadingPoint& p : s.calibration.loading)
            if (std::abs(p.velocity - v0) <= 1e-6 * v0 && p.samples > 0)
                at_v0 += p.wave_speed / static_cast<double>(cal.runs.size());
    const auto add = [&](CheckRunKind kind, double vs) {
        if (vs > 0.0)
            r.runs.push_back(
                check_run(kind, vs, cal.model, c.solver, cal.mean_dem, cal.mean_first_wave_end));
    };
    add(CheckRunKind::LoadingAtImpact, at_v0);
    add(CheckRunKind::Case, c.model.wave_speed);
    for (std::size_t i = 0; i < r.runs.size(); ++i)
        if (r.runs[i].kind == cal.recommendation().against_mean.kind)
            r.best = i;
    return r;
}

std::vector<Prediction> predict_scenes(const std::vector<SceneCase>& scenes, double wave_speed,
                                       std::size_t seeds, const PackingSource& packings,
                                       unsigned jobs, const StudyProgress& progress) {
    std::vector<SceneEnsemble> ensembles =
        run_free_fall_ensembles(scenes, seeds, packings, jobs, progress);
    std::vector<Prediction> out;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        Prediction p;
        p.dem = std::move(ensembles[i]);
        const core::ImpactModel m = model_on_dem_scene(scenes[i], p.dem.density.mean);
        p.model = check_run(CheckRunKind::Calibrated, wave_speed, m, scenes[i].solver, p.dem.mean,
                            p.dem.mean_first_wave_end);
        for (const dem::DemRunResult& run : p.dem.runs)
            if (run.summary.second_wave_found) {
                ++p.second_wave_seeds;
                p.second_wave_peak += run.summary.second_wave_peak_force;
                p.second_wave_time += run.summary.second_wave_time;
            }
        if (p.second_wave_seeds > 0) {
            p.second_wave_peak /= static_cast<double>(p.second_wave_seeds);
            p.second_wave_time /= static_cast<double>(p.second_wave_seeds);
        }
        out.push_back(std::move(p));
    }
    return out;
}

} // namespace rockshed::studies
