#include "rockshed/dem/world.hpp"

#include "message_text.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/hash.hpp"
#include "rockshed/dem/disc_geometry.hpp"
#include "rockshed/dem/time_step.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace rockshed::dem {

namespace {

using Clock = std::chrono::steady_clock;

// Times the stages of one step: each lap adds the time since the previous one to its
// stage.
class StageClock {
  public:
    explicit StageClock(StepProfile& profile) : profile_(profile), t0_(Clock::now()) {}
    void lap(StepStage stage) {
        const auto t1 = Clock::now();
        profile_[stage] += std::chrono::duration<double>(t1 - t0_).count();
        t0_ = t1;
    }

  private:
    StepProfile& profile_;
    Clock::time_point t0_;
};

// Keeps, in every array of a structure of arrays, the entries `kept` (increasing), in
// order: entry k becomes the old entry kept[k].
template <class Arrays> void keep_entries(Arrays& arrays, const std::vector<std::uint32_t>& kept) {
    arrays.for_each_array([&kept](auto& column) {
        for (std::size_t k = 0; k < kept.size(); ++k)
            column[k] = column[kept[k]];
        column.resize(kept.size());
    });
}

// Advances (c, s) = (cos θ, sin θ) by a rotation dθ. Small steps (every step of a
// resting or slowly turning body) use the Taylor series, exact to double precision for
// |dθ| < 1e-2 (next terms dθ⁷/5040, dθ⁸/40320 < 1e-18), instead of a sincos call; a
// Newton step keeps c² + s² = 1.
void rotate(double& c, double& s, double da) {
    if (da == 0.0)
        return;
    double cd, sd;
    if (std::abs(da) < 1e-2) {
        const double a2 = da * da;
        sd = da * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0));
        cd = 1.0 - a2 / 2.0 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0));
    } else {
        sd = std::sin(da);
        cd = std::cos(da);
    }
    const double nc = c * cd - s * sd, ns = s * cd + c * sd;
    const double k = 0.5 * (3.0 - (nc * nc + ns * ns)); // 1/√(c²+s²) to first order
    c = nc * k;
    s = ns * k;
}

using detail::num;

void require(bool ok, const char* key, const std::string& what) {
    detail::require_field(ok, key, what);
}

} // namespace

double StepProfile::total() const {
    double s = 0.0;
    for (double x : seconds)
        s += x;
    return s;
}

void validate(const WorldSettings& s) {
    require(std::isfinite(s.time_step) && s.time_step > 0.0, "time_step",
            "must be > 0 s, got " + num(s.time_step));
    require(std::isfinite(s.gravity_x) && std::isfinite(s.gravity_y), "gravity", "must be finite");
    require(s.time_step_safety > 0.0 && s.time_step_safety <= 1.0, "time_step_safety",
            "must be in (0, 1], got " + num(s.time_step_safety));
    require(std::isfinite(s.verlet_skin) && s.verlet_skin >= 0.0, "verlet_skin",
            "must be >= 0 m, got " + num(s.verlet_skin));
    require(std::isfinite(s.overlap_warning_ratio) && s.overlap_warning_ratio > 0.0,
            "overlap_warning_ratio", "must be > 0, got " + num(s.overlap_warning_ratio));
    require(s.max_step_displacement_ratio > 0.0 && s.max_step_displacement_ratio <= 1.0,
            "max_step_displacement_ratio",
            "must be in (0, 1], got " + num(s.max_step_displacement_ratio));
    require(std::isfinite(s.max_kinetic_energy) && s.max_kinetic_energy >= 0.0,
            "max_kinetic_energy", "must be >= 0 J, got " + num(s.max_kinetic_energy));
    validate(s.material);
}

World::World(const WorldSettings& settings) : settings_(settings) {
    validate(settings_);
}

std::uint32_t World::add_body(const BodyDef& def) {
    const MassProperties p = mass_properties(def.discs, def.density);
    const auto b = static_cast<std::uint32_t>(body_count());
    BodyArrays& a = bodies_;
    a.x.push_back(p.cx);
    a.y.push_back(p.cy);
    a.angle.push_back(0.0);
    a.rot_c.push_back(1.0);
    a.rot_s.push_back(0.0);
    a.vx.push_back(def.vx);
    a.vy.push_back(def.vy);
    a.omega.push_back(def.omega);
    a.mass.push_back(p.mass);
    a.inertia.push_back(p.inertia);
    const bool free = def.motion == Motion::Free;
    a.inv_mass.push_back(free ? 1.0 / p.mass : 0.0); // fixed/kinematic: infinite mass
    a.inv_inertia.push_back(free ? 1.0 / p.inertia : 0.0);
    a.force_x.push_back(0.0);
    a.force_y.push_back(0.0);
    a.torque.push_back(0.0);
    a.motion.push_back(def.motion);
    a.role.push_back(def.role);
    for (const DiscDef& d : def.discs) {
        discs_.x.push_back(d.x);
        discs_.y.push_back(d.y);
        discs_.r.push_back(d.radius);
        discs_.local_x.push_back(d.x - p.cx);
        discs_.local_y.push_back(d.y - p.cy);
        discs_.ref_x.push_back(d.x);
        discs_.ref_y.push_back(d.y);
        discs_.body.push_back(b);
    }
    a.first_disc.push_back(static_cast<std::uint32_t>(disc_count()));
    ready_ = false;
    pairs_built_ = false;
    return b;
}

void World::remove_bodies(const std::vector<bool>& remove) {
    if (remove.size() != body_count())
        throw ParameterError("remove", "remove_bodies: one flag per body expected");
    const auto invalid = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> kept_bodies, kept_discs, new_disc(disc_count(), invalid);
    std::vector<std::uint32_t> new_first{0};
    for (std::uint32_t b = 0; b < body_count(); ++b) {
        if (remove[b])
            continue;
        for (std::uint32_t d = bodies_.first_disc[b]; d < bodies_.first_disc[b + 1]; ++d) {
            new_disc[d] = static_cast<std::uint32_t>(kept_discs.size());
            kept_discs.push_back(d);
            discs_.body[d] = static_cast<std::uint32_t>(kept_bodies.size());
        }
        kept_bodies.push_back(b);
        new_first.push_back(static_cast<std::uint32_t>(kept_discs.size()));
    }
    keep_entries(bodies_, kept_bodies);
    keep_entries(discs_, kept_discs);
    bodies_.first_disc = std::move(new_first);
    // Keep the history of surviving pairs; the monotone renumbering keeps them sorted.
    std::size_t np = 0;
    for (const Pair& p : pairs_) {
        const std::uint32_t i = new_disc[p.i], j = new_disc[p.j];
        if (i == invalid || j == invalid)
            continue;
        pairs_[np] = p;
        pairs_[np].i = i;
        pairs_[np].j = j;
        ++np;
    }
    pairs_.resize(np);
    ready_ = false;
    pairs_built_ = false;
}

void World::set_friction_coefficient(double mu) {
    ContactMaterial m = settings_.material;
    m.friction_coefficient = mu;
    validate(m);
    settings_.material = m;
}

void World::set_gravity(double gx, double gy) {
    require(std::isfinite(gx) && std::isfinite(gy), "gravity", "must be finite");
    settings_.gravity_x = gx;
    settings_.gravity_y = gy;
}

double World::critical_time_step() const {
    // The stiffest single oscillator: a contact between two of the lightest bodies,
    // each with its contact masses at its discs (time_step.hpp). Δt_crit decreases
    // with ω², so the smallest over the bodies is that of the largest ω².
    double limit = std::numeric_limits<double>::infinity();
    for (std::uint32_t b = 0; b < body_count(); ++b) {
        if (bodies_.motion[b] != Motion::Free)
            continue;
        double rho = 0.0, rim = 0.0;
        for (std::uint32_t d = bodies_.first_disc[b]; d < bodies_.first_disc[b + 1]; ++d) {
            const double l = std::hypot(discs_.local_x[d], discs_.local_y[d]);
            rho = std::max(rho, l);
            rim = std::max(rim, l + discs_.r[d]);
        }
        const ContactMass cm = contact_mass(bodies_.mass[b], bodies_.inertia[b], rho, rim);
        limit = std::min(limit, dem::critical_time_step(settings_.material, cm));
    }
    return limit;
}

double World::stable_time_step() const {
    return settings_.time_step_safety * critical_time_step();
}

BodyState World::body_state(std::uint32_t b) const {
    const BodyArrays& a = bodies_;
    return {a.x[b], a.y[b], a.angle[b], a.vx[b], a.vy[b], a.omega[b]};
}

BodyDef World::body_def(std::uint32_t b, double density) const {
    BodyDef def;
    def.density = density;
    def.motion = bodies_.motion[b];
    def.role = bodies_.role[b];
    def.vx = bodies_.vx[b];
    def.vy = bodies_.vy[b];
    def.omega = bodies_.omega[b];
    for (std::uint32_t d = bodies_.first_disc[b]; d < bodies_.first_disc[b + 1]; ++d)
        def.discs.push_back({discs_.x[d], discs_.y[d], discs_.r[d]});
    return def;
}

void World::set_body_velocity(std::uint32_t b, double vx, double vy, double omega) {
    require(std::isfinite(vx) && std::isfinite(vy) && std::isfinite(omega), "velocity",
            "must be finite");
    bodies_.vx[b] = vx;
    bodies_.vy[b] = vy;
    bodies_.omega[b] = omega;
    ready_ = false; // dashpot forces depend on the velocities: re-evaluate
}

void World::prepare_pairs() {
    if (pairs_built_)
        return;
    min_radius_ = std::numeric_limits<double>::infinity();
    max_radius_ = 0.0;
    for (double r : discs_.r) {
        min_radius_ = std::min(min_radius_, r);
        max_radius_ = std::max(max_radius_, r);
    }
    if (discs_.r.empty())
        min_radius_ = max_radius_ = 0.0;
    skin_ = settings_.verlet_skin > 0.0 ? settings_.verlet_skin : 0.5 * min_radius_;
    update_disc_positions();
    rebuild_pairs();
    pairs_built_ = true;
}

void World::ensure_ready() {
    if (ready_)
        return;
    validate(settings_);
    const double limit = stable_time_step();
    if (settings_.time_step > limit)
        throw ParameterError(
            "time_step",
            "time step " + num(settings_.time_step) + " s exceeds the stability limit " +
                num(limit) + " s (" + num(settings_.time_step_safety) +
                " x (2/w)(sqrt(1+h^2)-h) with w = sqrt(k/m_eff) of the lightest body pair, "
                "critical " +
                num(critical_time_step()) + " s)");
    prepare_pairs();
    max_ref_disp2_ = 0.0;
    evaluate_contacts(0.0); // forces at the current state; no shear increment yet
    ready_ = true;
}

void World::step() {
    ensure_ready();
    StageClock clock(profile_);
    integrate_positions();
    clock.lap(StepStage::IntegratePositions);
    if (needs_rebuild()) {
        rebuild_pairs();
        ++profile_.neighbour_rebuilds;
    }
    clock.lap(StepStage::FindPairs);
    evaluate_contacts(settings_.time_step);
    clock.lap(StepStage::EvaluateContacts);
    integrate_velocities();
    clock.lap(StepStage::IntegrateVelocities);
    check_state();
    clock.lap(StepStage::Check);
    ++profile_.steps;
    ++steps_;
    time_ += settings_.time_step;
}

void World::integrate_positions() {
    const double dt = settings_.time_step, half = 0.5 * dt;
    const double gx = settings_.gravity_x, gy = settings_.gravity_y;
    BodyArrays& a = bodies_;
    const std::size_t n = body_count();
    for (std::size_t b = 0; b < n; ++b) {
        if (a.motion[b] == Motion::Fixed)
            continue;
        if (a.motion[b] == Motion::Free) {
            // First half kick with F_n (contact forces + gravity).
            a.vx[b] += half * (a.force_x[b] * a.inv_mass[b] + gx);
            a.vy[b] += half * (a.force_y[b] * a.inv_mass[b] + gy);
            a.omega[b] += half * a.torque[b] * a.inv_inertia[b];
        }
        // Drift with v_{n+1/2} (kinematic bodies: with the prescribed velocity).
        a.x[b] += dt * a.vx[b];
        a.y[b] += dt * a.vy[b];
        const double da = dt * a.omega[b];
        a.angle[b] += da;
        rotate(a.rot_c[b], a.rot_s[b], da);
    }
    update_disc_positions();
    const double limit = settings_.max_step_displacement_ratio * min_radius_;
    if (!(max_step_disp2_ <= limit * limit))
        throw_runaway();
}

void World::throw_runaway() const {
    // Cold path: name the body.
    const double dt = settings_.time_step;
    const double limit = settings_.max_step_displacement_ratio * min_radius_;
    for (std::uint32_t d = 0; d < disc_count(); ++d) {
        const std::uint32_t b = discs_.body[d];
        const double v =
            std::hypot(bodies_.vx[b], bodies_.vy[b]) +
            std::abs(bodies_.omega[b]) * std::hypot(discs_.local_x[d], discs_.local_y[d]);
        if (!std::isfinite(discs_.x[d]) || !std::isfinite(discs_.y[d]) || !std::isfinite(v))
            throw ComputationError("DEM state became non-finite at t = " + num(time_) +
                                   " s (body " + std::to_string(b) +
                                   "): the run is unstable; reduce the time step");
        if (v * dt > limit)
            throw ComputationError(
                "DEM run blew up at t = " + num(time_) + " s: body " + std::to_string(b) +
                " moves " + num(v * dt) + " m in one step (speed " + num(v) + " m/s), more than " +
                num(settings_.max_step_displacement_ratio) + " x the smallest disc radius " +
                num(min_radius_) + " m; reduce the time step or check the stiffness");
    }
    throw ComputationError("DEM run blew up at t = " + num(time_) + " s");
}

void World::update_disc_positions() {
    double step2 = 0.0, ref2 = max_ref_disp2_;
    const std::size_t n = body_count();
    for (std::size_t b = 0; b < n; ++b) {
        if (bodies_.motion[b] == Motion::Fixed && ready_)
            continue;
        const double c = bodies_.rot_c[b], s = bodies_.rot_s[b];
        for (std::uint32_t d = bodies_.first_disc[b]; d < bodies_.first_disc[b + 1]; ++d) {
            const double nx = bodies_.x[b] + c * discs_.local_x[d] - s * discs_.local_y[d];
            const double ny = bodies_.y[b] + s * discs_.local_x[d] + c * discs_.local_y[d];
            const double sx = nx - discs_.x[d], sy = ny - discs_.y[d];
            step2 = std::max(step2, sx * sx + sy * sy);
            const double rx = nx - discs_.ref_x[d], ry = ny - discs_.ref_y[d];
            ref2 = std::max(ref2, rx * rx + ry * ry);
            discs_.x[d] = nx;
            discs_.y[d] = ny;
        }
    }
    // A NaN never compares greater: propagate it explicitly.
    max_step_disp2_ = std::isfinite(step2) ? step2 : std::numeric_limits<double>::infinity();
    max_ref_disp2_ = std::isfinite(ref2) ? ref2 : std::numeric_limits<double>::infinity();
}

bool World::needs_rebuild() const {
    const double half_skin = 0.5 * skin_;
    return max_ref_disp2_ > half_skin * half_skin;
}

void World::rebuild_pairs() {
    const std::size_t nd = disc_count();
    cells_.build(discs_.x, discs_.y, 2.0 * max_radius_ + skin_);
    // Kept candidates as (min, max), then a counting sort by i and an insertion sort of
    // each (short) group by j: the list is sorted by (i, j), a deterministic order
    // that the history merge below relies on. O(N + pairs), no comparison sort.
    candidates_.clear();
    cells_.for_each_candidate_pair([&](std::uint32_t a, std::uint32_t b) {
        const std::uint32_t ba = discs_.body[a], bb = discs_.body[b];
        if (ba == bb)
            return; // discs of one rigid body never touch
        if (bodies_.motion[ba] != Motion::Free && bodies_.motion[bb] != Motion::Free)
            return;
        const double dx = discs_.x[b] - discs_.x[a], dy = discs_.y[b] - discs_.y[a];
        const double reach = discs_.r[a] + discs_.r[b] + skin_;
        if (dx * dx + dy * dy < reach * reach)
            candidates_.push_back(a < b ? std::pair(a, b) : std::pair(b, a));
    });
    group_start_.assign(nd + 1, 0);
    for (const auto& c : candidates_)
        ++group_start_[c.first + 1];
    for (std::size_t d = 0; d < nd; ++d)
        group_start_[d + 1] += group_start_[d];
    new_pairs_.resize(candidates_.size());
    group_fill_.assign(group_start_.begin(), group_start_.end() - 1);
    for (const auto& c : candidates_) {
        Pair& p = new_pairs_[group_fill_[c.first]++];
        p = Pair{};
        p.i = c.first;
        p.j = c.second;
    }
    for (std::size_t d = 0; d < nd; ++d)
        for (std::uint32_t a = group_start_[d] + 1; a < group_start_[d + 1]; ++a)
            for (std::uint32_t b = a; b > group_start_[d] && new_pairs_[b - 1].j > new_pairs_[b].j;
                 --b)
                std::swap(new_pairs_[b - 1], new_pairs_[b]);
    // Carry the history of pairs present in both lists (both sorted by (i, j)).
    std::size_t o = 0;
    const ContactMaterial& m = settings_.material;
    for (Pair& p : new_pairs_) {
        while (o < pairs_.size() &&
               (pairs_[o].i < p.i || (pairs_[o].i == p.i && pairs_[o].j < p.j)))
            ++o;
        if (o < pairs_.size() && pairs_[o].i == p.i && pairs_[o].j == p.j) {
            p = pairs_[o];
        } else {
            const double me = effective_mass(bodies_.inv_mass[discs_.body[p.i]],
                                             bodies_.inv_mass[discs_.body[p.j]]);
            const ContactCoefficients c = make_coefficients(m, me);
            p.cn = c.cn;
            p.cs = c.cs;
        }
    }
    std::swap(pairs_, new_pairs_);
    for (std::size_t d = 0; d < nd; ++d) {
        discs_.ref_x[d] = discs_.x[d];
        discs_.ref_y[d] = discs_.y[d];
    }
    max_ref_disp2_ = 0.0;
}

void World::forget_contact(Pair& p) {
    p.touch = 0;
    p.sliding = 0;
    p.shear = 0.0;
    p.nx = p.ny = 0.0;
    p.normal_force = p.shear_force = p.overlap = 0.0;
}

void World::evaluate_contacts(double shear_time_step) {
    std::fill(bodies_.force_x.begin(), bodies_.force_x.end(), 0.0);
    std::fill(bodies_.force_y.begin(), bodies_.force_y.end(), 0.0);
    std::fill(bodies_.torque.begin(), bodies_.torque.end(), 0.0);
    // The arrays as local pointers: the byte-sized stores to a pair's flags may alias
    // anything, and would otherwise make the compiler reload each vector's data.
    const double *const dx = discs_.x.data(), *const dy = discs_.y.data(),
                        *const dr = discs_.r.data();
    const std::uint32_t* const dbody = discs_.body.data();
    const double *const bx = bodies_.x.data(), *const by = bodies_.y.data();
    const double *const bvx = bodies_.vx.data(), *const bvy = bodies_.vy.data();
    const double* const bomega = bodies_.omega.data();
    double *const force_x = bodies_.force_x.data(), *const force_y = bodies_.force_y.data();
    double* const torque = bodies_.torque.data();
    // The material's constants; the dashpots are the pair's (made for its m_eff when it
    // entered the neighbour list).
    ContactCoefficients c = make_coefficients(settings_.material, 0.0);
    const double warn = settings_.overlap_warning_ratio;
    double step_max_ratio = 0.0;
    long long warnings = 0, crossed = 0;
    std::size_t touching = 0;
    for (Pair& p : pairs_) {
        const std::uint32_t i = p.i, j = p.j;
        const double ri = dr[i], rj = dr[j];
        {
            // Cheap reject of a listed pair that is apart (no sqrt): unless its centres
            // crossed (then it is pressed, on the far side of the previous normal).
            const double ex = dx[j] - dx[i], ey = dy[j] - dy[i];
            const double sum = ri + rj;
            if (ex * ex + ey * ey >= sum * sum && ex * p.nx + ey * p.ny >= 0.0) {
                if (p.touch)
                    forget_contact(p);
                continue;
            }
        }
        const PairGeometry g = disc_pair_geometry(dx[i], dy[i], ri, dx[j], dy[j], rj, p.nx, p.ny);
        if (g.overlap <= 0.0) {
            forget_contact(p); // not touching: the contact (and its shear spring) is gone
            continue;
        }
        ++touching;
        // δ / min(r_i, r_j) without a division per contact: compare δ with ratio × r.
        const double r_small = std::min(ri, rj);
        if (g.overlap > step_max_ratio * r_small)
            step_max_ratio = g.overlap / r_small;
        warnings += g.overlap > warn * r_small ? 1 : 0;
        crossed += g.crossed ? 1 : 0;
        const std::uint32_t bi = dbody[i], bj = dbody[j];
        // Velocities of the two material points at the contact point.
        const double aix = g.cx - bx[bi], aiy = g.cy - by[bi];
        const double ajx = g.cx - bx[bj], ajy = g.cy - by[bj];
        const double vix = bvx[bi] - bomega[bi] * aiy, viy = bvy[bi] + bomega[bi] * aix;
        const double vjx = bvx[bj] - bomega[bj] * ajy, vjy = bvy[bj] + bomega[bj] * ajx;
        const double rvx = vjx - vix, rvy = vjy - viy;
        ContactKinematics kin;
        kin.overlap = g.overlap;
        kin.approach_velocity = -(rvx * g.nx + rvy * g.ny);
        kin.slip_velocity = -rvx * g.ny + rvy * g.nx; // t = (−n_y, n_x)
        kin.time_step = shear_time_step;
        c.cn = p.cn;
        c.cs = p.cs;
        ContactHistory h{p.shear};
        const ContactForce f = linear_spring_dashpot(c, kin, h);
        p.shear = h.shear_spring_force;
        p.nx = g.nx;
        p.ny = g.ny;
        p.normal_force = f.normal;
        p.shear_force = f.shear;
        p.overlap = g.overlap;
        p.touch = 1;
        p.sliding = f.sliding ? 1 : 0;
        // Force on disc i: −F_n n + F_s t.
        const double fx = -f.normal * g.nx - f.shear * g.ny;
        const double fy = -f.normal * g.ny + f.shear * g.nx;
        force_x[bi] += fx;
        force_y[bi] += fy;
        torque[bi] += aix * fy - aiy * fx;
        force_x[bj] -= fx;
        force_y[bj] -= fy;
        torque[bj] -= ajx * fy - ajy * fx;
    }
    profile_.contact_evaluations += static_cast<long long>(touching);
    stats_.contacts = touching;
    stats_.last_step_max_overlap_ratio = step_max_ratio;
    if (step_max_ratio > stats_.max_overlap_ratio) {
        stats_.max_overlap_ratio = step_max_ratio;
        stats_.max_overlap_ratio_time = time_ + shear_time_step;
    }
    stats_.overlap_warnings += warnings;
    stats_.crossed_centres += crossed;
}

void World::integrate_velocities() {
    const double half = 0.5 * settings_.time_step;
    const double gx = settings_.gravity_x, gy = settings_.gravity_y;
    const std::size_t n = body_count();
    for (std::size_t b = 0; b < n; ++b) {
        if (bodies_.motion[b] != Motion::Free)
            continue;
        bodies_.vx[b] += half * (bodies_.force_x[b] * bodies_.inv_mass[b] + gx);
        bodies_.vy[b] += half * (bodies_.force_y[b] * bodies_.inv_mass[b] + gy);
        bodies_.omega[b] += half * bodies_.torque[b] * bodies_.inv_inertia[b];
    }
}

void World::check_state() {
    if (settings_.max_kinetic_energy > 0.0) {
        const double ke = kinetic_energy();
        if (!(ke <= settings_.max_kinetic_energy))
            throw ComputationError("DEM run stopped at t = " + num(time_) + " s: kinetic energy " +
                                   num(ke) + " J exceeds the limit " +
                                   num(settings_.max_kinetic_energy) + " J (runaway)");
    }
}

double World::kinetic_energy() const {
    double e = 0.0;
    for (std::size_t b = 0; b < body_count(); ++b) {
        if (bodies_.motion[b] != Motion::Free)
            continue;
        e += 0.5 * bodies_.mass[b] *
                 (bodies_.vx[b] * bodies_.vx[b] + bodies_.vy[b] * bodies_.vy[b]) +
             0.5 * bodies_.inertia[b] * bodies_.omega[b] * bodies_.omega[b];
    }
    return e;
}

double World::gravitational_energy() const {
    double e = 0.0;
    for (std::size_t b = 0; b < body_count(); ++b) {
        if (bodies_.motion[b] != Motion::Free)
            continue;
        e -= bodies_.mass[b] *
             (settings_.gravity_x * bodies_.x[b] + settings_.gravity_y * bodies_.y[b]);
    }
    return e;
}

double World::elastic_energy() const {
    const ContactMaterial& m = settings_.material;
    double e = 0.0;
    for (const Pair& p : pairs_) {
        if (!p.touch)
            continue;
        e += 0.5 * m.normal_stiffness * p.overlap * p.overlap; // ½ k_n δ²
        if (m.shear_stiffness > 0.0)
            e += 0.5 * p.shear * p.shear / m.shear_stiffness; // ½ F_s²/k_s
    }
    return e;
}

std::uint64_t World::state_hash() const {
    core::Fnv1a h(core::Fnv1a::dem_basis);
    for (const std::vector<double>* v :
         {&bodies_.x, &bodies_.y, &bodies_.angle, &bodies_.vx, &bodies_.vy, &bodies_.omega})
        h.add(*v);
    for (const Pair& p : pairs_)
        if (p.touch)
            h.add(p.shear); // contacts only: the skin changes no hash
    return h.value();
}

std::size_t World::find_pair(std::uint32_t i, std::uint32_t j) const {
    if (i > j)
        std::swap(i, j);
    const auto it =
        std::lower_bound(pairs_.begin(), pairs_.end(), std::pair(i, j),
                         [](const Pair& p, const std::pair<std::uint32_t, std::uint32_t>& key) {
                             return p.i < key.first || (p.i == key.first && p.j < key.second);
                         });
    if (it != pairs_.end() && it->i == i && it->j == j)
        return static_cast<std::size_t>(it - pairs_.begin());
    return pairs_.size();
}

double World::shear_history(std::uint32_t disc_i, std::uint32_t disc_j) const {
    const std::size_t k = find_pair(disc_i, disc_j);
    return k < pairs_.size() ? pairs_[k].shear : 0.0;
}

void World::set_contact_history(std::uint32_t disc_i, std::uint32_t disc_j, double nx, double ny,
                                double shear_spring_force) {
    prepare_pairs();
    const std::size_t k = find_pair(disc_i, disc_j);
    if (k == pairs_.size())
        return;                                        // not within range: nothing to restore
    const double sign = disc_i <= disc_j ? 1.0 : -1.0; // normal is stored from i to j
    pairs_[k].nx = sign * nx;
    pairs_[k].ny = sign * ny;
    pairs_[k].shear = shear_spring_force;
    ready_ = false;
}

ContactView World::contact_view(std::size_t k) const {
    const Pair& p = pairs_[k];
    ContactView v;
    v.disc_i = p.i;
    v.disc_j = p.j;
    v.body_i = discs_.body[p.i];
    v.body_j = discs_.body[p.j];
    v.nx = p.nx;
    v.ny = p.ny;
    v.overlap = p.overlap;
    const double a = discs_.r[p.i] - 0.5 * p.overlap;
    v.point_x = discs_.x[p.i] + a * p.nx;
    v.point_y = discs_.y[p.i] + a * p.ny;
    v.normal_force = p.normal_force;
    v.shear_force = p.shear_force;
    v.sliding = p.sliding != 0;
    return v;
}

} // namespace rockshed::dem
