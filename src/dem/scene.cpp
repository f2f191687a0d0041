// DEM impact and loading runs (seed paper Sects. 2.3–2.4, 3, 4, 5.2).
#include "rockshed/dem/scene.hpp"

#include "message_text.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/dem/scene_fields.hpp"
#include "rockshed/dem/scene_record.hpp"
#include "scene_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace rockshed::dem {

namespace {

std::string num(double x, int significant = 4) {
    return detail::num(x, significant);
}

void require(bool ok, const char* key, const std::string& what) {
    if (!ok)
        throw ParameterError(key, what);
}

// A number of the scene finite and in its field's range (dem/scene_fields.hpp).
bool in_range(const SceneParams& p, const SceneField& f) {
    const double v = f.get(p);
    return std::isfinite(v) && f.range.contains(v);
}

// The field's error: "must be > 0 s", at its key.
void require_in_range(const SceneParams& p, const SceneField& f) {
    if (!in_range(p, f))
        throw ParameterError(std::string(f.key), scene_field_requirement(f));
}

} // namespace

std::vector<std::string> check_scene(const SceneParams& p, const PackingParams& pk,
                                     const WorldSettings& ws) {
    std::vector<std::string> warnings;
    const double D = 2.0 * p.block.profile.max_radius();
    require(p.block.mass > 0.0 && std::isfinite(p.block.mass), "mass",
            "the block mass must be > 0 kg per metre, got " + num(p.block.mass));
    const SceneField& velocity = scene_field("velocity");
    require(in_range(p, velocity), "velocity",
            "the impact (or loading) velocity " + scene_field_requirement(velocity) + ", got " +
                num(p.velocity));
    require(D <= pk.width - 2.0 * pk.d_max, "width",
            "the block (D = " + num(D) + " m) is wider than the box W = " + num(pk.width) +
                " m minus two particles (" + num(pk.width - 2.0 * pk.d_max) + " m)");
    require(std::isfinite(p.block_offset) &&
                std::abs(p.block_offset) <= 0.5 * (pk.width - D) - pk.d_max + 1e-12,
            "block_offset",
            "the block (D = " + num(D) + " m) centred " + num(p.block_offset) +
                " m from the middle reaches past the box W = " + num(pk.width) +
                " m minus a particle; |block_offset| <= " +
                num(std::max(0.0, 0.5 * (pk.width - D) - pk.d_max)) + " m");
    require(pk.thickness >= 3.0 * pk.d_max, "thickness",
            "the cushion T = " + num(pk.thickness) +
                " m is thinner than 3 particles (3 d_max = " + num(3.0 * pk.d_max) + " m)");
    require_in_range(p, scene_field("min_size_ratio"));
    require(D / pk.d_max >= p.min_size_ratio, "d_max",
            "D / d_max = " + num(D / pk.d_max) +
                " is below min_size_ratio = " + num(p.min_size_ratio) +
                " (seed paper Sect. 2.4: the peak force converges once D/Dmax exceeds 10-20); use "
                "d_max <= " +
                num(D / p.min_size_ratio) + " m or lower [dem.scene] min_size_ratio");
    require_in_range(p, scene_field("output_interval"));
    const double k = p.output_interval / ws.time_step;
    require(std::abs(k - std::round(k)) < 1e-6 * k && std::round(k) >= 1.0, "output_interval",
            num(p.output_interval) + " s is not a multiple of the time step " + num(ws.time_step) +
                " s");
    const double h = p.average_window / (2.0 * p.output_interval);
    require(p.average_window >= 0.0 && std::abs(h - std::round(h)) < 1e-6 * std::max(h, 1.0),
            "average_window",
            "must be an even multiple of output_interval (" + num(2.0 * p.output_interval) +
                " s), got " + num(p.average_window) + " s");
    require(p.cell_size > 0.0 && p.cell_size < pk.thickness, "cell_size",
            "must be in (0, T) m, got " + num(p.cell_size));
    require_in_range(p, scene_field("max_duration"));
    require_in_range(p, scene_field("duration"));
    require(p.gap >= 0.0 && p.gap < 0.5 * pk.thickness, "gap", "must be in [0, T/2) m");
    require_in_range(p, scene_field("arrival_threshold"));
    require(p.base_bin_width > 0.0 && p.base_bin_width <= pk.width, "base_bin_width",
            "must be in (0, W] = (0, " + num(pk.width) + "] m, got " + num(p.base_bin_width));
    for (const SceneField& f : scene_field_table()) // every other number in its range
        require_in_range(p, f);
    if (pk.width < p.min_width_ratio * D)
        warnings.push_back("the cushion W = " + num(pk.width) + " m is narrower than " +
                           num(p.min_width_ratio) + " D = " + num(p.min_width_ratio * D) +
                           " m: the side walls may affect the result (seed paper Sect. 2.2)");
    return warnings;
}

double default_cushion_width(double block_width) {
    require(std::isfinite(block_width) && block_width > 0.0, "width",
            "the block width D must be > 0 m, got " + num(block_width));
    // W = max(5 m, 4 D) rounded up to 0.1 m (seed paper Sect. 2.2).
    return std::max(5.0, std::ceil(4.0 * block_width * 10.0 - 1e-9) / 10.0);
}

double default_end_penetration(const core::BlockProfile& envelope, double cushion_thickness) {
    require(std::isfinite(cushion_thickness) && cushion_thickness > 0.0, "thickness",
            "the cushion thickness T must be > 0 m, got " + num(cushion_thickness));
    return std::min(envelope.profile_height() + 0.15, 0.5 * cushion_thickness);
}

double end_penetration(const SceneParams& p, const core::BlockProfile& envelope,
                       double cushion_thickness) {
    return p.end_penetration > 0.0 ? p.end_penetration
                                   : default_end_penetration(envelope, cushion_thickness);
}

namespace {

// The cushion as the scene sees it: sizes, measures, counts of bodies and discs.
void describe_cushion(SceneInfo& info, const Packing& packing, const World& w) {
    const PackingParams& pk = packing.params;
    info.cushion_width = pk.width;
    info.cushion_thickness = pk.thickness;
    info.density = packing.report.interior.dry_density;
    info.void_ratio = packing.report.interior.void_ratio;
    info.boundary_discs = packing.report.boundary_discs;
    for (std::uint32_t b = 0; b < w.body_count(); ++b) {
        if (w.body_motion(b) != Motion::Free)
            continue;
        ++info.clumps;
        info.sand_discs += w.body_disc_count(b);
    }
}

// The time steps and dashpots the world derived for its bodies (block included).
void describe_derived(SceneInfo& info, const World& w, const SceneParams& p, double end_S) {
    info.time_step = w.settings().time_step;
    info.stable_time_step = w.stable_time_step();
    DerivedParameters& d = info.derived;
    d.critical_time_step = w.critical_time_step();
    d.lightest_body_mass = std::numeric_limits<double>::infinity();
    for (std::uint32_t b = 0; b < w.body_count(); ++b)
        if (w.body_motion(b) == Motion::Free)
            d.lightest_body_mass = std::min(d.lightest_body_mass, w.body_mass(b));
    if (std::isfinite(d.lightest_body_mass)) {
        const ContactCoefficients c =
            pair_coefficients(w.settings().material, d.lightest_body_mass);
        d.normal_dashpot = c.cn;
        d.shear_dashpot = c.cs;
    } else {
        d.lightest_body_mass = 0.0;
    }
    if (p.mode == LoadingMode::ConstantVelocity) {
        d.end_penetration = end_S;
        d.end_penetration_automatic = !(p.end_penetration > 0.0);
    }
}

// The block placed on the cushion and added to the world; the layout the probe reads.
detail::SceneLayout add_block(World& w, const SceneParams& p, const Packing& packing,
                              SceneInfo& info) {
    const PackingParams& pk = packing.params;
    detail::SceneLayout layout;
    detail::find_boundary(w, layout);
    detail::bin_base(w, pk.width, p.base_bin_width, layout);
    info.bottom_bodies = layout.base.size();
    const double xc = 0.5 * pk.width + p.block_offset;
    detail::PlacedBlock placed = detail::place_block(w, p.block, xc, p.gap);
    BlockBody& block = placed.block;
    info.block = block;
    info.block_width = block.width;
    info.contact_level = placed.contact_level;
    block.def.motion = p.mode == LoadingMode::ConstantVelocity ? Motion::Kinematic : Motion::Free;
    block.def.vy = -p.velocity; // y up, v downward positive
    layout.block = w.add_body(block.def);
    layout.block_first_disc = w.body_first_disc(layout.block);
    layout.block_discs = w.body_disc_count(layout.block);
    layout.contact_level = placed.contact_level;
    layout.cells = detail::observation_cells(p.cell_size, pk.width, pk.thickness, xc, block.width);
    return layout;
}

void copy_peaks(DemRunSummary& sum, const PeakReadout& r) {
    sum.peak_impact_force = r.peak_impact_force;
    sum.time_to_peak = r.time_to_peak;
    sum.peak_transmitted_force = r.peak_transmitted_force;
    sum.time_to_peak_transmitted = r.time_to_peak_transmitted;
    sum.peak_transmitted_dynamic = r.peak_transmitted_dynamic;
    sum.force_ratio = r.force_ratio;
    sum.max_penetration = r.max_penetration;
    sum.time_of_max_penetration = r.time_of_max_penetration;
    sum.rebound_velocity = r.rebound_velocity;
}

// Why a run has no plateau of full engagement, for its warning.
std::string loading_shortfall_text(const DemRunSummary& sum, double full_engagement) {
    const std::string bound = "the wave reflected from the base is back at t = 2T/c - w/2 = " +
                              num(units::to_ms(sum.loading_return_time), 3) +
                              " ms (c = T/t_p = " + num(sum.wave_speed_arrival, 4) + " m/s)";
    switch (sum.loading_shortfall) {
    case LoadingShortfall::None:
        return "";
    case LoadingShortfall::NoArrival:
        return "no arrival at the base: the loading window cannot be closed before the "
               "reflected wave, no loading wave speed";
    case LoadingShortfall::EngagedLate:
        return "no plateau: full engagement (S >= " + num(full_engagement, 3) +
               " m) at t = " + num(units::to_ms(sum.loading_engagement_time), 3) + " ms, " + bound +
               "; the loading wave speed is the mean over the rising part (S >= 2 d_max)";
    case LoadingShortfall::NeverEngaged:
        return "no plateau: S never reached full engagement (" + num(full_engagement, 3) +
               " m) before " + bound +
               "; the loading wave speed is the mean over the rising part (S >= 2 d_max)";
    case LoadingShortfall::NoSamples:
        return "no loading wave speed: not even the rising part (S >= 2 d_max) is reached "
               "before " +
               bound;
    }
    return "";
}

// Both definitions of Vσ (seed paper Sect. 2.4 and Sects. 3–4), with what they say.
void read_wave_speeds(DemRunSummary& sum, const detail::SteppedRun& run,
                      const std::vector<DemSample>& samples, const SceneParams& p,
                      const core::BlockProfile& envelope, const SceneInfo& info, double d_max) {
    const ArrivalReadout arrival =
        read_arrival(run.steps, {run.contact_step, run.contact_time, 0.0, p.arrival_threshold});
    sum.arrival_found = arrival.found;
    sum.arrival_time = arrival.time;
    sum.wave_speed_arrival = arrival_wave_speed(arrival, sum.layer_thickness);
    sum.wave_speed_arrival_contact_level = arrival_wave_speed(arrival, sum.contact_level);
    if (!(sum.arrival_found && sum.arrival_time > 0.0))
        sum.warnings.push_back("the transmitted force never rose " +
                               num(p.arrival_threshold / 1e3) +
                               " kN/m over its static value: no arrival wave speed");
    LoadingSpec spec;
    spec.density = info.density;
    spec.layer_thickness = sum.layer_thickness;
    spec.reflection_speed = sum.wave_speed_arrival; // the reflection crosses at the arrival speed
    spec.full_engagement = envelope.profile_height() + d_max;
    spec.rising_start = 2.0 * d_max;
    // In free fall only v >= v0/2: slower, the static bearing and the reflected wave
    // dominate F and the ratio F/(ρ v A') is no longer the dynamic stress.
    spec.min_velocity = p.mode == LoadingMode::FreeFall ? 0.5 * p.velocity : 1e-12;
    spec.average_window = p.average_window;
    const LoadingReadout loading = read_loading(samples, envelope, spec);
    sum.wave_speed_loading = loading.mean.wave_speed;
    sum.loading_stress = loading.mean.stress;
    sum.loading_samples = loading.mean.count;
    sum.loading_window_start = loading.mean.start;
    sum.loading_window_end = loading.mean.end;
    sum.loading_window_start_penetration = loading.mean.start_penetration;
    sum.loading_window_end_penetration = loading.mean.end_penetration;
    sum.loading_return_time = loading.return_time;
    sum.loading_engagement_time = loading.engagement_time;
    sum.loading_plateau = loading.plateau;
    sum.loading_shortfall = loading.shortfall;
    if (!sum.loading_plateau && p.mode == LoadingMode::ConstantVelocity)
        sum.warnings.push_back(loading_shortfall_text(sum, spec.full_engagement));
    else if (!sum.loading_plateau)
        sum.notes.push_back(loading_shortfall_text(sum, spec.full_engagement));
    if (loading.cut_by_run_end)
        sum.warnings.push_back("the run ends before the reflected wave is back (t = " +
                               num(units::to_ms(loading.return_time), 3) +
                               " ms): the loading window is cut by the run's end");
    if (p.mode == LoadingMode::FreeFall)
        sum.notes.push_back("loading wave speed of a free-fall run: F/(rho v A'(S)) with the "
                            "block's current velocity, v >= v0/2");
}

// The second wave on the block and the base force along x at the time of the peak
// transmitted force (docs/dem.md "Base force and its spread").
void read_second_wave_and_spread(DemRunSummary& sum, const DemRunResult& res, double impact_x) {
    const FirstWaveReadout first =
        read_first_wave(res.samples, sum.peak_impact_force, sum.time_to_peak);
    const SecondWaveReadout second = read_second_wave(res.samples, first, sum.peak_impact_force);
    sum.first_wave_end = first.end;
    const FirstWavePeak first_peak = read_first_wave_peak(res.samples, sum.peak_impact_force);
    sum.first_wave_peak_force = first_peak.peak_force;
    sum.first_wave_time_to_peak = first_peak.time_to_peak;
    sum.second_wave_found = second.found;
    sum.second_wave_time = second.time;
    sum.second_wave_peak_force = second.peak_force;
    sum.impact_point_x = impact_x;
    sum.base_bin_width = res.base_force.bin_width;
    const BaseProfile at_peak = base_profile_at(
        res.base_force, res.samples, nearest_sample(res.samples, sum.time_to_peak_transmitted));
    const LoadSpreadReadout spread = read_load_spread(at_peak, impact_x);
    sum.load_spread_found = spread.found;
    sum.load_spread_half_width_50 = spread.half_width_50;
    sum.load_spread_half_width_90 = spread.half_width_90;
    sum.peak_line_pressure = spread.peak_pressure;
    sum.peak_line_pressure_dynamic = spread.peak_pressure_dynamic;
}

// The hard case (docs/dem.md "Geometry and the hard case") and the bookkeeping.
void copy_world_stats(DemRunSummary& sum, const World& w, const WorldSettings& ws,
                      double t_contact) {
    const WorldStats& stats = w.stats();
    sum.max_overlap_ratio = stats.max_overlap_ratio;
    sum.max_overlap_time = stats.max_overlap_ratio_time;
    sum.overlap_warnings = stats.overlap_warnings;
    sum.crossed_centres = stats.crossed_centres;
    if (stats.max_overlap_ratio > ws.overlap_warning_ratio)
        sum.warnings.push_back(
            "largest overlap " + num(stats.max_overlap_ratio, 3) + " x the smaller radius at t = " +
            num(units::to_ms(stats.max_overlap_ratio_time - t_contact), 3) + " ms (threshold " +
            num(ws.overlap_warning_ratio) + "; " + std::to_string(stats.overlap_warnings) +
            " contact-steps past it, " + std::to_string(stats.crossed_centres) +
            " with crossed centres): the linear contact is far outside small overlaps");
    sum.steps = w.step_count();
    sum.profile = w.profile();
}

} // namespace

namespace {

// The world with the block, the layout the probe reads, and the setup's description.
struct PreparedScene {
    World world;
    detail::SceneLayout layout;
    SceneInfo info;
    double end_penetration = 0.0;
    std::vector<std::string> warnings;
};

PreparedScene prepare_scene(const SceneParams& p, const core::BlockProfile& envelope,
                            const Packing& packing, const WorldSettings& ws) {
    std::vector<std::string> warnings = check_scene(p, packing.params, ws);
    PreparedScene s{make_world(packing, ws), {}, {}, 0.0, std::move(warnings)};
    describe_cushion(s.info, packing, s.world);
    s.layout = add_block(s.world, p, packing, s.info);
    s.end_penetration = end_penetration(p, envelope, packing.params.thickness);
    describe_derived(s.info, s.world, p, s.end_penetration);
    s.info.projected_area_full = envelope.max_projected_area(core::Dimension::Plane2D);
    s.info.steps_per_sample = static_cast<int>(std::lround(p.output_interval / ws.time_step));
    return s;
}

} // namespace

SceneSetup setup_scene(const SceneParams& p, const core::BlockProfile& envelope,
                       const Packing& packing, const WorldSettings& ws) {
    PreparedScene s = prepare_scene(p, envelope, packing, ws);
    SceneSetup out;
    out.info = s.info;
    out.block = s.info.block.def;
    out.block.motion = p.mode == LoadingMode::ConstantVelocity ? Motion::Kinematic : Motion::Free;
    out.block.vy = -p.velocity; // y up, v downward positive
    out.base = s.layout.base;
    out.walls = s.layout.walls;
    out.base_bin = s.layout.base_bin;
    out.base_bins = s.layout.base_bins;
    out.base_bin_width = s.layout.base_bin_width;
    out.contact_level = s.layout.contact_level;
    out.end_penetration = s.end_penetration;
    out.warnings = std::move(s.warnings);
    return out;
}

void summarize_scene(DemRunResult& res, SceneRecord run, const SceneParams& p,
                     const core::BlockProfile& envelope, const Packing& packing,
                     const WorldSettings& ws, const RecordEnd& end) {
    DemRunSummary& sum = res.summary;
    const SceneInfo& info = res.scene;
    if (run.steps.empty() || run.samples.empty())
        throw ComputationError("the run recorded no samples after the first contact");
    sum.end_reason = end.reason;
    if (end.capped)
        sum.warnings.push_back("the run stopped at " + end.cap +
                               " before its end criterion was met");
    // The read-outs over the samples, with the paper's moving average (Sect. 2.3).
    res.samples = std::move(run.samples);
    res.base_force = std::move(run.base_force);
    const double static_ft =
        run.steps.front().base; // the packing at rest, before the block touches
    const int half_width =
        static_cast<int>(std::lround(p.average_window / (2.0 * p.output_interval)));
    apply_moving_average(res.samples, half_width, static_ft);
    res.base_force.average_half_width = half_width;
    sum.static_transmitted_force = static_ft;
    copy_peaks(sum, read_peaks(res.samples));
    read_second_wave_and_spread(sum, res, run.impact_x);
    const double M = end.block_mass;
    sum.impulse = run.impulse;
    sum.initial_momentum = M * p.velocity;
    sum.final_momentum = M * end.end_velocity;
    sum.duration = end.end_time;
    sum.weight_impulse = p.mode == LoadingMode::FreeFall ? M * -ws.gravity_y * end.end_time : 0.0;
    sum.contact_time = run.contact_time;
    sum.layer_thickness = info.cushion_thickness; // T of the paper's T/t_p (Sect. 2.4)
    sum.contact_level = info.contact_level;       // base top at y = 0
    read_wave_speeds(sum, run, res.samples, p, envelope, info, packing.params.d_max);
    const ObservationReadout obs =
        read_observation(res.samples, p.observation_penetration, info.block.width);
    sum.observation_reached = obs.reached;
    sum.observation_velocity = obs.velocity;
    sum.observation_mean_stress = obs.mean_stress;
    sum.observation_impact_stress = obs.impact_stress;
}

DemRunResult run_scene(const SceneParams& p, const core::BlockProfile& envelope,
                       const Packing& packing, const WorldSettings& ws, const RunCallbacks& cb) {
    const auto wall0 = std::chrono::steady_clock::now();
    PreparedScene s = prepare_scene(p, envelope, packing, ws);
    World& w = s.world;
    DemRunResult res;
    res.scene = s.info;
    res.summary.warnings = std::move(s.warnings);

    // Step with the probe until the stop rule ends the run.
    detail::SceneProbe probe(s.layout, s.info.steps_per_sample, ws.time_step);
    const detail::EndReason reason = detail::step_until_stop(probe, w, p, s.end_penetration, cb);
    RecordEnd end;
    end.reason = detail::end_reason_text(reason, s.end_penetration);
    end.capped = reason == detail::EndReason::MaxDuration;
    end.cap = "max_duration = " + num(p.max_duration) + " s";
    end.block_mass = w.body_mass(s.layout.block);
    end.end_velocity = -w.body_state(s.layout.block).vy;
    end.end_time = w.time();
    summarize_scene(res, probe.take_run(), p, envelope, packing, ws, end);
    copy_world_stats(res.summary, w, ws, res.summary.contact_time);
    res.summary.runtime_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return res;
}

} // namespace rockshed::dem
