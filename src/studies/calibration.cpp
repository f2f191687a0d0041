// `dem calibrate`: three definitions of Vσ on a case's calibration scenes over packing
// seeds, the recommended one, and the k_n search for a target.
#include "rockshed/studies/calibration.hpp"

#include "rockshed/core/error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace rockshed::studies {

namespace {

CheckRunKind run_kind(dem::WaveSpeedDefinition d) {
    switch (d) {
    case dem::WaveSpeedDefinition::Arrival:
        return CheckRunKind::Arrival;
    case dem::WaveSpeedDefinition::Loading:
        return CheckRunKind::LoadingFit;
    case dem::WaveSpeedDefinition::Waveform:
        break;
    }
    return CheckRunKind::Waveform;
}

std::string velocity_text(double v) {
    const double r = std::round(v * 100.0) / 100.0;
    std::string s = std::to_string(r);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.')
        s.pop_back();
    return s;
}

// Runs `scenes` with run_scenes, telling `progress` "LABEL: STAGE" per scene.
std::vector<dem::DemRunResult> run_labelled(const std::vector<SceneCase>& scenes,
                                            const std::vector<std::string>& labels,
                                            const PackingSource& packings, unsigned jobs,
                                            const StudyProgress& progress) {
    EnsembleProgress p;
    if (progress)
        p = [&](std::size_t i, const std::string& stage) { progress(labels[i] + ": " + stage); };
    return run_scenes(scenes, packings, jobs, p);
}

// The calibration of one seed from its free fall and its loading runs.
SeedCalibration seed_calibration(const SceneCase& c, std::uint64_t seed,
                                 dem::DemRunResult free_fall, const std::vector<double>& velocities,
                                 const std::vector<dem::DemRunResult>& loading) {
    SeedCalibration s;
    s.seed = seed;
    dem::WaveSpeedCalibration& cal = s.calibration;
    cal.density = free_fall.scene.density;
    cal.wave_speed_arrival = free_fall.summary.wave_speed_arrival;
    cal.runtime_s = free_fall.summary.runtime_s;
    for (std::size_t i = 0; i < velocities.size(); ++i) {
        for (const std::string& w : loading[i].summary.warnings)
            cal.warnings.push_back("seed " + std::to_string(seed) +
                                   ", v = " + velocity_text(velocities[i]) + " m/s: " + w);
        cal.loading.push_back(dem::loading_point(velocities[i], loading[i]));
        cal.runtime_s += loading[i].summary.runtime_s;
    }
    dem::fit_loading(cal);
    cal.free_fall = std::move(free_fall);
    s.first_wave_end = first_wave_end(cal.free_fall);
    s.model = model_on_dem_scene(c, cal.density);
    WaveformFitSettings fit;
    if (cal.wave_speed_loading > 0.0)
        fit.start = cal.wave_speed_loading; // near the optimum: a short bracket
    s.waveform = fit_waveform_wave_speed(s.model, c.solver, cal.free_fall, s.first_wave_end, fit);
    return s;
}

double definition_value(const SeedCalibration& s, dem::WaveSpeedDefinition d) {
    switch (d) {
    case dem::WaveSpeedDefinition::Arrival:
        return s.calibration.wave_speed_arrival;
    case dem::WaveSpeedDefinition::Loading:
        return s.calibration.wave_speed_loading;
    case dem::WaveSpeedDefinition::Waveform:
        break;
    }
    return s.waveform.wave_speed;
}

// Each definition's mean Vσ in the model against every seed and against the mean DEM.
void score_definitions(CalibrationResult& r, const SceneCase& c) {
    for (const auto d : {dem::WaveSpeedDefinition::Arrival, dem::WaveSpeedDefinition::Loading,
                         dem::WaveSpeedDefinition::Waveform}) {
        DefinitionScore score;
        score.definition = d;
        std::vector<double> values;
        for (const SeedCalibration& s : r.runs)
            values.push_back(definition_value(s, d));
        score.wave_speed = seed_statistics(values);
        const double vs = score.wave_speed.mean;
        if (std::any_of(values.begin(), values.end(), [](double v) { return !(v > 0.0); }))
            continue; // not measured on every seed (e.g. no loading window): not a candidate
        for (const SeedCalibration& s : r.runs) {
            score.per_seed.push_back(check_run(run_kind(d), vs, s.model, c.solver,
                                               s.calibration.free_fall, s.first_wave_end));
            score.score += score.per_seed.back().score() / static_cast<double>(r.runs.size());
        }
        score.against_mean =
            check_run(run_kind(d), vs, r.model, c.solver, r.mean_dem, r.mean_first_wave_end);
        r.definitions.push_back(std::move(score));
        if (r.definitions.back().score < r.definitions[r.recommended].score)
            r.recommended = r.definitions.size() - 1;
    }
}

// The k_n search on the first seed's packing; the waveform definition measures Vσ by
// the model's fit to a free fall under each k_n.
dem::StiffnessSearch stiffness_search(const SceneCase& c, const CalibrationResult& r,
                                      const PackingSource& packings,
                                      const dem::CalibrationCallbacks& cb) {
    dem::CalibrationScenes sc = calibration_scenes(c);
    if (r.runs.front().calibration.wave_speed_arrival > 0.0)
        sc.wave_speed_guess = r.runs.front().calibration.wave_speed_arrival;
    const dem::Packing packing = packings(c.packing);
    const double target = *c.calibration.target_wave_speed;
    const dem::StiffnessSearchSettings& set = c.calibration.search;
    if (c.calibration.definition != dem::WaveSpeedDefinition::Waveform)
        return dem::find_stiffness_for_wave_speed(target, c.calibration.definition, sc, packing,
                                                  c.world, set, cb);
    const dem::WaveSpeedMeasure waveform = [&](double kn) {
        const dem::WorldSettings ws = dem::with_normal_stiffness(c.world, kn, packing);
        const dem::Packing settled = dem::resettle(packing, ws, set.resettle_time);
        const dem::DemRunResult ff =
            dem::run_scene(sc.free_fall, sc.free_fall_envelope, settled, ws, cb.run);
        const core::ImpactModel m = model_on_dem_scene(c, settled.report.interior.dry_density);
        return fit_waveform_wave_speed(m, c.solver, ff, first_wave_end(ff)).wave_speed;
    };
    return dem::find_stiffness_for_wave_speed(target, c.calibration.definition, waveform, c.world,
                                              set, cb);
}

} // namespace

const DefinitionScore& CalibrationResult::definition(dem::WaveSpeedDefinition d) const {
    for (const DefinitionScore& s : definitions)
        if (s.definition == d)
            return s;
    throw std::out_of_range("CalibrationResult: no score of that definition");
}

SceneCase free_fall_case(const SceneCase& c) {
    const dem::CalibrationScenes sc = calibration_scenes(c);
    SceneCase f = c;
    f.scene = sc.free_fall;
    f.envelope = sc.free_fall_envelope;
    return f;
}

std::vector<SceneEnsemble> run_free_fall_ensembles(const std::vector<SceneCase>& scenes,
                                                   std::size_t seeds, const PackingSource& packings,
                                                   unsigned jobs, const StudyProgress& progress) {
    if (seeds == 0)
        throw ParameterError("seeds", "at least one packing seed");
    std::vector<SceneCase> all;
    std::vector<std::string> labels;
    std::vector<SceneEnsemble> out(scenes.size());
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        out[i].seeds = packing_seeds(scenes[i].packing.seed, seeds);
        for (const std::uint64_t seed : out[i].seeds) {
            all.push_back(with_packing_seed(free_fall_case(scenes[i]), seed));
            labels.push_back("scene " + std::to_string(i + 1) + ", seed " + std::to_string(seed) +
                             ", free fall");
        }
    }
    std::vector<dem::DemRunResult> runs = run_labelled(all, labels, packings, jobs, progress);
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        SceneEnsemble& e = out[i];
        std::vector<double> peaks, densities;
        for (std::size_t k = 0; k < seeds; ++k) {
            e.runs.push_back(std::move(runs[i * seeds + k]));
            peaks.push_back(e.runs.back().summary.peak_impact_force);
            densities.push_back(e.runs.back().scene.density);
        }
        e.mean = mean_free_fall(e.runs);
        e.mean_first_wave_end = mean_first_wave_end(e.mean);
        e.peak_force = seed_statistics(peaks);
        e.density = seed_statistics(densities);
    }
    return out;
}

std::vector<SceneCase> loading_cases(const SceneCase& c, std::uint64_t seed, double arrival) {
    const dem::CalibrationScenes sc = calibration_scenes(c);
    std::vector<SceneCase> out;
    for (const double v : sc.velocities) {
        SceneCase l = with_packing_seed(c, seed);
        l.scene = dem::loading_scene(sc.loading, v, c.packing.thickness,
                                     arrival > 0.0 ? arrival : sc.wave_speed_guess);
        l.envelope = sc.loading_envelope;
        out.push_back(std::move(l));
    }
    return out;
}

CalibrationResult run_calibration(const SceneCase& c, const PackingSource& packings, unsigned jobs,
                                  const StudyProgress& progress,
                                  const dem::CalibrationCallbacks& search_callbacks) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t n = c.calibration.seeds;
    SceneEnsemble ff = std::move(run_free_fall_ensembles({c}, n, packings, jobs, progress).front());
    CalibrationResult r;
    r.seeds = ff.seeds;
    // The loading runs of every seed, each sized by its seed's arrival speed.
    const dem::CalibrationScenes sc = calibration_scenes(c);
    if (sc.velocities.empty())
        throw ParameterError("velocities", "at least one loading velocity");
    std::vector<SceneCase> loading;
    std::vector<std::string> labels;
    for (std::size_t k = 0; k < n; ++k) {
        for (SceneCase& l : loading_cases(c, r.seeds[k], ff.runs[k].summary.wave_speed_arrival)) {
            labels.push_back("seed " + std::to_string(r.seeds[k]) + ", constant velocity " +
                             velocity_text(l.scene.velocity) + " m/s");
            loading.push_back(std::move(l));
        }
    }
    const std::vector<dem::DemRunResult> lr =
        run_labelled(loading, labels, packings, jobs, progress);
    const std::size_t nv = sc.velocities.size();
    for (std::size_t k = 0; k < n; ++k) {
        const std::vector<dem::DemRunResult> mine(lr.begin() + static_cast<long>(k * nv),
                                                  lr.begin() + static_cast<long>((k + 1) * nv));
        r.runs.push_back(
            seed_calibration(c, r.seeds[k], std::move(ff.runs[k]), sc.velocities, mine));
    }
    r.peak_force = ff.peak_force;
    r.density = ff.density;
    r.mean_dem = std::move(ff.mean);
    r.mean_first_wave_end = ff.mean_first_wave_end;
    r.model = model_on_dem_scene(c, r.density.mean);
    score_definitions(r, c);
    if (r.definitions.empty())
        throw ComputationError("calibration: no definition of Vsigma gave a value");
    if (c.calibration.target_wave_speed)
        r.search = stiffness_search(c, r, packings, search_callbacks);
    r.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.engine_name = c.engine_name;
    return r;
}

} // namespace rockshed::studies
