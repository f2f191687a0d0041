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
                          double wave_speed_guess) {
    SceneParams p = base;
    p.mode = LoadingMode::ConstantVelocity;
    p.velocity = v;
    const double t_reflect = 2.4 * thickness / wave_speed_guess; // 2 t_p with margin
    p.duration = std::min(t_reflect, 0.5 * thickness / v) + p.gap / v;
    p.duration = std::ceil(p.duration / p.output_interval) * p.output_interval;
    return p;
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
    const double guess = sc.wave_speed_guess;
    std::vector<double> vs, ss;
    for (double v : sc.velocities) {
        if (cb.stage)
            cb.stage("constant velocity " + num(v) + " m/s (loading definition)");
        const auto t1 = std::chrono::steady_clock::now();
        const DemRunResult r =
            run_scene(loading_scene(sc.loading, v, packing.params.thickness, guess),
                      sc.loading_envelope, packing, world, cb.run);
        LoadingPoint pt;
        pt.velocity = v;
        pt.stress = r.summary.loading_stress;
        pt.wave_speed = r.summary.wave_speed_loading;
        pt.plateau = r.summary.loading_plateau;
        pt.window_start = r.summary.loading_window_start;
        pt.window_end = r.summary.loading_window_end;
        pt.wave_speed_arrival = r.summary.wave_speed_arrival;
        pt.max_overlap_ratio = r.summary.max_overlap_ratio;
        pt.runtime_s = seconds_since(t1);
        if (!pt.plateau)
            out.warnings.push_back("v = " + num(v) +
                                   " m/s: no plateau of full engagement before the reflected wave");
        for (const std::string& wmsg : r.summary.warnings)
            out.warnings.push_back("v = " + num(v) + " m/s: " + wmsg);
        out.loading.push_back(pt);
        vs.push_back(v);
        ss.push_back(pt.stress);
    }
    out.fit = fit_stress_velocity(vs, ss);
    out.wave_speed_loading =
        out.fit.slope_origin / out.density; // σ = ρ Vσ v (seed paper Sect. 5.1)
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

double measure_wave_speed(double kn, WaveSpeedDefinition def, const CalibrationScenes& sc,
                          const Packing& packing, const WorldSettings& world, double resettle_time,
                          const CalibrationCallbacks& cb) {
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
    const Packing settled = resettle(packing, ws, resettle_time);
    if (def == WaveSpeedDefinition::Arrival) {
        const DemRunResult r = run_scene(sc.free_fall, sc.free_fall_envelope, settled, ws, cb.run);
        if (!r.summary.arrival_found)
            throw ComputationError("k_n = " + num(kn) + " N/m: no arrival at the base");
        return r.summary.wave_speed_arrival;
    }
    const double v = sc.loading.velocity;
    const DemRunResult r =
        run_scene(loading_scene(sc.loading, v, settled.params.thickness, sc.wave_speed_guess),
                  sc.loading_envelope, settled, ws, cb.run);
    return r.summary.wave_speed_loading;
}

StiffnessSearch find_stiffness_for_wave_speed(double target, WaveSpeedDefinition def,
                                              const CalibrationScenes& sc, const Packing& packing,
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
        s.wave_speed = measure_wave_speed(kn, def, sc, packing, world, set.resettle_time, cb);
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
