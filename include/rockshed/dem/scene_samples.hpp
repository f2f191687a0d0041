#pragma once
// What a block scene measures and what is read from it. The run steps the world with a
// probe that emits one StepForces per step and one DemSample per output interval
// (scene.cpp); every result of the run is a read-out, a pure function over those
// series, each tested on series whose answer is known by construction
// (tests/dem/test_scene_samples.cpp).
//
// A new measurement is one more field of DemSample (or of StepForces, or a series beside
// the samples like BaseForceBins), filled where the probe closes an interval
// (src/dem/scene_run.cpp), and a read-out of it is one more function here.
#include "rockshed/core/geometry.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace rockshed::dem {

/// The forces of one step (every Δt), per metre of depth.
struct StepForces {
    double time = 0.0;  ///< run time at the end of the step [s]
    double block = 0.0; ///< upward contact force on the block [N/m]
    double base = 0.0;  ///< downward force on the base (role Base) [N/m]
    double wall = 0.0;  ///< downward force on the side walls [N/m]
};

/// One output sample (every output_interval). Forces per metre of depth; "mean" is
/// the mean over the interval ending at `time` (trapezoid over the steps, so that
/// Σ mean × interval is the exact impulse of the integrator).
struct DemSample {
    double time = 0.0;             ///< from the first contact [s] (end of the interval)
    double impact_force = 0.0;     ///< F_f: upward contact force on the block [N/m], interval mean
    double impact_force_avg = 0.0; ///< the same, moving average over average_window, centred [N/m]
    double transmitted_force =
        0.0; ///< F_t: downward force on the bottom boundary [N/m], interval mean
    double transmitted_force_avg = 0.0;   ///< moving average [N/m]
    double transmitted_dynamic_avg = 0.0; ///< moving average minus the static value [N/m]
    double wall_vertical_force = 0.0;     ///< downward force on the side walls [N/m], interval mean
    double penetration = 0.0;             ///< S: contact level − lowest point of the block [m]
    double velocity = 0.0;                ///< block velocity, downward positive [m/s]
    double cell_mean_stress = 0.0;        ///< σm of the observation cells under the block [Pa]
    double max_overlap_ratio = 0.0;       ///< largest δ / r_min in the interval [-]
};

/// The paper's moving average: the mean over [t − w/2, t + w/2] of interval means
/// (w = 2h intervals: the h samples on either side), truncated at the ends.
std::vector<double> centred_moving_average(const std::vector<double>& interval_means,
                                           int half_width);

/// Fills the moving averages of the samples from their interval means (seed paper
/// Sect. 2.3: outputs every 0.5 ms averaged over 1 ms), and the transmitted force
/// over its static value. half_width 0: the averages are the interval means.
void apply_moving_average(std::vector<DemSample>& samples, int half_width,
                          double static_transmitted_force);

/// Peaks of the moving averages (seed paper Sect. 2.3), the deepest penetration and
/// the rebound after it.
struct PeakReadout {
    double peak_impact_force = 0.0;        ///< [N/m]
    double time_to_peak = 0.0;             ///< [s] from the first contact
    double peak_transmitted_force = 0.0;   ///< [N/m], static value included
    double time_to_peak_transmitted = 0.0; ///< [s]
    double peak_transmitted_dynamic = 0.0; ///< [N/m], minus the static value
    double force_ratio = 0.0;              ///< F_t,dyn peak / F_f peak [-] (Sect. 1, Fig. 1)
    double max_penetration = 0.0;          ///< [m]
    double time_of_max_penetration = 0.0;  ///< [s]
    double rebound_velocity = 0.0;         ///< largest upward speed after max penetration [m/s]
};
PeakReadout read_peaks(const std::vector<DemSample>& samples);

/// How the arrival of the wave at the base is found (seed paper Sect. 2.4, Fig. 5).
struct ArrivalSpec {
    std::size_t contact_step = 0; ///< index of the first step with a contact on the block
    double contact_time = 0.0;    ///< run time of the first contact (t = 0) [s]
    double start_time = 0.0;      ///< run time before the first step [s]
    double threshold = 1.0e3;     ///< rise of the base force over its static value [N/m]
};
struct ArrivalReadout {
    bool found = false;
    double time = 0.0; ///< t_p from the first contact [s]
};
/// t_p: the first time after the first contact at which the base force exceeds its
/// static value (that of the first step, before the block touches) by the threshold,
/// interpolated linearly between steps.
ArrivalReadout read_arrival(const std::vector<StepForces>& steps, const ArrivalSpec& spec);

/// Vσ = T / t_p (seed paper Sect. 2.4, Fig. 5: T the initial thickness of the cushion
/// layer); 0 without an arrival. Another height (the contact level) gives the variant
/// the caller labels as such.
double arrival_wave_speed(const ArrivalReadout& arrival, double layer_thickness);

/// The loading definition of Vσ (seed paper Sects. 3–4, Figs. 7–8): the mean of
/// F / (ρ v A'(S)) over a window of samples.
struct LoadingWindow {
    double min_penetration = 0.0; ///< samples with S below are left out [m]
    double end_time = 0.0;        ///< samples after are left out [s]
    double min_velocity = 0.0;    ///< samples slower are left out [m/s]
};
struct LoadingWindowMean {
    int count = 0;                  ///< samples in the window
    double wave_speed = 0.0;        ///< mean F/(ρ v A') [m/s]
    double stress = 0.0;            ///< mean F/A' [Pa]
    double start = 0.0;             ///< first sample in the window [s]
    double end = 0.0;               ///< last sample in the window [s]
    double start_penetration = 0.0; ///< S at the first sample [m]
    double end_penetration = 0.0;   ///< S at the last sample [m]
};
/// The means over the samples inside `window` with A'(S) > 0, from the moving
/// average of the impact force; all zero without samples.
LoadingWindowMean loading_window_mean(const std::vector<DemSample>& samples,
                                      const core::BlockProfile& envelope, double density,
                                      const LoadingWindow& window);

/// The run's loading window (seed paper Sect. 4.2, Fig. 8a: the force is a plateau
/// once the block is engaged, until the wave reflected from the base is back at it):
/// from full engagement (S >= profile height + d_max) to the return of the reflected
/// wave, t_r = 2 T / c − w/2, c the speed the wave crosses the layer with (the run's
/// arrival T/t_p) and w/2 the reach of the centred moving average. Without two samples
/// there, the rising part (S >= 2 d_max) before t_r, not a plateau.
struct LoadingSpec {
    double density = 0.0;          ///< ρ of the cushion [kg/m³]
    double layer_thickness = 0.0;  ///< T, the cushion's thickness above the base [m]
    double reflection_speed = 0.0; ///< c of the reflected wave [m/s]; 0 = unknown (no window)
    double full_engagement = 0.0;  ///< S of full engagement [m]
    double rising_start = 0.0;     ///< S where the rising part starts [m]
    double min_velocity = 0.0;     ///< slower samples are left out [m/s]
    double average_window = 1e-3;  ///< of the moving average [s]
};
/// Why a run has no plateau.
enum class LoadingShortfall {
    None,         ///< a plateau
    NoArrival,    ///< no reflection speed: the window cannot be closed (no value)
    EngagedLate,  ///< full engagement at or after the return (fewer than two samples)
    NeverEngaged, ///< S never reached full engagement in the run
    NoSamples,    ///< not even the rising part has a sample before the return (no value)
};
struct LoadingReadout {
    LoadingWindowMean mean; ///< the window chosen (count 0: none)
    bool plateau = false;   ///< on the plateau of full engagement (else the rising part)
    LoadingShortfall shortfall = LoadingShortfall::None;
    double return_time = 0.0;        ///< t_r, the window's end bound [s] (0 without c)
    double return_penetration = 0.0; ///< S of the last sample before t_r [m]
    double engagement_time = 0.0;    ///< first sample with S >= full engagement [s] (0: none)
    /// The window reaches the run's last sample before t_r: the run may be too short.
    bool cut_by_run_end = false;
};
LoadingReadout read_loading(const std::vector<DemSample>& samples,
                            const core::BlockProfile& envelope, const LoadingSpec& spec);

/// The read-out of seed paper Fig. 7 at one penetration, interpolated linearly
/// between the two samples around it.
struct ObservationReadout {
    bool reached = false;
    double velocity = 0.0;      ///< v there [m/s]
    double mean_stress = 0.0;   ///< σm of the cells under the block [Pa]
    double impact_stress = 0.0; ///< σf = F_f / D from the moving average (Sect. 3.2) [Pa]
};
ObservationReadout read_observation(const std::vector<DemSample>& samples, double penetration,
                                    double block_width);

/// The sample whose time is nearest to `time` [s] (the first of two as near); 0 without
/// samples.
std::size_t nearest_sample(const std::vector<DemSample>& samples, double time);

// --- the first wave and the second (seed paper Sect. 5.2.2) -----------------------

/// The end of the block's first wave. The trough before the second wave (the wave
/// reflected from the base back at the block) is the first minimum of the moving
/// average after the peak that is followed by a rise of 10 % of the peak; without
/// one, the first wave ends where the moving average falls to 1 % of the peak, else
/// at the last sample.
struct FirstWaveReadout {
    bool trough_found = false; ///< a trough followed by the 10 % rise
    double trough_time = 0.0;  ///< [s] from the first contact
    double trough_force = 0.0; ///< moving average there [N/m]
    double end = 0.0;          ///< end of the first wave [s]
};
/// `peak_force` and `time_to_peak`: those of read_peaks (the largest moving average).
FirstWaveReadout read_first_wave(const std::vector<DemSample>& samples, double peak_force,
                                 double time_to_peak);

/// The second impact-force peak: after the trough, the largest moving average up to
/// the first fall of 10 % of the first peak below it (or the end of the run). Without
/// a trough there is no second wave (found false, time and force 0).
struct SecondWaveReadout {
    bool found = false;
    double time = 0.0;       ///< of the second peak [s] from the first contact
    double peak_force = 0.0; ///< moving average there [N/m]
};
SecondWaveReadout read_second_wave(const std::vector<DemSample>& samples,
                                   const FirstWaveReadout& first_wave, double peak_force);

/// The peak of the first wave on the block, apart from the overall peak (read_peaks):
/// a later wave (the one reflected from the base, the block's strike through the
/// compacted layer onto the base) can be the larger. Scanning the moving average from the
/// contact, the first wave ends at the first trough that lies 10 % of the overall peak
/// below the largest value before it and is followed by a rise of 10 % of the overall
/// peak (read_first_wave's rise, measured from the running peak instead of the overall
/// one); its peak is the largest value before that trough. Without such a trough it is the
/// overall peak.
struct FirstWavePeak {
    bool later_wave = false;   ///< a trough and a later rise were found
    double peak_force = 0.0;   ///< [N/m] (3D: N)
    double time_to_peak = 0.0; ///< [s] from the first contact
    double trough_time = 0.0;  ///< [s], 0 without a later wave
};
/// `peak_force`: the overall peak of the moving average (read_peaks).
FirstWavePeak read_first_wave_peak(const std::vector<DemSample>& samples, double peak_force);

// --- the base force along x ---------------------------------------------------------

/// The downward force on the base binned along x, beside the samples: each body with
/// the role Base in the bin of its centre (the corner discs outside [0, W] in the end
/// bins), so the bins of a row add up to the sample's transmitted force.
struct BaseForceBins {
    double x0 = 0.0;                    ///< left edge of the first bin [m]
    double bin_width = 0.0;             ///< Δx [m]
    std::size_t count = 0;              ///< bins
    int average_half_width = 0;         ///< of the samples' moving average (intervals each side)
    std::vector<double> static_force;   ///< per bin, the packing at rest (first step) [N/m]
    std::vector<double> interval_force; ///< row j (count values): sample j's interval mean [N/m]
};

/// A line pressure in bins along x: bin i is [x0 + i Δx, x0 + (i+1) Δx], uniform inside.
/// In 2D, force per unit length along x per metre of depth [Pa].
struct LinePressure {
    double x0 = 0.0;              ///< [m]
    double bin_width = 0.0;       ///< Δx [m]
    std::vector<double> pressure; ///< p per bin [Pa]
    double bin_centre(std::size_t i) const {
        return x0 + (static_cast<double>(i) + 0.5) * bin_width;
    }
    double force() const; ///< Σ p Δx [N/m]
    double peak() const;  ///< the largest p [Pa] (0 without bins)
};

/// The base profile at one sample.
struct BaseProfile {
    double time = 0.0;    ///< of the sample [s] from the first contact
    LinePressure total;   ///< p(x), static included: Σ p Δx = the sample's F_t moving average
    LinePressure dynamic; ///< p(x) − p_static(x): Σ p Δx = F_t over static
};
/// p(x) at sample j, averaged over the same window as the samples' transmitted force
/// (the moving average of the interval means, seed paper Sect. 2.3).
BaseProfile base_profile_at(const BaseForceBins& bins, const std::vector<DemSample>& samples,
                            std::size_t sample);

/// The half-width a of the interval [c − a, c + a] around `centre` that holds `fraction`
/// (in (0, 1)) of the profile's force: the smallest a with ∫ p over it = fraction × Σ p Δx,
/// interpolated within a bin (p uniform in each bin), the interval cut at the ends of
/// the profile. nullopt unless the profile's force is > 0.
std::optional<double> spread_half_width(const LinePressure& profile, double centre,
                                        double fraction);

/// How the force over static spreads along the base around the impact point.
struct LoadSpreadReadout {
    bool found = false;                 ///< a force over static to spread (> 0)
    double half_width_50 = 0.0;         ///< holds 50 % of the force over static [m]
    double half_width_90 = 0.0;         ///< holds 90 % [m]
    double peak_pressure = 0.0;         ///< largest p, static included [Pa]
    double peak_pressure_dynamic = 0.0; ///< largest p over static [Pa]
};
LoadSpreadReadout read_load_spread(const BaseProfile& profile, double impact_x);

} // namespace rockshed::dem
