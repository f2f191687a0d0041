#include "rockshed/dem/calibration.hpp"

#include "message_text.hpp"
#include "rockshed/core/error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace rockshed::dem {

namespace {

std::string num(double x) {
    return detail::num(x, 4);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

SceneParams loading_scene(const SceneParams& base, double v, double thickness,
                          double reflection_speed) {
    SceneParams p = base;
    p.mode = LoadingMode::ConstantVelocity;
    p.velocity = v;
    // Past the return of the reflected wave, 2T/c, for runs whose own arrival speed is
    // down to 2/3 of c (slower runs cross the layer slower: docs/validation.md).
    const double t_reflect = 3.0 * thickness / reflection_speed;
    p.duration = std::min(t_reflect, 0.5 * thickness / v) + p.gap / v;
    p.duration = std::ceil(p.duration / p.output_interval) * p.output_interval;
    return p;
}

const char* definition_keyword(WaveSpeedDefinition d) {
    switch (d) {
    case WaveSpeedDefinition::Arrival:
        return "arrival";
    case WaveSpeedDefinition::Loading:
        return "loading";
    case WaveSpeedDefinition::Waveform:
        return "waveform";
    }
    return "arrival";
}

StressVelocityFit fit_stress_velocity(const std::vector<double>& v, const std::vector<double>& s) {
    if (v.empty() || v.size() != s.size())
        throw ParameterError("velocities", "the fit needs at least one (velocity, stress) pair");
    StressVelocityFit f;
    double svv = 0.0, svs = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i)
        svv += v[i] * v[i], svs += v[i] * s[i];
    f.slope_origin = svs / svv; // least squares through the origin: s = Σ v σ / Σ v²
    double ss = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        f.residuals_origin.push_back(s[i] - f.slope_origin * v[i]);
        ss += f.residuals_origin.back() * f.residuals_origin.back();
    }
    f.rms_residual_origin = std::sqrt(ss / static_cast<double>(v.size()));
    if (v.size() >= 2) {
        const double n = static_cast<double>(v.size());
        double mv = 0.0, ms = 0.0;
        for (std::size_t i = 0; i < v.size(); ++i)
            mv += v[i] / n, ms += s[i] / n;
        double cvv = 0.0, cvs = 0.0, css = 0.0;
        for (std::size_t i = 0; i < v.size(); ++i)
            cvv += (v[i] - mv) * (v[i] - mv), cvs += (v[i] - mv) * (s[i] - ms),
                css += (s[i] - ms) * (s[i] - ms);
        if (cvv > 0.0) {
            f.slope = cvs / cvv;
            f.intercept = ms - f.slope * mv;
            f.r_squared = css > 0.0 ? cvs * cvs / (cvv * css) : 1.0;
        }
    }
    return f;
}

LoadingPoint loading_point(double v, const DemRunResult& r) {
    const DemRunSummary& m = r.summary;
    LoadingPoint pt;
    pt.velocity = v;
    pt.stress = m.loading_stress;
    pt.wave_speed = m.wave_speed_loading;
    pt.plateau = m.loading_plateau;
    pt.shortfall = m.loading_shortfall;
    pt.samples = m.loading_samples;
    pt.window_start = m.loading_window_start;
    pt.window_end = m.loading_window_end;
    pt.window_start_penetration = m.loading_window_start_penetration;
    pt.window_end_penetration = m.loading_window_end_penetration;
    pt.return_time = m.loading_return_time;
    pt.wave_speed_arrival = m.wave_speed_arrival;
    pt.max_overlap_ratio = m.max_overlap_ratio;
    pt.runtime_s = m.runtime_s;
    return pt;
}

void fit_loading(WaveSpeedCalibration& out) {
    const auto plateaus = static_cast<std::size_t>(std::count_if(
        out.loading.begin(), out.loading.end(), [](const LoadingPoint& p) { return p.plateau; }));
    out.fit_on_plateaus = plateaus > 0;
    std::vector<double> vs, ss;
    for (LoadingPoint& p : out.loading) {
        p.in_fit = out.fit_on_plateaus ? p.plateau : p.samples > 0;
        if (!p.in_fit)
            continue;
        vs.push_back(p.velocity);
        ss.push_back(p.stress);
    }
    out.fit_runs = vs.size();
    if (vs.empty()) {
        out.warnings.push_back("loading definition: no constant-velocity run has a sample "
                               "between engagement and the return of the reflected wave: no "
                               "loading wave speed");
        out.wave_speed_loading = 0.0;
        return;
    }
    if (!out.fit_on_plateaus)
        out.warnings.push_back(
            "no loading run has a plateau before the reflected wave is back: the fit sigma = rho "
            "Vsigma v uses the rising parts of " +
            std::to_string(vs.size()) + " runs, not the plateau the definition asks for");
    out.fit = fit_stress_velocity(vs, ss);
    out.wave_speed_loading =
        out.fit.slope_origin / out.density; // σ = ρ Vσ v (seed paper Sect. 5.1)
}

WaveSpeedCalibration calibrate_wave_speed(const CalibrationScenes& sc, const Packing& packing,
                                          const WorldSettings& world,
                                          const CalibrationCallbacks& cb) {
    const auto t0 = std::chrono::steady_clock::now();
    if (sc.velocities.empty())
        throw ParameterError("velocities", "at least one loading velocity");
    WaveSpeedCalibration out;
    out.density = packing.report.interior.dry_density;
    if (cb.stage)
        cb.stage("free fall at " + num(sc.free_fall.velocity) + " m/s (arrival definition)");
    out.free_fall = run_scene(sc.free_fall, sc.free_fall_envelope, packing, world, cb.run);
    out.wave_speed_arrival = out.free_fall.summary.wave_speed_arrival;
    const double c = out.wave_speed_arrival > 0.0 ? out.wave_speed_arrival : sc.wave_speed_guess;
    for (double v : sc.velocities) {
        if (cb.stage)
            cb.stage("constant velocity " + num(v) + " m/s (loading definition)");
        const DemRunResult r = run_scene(loading_scene(sc.loading, v, packing.params.thickness, c),
                                         sc.loading_envelope, packing, world, cb.run);
        for (const std::string& wmsg : r.summary.warnings)
            out.warnings.push_back("v = " + num(v) + " m/s: " + wmsg);
        out.loading.push_back(loading_point(v, r));
    }
    fit_loading(out);
    out.runtime_s = seconds_since(t0);
    return out;
}

Packing resettle(const Packing& packing, const WorldSettings& world, double time) {
    World w = make_world(packing, world);
    const auto steps = static_cast<long long>(std::ceil(time / world.time_step));
    w.run(steps);
    Packing out = extract_packing(w, packing);
    out.params.material = world.material;
    measure_packing(make_world(out, world), out.params, out.report);
    return out;
}

WorldSettings with_normal_stiffness(const WorldSettings& world, double kn, const Packing& packing) {
    WorldSettings ws = world;
    const double ratio = world.material.shear_stiffness / world.material.normal_stiffness;
    ws.material.normal_stiffness = kn;
    ws.material.shear_stiffness = ratio * kn; // k_s at the fixed ratio
    validate(ws);
    const double limit =
        stable_time_step(ws.material, lightest_clump(packing.params), ws.time_step_safety);
    if (ws.time_step > limit)
        throw ParameterError("normal_stiffness", "k_n = " + num(kn) +
                                                     " N/m needs a time step below " + num(limit) +
                                                     " s (Δt = " + num(ws.time_step) + " s)");
    return ws;
}

double measure_wave_speed(double kn, WaveSpeedDefinition def, const CalibrationScenes& sc,
                          const Packing& packing, const WorldSettings& world, double resettle_time,
                          const CalibrationCallbacks& cb) {
    if (def == WaveSpeedDefinition::Waveform)
        throw ParameterError("definition", "the waveform definition needs the model on the "
                                           "DEM's scene (studies::run_calibration)");
    const WorldSettings ws = with_normal_stiffness(world, kn, packing);
    const Packing settled = resettle(packing, ws, resettle_time);
    if (def == WaveSpeedDefinition::Arrival) {
        const DemRunResult r = run_scene(sc.free_fall, sc.free_fall_envelope, settled, ws, cb.run);
        if (!r.summary.arrival_found)
            throw ComputationError("k_n = " + num(kn) + " N/m: no arrival at the base");
        return r.summary.wave_speed_arrival;
    }
    // Lattice waves travel at a √(k/m) (docs/validation.md): the run's length follows.
    const double c = sc.wave_speed_guess * std::sqrt(kn / world.material.normal_stiffness);
    const double v = sc.loading.velocity;
    const DemRunResult r = run_scene(loading_scene(sc.loading, v, settled.params.thickness, c),
                                     sc.loading_envelope, settled, ws, cb.run);
    if (!(r.summary.loading_samples > 0))
        throw ComputationError("k_n = " + num(kn) +
                               " N/m: no loading window before the "
                               "reflected wave at v = " +
                               num(v) + " m/s");
    return r.summary.wave_speed_loading;
}

StiffnessSearch find_stiffness_for_wave_speed(double target, WaveSpeedDefinition def,
                                              const CalibrationScenes& sc, const Packing& packing,
                                              const WorldSettings& world,
                                              const StiffnessSearchSettings& set,
                                              const CalibrationCallbacks& cb) {
    const WaveSpeedMeasure measure = [&](double kn) {
        return measure_wave_speed(kn, def, sc, packing, world, set.resettle_time, cb);
    };
    return find_stiffness_for_wave_speed(target, def, measure, world, set, cb);
}

StiffnessSearch find_stiffness_for_wave_speed(double target, WaveSpeedDefinition def,
                                              const WaveSpeedMeasure& measure,
                                              const WorldSettings& world,
                                              const StiffnessSearchSettings& set,
                                              const CalibrationCallbacks& cb) {
    if (!(target > 0.0) || !std::isfinite(target))
        throw ParameterError("target_wave_speed",
                             "target wave speed must be > 0 m/s, got " + num(target));
    StiffnessSearch out;
    out.target = target;
    out.definition = def;
    const double ratio = world.material.shear_stiffness / world.material.normal_stiffness;
    double kn = world.material.normal_stiffness;
    for (int it = 0; it < set.max_iterations; ++it) {
        const auto t0 = std::chrono::steady_clock::now();
        if (cb.stage)
            cb.stage("iteration " + std::to_string(it + 1) + ": k_n = " + num(kn) + " N/m");
        StiffnessIteration s;
        s.normal_stiffness = kn;
        s.shear_stiffness = ratio * kn;
        s.wave_speed = measure(kn);
        s.relative_error = (s.wave_speed - target) / target;
        s.runtime_s = seconds_since(t0);
        out.iterations.push_back(s);
        out.normal_stiffness = s.normal_stiffness;
        out.shear_stiffness = s.shear_stiffness;
        if (std::abs(s.relative_error) <= set.tolerance) {
            out.converged = true;
            break;
        }
        // Next guess: Vσ ∝ k_n^β, β = 1/2 first (lattice waves a √(k/m)), then the
        // exponent measured between the last two iterations (log-secant).
        double beta = 0.5;
        if (out.iterations.size() >= 2) {
            const StiffnessIteration& a = out.iterations[out.iterations.size() - 2];
            const double b = std::log(s.wave_speed / a.wave_speed) /
                             std::log(s.normal_stiffness / a.normal_stiffness);
            if (std::isfinite(b) && b > 0.05 && b < 2.0)
                beta = b;
        }
        kn *= std::pow(target / s.wave_speed, 1.0 / beta);
    }
    return out;
}

} // namespace rockshed::dem
