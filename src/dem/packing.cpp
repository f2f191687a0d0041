#include "rockshed/dem/packing.hpp"
#include "rockshed/dem/packing_fields.hpp"

#include "message_text.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/dem/disc_geometry.hpp"
#include "rockshed/dem/guards.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>

namespace rockshed::dem {

namespace {

// Uniform in [0, 1) from the top 53 bits: std::uniform_real_distribution is not
// specified bit-for-bit, so a seed would give other packings on other libraries.
double uniform01(std::mt19937_64& g) {
    return static_cast<double>(g() >> 11) * 0x1.0p-53;
}

using detail::num;

void require(bool ok, const char* key, const std::string& what) {
    detail::require_field(ok, key, what);
}

double max_clump_speed(const World& w) {
    double vmax = 0.0;
    for (std::uint32_t b = 0; b < w.body_count(); ++b) {
        if (w.body_motion(b) != Motion::Free)
            continue;
        const BodyState s = w.body_state(b);
        double rim = 0.0;
        const std::uint32_t d0 = w.body_first_disc(b);
        for (std::uint32_t d = d0; d < d0 + w.body_disc_count(b); ++d)
            rim =
                std::max(rim, std::hypot(w.disc_x(d) - s.x, w.disc_y(d) - s.y) + w.disc_radius(d));
        vmax = std::max(vmax, std::hypot(s.vx, s.vy) + std::abs(s.omega) * rim);
    }
    return vmax;
}

// Runs until every clump is slower than rest_speed (checked every `interval` steps,
// after t_min), or t_max. Returns {simulated time, at rest}.
std::pair<double, bool> run_to_rest(World& w, double rest_speed, const char* phase, double t_min,
                                    double t_max, const ProgressCallback& progress,
                                    std::size_t clumps) {
    const double t0 = w.time();
    const int interval = 100;
    double next_report = 0.0;
    const PhysicsGuard guard(w);
    while (true) {
        w.run(interval);
        guard.check(w, std::string("packing (") + phase + ")");
        const double t = w.time() - t0;
        const double v = max_clump_speed(w);
        if (progress && t >= next_report) {
            progress({phase, t, v, clumps});
            next_report += 0.1;
        }
        if (t >= t_min && v < rest_speed)
            return {t, true};
        if (t >= t_max)
            return {t, false};
    }
}

} // namespace

void require_settled(const PackingReport& r, const PackingParams& p) {
    const double e = r.interior.void_ratio;
    if (std::isfinite(e) && e <= max_settled_void_ratio)
        return;
    std::string why;
    if (!r.deposition_at_rest)
        why += "the deposition stopped at max_deposition_time = " + num(p.max_deposition_time) +
               " s before rest; ";
    if (!r.settled_at_rest)
        why += "the settling stopped at max_settle_time = " + num(p.max_settle_time) +
               " s with the fastest clump at " + num(r.max_speed) + " m/s; ";
    throw ComputationError("packing: interior void ratio " + num(e) + " is past " +
                           num(max_settled_void_ratio) + ": the cushion never settled (" + why +
                           "raise [dem.packing] max_deposition_time and max_settle_time, or "
                           "check the grains' density and stiffness); not used, not cached");
}

void validate(const PackingParams& p) {
    // Each field's own range (the field table), then what ties the fields together.
    for (const PackingField& f : packing_field_table()) {
        if (!f.range)
            continue;
        const double v = f.get(p);
        require(std::isfinite(v) && f.range->contains(v), f.name.data(),
                "must be " + f.range->describe(f.unit) + ", got " + num(v));
    }
    validate(p.material);
    require(p.d_max >= p.d_min, "d_max",
            "must be >= d_min = " + num(p.d_min) + " m, got " + num(p.d_max));
    require(p.width >= 4.0 * clump_circumradius(p.d_max), "width",
            "must hold at least two of the largest clumps (>= " +
                num(4.0 * clump_circumradius(p.d_max)) + " m), got " + num(p.width));
    require(2.0 * p.interior_margin < std::min(p.width, p.thickness), "interior_margin",
            "must be >= 0 m and leave a window (< half of the smaller of W and T), got " +
                num(p.interior_margin));
    const double discs = packing_disc_estimate(p);
    require(discs <= max_packing_discs, "width",
            "the cushion W x T = " + num(p.width) + " m x " + num(p.thickness) +
                " m of discs d >= d_min = " + num(p.d_min) + " m needs up to " + num(discs) +
                " discs, more than the bound of " + num(max_packing_discs) +
                " (README \"What happens on bad input\"); use a smaller W or T or a larger "
                "d_min");
}

double packing_disc_estimate(const PackingParams& p) {
    // The clumps of draw_grains (below), each of area >= 3 π d_min²/4, plus one.
    const double solid_needed = p.fill_factor * p.width * p.thickness / (1.0 + p.target_void_ratio);
    const double clumps = solid_needed / (3.0 * units::pi * 0.25 * p.d_min * p.d_min) + 1.0;
    // The boundary: a line of discs along the base and up both sides to the fill height.
    const double boundary =
        (p.width + 2.0 * p.fill_factor * p.thickness) / p.boundary_disc_diameter;
    return 3.0 * clumps + boundary;
}

WindowMeasure measure_window(const World& w, double density, double x0, double x1, double y0,
                             double y1) {
    WindowMeasure m{x0, x1, y0, y1, 0.0, 0.0, 0.0};
    for (std::uint32_t d = 0; d < w.disc_count(); ++d) {
        if (w.body_motion(w.disc_body(d)) != Motion::Free)
            continue;
        const double x = w.disc_x(d), y = w.disc_y(d), r = w.disc_radius(d);
        if (x + r <= x0 || x - r >= x1 || y + r <= y0 || y - r >= y1)
            continue;
        m.solid_area += disc_rectangle_area(x, y, r, x0, x1, y0, y1);
    }
    const double area = (x1 - x0) * (y1 - y0);
    m.void_ratio = m.solid_area > 0.0 ? (area - m.solid_area) / m.solid_area : 0.0; // e = V_v/V_s
    m.dry_density = density * m.solid_area / area; // ρ_d = ρ_s A_s / A per metre depth
    return m;
}

void measure_packing(const World& w, const PackingParams& p, PackingReport& rep) {
    rep.clumps = 0;
    rep.boundary_discs = 0;
    for (std::uint32_t b = 0; b < w.body_count(); ++b) {
        if (w.body_motion(b) == Motion::Free)
            ++rep.clumps;
        if (w.body_motion(b) == Motion::Fixed)
            rep.boundary_discs += w.body_disc_count(b);
    }
    rep.discs = w.disc_count();
    const double m = p.interior_margin;
    rep.box = measure_window(w, p.density, 0.0, p.width, 0.0, p.thickness);
    rep.interior = measure_window(w, p.density, m, p.width - m, m, p.thickness - m);
    // Surface: mean over columns of width d_max of the highest disc top.
    const auto columns = static_cast<std::size_t>(std::max(1.0, std::floor(p.width / p.d_max)));
    std::vector<double> top(columns, 0.0);
    for (std::uint32_t d = 0; d < w.disc_count(); ++d) {
        if (w.body_motion(w.disc_body(d)) != Motion::Free)
            continue;
        const double c = std::clamp(w.disc_x(d) / p.width * static_cast<double>(columns), 0.0,
                                    static_cast<double>(columns - 1));
        const auto k = static_cast<std::size_t>(c);
        top[k] = std::max(top[k], w.disc_y(d) + w.disc_radius(d));
    }
    rep.surface_height =
        std::accumulate(top.begin(), top.end(), 0.0) / static_cast<double>(columns);
}

namespace {

struct Grain {
    double d, angle; // disc diameter [m], orientation [rad]
};

// Clumps: disc diameter uniform in [d_min, d_max], orientation uniform, until the
// solid area reaches fill_factor × W T / (1 + e_target) (docs/dem.md "Packing").
std::vector<Grain> draw_grains(const PackingParams& p, std::mt19937_64& rng) {
    const double solid_needed = p.fill_factor * p.width * p.thickness / (1.0 + p.target_void_ratio);
    std::vector<Grain> grains;
    double solid = 0.0;
    while (solid < solid_needed) {
        const double d = p.d_min + (p.d_max - p.d_min) * uniform01(rng);
        const double angle = 2.0 * units::pi * uniform01(rng);
        grains.push_back({d, angle});
        solid += 3.0 * units::pi * 0.25 * d * d; // three discs of area π d²/4
    }
    return grains;
}

struct Layout {
    struct Placed {
        double x, y, d, angle; // centre [m], disc diameter [m], orientation [rad]
    };
    std::vector<Placed> clumps;
    double fill_height = 0.0; // top of the highest row [m]
};

// Rows of clumps, each in a slot of its circumscribed size plus a gap, above the base;
// they start at rest and fall under gravity.
Layout lay_out_in_rows(const std::vector<Grain>& grains, const PackingParams& p) {
    Layout out;
    std::vector<Layout::Placed>& placed = out.clumps;
    placed.reserve(grains.size());
    const double gap = 0.1 * p.d_min;
    double row_y = gap, cursor = gap, row_h = 0.0;
    std::size_t row_first = 0;
    const auto close_row = [&] {
        for (std::size_t k = row_first; k < placed.size(); ++k)
            placed[k].y = row_y + 0.5 * row_h;
    };
    for (const Grain& g : grains) {
        const double size = 2.0 * clump_circumradius(g.d);
        if (cursor + size > p.width - gap) {
            close_row();
            row_y += row_h + gap;
            cursor = gap;
            row_h = 0.0;
            row_first = placed.size();
        }
        placed.push_back({cursor + 0.5 * size, 0.0, g.d, g.angle});
        cursor += size + gap;
        row_h = std::max(row_h, size);
    }
    close_row();
    out.fill_height = row_y + row_h + gap;
    return out;
}

// The box of fixed boundary discs (seed paper Sect. 2.2, Fig. 3a): the base below
// y = 0 from wall to wall, the side walls outside x = 0 and x = W up to `wall_top`.
std::vector<BodyDef> make_box(const PackingParams& p, double wall_top) {
    const double d = p.boundary_disc_diameter, rb = 0.5 * d, w = p.width;
    std::vector<BodyDef> box =
        make_fixed_line(-rb, -rb, w + rb, -rb, d, p.density, BoundaryRole::Base);
    for (BodyDef& b : make_fixed_line(-rb, rb, -rb, wall_top, d, p.density, BoundaryRole::LeftWall))
        box.push_back(std::move(b));
    for (BodyDef& b :
         make_fixed_line(w + rb, rb, w + rb, wall_top, d, p.density, BoundaryRole::RightWall))
        box.push_back(std::move(b));
    return box;
}

std::size_t count_clumps(const World& w) {
    std::size_t clumps = 0;
    for (std::uint32_t b = 0; b < w.body_count(); ++b)
        clumps += w.body_motion(b) == Motion::Free;
    return clumps;
}

// Trim to T: clumps whose centre is above T go, and the side walls above T + d_max.
void trim_to_thickness(World& w, const PackingParams& p) {
    std::vector<bool> remove(w.body_count(), false);
    for (std::uint32_t b = 0; b < w.body_count(); ++b) {
        const BodyState s = w.body_state(b);
        if (w.body_motion(b) == Motion::Free)
            remove[b] = s.y > p.thickness;
        else
            remove[b] = s.y > p.thickness + p.d_max;
    }
    w.remove_bodies(remove);
}

Packing generate_once(const PackingParams& p, double deposition_mu,
                      const ProgressCallback& progress) {
    const auto wall_start = std::chrono::steady_clock::now();
    std::mt19937_64 rng(p.seed);
    const Layout layout = lay_out_in_rows(draw_grains(p, rng), p);

    WorldSettings ws;
    ws.time_step = p.time_step;
    ws.material = p.material;
    ws.material.friction_coefficient = deposition_mu;
    World w(ws);
    for (const BodyDef& b : make_box(p, std::max(layout.fill_height, p.thickness) + p.d_max))
        w.add_body(b);
    for (const Layout::Placed& c : layout.clumps)
        w.add_body(make_clump(c.x, c.y, c.d, c.angle, p.density));

    PackingReport rep;
    // Deposition: at least the free-fall time of the top row to the base.
    const double t_fall = std::sqrt(2.0 * layout.fill_height / units::standard_gravity);
    auto [t_dep, dep_rest] = run_to_rest(w, p.deposition_rest_speed, "deposit", t_fall,
                                         p.max_deposition_time, progress, layout.clumps.size());
    rep.deposition_time = t_dep;
    rep.deposition_at_rest = dep_rest;
    trim_to_thickness(w, p);

    // Settle with the production friction.
    w.set_friction_coefficient(p.material.friction_coefficient);
    auto [t_set, set_rest] =
        run_to_rest(w, p.rest_speed, "settle", 0.02, p.max_settle_time, progress, count_clumps(w));
    rep.settle_time = t_set;
    rep.settled_at_rest = set_rest;
    rep.max_speed = max_clump_speed(w);
    rep.max_overlap_ratio = w.stats().max_overlap_ratio;

    Packing out;
    out.params = p;
    out = extract_packing(w, out);
    measure_packing(make_world(out, ws), p, rep);
    if (!(rep.interior.dry_density > 0.0))
        throw ComputationError(
            "packing: no grains in the interior window (" + num(rep.interior.x1 - rep.interior.x0) +
            " m x " + num(rep.interior.y1 - rep.interior.y0) +
            " m): not a physical result; the grains fell through the base or did not deposit; " +
            likely_causes(w));
    require_settled(rep, p);
    rep.runtime_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    rep.deposition_friction_used = deposition_mu;
    rep.target_reached =
        std::abs(rep.interior.void_ratio - p.target_void_ratio) <= p.void_ratio_tolerance;
    out.report = rep;
    return out;
}

} // namespace

Packing generate_packing(const PackingParams& p, const ProgressCallback& progress) {
    validate(p);
    Packing best = generate_once(p, p.deposition_friction_coefficient, progress);
    if (!p.calibrate_deposition_friction || best.report.target_reached)
        return best;
    // e_interior grows with the deposition friction (docs/dem.md calibration table):
    // a secant on μ, kept within [0, production μ]; the closest packing is kept.
    const double mu_max = p.material.friction_coefficient, step = 0.05;
    const double target = p.target_void_ratio;
    double mu0 = p.deposition_friction_coefficient, e0 = best.report.interior.void_ratio;
    double mu1 = std::clamp(e0 > target ? mu0 - step : mu0 + step, 0.0, mu_max);
    double runtime = best.report.runtime_s;
    int runs = 1;
    while (runs < p.max_calibration_runs && mu1 != mu0) {
        Packing next = generate_once(p, mu1, progress);
        ++runs;
        runtime += next.report.runtime_s;
        const double e1 = next.report.interior.void_ratio;
        if (std::abs(e1 - target) < std::abs(best.report.interior.void_ratio - target))
            best = std::move(next);
        if (best.report.target_reached)
            break;
        if ((mu1 == 0.0 && e1 > target) || (mu1 == mu_max && e1 < target))
            break; // out of reach
        const double mu2 = e1 != e0 ? mu1 + (target - e1) * (mu1 - mu0) / (e1 - e0)
                                    : mu1 + (e1 > target ? -step : step);
        mu0 = mu1, e0 = e1;
        mu1 = std::clamp(mu2, 0.0, mu_max);
    }
    best.report.runtime_s = runtime;
    best.report.calibration_runs = runs;
    return best;
}

World make_world(const Packing& packing, const WorldSettings& settings) {
    World w(settings);
    for (const BodyDef& b : packing.bodies)
        w.add_body(b);
    for (const PackedContact& c : packing.contacts)
        w.set_contact_history(c.disc_i, c.disc_j, c.nx, c.ny, c.shear_spring_force);
    return w;
}

ContactMass lightest_clump(const PackingParams& p) {
    return contact_mass(make_clump(0.0, 0.0, p.d_min, 0.0, p.density));
}

Packing extract_packing(const World& w, const Packing& like) {
    // Order: fixed bodies first (as they are), then clumps in horizontal bands of
    // 2 d_max sorted by x, so that neighbours are near in memory (cache locality).
    const double band = 2.0 * like.params.d_max;
    std::vector<std::uint32_t> order(w.body_count());
    std::iota(order.begin(), order.end(), 0u);
    const auto key = [&](std::uint32_t b) {
        const BodyState s = w.body_state(b);
        const bool free = w.body_motion(b) == Motion::Free;
        return std::tuple(free ? 1 : 0, free ? std::floor(s.y / band) : 0.0, free ? s.x : 0.0, b);
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
    Packing out;
    out.params = like.params;
    out.report = like.report;
    std::vector<std::uint32_t> new_disc(w.disc_count());
    std::uint32_t next = 0;
    for (std::uint32_t b : order) {
        const std::uint32_t d0 = w.body_first_disc(b);
        for (std::uint32_t d = d0; d < d0 + w.body_disc_count(b); ++d)
            new_disc[d] = next++;
        out.bodies.push_back(w.body_def(b, like.params.density));
    }
    w.for_each_contact([&](const ContactView& c) {
        PackedContact pc;
        pc.disc_i = new_disc[c.disc_i];
        pc.disc_j = new_disc[c.disc_j];
        pc.nx = c.nx, pc.ny = c.ny;
        pc.shear_spring_force = w.shear_history(c.disc_i, c.disc_j);
        if (pc.disc_i > pc.disc_j) { // the normal points from the lower index
            std::swap(pc.disc_i, pc.disc_j);
            pc.nx = -pc.nx, pc.ny = -pc.ny;
        }
        out.contacts.push_back(pc);
    });
    std::sort(out.contacts.begin(), out.contacts.end(),
              [](const PackedContact& a, const PackedContact& b) {
                  return std::tie(a.disc_i, a.disc_j) < std::tie(b.disc_i, b.disc_j);
              });
    return out;
}

} // namespace rockshed::dem
