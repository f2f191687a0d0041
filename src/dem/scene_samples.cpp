// Read-outs over the samples of a block scene (seed paper Sects. 2.3–2.4, 3, 4).
#include "rockshed/dem/scene_samples.hpp"

#include <algorithm>
#include <cmath>

namespace rockshed::dem {

std::vector<double> centred_moving_average(const std::vector<double>& v, int h) {
    // Window [t_j − w/2, t_j + w/2] with w = 2h intervals: interval means j−h+1 … j+h.
    std::vector<double> out(v.size(), 0.0);
    const long long n = static_cast<long long>(v.size());
    for (long long j = 0; j < n; ++j) {
        const long long lo = std::max(0LL, j - h + 1), hi = std::min(n - 1, j + h);
        double s = 0.0;
        for (long long k = lo; k <= hi; ++k)
            s += v[static_cast<std::size_t>(k)];
        out[static_cast<std::size_t>(j)] = s / static_cast<double>(hi - lo + 1);
    }
    return out;
}

void apply_moving_average(std::vector<DemSample>& samples, int half_width,
                          double static_transmitted_force) {
    std::vector<double> ff, ft;
    ff.reserve(samples.size());
    ft.reserve(samples.size());
    for (const DemSample& s : samples) {
        ff.push_back(s.impact_force);
        ft.push_back(s.transmitted_force);
    }
    const std::vector<double> ff_avg = half_width > 0 ? centred_moving_average(ff, half_width) : ff;
    const std::vector<double> ft_avg = half_width > 0 ? centred_moving_average(ft, half_width) : ft;
    for (std::size_t j = 0; j < samples.size(); ++j) {
        samples[j].impact_force_avg = ff_avg[j];
        samples[j].transmitted_force_avg = ft_avg[j];
        samples[j].transmitted_dynamic_avg = ft_avg[j] - static_transmitted_force;
    }
}

PeakReadout read_peaks(const std::vector<DemSample>& samples) {
    PeakReadout r;
    for (const DemSample& s : samples) {
        if (s.impact_force_avg > r.peak_impact_force)
            r.peak_impact_force = s.impact_force_avg, r.time_to_peak = s.time;
        if (s.transmitted_force_avg > r.peak_transmitted_force)
            r.peak_transmitted_force = s.transmitted_force_avg, r.time_to_peak_transmitted = s.time;
        r.peak_transmitted_dynamic =
            std::max(r.peak_transmitted_dynamic, s.transmitted_dynamic_avg);
        if (s.penetration > r.max_penetration)
            r.max_penetration = s.penetration, r.time_of_max_penetration = s.time;
    }
    // F_t / F_f (seed paper Sect. 1, Fig. 1), the transmitted force over its static value.
    r.force_ratio =
        r.peak_impact_force > 0.0 ? r.peak_transmitted_dynamic / r.peak_impact_force : 0.0;
    for (const DemSample& s : samples)
        if (s.time > r.time_of_max_penetration)
            r.rebound_velocity = std::max(r.rebound_velocity, -s.velocity);
    return r;
}

ArrivalReadout read_arrival(const std::vector<StepForces>& steps, const ArrivalSpec& spec) {
    ArrivalReadout r;
    if (steps.empty())
        return r;
    const double static_force = steps.front().base; // the packing at rest, before the block touches
    for (std::size_t k = spec.contact_step; k < steps.size(); ++k) {
        const StepForces& now = steps[k];
        if (!(now.base - static_force >= spec.threshold))
            continue;
        const double prev_time = k > 0 ? steps[k - 1].time : spec.start_time;
        const double prev_base = k > 0 ? steps[k - 1].base : static_force;
        // Linear between the two steps around the crossing (seed paper Fig. 5).
        const double a = (spec.threshold - (prev_base - static_force)) / (now.base - prev_base);
        const double t_cross = prev_time + std::clamp(a, 0.0, 1.0) * (now.time - prev_time);
        r.found = true;
        r.time = t_cross - spec.contact_time;
        break;
    }
    return r;
}

double arrival_wave_speed(const ArrivalReadout& arrival, double layer_thickness) {
    if (!arrival.found || !(arrival.time > 0.0))
        return 0.0;
    return layer_thickness / arrival.time; // Vσ = T / t_p (seed paper Sect. 2.4)
}

LoadingWindowMean loading_window_mean(const std::vector<DemSample>& samples,
                                      const core::BlockProfile& envelope, double density,
                                      const LoadingWindow& w) {
    LoadingWindowMean m;
    double ratio = 0.0, stress = 0.0;
    for (const DemSample& s : samples) {
        if (s.time <= 0.0 || s.time > w.end_time || s.penetration < w.min_penetration ||
            s.velocity < w.min_velocity)
            continue;
        const double a = envelope.at(s.penetration, core::Dimension::Plane2D).projected_area;
        if (!(a > 0.0))
            continue;
        if (m.count == 0)
            m.start = s.time;
        m.end = s.time;
        stress += s.impact_force_avg / a; // σ = F / A' (seed paper Sect. 5.1)
        ratio += s.impact_force_avg /
                 (density * s.velocity * a); // Vσ = F / (ρ v A'), Sect. 5.1 inverted
        ++m.count;
    }
    if (m.count > 0)
        stress /= m.count, ratio /= m.count;
    m.stress = stress;
    m.wave_speed = ratio;
    return m;
}

LoadingReadout read_loading(const std::vector<DemSample>& samples,
                            const core::BlockProfile& envelope, const LoadingSpec& spec) {
    LoadingReadout r;
    const double first_reflection = 2.0 * spec.layer_thickness / spec.initial_wave_speed;
    LoadingWindow w{spec.full_engagement, first_reflection, spec.min_velocity};
    for (int pass = 0; pass < 2; ++pass) {
        int good = 0;
        for (int it = 0; it < 8; ++it) {
            const LoadingWindowMean m = loading_window_mean(samples, envelope, spec.density, w);
            if (m.count < 2 || !(m.wave_speed > 0.0))
                break; // keep the last window with samples
            good = m.count;
            r.mean = m;
            // The reflected wave is back at t_r = 2 T / Vσ; the moving average reaches
            // half a window ahead.
            const double next =
                2.0 * spec.layer_thickness / m.wave_speed - 0.5 * spec.average_window;
            if (std::abs(next - w.end_time) < 0.5 * spec.output_interval)
                break;
            w.end_time = next;
        }
        r.plateau = pass == 0 && good >= 2;
        if (good >= 2)
            break;
        w = {spec.rising_start, first_reflection, spec.min_velocity}; // no plateau: the rising part
    }
    return r;
}

ObservationReadout read_observation(const std::vector<DemSample>& samples, double penetration,
                                    double block_width) {
    ObservationReadout r;
    for (std::size_t j = 1; j < samples.size(); ++j) {
        const DemSample &a = samples[j - 1], &b = samples[j];
        if (b.time <= 0.0 || b.penetration < penetration)
            continue;
        const double wgt =
            b.penetration > a.penetration
                ? std::clamp((penetration - a.penetration) / (b.penetration - a.penetration), 0.0,
                             1.0)
                : 1.0;
        const auto lerp = [&](double x, double y) { return x + wgt * (y - x); };
        r.reached = true;
        r.velocity = lerp(a.velocity, b.velocity);
        r.mean_stress = lerp(a.cell_mean_stress, b.cell_mean_stress);
        r.impact_stress =
            lerp(a.impact_force_avg, b.impact_force_avg) / block_width; // σf = F_f / D (Sect. 3.2)
        break;
    }
    return r;
}

} // namespace rockshed::dem
