// Read-outs over the samples of a block scene (seed paper Sects. 2.3–2.4, 3, 4).
#include "rockshed/dem/scene_samples.hpp"

#include "message_text.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace rockshed::dem {

namespace {

// The samples of the centred moving average at sample j (of n): the window
// [t_j − w/2, t_j + w/2] with w = 2h intervals holds interval means j−h+1 … j+h,
// truncated at the ends; h <= 0 is sample j alone.
struct AverageWindow {
    std::size_t lo = 0, hi = 0; ///< first and last sample, inclusive
    double count() const { return static_cast<double>(hi - lo + 1); }
};
AverageWindow average_window(std::size_t j, std::size_t n, int h) {
    if (h <= 0)
        return {j, j};
    const long long jj = static_cast<long long>(j), nn = static_cast<long long>(n);
    return {static_cast<std::size_t>(std::max(0LL, jj - h + 1)),
            static_cast<std::size_t>(std::min(nn - 1, jj + h))};
}

} // namespace

std::vector<double> centred_moving_average(const std::vector<double>& v, int h) {
    std::vector<double> out(v.size(), 0.0);
    for (std::size_t j = 0; j < v.size(); ++j) {
        const AverageWindow win = average_window(j, v.size(), h);
        double s = 0.0;
        for (std::size_t k = win.lo; k <= win.hi; ++k)
            s += v[k];
        out[j] = s / win.count();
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
            m.start = s.time, m.start_penetration = s.penetration;
        m.end = s.time, m.end_penetration = s.penetration;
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
    if (!(spec.reflection_speed > 0.0)) {
        r.shortfall = LoadingShortfall::NoArrival;
        return r;
    }
    // The reflected wave crosses the layer twice (seed paper Sect. 4.2); the centred
    // moving average at t reaches w/2 ahead (Sect. 2.3).
    r.return_time = 2.0 * spec.layer_thickness / spec.reflection_speed - 0.5 * spec.average_window;
    for (const DemSample& s : samples) {
        if (s.time <= 0.0)
            continue;
        if (s.time <= r.return_time)
            r.return_penetration = s.penetration;
        if (r.engagement_time == 0.0 && s.penetration >= spec.full_engagement)
            r.engagement_time = s.time;
    }
    r.cut_by_run_end = !samples.empty() && samples.back().time <= r.return_time;
    r.mean = loading_window_mean(samples, envelope, spec.density,
                                 {spec.full_engagement, r.return_time, spec.min_velocity});
    r.plateau = r.mean.count >= 2 && r.mean.wave_speed > 0.0;
    if (r.plateau)
        return r;
    r.shortfall =
        r.engagement_time > 0.0 ? LoadingShortfall::EngagedLate : LoadingShortfall::NeverEngaged;
    r.mean = loading_window_mean(samples, envelope, spec.density,
                                 {spec.rising_start, r.return_time, spec.min_velocity});
    if (r.mean.count == 0)
        r.shortfall = LoadingShortfall::NoSamples;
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

std::size_t nearest_sample(const std::vector<DemSample>& samples, double time) {
    std::size_t best = 0;
    for (std::size_t j = 1; j < samples.size(); ++j)
        if (std::abs(samples[j].time - time) < std::abs(samples[best].time - time))
            best = j;
    return best;
}

namespace {

// A rise of this fraction of the peak after a minimum marks the second wave, and the
// same fall after the second peak ends it (the definition of the `check` comparison,
// docs/dem.md "Base force and its spread").
constexpr double second_wave_rise = 0.1;
// Without a second wave, the first wave ends where the force falls to this fraction
// of the peak.
constexpr double first_wave_floor = 0.01;

} // namespace

FirstWaveReadout read_first_wave(const std::vector<DemSample>& samples, double peak_force,
                                 double time_to_peak) {
    FirstWaveReadout r;
    r.end = samples.empty() ? 0.0 : samples.back().time;
    double trough = 1e300, trough_t = 0.0;
    for (const DemSample& s : samples) {
        if (s.time <= time_to_peak)
            continue;
        if (s.impact_force_avg < trough)
            trough = s.impact_force_avg, trough_t = s.time;
        if (s.impact_force_avg > trough + second_wave_rise * peak_force) {
            r.trough_found = true;
            r.trough_time = trough_t;
            r.trough_force = trough;
            r.end = trough_t;
            break;
        }
        if (s.impact_force_avg <= first_wave_floor * peak_force) {
            r.end = s.time;
            break;
        }
    }
    return r;
}

FirstWavePeak read_first_wave_peak(const std::vector<DemSample>& samples, double peak_force) {
    FirstWavePeak r;
    double low = 0.0, low_t = 0.0; // the lowest value since the running peak
    const double rise = second_wave_rise * peak_force;
    for (const DemSample& s : samples) {
        const double v = s.impact_force_avg;
        if (r.peak_force - low > rise && v - low > rise) {
            r.later_wave = true;
            r.trough_time = low_t;
            return r;
        }
        if (v > r.peak_force)
            r.peak_force = low = v, r.time_to_peak = low_t = s.time;
        else if (v < low)
            low = v, low_t = s.time;
    }
    return r;
}

SecondWaveReadout read_second_wave(const std::vector<DemSample>& samples,
                                   const FirstWaveReadout& first_wave, double peak_force) {
    SecondWaveReadout r;
    if (!first_wave.trough_found)
        return r;
    r.found = true;
    r.time = first_wave.trough_time;
    r.peak_force = first_wave.trough_force;
    for (const DemSample& s : samples) {
        if (s.time <= first_wave.trough_time)
            continue;
        if (s.impact_force_avg > r.peak_force)
            r.peak_force = s.impact_force_avg, r.time = s.time;
        else if (s.impact_force_avg < r.peak_force - second_wave_rise * peak_force)
            break;
    }
    return r;
}

double LinePressure::force() const {
    double f = 0.0;
    for (double p : pressure)
        f += p * bin_width;
    return f;
}

double LinePressure::peak() const {
    return pressure.empty() ? 0.0 : *std::max_element(pressure.begin(), pressure.end());
}

BaseProfile base_profile_at(const BaseForceBins& bins, const std::vector<DemSample>& samples,
                            std::size_t sample) {
    const std::size_t rows = bins.count > 0 ? bins.interval_force.size() / bins.count : 0;
    if (sample >= samples.size() || sample >= rows)
        throw ParameterError(
            "sample", "base profile: sample " + std::to_string(sample) + " is past the last one (" +
                          std::to_string(std::min(samples.size(), rows)) + " samples)");
    BaseProfile out;
    out.time = samples[sample].time;
    out.total = {bins.x0, bins.bin_width, std::vector<double>(bins.count, 0.0)};
    out.dynamic = out.total;
    const AverageWindow win = average_window(sample, rows, bins.average_half_width);
    for (std::size_t i = 0; i < bins.count; ++i) {
        double s = 0.0;
        for (std::size_t k = win.lo; k <= win.hi; ++k)
            s += bins.interval_force[k * bins.count + i];
        const double mean = s / win.count(); // the samples' moving average (Sect. 2.3)
        out.total.pressure[i] = mean / bins.bin_width;
        out.dynamic.pressure[i] = (mean - bins.static_force[i]) / bins.bin_width;
    }
    return out;
}

std::optional<double> spread_half_width(const LinePressure& profile, double centre,
                                        double fraction) {
    detail::require_field(fraction > 0.0 && fraction < 1.0, "fraction",
                          "the share of the force held must be in (0, 1), got ", fraction);
    const std::size_t n = profile.pressure.size();
    const double w = profile.bin_width, total = profile.force();
    if (n == 0 || !(w > 0.0) || !(total > 0.0))
        return std::nullopt;
    // G(x) = ∫ p from the left end to x: piecewise linear, exact at the bin edges.
    std::vector<double> cumulative(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i)
        cumulative[i + 1] = cumulative[i] + profile.pressure[i] * w;
    const auto G = [&](double x) {
        const double u = std::clamp((x - profile.x0) / w, 0.0, static_cast<double>(n));
        const std::size_t i = std::min(static_cast<std::size_t>(u), n - 1);
        return cumulative[i] + profile.pressure[i] * w * (u - static_cast<double>(i));
    };
    const auto held = [&](double a) { return G(centre + a) - G(centre - a); };
    // Between two distances from the centre to bin edges both ends of [c − a, c + a]
    // stay within one bin each, so the force held is linear in a there.
    std::vector<double> breaks;
    breaks.reserve(n + 1);
    for (std::size_t k = 0; k <= n; ++k)
        breaks.push_back(std::abs(profile.x0 + static_cast<double>(k) * w - centre));
    std::sort(breaks.begin(), breaks.end());
    const double target = fraction * total;
    double a_prev = 0.0, f_prev = 0.0;
    for (double a : breaks) {
        if (!(a > a_prev))
            continue;
        const double f = held(a);
        if (f >= target)
            return a_prev + (target - f_prev) / (f - f_prev) * (a - a_prev);
        a_prev = a, f_prev = f;
    }
    return a_prev; // the whole profile holds it (reached only through round-off)
}

LoadSpreadReadout read_load_spread(const BaseProfile& profile, double impact_x) {
    LoadSpreadReadout r;
    r.peak_pressure = profile.total.peak();
    r.peak_pressure_dynamic = profile.dynamic.peak();
    const std::optional<double> a50 = spread_half_width(profile.dynamic, impact_x, 0.5);
    const std::optional<double> a90 = spread_half_width(profile.dynamic, impact_x, 0.9);
    if (a50 && a90) {
        r.found = true;
        r.half_width_50 = *a50;
        r.half_width_90 = *a90;
    }
    return r;
}

} // namespace rockshed::dem
