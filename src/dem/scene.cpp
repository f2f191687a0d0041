// DEM impact and loading runs (seed paper Sects. 2.3–2.4, 3, 4, 5.2).
#include "rockshed/dem/scene.hpp"

#include "message_text.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/dem/probes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace rockshed::dem {

namespace {

std::string num(double x, int significant = 4) { return detail::num(x, significant); }

void require(bool ok, const char* key, const std::string& what) {
    if (!ok)
        throw ParameterError(key, what);
}

} // namespace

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

std::vector<std::string> check_scene(const SceneParams& p, const PackingParams& pk,
                                     const WorldSettings& ws) {
    std::vector<std::string> warnings;
    const double D = 2.0 * p.block.profile.max_radius();
    require(p.block.mass > 0.0 && std::isfinite(p.block.mass), "mass",
            "mass: the block mass must be > 0 kg per metre, got " + num(p.block.mass));
    require(std::isfinite(p.velocity) && p.velocity > 0.0, "velocity",
            "velocity: the impact (or loading) velocity must be > 0 m/s, got " + num(p.velocity));
    require(D <= pk.width - 2.0 * pk.d_max, "width",
            "width: the block (D = " + num(D) + " m) is wider than the box W = " + num(pk.width) +
                " m minus two particles (" + num(pk.width - 2.0 * pk.d_max) + " m)");
    require(pk.thickness >= 3.0 * pk.d_max, "thickness",
            "thickness: the cushion T = " + num(pk.thickness) +
                " m is thinner than 3 particles (3 d_max = " + num(3.0 * pk.d_max) + " m)");
    require(D / pk.d_max >= p.min_size_ratio, "d_max",
            "d_max: D / d_max = " + num(D / pk.d_max) +
                " is below min_size_ratio = " + num(p.min_size_ratio) +
                " (seed paper Sect. 2.4: the peak force converges once D/Dmax exceeds 10-20); use "
                "d_max <= " +
                num(D / p.min_size_ratio) + " m or lower [dem.scene] min_size_ratio");
    require(p.output_interval > 0.0 && std::isfinite(p.output_interval), "output_interval",
            "output_interval: must be > 0 s");
    const double k = p.output_interval / ws.time_step;
    require(std::abs(k - std::round(k)) < 1e-6 * k && std::round(k) >= 1.0, "output_interval",
            "output_interval: " + num(p.output_interval) +
                " s is not a multiple of the time step " + num(ws.time_step) + " s");
    const double h = p.average_window / (2.0 * p.output_interval);
    require(p.average_window >= 0.0 && std::abs(h - std::round(h)) < 1e-6 * std::max(h, 1.0),
            "average_window",
            "average_window: must be an even multiple of output_interval (" +
                num(2.0 * p.output_interval) + " s), got " + num(p.average_window) + " s");
    require(p.cell_size > 0.0 && p.cell_size < pk.thickness, "cell_size",
            "cell_size: must be in (0, T) m, got " + num(p.cell_size));
    require(p.max_duration > 0.0, "max_duration", "max_duration: must be > 0 s");
    require(p.duration >= 0.0, "duration", "duration: must be >= 0 s");
    require(p.gap >= 0.0 && p.gap < 0.5 * pk.thickness, "gap", "gap: must be in [0, T/2) m");
    require(p.arrival_threshold > 0.0, "arrival_threshold", "arrival_threshold: must be > 0 N/m");
    if (pk.width < p.min_width_ratio * D)
        warnings.push_back("the cushion W = " + num(pk.width) + " m is narrower than " +
                           num(p.min_width_ratio) + " D = " + num(p.min_width_ratio * D) +
                           " m: the side walls may affect the result (seed paper Sect. 2.2)");
    return warnings;
}

DemRunResult run_scene(const SceneParams& p, const core::BlockProfile& envelope,
                       const Packing& packing, const WorldSettings& ws, const RunCallbacks& cb) {
    const auto wall0 = std::chrono::steady_clock::now();
    DemRunResult res;
    DemRunSummary& sum = res.summary;
    sum.warnings = check_scene(p, packing.params, ws);
    SceneInfo& info = res.scene;
    const PackingParams& pk = packing.params;

    World w = make_world(packing, ws);
    info.cushion_width = pk.width;
    info.cushion_thickness = pk.thickness;
    info.density = packing.report.interior.dry_density;
    info.void_ratio = packing.report.interior.void_ratio;
    info.boundary_discs = packing.report.boundary_discs;
    std::vector<std::uint32_t> bottom, walls;
    for (std::uint32_t b = 0; b < w.body_count(); ++b) {
        if (w.body_motion(b) == Motion::Free) {
            ++info.clumps;
            info.sand_discs += w.body_disc_count(b);
        } else if (w.body_role(b) == BoundaryRole::Base) {
            bottom.push_back(b);
        } else if (w.body_role(b) != BoundaryRole::None) {
            walls.push_back(b);
        }
    }
    info.bottom_bodies = bottom.size();
    require(!bottom.empty(), "packing", "packing: no base (no body with the role base)");

    // The block, just above the highest grain under it (no initial overlap).
    const double xc = 0.5 * pk.width;
    BlockBody block = build_block(p.block, xc, 0.0);
    double lift = 0.0;
    for (const DiscDef& bd : block.def.discs) {
        for (std::uint32_t d = 0; d < w.disc_count(); ++d) {
            if (w.body_motion(w.disc_body(d)) != Motion::Free)
                continue;
            const double reach = bd.radius + w.disc_radius(d), dx = w.disc_x(d) - bd.x;
            if (std::abs(dx) >= reach)
                continue;
            lift = std::max(lift, w.disc_y(d) + std::sqrt(reach * reach - dx * dx) - bd.y);
        }
    }
    const double y_bottom = lift + p.gap;
    block = build_block(p.block, xc, y_bottom);
    info.block = block;
    info.block_width = block.width;
    info.contact_level = y_bottom - p.gap; // S = 0 at the first contact (docs/validation.md)
    block.def.motion = p.mode == LoadingMode::ConstantVelocity ? Motion::Kinematic : Motion::Free;
    block.def.vy = -p.velocity; // y up, v downward positive
    const std::uint32_t bk = w.add_body(block.def);
    const double M = w.body_mass(bk);
    const std::uint32_t bd0 = w.body_first_disc(bk), bdn = w.body_disc_count(bk);
    info.time_step = ws.time_step;
    info.stable_time_step = w.stable_time_step();
    info.projected_area_full = envelope.max_projected_area(core::Dimension::Plane2D);
    const int per_sample = static_cast<int>(std::lround(p.output_interval / ws.time_step));
    info.steps_per_sample = per_sample;
    const double gravity = -ws.gravity_y;

    const auto lowest = [&] {
        double y = std::numeric_limits<double>::infinity();
        for (std::uint32_t d = bd0; d < bd0 + bdn; ++d)
            y = std::min(y, w.disc_y(d) - w.disc_radius(d));
        return y;
    };
    const auto base_force = [&] {
        double f = 0.0;
        for (std::uint32_t b : bottom)
            f -= w.body_contact_force_y(b); // downward on the base
        return f;
    };
    const auto wall_force = [&] {
        double f = 0.0;
        for (std::uint32_t b : walls)
            f -= w.body_contact_force_y(b);
        return f;
    };
    // Observation cells (Fig. 7): the row below the excluded uppermost row, the cells
    // lying wholly under the block (or the one under its centre).
    const double cs = p.cell_size;
    const int rows = static_cast<int>(std::floor(pk.thickness / cs + 1e-9));
    const double obs_y0 = (rows - 2) * cs, obs_y1 = (rows - 1) * cs;
    std::vector<std::pair<double, double>> obs_cells;
    for (int i = 0; (i + 1) * cs <= pk.width + 1e-9; ++i)
        if (i * cs >= xc - 0.5 * block.width - 1e-9 &&
            (i + 1) * cs <= xc + 0.5 * block.width + 1e-9)
            obs_cells.push_back({i * cs, (i + 1) * cs});
    if (obs_cells.empty()) {
        const double i = std::floor(xc / cs);
        obs_cells.push_back({i * cs, (i + 1) * cs});
    }
    require(rows >= 2, "cell_size", "cell_size: the cushion holds fewer than two rows of cells");

    // Interval accumulators (trapezoid over the steps of the interval).
    std::vector<double> ff, ft, fw, sS, sv, ssig, sov, st;
    double prev_ff = 0.0, prev_ft = 0.0, prev_fw = 0.0;
    double acc_ff = 0.0, acc_ft = 0.0, acc_fw = 0.0, acc_ov = 0.0;
    double impulse = 0.0;
    bool contact = false, first_step = true;
    double t_contact = 0.0, static_ft = 0.0;
    double prev_step_ft = 0.0, prev_step_time = 0.0;
    bool reached_max = false, moved_up = false;
    double max_S = -1e300, t_max_S = 0.0, min_v = 1e300;
    double next_progress = 0.0, next_snapshot = 0.0;
    const double dt = ws.time_step;
    const double auto_end_S = p.end_penetration > 0.0
                                  ? p.end_penetration
                                  : std::min(envelope.profile_height() + 0.15, 0.5 * pk.thickness);
    std::string end_reason;

    const auto snapshot = [&](double t_rel) {
        const ParticleStresses s = particle_stresses(w);
        ParticleSnapshot snap;
        snap.time = t_rel;
        for (std::uint32_t d = 0; d < w.disc_count(); ++d) {
            const std::uint32_t b = w.disc_body(d);
            const BodyState bs = w.body_state(b);
            snap.x.push_back(w.disc_x(d));
            snap.y.push_back(w.disc_y(d));
            snap.radius.push_back(w.disc_radius(d));
            snap.vx.push_back(bs.vx - bs.omega * (w.disc_y(d) - bs.y));
            snap.vy.push_back(bs.vy + bs.omega * (w.disc_x(d) - bs.x));
            snap.body.push_back(static_cast<std::int32_t>(b));
            snap.kind.push_back(b == bk ? 1 : w.body_motion(b) == Motion::Free ? 0 : 2);
            snap.sxx.push_back(s.sxx[b]);
            snap.syy.push_back(s.syy[b]);
            snap.sxy.push_back(0.5 * (s.sxy[b] + s.syx[b]));
            snap.mean_stress.push_back(mean_principal_stress(s.sxx[b], s.syy[b]));
        }
        cb.snapshot(snap);
    };

    while (true) {
        for (int k = 0; k < per_sample; ++k) {
            w.step();
            const double f_block = w.body_contact_force_y(bk);
            const double f_base = base_force(), f_wall = wall_force();
            if (first_step) {
                static_ft = f_base; // the packing at rest, before the block touches
                prev_ft = f_base, prev_fw = f_wall;
                prev_step_ft = f_base;
                first_step = false;
            }
            if (!contact && f_block != 0.0) {
                // t = 0 at the last state without contact; the sample grid starts there,
                // so the interval restarts with this step (the free flight is not sampled).
                contact = true;
                t_contact = w.time() - dt;
                acc_ff = acc_ft = acc_fw = acc_ov = 0.0;
                k = 0;
            }
            // Trapezoid: velocity Verlet changes v by Δt (F_n + F_{n+1}) / 2m + g Δt.
            acc_ff += 0.5 * (prev_ff + f_block);
            acc_ft += 0.5 * (prev_ft + f_base);
            acc_fw += 0.5 * (prev_fw + f_wall);
            impulse += 0.5 * (prev_ff + f_block) * dt;
            prev_ff = f_block, prev_ft = f_base, prev_fw = f_wall;
            acc_ov = std::max(acc_ov, w.stats().last_step_max_overlap_ratio);
            // Arrival of the wave at the base (Sect. 2.4, Fig. 5), at step resolution.
            if (contact && !sum.arrival_found && f_base - static_ft >= p.arrival_threshold) {
                const double a =
                    (p.arrival_threshold - (prev_step_ft - static_ft)) / (f_base - prev_step_ft);
                const double t_cross =
                    prev_step_time + std::clamp(a, 0.0, 1.0) * (w.time() - prev_step_time);
                sum.arrival_found = true;
                sum.arrival_time = t_cross - t_contact;
            }
            prev_step_ft = f_base;
            prev_step_time = w.time();
        }
        if (!contact) {
            acc_ff = acc_ft = acc_fw = acc_ov = 0.0;
            if (w.time() >= p.max_duration - 1e-12)
                break;
            continue;
        }
        const double t_rel = w.time() - t_contact;
        const BodyState bs = w.body_state(bk);
        const double v = -bs.vy;
        const double S = info.contact_level - lowest();
        double sigma = 0.0;
        {
            const ParticleStresses s = particle_stresses(w);
            for (const auto& [x0, x1] : obs_cells)
                sigma += cell_stress(w, s, x0, x1, obs_y0, obs_y1, bk).mean_stress();
            sigma /= static_cast<double>(obs_cells.size());
        }
        st.push_back(w.time());
        ff.push_back(acc_ff / per_sample);
        ft.push_back(acc_ft / per_sample);
        fw.push_back(acc_fw / per_sample);
        sS.push_back(S);
        sv.push_back(v);
        ssig.push_back(sigma);
        sov.push_back(acc_ov);
        acc_ff = acc_ft = acc_fw = acc_ov = 0.0;
        if (cb.progress && w.time() >= next_progress) {
            cb.progress({t_rel, S, v, ff.back(), w.stats().max_overlap_ratio});
            next_progress += 0.005;
        }
        if (cb.snapshot && p.snapshot_interval > 0.0 && contact && t_rel >= next_snapshot - 1e-12) {
            snapshot(t_rel);
            next_snapshot += p.snapshot_interval;
        }

        // When to stop.
        if (contact) {
            if (S > max_S)
                max_S = S, t_max_S = t_rel;
            if (v <= 0.0)
                reached_max = true;
            if (reached_max) {
                min_v = std::min(min_v, v);
                if (v < 0.0)
                    moved_up = true;
            }
        }
        const double t_run = w.time();
        if (p.duration > 0.0) {
            if (t_run >= p.duration - 1e-12) {
                end_reason = "the requested duration";
                break;
            }
            continue;
        }
        if (t_run >= p.max_duration - 1e-12) {
            end_reason = "max_duration";
            sum.warnings.push_back("the run stopped at max_duration = " + num(p.max_duration) +
                                   " s before its end criterion was met");
            break;
        }
        if (!contact)
            continue;
        if (p.mode == LoadingMode::ConstantVelocity) {
            if (S >= auto_end_S) {
                end_reason = "the end penetration S = " + num(auto_end_S) + " m";
                break;
            }
            continue;
        }
        if (reached_max && t_rel >= 2.0 * t_max_S) {
            if (moved_up && v >= 0.0) {
                end_reason = "the rebound is over (the block moves down again)";
                break;
            }
            if (moved_up && ff.back() == 0.0) {
                end_reason = "the block left the cushion";
                break;
            }
            if (std::abs(v) < 0.01 * p.velocity) {
                end_reason = "the block is at rest";
                break;
            }
        }
    }
    if (!contact)
        throw ComputationError("the block never touched the cushion within the run");

    // Samples, with the paper's moving average (Sect. 2.3).
    const int h = static_cast<int>(std::lround(p.average_window / (2.0 * p.output_interval)));
    const std::vector<double> ff_avg = h > 0 ? centred_moving_average(ff, h) : ff;
    const std::vector<double> ft_avg = h > 0 ? centred_moving_average(ft, h) : ft;
    res.samples.resize(st.size());
    for (std::size_t j = 0; j < st.size(); ++j) {
        DemSample& s = res.samples[j];
        s.time = st[j] - t_contact;
        s.impact_force = ff[j];
        s.impact_force_avg = ff_avg[j];
        s.transmitted_force = ft[j];
        s.transmitted_force_avg = ft_avg[j];
        s.transmitted_dynamic_avg = ft_avg[j] - static_ft;
        s.wall_vertical_force = fw[j];
        s.penetration = sS[j];
        s.velocity = sv[j];
        s.cell_mean_stress = ssig[j];
        s.max_overlap_ratio = sov[j];
    }
    sum.static_transmitted_force = static_ft;
    for (const DemSample& s : res.samples) {
        if (s.impact_force_avg > sum.peak_impact_force)
            sum.peak_impact_force = s.impact_force_avg, sum.time_to_peak = s.time;
        if (s.transmitted_force_avg > sum.peak_transmitted_force)
            sum.peak_transmitted_force = s.transmitted_force_avg,
            sum.time_to_peak_transmitted = s.time;
        sum.peak_transmitted_dynamic =
            std::max(sum.peak_transmitted_dynamic, s.transmitted_dynamic_avg);
        if (s.penetration > sum.max_penetration)
            sum.max_penetration = s.penetration, sum.time_of_max_penetration = s.time;
    }
    // F_t / F_f (seed paper Sect. 1, Fig. 1), the transmitted force over its static value.
    sum.force_ratio =
        sum.peak_impact_force > 0.0 ? sum.peak_transmitted_dynamic / sum.peak_impact_force : 0.0;
    for (const DemSample& s : res.samples)
        if (s.time > sum.time_of_max_penetration)
            sum.rebound_velocity = std::max(sum.rebound_velocity, -s.velocity);
    sum.impulse = impulse;
    sum.initial_momentum = M * p.velocity;
    sum.final_momentum = M * (-w.body_state(bk).vy);
    sum.duration = w.time();
    sum.weight_impulse = p.mode == LoadingMode::FreeFall ? M * gravity * w.time() : 0.0;
    sum.contact_time = t_contact;
    sum.layer_thickness = info.contact_level; // base top at y = 0
    if (sum.arrival_found && sum.arrival_time > 0.0)
        sum.wave_speed_arrival = sum.layer_thickness / sum.arrival_time; // Vσ = T / t_p (Sect. 2.4)
    else
        sum.warnings.push_back("the transmitted force never rose " +
                               num(p.arrival_threshold / 1e3) +
                               " kN/m over its static value: no arrival wave speed");

    // Loading definition: F / (ρ v A'(S)) on the plateau (Sects. 3–4), before the wave
    // reflected from the base is back at the block (t < 2 t_p).
    // The main front is slower than the precursor that sets t_p (docs/validation.md), so
    // the return time is taken from the loading speed itself: t_r = 2 T / Vσ_loading,
    // iterated from Vσ = 100 m/s (the paper's order of magnitude) to a fixed point.
    double t_reflect = 2.0 * sum.layer_thickness / 100.0;
    const double S_full = envelope.profile_height() + pk.d_max;
    // In free fall only v >= v0/2: slower, the static bearing and the reflected wave
    // dominate F and the ratio F/(ρ v A') is no longer the dynamic stress.
    const double v_min = p.mode == LoadingMode::FreeFall ? 0.5 * p.velocity : 1e-12;
    const auto window_mean = [&](double S_lo, double& stress, int& count, double& t0, double& t1) {
        double ratio = 0.0;
        stress = 0.0;
        count = 0;
        for (const DemSample& s : res.samples) {
            if (s.time <= 0.0 || s.time > t_reflect || s.penetration < S_lo || s.velocity < v_min)
                continue;
            const double a = envelope.at(s.penetration, core::Dimension::Plane2D).projected_area;
            if (!(a > 0.0))
                continue;
            if (count == 0)
                t0 = s.time;
            t1 = s.time;
            stress += s.impact_force_avg / a; // σ = F / A' (seed paper Sect. 5.1)
            ratio += s.impact_force_avg /
                     (info.density * s.velocity * a); // Vσ = F / (ρ v A'), Sect. 5.1 inverted
            ++count;
        }
        if (count > 0)
            stress /= count, ratio /= count;
        return ratio;
    };
    int count = 0;
    double S_lo = S_full;
    for (int pass = 0; pass < 2; ++pass) {
        int good = 0;
        for (int it = 0; it < 8; ++it) {
            double stress = 0.0, t0 = 0.0, t1 = 0.0;
            const double vs = window_mean(S_lo, stress, count, t0, t1);
            if (count < 2 || !(vs > 0.0))
                break; // keep the last window with samples
            good = count;
            sum.wave_speed_loading = vs;
            sum.loading_stress = stress;
            sum.loading_window_start = t0;
            sum.loading_window_end = t1;
            const double next = 2.0 * sum.layer_thickness / vs - 0.5 * p.average_window;
            if (std::abs(next - t_reflect) < 0.5 * p.output_interval)
                break;
            t_reflect = next;
        }
        count = good;
        sum.loading_plateau = pass == 0 && count >= 2;
        if (count >= 2)
            break;
        S_lo = 2.0 * pk.d_max; // no plateau: the rising part
        t_reflect = 2.0 * sum.layer_thickness / 100.0;
    }
    if (!sum.loading_plateau) {
        sum.notes.push_back(
            "no plateau of full engagement before the reflected wave: the loading wave speed is "
            "the mean of F/(rho v A'(S)) over the rising part (S >= 2 d_max)");
        if (count == 0)
            sum.wave_speed_loading = 0.0;
    }
    if (p.mode == LoadingMode::FreeFall)
        sum.notes.push_back("loading wave speed of a free-fall run: F/(rho v A'(S)) with the "
                            "block's current velocity");

    // Fig. 7 read-out at S = observation_penetration.
    for (std::size_t j = 1; j < res.samples.size(); ++j) {
        const DemSample &a = res.samples[j - 1], &b = res.samples[j];
        if (b.time <= 0.0 || b.penetration < p.observation_penetration)
            continue;
        const double wgt = b.penetration > a.penetration
                               ? std::clamp((p.observation_penetration - a.penetration) /
                                                (b.penetration - a.penetration),
                                            0.0, 1.0)
                               : 1.0;
        const auto lerp = [&](double x, double y) { return x + wgt * (y - x); };
        sum.observation_reached = true;
        sum.observation_velocity = lerp(a.velocity, b.velocity);
        sum.observation_mean_stress = lerp(a.cell_mean_stress, b.cell_mean_stress);
        sum.observation_impact_stress =
            lerp(a.impact_force_avg, b.impact_force_avg) / block.width; // σf = F_f / D (Sect. 3.2)
        break;
    }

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
    sum.end_reason = end_reason;
    sum.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return res;
}

} // namespace rockshed::dem
