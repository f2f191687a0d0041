// The stages of a block scene (seed paper Sects. 2.2–2.4): placing the block, the probe
// of every step and interval, the stop rule, and the loop that joins them.
#include "scene_run.hpp"

#include "rockshed/dem/guards.hpp"
#include "rockshed/dem/scene_record.hpp"

#include "message_text.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/dem/probes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rockshed::dem::detail {

ObservationCells observation_cells(double cs, double width, double thickness, double xc,
                                   double block_width) {
    ObservationCells out;
    const int rows = static_cast<int>(std::floor(thickness / cs + 1e-9));
    if (rows < 2)
        throw ParameterError("cell_size", "the cushion holds fewer than two rows of cells");
    out.y0 = (rows - 2) * cs; // the uppermost row is excluded (seed paper Sect. 2.3)
    out.y1 = (rows - 1) * cs;
    for (int i = 0; (i + 1) * cs <= width + 1e-9; ++i)
        if (i * cs >= xc - 0.5 * block_width - 1e-9 &&
            (i + 1) * cs <= xc + 0.5 * block_width + 1e-9)
            out.x.push_back({i * cs, (i + 1) * cs});
    if (out.x.empty()) {
        const double i = std::floor(xc / cs);
        out.x.push_back({i * cs, (i + 1) * cs});
    }
    return out;
}

void find_boundary(const World& w, SceneLayout& layout) {
    for (std::uint32_t b = 0; b < w.body_count(); ++b) {
        const BoundaryRole role = w.body_role(b);
        if (role == BoundaryRole::Base)
            layout.base.push_back(b);
        else if (role == BoundaryRole::LeftWall || role == BoundaryRole::RightWall)
            layout.walls.push_back(b);
    }
    if (layout.base.empty())
        throw ParameterError("packing", "no base (no body with the role base)");
}

void bin_base(const World& w, double width, double bin_width, SceneLayout& layout) {
    detail::require_field(bin_width > 0.0 && bin_width <= width, "base_bin_width",
                          "the bins of the base force must be in (0, W] m, got ", bin_width);
    const double n = std::max(1.0, std::round(width / bin_width));
    layout.base_bins = static_cast<std::size_t>(n);
    layout.base_bin_width = width / n;
    layout.base_bin.clear();
    for (std::uint32_t b : layout.base) {
        const double u = std::floor(w.body_state(b).x / layout.base_bin_width);
        layout.base_bin.push_back(static_cast<std::uint32_t>(std::clamp(u, 0.0, n - 1.0)));
    }
}

PlacedBlock place_block(const World& w, const BlockSpec& spec, double xc, double gap) {
    const BlockBody probe = build_block(spec, xc, 0.0);
    double lift = 0.0;
    for (const DiscDef& bd : probe.def.discs) {
        for (std::uint32_t d = 0; d < w.disc_count(); ++d) {
            if (w.body_motion(w.disc_body(d)) != Motion::Free)
                continue;
            const double reach = bd.radius + w.disc_radius(d), dx = w.disc_x(d) - bd.x;
            if (std::abs(dx) >= reach)
                continue;
            lift = std::max(lift, w.disc_y(d) + std::sqrt(reach * reach - dx * dx) - bd.y);
        }
    }
    const double y_bottom = lift + gap;
    PlacedBlock out;
    out.block = build_block(spec, xc, y_bottom);
    out.contact_level = y_bottom - gap; // S = 0 at the first contact (docs/validation.md)
    return out;
}

StepForces read_step_forces(const World& w, const SceneLayout& layout) {
    StepForces f;
    f.time = w.time();
    f.block = w.body_contact_force_y(layout.block);
    for (std::uint32_t b : layout.base)
        f.base -= w.body_contact_force_y(b); // downward on the base
    for (std::uint32_t b : layout.walls)
        f.wall -= w.body_contact_force_y(b);
    return f;
}

SceneProbe::SceneProbe(const SceneLayout& layout, int steps_per_sample, double time_step)
    : layout_(layout), steps_per_sample_(steps_per_sample), time_step_(time_step),
      bin_now_(layout.base_bins, 0.0), bin_prev_(layout.base_bins, 0.0),
      bin_sum_(layout.base_bins, 0.0) {
    run_.base_force.bin_width = layout.base_bin_width;
    run_.base_force.count = layout.base_bins;
}

void SceneProbe::read_base_bins(const World& w) {
    std::fill(bin_now_.begin(), bin_now_.end(), 0.0);
    for (std::size_t k = 0; k < layout_.base_bin.size(); ++k) // none without bin_base
        bin_now_[layout_.base_bin[k]] -= w.body_contact_force_y(layout_.base[k]); // downward
}

bool SceneProbe::after_step(const World& w) {
    const StepForces f = read_step_forces(w, layout_);
    read_base_bins(w);
    if (run_.steps.empty()) {
        prev_.base = f.base; // the trapezoid starts from the packing at rest
        prev_.wall = f.wall;
        bin_prev_ = bin_now_;
        run_.base_force.static_force = bin_now_;
    }
    bool started = false;
    if (!contact_ && f.block != 0.0) {
        contact_ = started = true;
        run_.contact_step = run_.steps.size();
        run_.contact_time = w.time() - time_step_;
        run_.impact_x = w.body_state(layout_.block).x;
        discard_interval();
    }
    // Trapezoid: velocity Verlet changes v by Δt (F_n + F_{n+1}) / 2m + g Δt.
    sum_block_ += 0.5 * (prev_.block + f.block);
    sum_base_ += 0.5 * (prev_.base + f.base);
    sum_wall_ += 0.5 * (prev_.wall + f.wall);
    for (std::size_t i = 0; i < bin_sum_.size(); ++i)
        bin_sum_[i] += 0.5 * (bin_prev_[i] + bin_now_[i]);
    std::swap(bin_prev_, bin_now_);
    run_.impulse += 0.5 * (prev_.block + f.block) * time_step_;
    prev_ = f;
    interval_max_overlap_ = std::max(interval_max_overlap_, w.stats().last_step_max_overlap_ratio);
    run_.steps.push_back(f);
    return started;
}

void SceneProbe::discard_interval() {
    sum_block_ = sum_base_ = sum_wall_ = interval_max_overlap_ = 0.0;
    std::fill(bin_sum_.begin(), bin_sum_.end(), 0.0);
}

double SceneProbe::penetration(const World& w) const {
    double lowest = std::numeric_limits<double>::infinity();
    for (std::uint32_t d = layout_.block_first_disc;
         d < layout_.block_first_disc + layout_.block_discs; ++d)
        lowest = std::min(lowest, w.disc_y(d) - w.disc_radius(d));
    return layout_.contact_level - lowest;
}

double SceneProbe::observation_stress(const World& w) const {
    const ParticleStresses s = particle_stresses(w);
    const ObservationCells& c = layout_.cells;
    double sigma = 0.0;
    for (const auto& [x0, x1] : c.x)
        sigma += cell_stress(w, s, x0, x1, c.y0, c.y1, layout_.block).mean_stress();
    return sigma / static_cast<double>(c.x.size());
}

const DemSample& SceneProbe::close_interval(const World& w) {
    DemSample s;
    s.time = w.time() - run_.contact_time;
    s.impact_force = sum_block_ / steps_per_sample_;
    s.transmitted_force = sum_base_ / steps_per_sample_;
    s.wall_vertical_force = sum_wall_ / steps_per_sample_;
    s.penetration = penetration(w);
    s.velocity = -w.body_state(layout_.block).vy; // y up, v downward positive
    s.cell_mean_stress = observation_stress(w);
    s.max_overlap_ratio = interval_max_overlap_;
    for (double sum : bin_sum_)
        run_.base_force.interval_force.push_back(sum / steps_per_sample_);
    discard_interval();
    run_.samples.push_back(s);
    return run_.samples.back();
}

std::string end_reason_text(EndReason reason, double end_penetration) {
    switch (reason) {
    case EndReason::None:
        return "";
    case EndReason::Duration:
        return "the requested duration";
    case EndReason::MaxDuration:
        return "max_duration";
    case EndReason::EndPenetration:
        return "the end penetration S = " + num(end_penetration, 4) + " m";
    case EndReason::ReboundOver:
        return "the rebound is over (the block moves down again)";
    case EndReason::LeftCushion:
        return "the block left the cushion";
    case EndReason::AtRest:
        return "the block is at rest";
    }
    return "";
}

EndReason stop_rule(const DemSample& s, double run_time, const SceneParams& p,
                    double end_penetration, StopState& st) {
    if (s.penetration > st.max_penetration)
        st.max_penetration = s.penetration, st.time_of_max = s.time;
    if (s.velocity <= 0.0)
        st.reached_max = true;
    if (st.reached_max && s.velocity < 0.0)
        st.moved_up = true;
    if (p.duration > 0.0)
        return run_time >= p.duration - 1e-12 ? EndReason::Duration : EndReason::None;
    if (run_time >= p.max_duration - 1e-12)
        return EndReason::MaxDuration;
    if (p.mode == LoadingMode::ConstantVelocity)
        return s.penetration >= end_penetration ? EndReason::EndPenetration : EndReason::None;
    if (st.reached_max && s.time >= 2.0 * st.time_of_max) {
        if (st.moved_up && s.velocity >= 0.0)
            return EndReason::ReboundOver;
        if (st.moved_up && s.impact_force == 0.0)
            return EndReason::LeftCushion;
        if (std::abs(s.velocity) < 0.01 * p.velocity)
            return EndReason::AtRest;
    }
    return EndReason::None;
}

EndReason step_until_stop(SceneProbe& probe, World& w, const SceneParams& p, double end_penetration,
                          const RunCallbacks& cb) {
    StopState stop;
    double next_progress = 0.0, next_snapshot = 0.0;
    const PhysicsGuard guard(w); // checked once a sample, not every step
    while (true) {
        for (int k = 0; k < probe.steps_per_sample(); ++k) {
            w.step();
            if (probe.after_step(w))
                k = 0; // the interval restarts with the contact step
        }
        guard.check(w, "DEM run");
        if (!probe.in_contact()) {
            probe.discard_interval();
            if (w.time() >= p.max_duration - 1e-12)
                throw ComputationError("the block never touched the cushion within the run");
            continue;
        }
        const DemSample& s = probe.close_interval(w);
        if (cb.progress && w.time() >= next_progress) {
            cb.progress(
                {s.time, s.penetration, s.velocity, s.impact_force, w.stats().max_overlap_ratio});
            next_progress += 0.005;
        }
        if (cb.snapshot && p.snapshot_interval > 0.0 && s.time >= next_snapshot - 1e-12) {
            cb.snapshot(take_snapshot(w, probe.layout().block, s.time));
            next_snapshot += p.snapshot_interval;
        }
        const EndReason end = stop_rule(s, w.time(), p, end_penetration, stop);
        if (end != EndReason::None)
            return end;
    }
}

ParticleSnapshot take_snapshot(const World& w, std::uint32_t block, double time) {
    const ParticleStresses s = particle_stresses(w);
    ParticleSnapshot snap;
    snap.time = time;
    for (std::uint32_t d = 0; d < w.disc_count(); ++d) {
        const std::uint32_t b = w.disc_body(d);
        const BodyState bs = w.body_state(b);
        snap.x.push_back(w.disc_x(d));
        snap.y.push_back(w.disc_y(d));
        snap.radius.push_back(w.disc_radius(d));
        snap.vx.push_back(bs.vx - bs.omega * (w.disc_y(d) - bs.y));
        snap.vy.push_back(bs.vy + bs.omega * (w.disc_x(d) - bs.x));
        snap.body.push_back(static_cast<std::int32_t>(b));
        snap.kind.push_back(b == block ? 1 : w.body_motion(b) == Motion::Free ? 0 : 2);
        snap.sxx.push_back(s.sxx[b]);
        snap.syy.push_back(s.syy[b]);
        snap.sxy.push_back(0.5 * (s.sxy[b] + s.syx[b]));
        snap.mean_stress.push_back(mean_principal_stress(s.sxx[b], s.syy[b]));
    }
    return snap;
}

} // namespace rockshed::dem::detail

namespace rockshed::dem {

SceneStop find_scene_end(const std::vector<DemSample>& samples, double contact_time,
                         const SceneParams& params, double end_penetration) {
    detail::StopState state;
    SceneStop out;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const detail::EndReason end = detail::stop_rule(samples[k], contact_time + samples[k].time,
                                                        params, end_penetration, state);
        if (end == detail::EndReason::None)
            continue;
        out.samples = k + 1;
        out.stopped = true;
        out.max_duration = end == detail::EndReason::MaxDuration;
        out.reason = detail::end_reason_text(end, end_penetration);
        return out;
    }
    out.samples = samples.size();
    return out;
}

} // namespace rockshed::dem
