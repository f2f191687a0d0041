// The analytical model (seed paper Sect. 5.1) scored against a DEM free fall (Sect.
// 5.2, Fig. 14), the mean DEM free fall over seeds, and the waveform Vσ.
#include "rockshed/studies/model_vs_dem.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/dem/scene_samples.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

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

// A sample of a run at time t, linear between its samples (inside its times).
dem::DemSample sample_at(const std::vector<dem::DemSample>& s, double t) {
    const auto it = std::lower_bound(s.begin(), s.end(), t,
                                     [](const dem::DemSample& x, double y) { return x.time < y; });
    if (it == s.begin())
        return s.front();
    if (it == s.end())
        return s.back();
    const dem::DemSample &b = *it, &a = *(it - 1);
    const double f = b.time > a.time ? (t - a.time) / (b.time - a.time) : 1.0;
    const auto lerp = [f](double x, double y) { return x + f * (y - x); };
    dem::DemSample out;
    out.time = t;
    out.impact_force_avg = lerp(a.impact_force_avg, b.impact_force_avg);
    out.transmitted_dynamic_avg = lerp(a.transmitted_dynamic_avg, b.transmitted_dynamic_avg);
    out.penetration = lerp(a.penetration, b.penetration);
    out.velocity = lerp(a.velocity, b.velocity);
    return out;
}

// ‖F − F_DEM‖₂ / ‖F_DEM‖₂ over the DEM samples in (0, end], F_DEM the samples' `field`,
// `force(t)` the model's [-].
template <class Force>
double l2_error(const std::vector<dem::DemSample>& dem, double end, double dem::DemSample::*field,
                Force&& force) {
    double num = 0.0, den = 0.0;
    for (const dem::DemSample& s : dem) {
        if (s.time <= 0.0 || s.time > end)
            continue;
        const double e = force(s.time) - s.*field;
        num += e * e;
        den += s.*field * s.*field;
    }
    return den > 0.0 ? std::sqrt(num / den) : 0.0;
}

// The load on the slab of a check run against the DEM's (docs/validation.md): the block
// force with the returning wave over the first wave's window, and F_t.
void compare_slab(CheckRun& run, const core::ImpactModel& m, const dem::DemRunResult& dem,
                  double first_wave_end) {
    const dem::DemRunSummary& d = dem.summary;
    run.slab = core::slab_load(m, run.model.summary); // none without T
    if (!run.slab || !run.slab->valid || run.slab->waveform.empty())
        return;
    const std::vector<core::TransmissionSample>& w = run.slab->waveform;
    run.return_compared = true;
    run.peak_force_error_with_return =
        (peak_block_force(w, first_wave_end) - d.peak_impact_force) / d.peak_impact_force;
    run.first_wave_l2_error_with_return = first_wave_l2_error(w, dem.samples, first_wave_end);
    if (!(d.peak_transmitted_dynamic > 0.0))
        return;
    run.transmitted_compared = true;
    run.transmitted_peak_error = (run.slab->peak_transmitted_force - d.peak_transmitted_dynamic) /
                                 d.peak_transmitted_dynamic;
    // over the model's run (to its last sample), against the DEM's F_t over static
    run.transmitted_l2_error =
        l2_error(dem.samples, w.back().time, &dem::DemSample::transmitted_dynamic_avg,
                 [&](double t) { return core::sample_at(w, t).transmitted_force; });
    run.second_wave_compared = d.second_wave_found && run.slab->second_wave_found;
    if (run.second_wave_compared) {
        run.second_wave_time_error =
            (run.slab->second_wave_time - d.second_wave_time) / d.second_wave_time;
        run.second_wave_peak_error = (run.slab->second_wave_peak_force - d.second_wave_peak_force) /
                                     d.second_wave_peak_force;
    }
}

} // namespace

std::string_view check_run_name(CheckRunKind kind) {
    switch (kind) {
    case CheckRunKind::Arrival:
        return "arrival (DEM free fall, T/t_p)";
    case CheckRunKind::LoadingFit:
        return "loading (DEM, fit sigma = rho Vsigma v on the plateaus)";
    case CheckRunKind::Waveform:
        return "waveform (model's first wave closest to the DEM's)";
    case CheckRunKind::LoadingAtImpact:
        return "loading (DEM, constant velocity at v0 only)";
    case CheckRunKind::Case:
        return "case [cushion] wave_speed";
    case CheckRunKind::Calibrated:
        return "calibrated on another scene";
    }
    throw std::logic_error("check_run_name: unknown kind");
}

double CheckRun::score() const {
    return std::abs(peak_force_error) + first_wave_l2_error;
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
    return l2_error(dem, end, &dem::DemSample::impact_force_avg,
                    [&](double t) { return model_force(model, t); });
}

double first_wave_l2_error(const std::vector<core::TransmissionSample>& coupled,
                           const std::vector<dem::DemSample>& dem, double end) {
    return l2_error(dem, end, &dem::DemSample::impact_force_avg,
                    [&](double t) { return core::sample_at(coupled, t).block_force; });
}

double peak_block_force(const std::vector<core::TransmissionSample>& coupled, double end) {
    double peak = core::sample_at(coupled, end).block_force;
    for (const core::TransmissionSample& s : coupled) {
        if (s.time > end)
            break;
        peak = std::max(peak, s.block_force);
    }
    return peak;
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
    compare_slab(run, m, dem, first_wave_end);
    return run;
}

dem::DemRunResult mean_free_fall(const std::vector<dem::DemRunResult>& runs) {
    if (runs.empty())
        throw ParameterError("runs", "no DEM runs to average");
    for (const dem::DemRunResult& r : runs)
        if (r.samples.empty())
            throw ParameterError("runs", "a DEM run has no samples");
    double last = runs.front().samples.back().time;
    for (const dem::DemRunResult& r : runs)
        last = std::min(last, r.samples.back().time);
    dem::DemRunResult mean;
    mean.scene = runs.front().scene;
    const double n = static_cast<double>(runs.size());
    for (const dem::DemSample& s0 : runs.front().samples) {
        if (s0.time > last)
            break;
        dem::DemSample m;
        m.time = s0.time;
        for (const dem::DemRunResult& r : runs) {
            const dem::DemSample s = sample_at(r.samples, s0.time);
            m.impact_force_avg += s.impact_force_avg / n;
            m.transmitted_dynamic_avg += s.transmitted_dynamic_avg / n;
            m.penetration += s.penetration / n;
            m.velocity += s.velocity / n;
        }
        m.impact_force = m.impact_force_avg;
        mean.samples.push_back(m);
    }
    dem::DemRunSummary& sum = mean.summary;
    for (const dem::DemRunResult& r : runs) {
        sum.peak_impact_force += r.summary.peak_impact_force / n;
        sum.time_to_peak += r.summary.time_to_peak / n;
        sum.max_penetration += r.summary.max_penetration / n;
        sum.peak_transmitted_dynamic += r.summary.peak_transmitted_dynamic / n;
        sum.time_to_peak_transmitted += r.summary.time_to_peak_transmitted / n;
    }
    // The mean waveform's own second wave (the DEM's rule on the mean moving average).
    const dem::PeakReadout own = dem::read_peaks(mean.samples);
    const dem::FirstWaveReadout first =
        dem::read_first_wave(mean.samples, own.peak_impact_force, own.time_to_peak);
    const dem::SecondWaveReadout second =
        dem::read_second_wave(mean.samples, first, own.peak_impact_force);
    sum.second_wave_found = second.found;
    sum.second_wave_time = second.time;
    sum.second_wave_peak_force = second.peak_force;
    return mean;
}

double mean_first_wave_end(const dem::DemRunResult& mean) {
    if (mean.samples.empty())
        return 0.0;
    const dem::PeakReadout own = dem::read_peaks(mean.samples);
    return dem::read_first_wave(mean.samples, own.peak_impact_force, own.time_to_peak).end;
}

WaveformFit fit_waveform_wave_speed(const core::ImpactModel& model,
                                    const core::SolverSettings& solver,
                                    const dem::DemRunResult& dem, double end,
                                    const WaveformFitSettings& set) {
    if (!(set.low > 0.0 && set.low <= set.start && set.start <= set.high &&
          set.bracket_factor > 1.0 && set.tolerance > 0.0 && set.sensitivity_step > 0.0 &&
          set.sensitivity_step < 1.0))
        throw ParameterError("wave_speed",
                             "the waveform fit needs 0 < low <= start <= high, a "
                             "bracket factor > 1, a tolerance > 0 and a step in (0, 1)");
    WaveformFit fit;
    const double lo = std::log(set.low), hi = std::log(set.high);
    const auto f = [&](double x) {
        ++fit.evaluations;
        return check_run(CheckRunKind::Waveform, std::exp(x), model, solver, dem, end)
            .first_wave_l2_error;
    };
    // Bracket a minimum on x = ln Vσ: walk downhill from the start by a fixed step.
    const double h = std::log(set.bracket_factor);
    double b = std::log(set.start), fb = f(b);
    const double right = std::min(b + h, hi), f_right = f(right);
    double x_lo = std::max(b - h, lo), x_hi = right;
    if (f_right < fb || f(x_lo) < fb) {
        const double dir = f_right < fb ? 1.0 : -1.0;
        double a = b, c = dir > 0.0 ? right : x_lo;
        double fc = dir > 0.0 ? f_right : f(c); // evaluated again on the left: one more run
        while (fc < fb) {
            a = b, b = c, fb = fc;
            if ((dir > 0.0 && b >= hi) || (dir < 0.0 && b <= lo)) {
                fit.at_bound = true;
                break;
            }
            c = dir > 0.0 ? std::min(b + h, hi) : std::max(b - h, lo);
            fc = f(c);
        }
        x_lo = std::min(a, c), x_hi = std::max(a, c);
        if (fit.at_bound)
            x_lo = x_hi = b;
    }
    // Golden-section search on [x_lo, x_hi] (Press et al., Numerical Recipes, Sect. 10.2).
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = x_hi - g * (x_hi - x_lo), x2 = x_lo + g * (x_hi - x_lo);
    double f1 = x_hi > x_lo ? f(x1) : fb, f2 = x_hi > x_lo ? f(x2) : fb;
    while (x_hi - x_lo > set.tolerance) {
        if (f1 <= f2) {
            x_hi = x2, x2 = x1, f2 = f1;
            x1 = x_hi - g * (x_hi - x_lo), f1 = f(x1);
        } else {
            x_lo = x1, x1 = x2, f1 = f2;
            x2 = x_lo + g * (x_hi - x_lo), f2 = f(x2);
        }
    }
    const double x = 0.5 * (x_lo + x_hi);
    const CheckRun best = check_run(CheckRunKind::Waveform, std::exp(x), model, solver, dem, end);
    ++fit.evaluations;
    fit.wave_speed = best.wave_speed;
    fit.l2_error = best.first_wave_l2_error;
    fit.peak_error = best.peak_force_error;
    fit.sensitivity_step = set.sensitivity_step;
    const double xb = std::log(1.0 - set.sensitivity_step),
                 xa = std::log(1.0 + set.sensitivity_step);
    fit.l2_below = f(x + xb);
    fit.l2_above = f(x + xa);
    // Second derivative through three unevenly spaced points (Lagrange interpolation).
    fit.curvature = 2.0 *
                    ((fit.l2_above - fit.l2_error) / xa - (fit.l2_error - fit.l2_below) / -xb) /
                    (xa - xb);
    return fit;
}

} // namespace rockshed::studies
