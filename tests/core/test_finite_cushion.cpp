#include "rockshed/core/finite_cushion.hpp"

#include "model_fixtures.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace rockshed;
using doctest::Approx;

namespace {

core::ImpactSummary first_wave(const core::ImpactModel& m) {
    return core::simulate_impact(m, test::adaptive()).summary;
}

core::FiniteCushionResult run(const core::ImpactModel& m, core::FiniteCushionConstants k,
                              double steps_per_travel = 20.0, bool waveform = false,
                              bool peak_only = false) {
    core::FiniteCushionDefinition d;
    d.model = m;
    d.constants = k;
    d.settings.steps_per_travel = steps_per_travel;
    d.settings.keep_waveform = waveform;
    d.settings.peak_only = peak_only;
    return core::simulate_finite_cushion(d, first_wave(m));
}

core::FiniteCushionConstants calibrated2d() {
    return core::calibrated_finite_cushion_constants(core::Dimension::Plane2D);
}

core::ImpactModel cap_scene(double T) {
    core::ImpactModel m = test::paper_scene(core::BlockProfile::capped_cylinder(1.0, 0.8, 0.175));
    m.thickness = T;
    return m;
}

/// A flat 3D block like the 3D DEM study's 2 t one (D = 1 m, 19.8 m/s; its cushion's ρ and
/// loading Vσ) on T [m].
/// The 3D constants before the subsonic edge, the slab's reflection excess and the return's
/// floor (main at a74f207): the ones the cushion's flight was read with (docs/model.md,
/// "Heavy slow blocks: the cushion's flight").
core::FiniteCushionConstants pre_merge_3d() {
    core::FiniteCushionConstants k =
        core::calibrated_finite_cushion_constants(core::Dimension::Axisymmetric3D);
    k.travel_speed_ratio = 1.04608, k.dispersion = 0.130846, k.damping_length = 1556.16;
    k.return_spread_angle = std::atan(0.840258), k.flat_return_spread_angle = std::atan(0.488829);
    k.spread_angle = std::atan(1.03816), k.layer_stiffness_ratio = 0.0289236;
    k.subsonic_edge_exponent = 0.0, k.wall_reflection_excess = 0.0, k.return_column_share = 0.0;
    return k;
}

/// The calibrated 3D constants (the term of `constant` on) and the same with that term off
/// (its constant at 0).
std::pair<core::FiniteCushionConstants, core::FiniteCushionConstants>
calibrated3d_and_off(double core::FiniteCushionConstants::*constant) {
    const core::FiniteCushionConstants k =
        core::calibrated_finite_cushion_constants(core::Dimension::Axisymmetric3D);
    core::FiniteCushionConstants off = k;
    off.*constant = 0.0;
    return {k, off};
}

core::ImpactModel dem_flat_3d(double T) {
    core::ImpactModel m = test::paper_scene(core::BlockProfile::flat(1.0, 0.025));
    m.block.dimension = core::Dimension::Axisymmetric3D;
    m.density = 1700.0, m.wave_speed = 73.0, m.mass = 2000.0, m.impact_velocity = 19.8;
    m.thickness = T;
    return m;
}

/// ∫₀^x −ln(1 − u) du = (1 − x) ln(1 − x) + x: the work of the log layer per E_L A' T.
double layer_work(double x) {
    return (1.0 - x) * std::log1p(-x) + x;
}

} // namespace

TEST_SUITE("core/finite_cushion") {
    TEST_CASE("the regime table: four keywords, each found by its kind") {
        std::set<std::string> keys;
        std::size_t i = 0; // in the enum's order (the Monte Carlo's regime counts index it)
        for (const core::CushionRegimeEntry& e : core::cushion_regime_table()) {
            CHECK(static_cast<std::size_t>(e.kind) == i++);
            keys.insert(std::string(e.keyword));
            CHECK(core::cushion_regime_entry(e.kind).keyword == e.keyword);
            CHECK(!e.meaning.empty());
        }
        CHECK(keys ==
              std::set<std::string>{"first_wave", "reflected", "quasi_static", "reaches_slab"});
    }

    TEST_CASE("T → ∞: the paper's first wave (the layer and the returning wave vanish as 1/T)") {
        core::ImpactModel m = cap_scene(1.0);
        const double reference = first_wave(m).peak_force;
        core::FiniteCushionConstants k = calibrated2d();
        k.bearing_factor = 0.0;   // the bearing does not vanish with T (the next test)
        k.front_rise_ratio = 0.0; // nor the front's depth (its own limit below)
        double last = 1.0;
        for (const double T : {1e1, 1e2, 1e3}) {
            m.thickness = T;
            const core::FiniteCushionResult r = run(m, k, 80.0);
            const double dev = std::abs(r.peak_block_force / reference - 1.0);
            CAPTURE(T);
            CHECK(dev < last);
            last = dev;
            CHECK(r.regime == core::CushionRegime::FirstWave);
        }
        CHECK(last < 2e-4);
    }

    TEST_CASE("bearing_pressure: Vesić's N_q, N_γ, De Beer's shape and Hansen's depth factors") {
        // Textbook values of the factors (Vesić 1973; e.g. Das, Principles of Foundation
        // Engineering, the table of N_q and N_γ): φ = 30°: N_q = 18.40, N_γ = 22.40;
        // φ = 35°: N_q = 33.30, N_γ = 48.03.
        const double g = 2000.0 * 9.81, B = 1.2, d30 = units::deg_to_rad(30.0);
        const core::Dimension strip = core::Dimension::Plane2D;
        const core::Dimension circle = core::Dimension::Axisymmetric3D;
        CHECK(core::bearing_pressure(B, 0.0, g, d30, strip) ==
              Approx(0.5 * g * B * 22.40).epsilon(5e-4));
        CHECK(core::bearing_pressure(B, 0.0, g, units::deg_to_rad(35.0), strip) ==
              Approx(0.5 * g * B * 48.03).epsilon(5e-4));
        // the depth term alone: q(S) − q(0) = γ S N_q s_q d_q
        const double t30 = std::tan(d30), dq_coef = 2.0 * t30 * std::pow(1.0 - std::sin(d30), 2);
        const double S = 0.5 * B; // S/B = 0.5: d_q = 1 + coef 0.5
        CHECK(core::bearing_pressure(B, S, g, d30, strip) -
                  core::bearing_pressure(B, 0.0, g, d30, strip) ==
              Approx(g * S * 18.40 * (1.0 + 0.5 * dq_coef)).epsilon(5e-4));
        // beyond S = B the depth factor goes as atan(S/B) (Hansen 1970)
        CHECK(core::bearing_pressure(B, 2.0 * B, g, d30, strip) -
                  core::bearing_pressure(B, 0.0, g, d30, strip) ==
              Approx(g * 2.0 * B * 18.40 * (1.0 + std::atan(2.0) * dq_coef)).epsilon(5e-4));
        // the circle: s_γ = 0.6, s_q = 1 + tan φ (De Beer 1970)
        CHECK(core::bearing_pressure(B, 0.0, g, d30, circle) ==
              Approx(0.6 * core::bearing_pressure(B, 0.0, g, d30, strip)));
        CHECK(core::bearing_pressure(B, S, g, d30, circle) -
                  core::bearing_pressure(B, 0.0, g, d30, circle) ==
              Approx((1.0 + t30) * (core::bearing_pressure(B, S, g, d30, strip) -
                                    core::bearing_pressure(B, 0.0, g, d30, strip))));
        // φ = 0: N_q = 1, N_γ = 0, no depth factor: the overburden γ S alone
        CHECK(core::bearing_pressure(B, S, g, 0.0, strip) == Approx(g * S));
        CHECK(core::bearing_pressure(0.0, S, g, d30, strip) == 0.0); // no footprint
    }

    TEST_CASE("the bearing: a block pressed slowly settles where the capacity holds its weight") {
        // A flat 2D block, 1 m wide, on a deep cushion (T = 1000 m: no layer, no return),
        // heavier than the capacity at the surface: rigid-plastic, it stops where its
        // momentum is spent, at least as deep as S* where q_b(B, S*) B = M g (the
        // capacity mobilized at once, ε_m = 0), the deeper the faster it came; at rest R_b
        // is then M g, within the capacity there.
        core::FiniteCushionConstants k = calibrated2d();
        k.bearing_factor = 1.0;
        k.bearing_mobilization = 0.0;
        k.front_rise_ratio = 0.0; // the whole face pushes at contact (Z v0 + q_b B below)
        k.friction_angle = units::deg_to_rad(30.0);
        k.layer_stiffness_ratio = 0.0;
        core::ImpactModel m = test::paper_scene(core::BlockProfile::flat(1.0));
        m.thickness = 1000.0;
        m.impact_velocity = 5.0; // above the paper's terminal speed M g / Z (its first wave ends)
        const double gamma = m.density * m.g;
        const double q0 =
            core::bearing_pressure(1.0, 0.0, gamma, k.friction_angle, m.block.dimension);
        m.mass = 1.5 * q0 / m.g;   // the weight 1.5 times the surface capacity
        double lo = 0.0, hi = 1.0; // the depth where the capacity equals the weight
        for (int i = 0; i < 100; ++i)
            (core::bearing_pressure(1.0, 0.5 * (lo + hi), gamma, k.friction_angle,
                                    m.block.dimension) < m.mass * m.g
                 ? lo
                 : hi) = 0.5 * (lo + hi);
        const double S_star = 0.5 * (lo + hi);
        double S_prev = 1e300;
        for (const double v0 : {5.0, 3.0, 2.0}) { // above the paper's terminal M g / Z, 1.7 m/s
            m.impact_velocity = v0;
            const core::FiniteCushionResult r = run(m, k, 20.0, true);
            CAPTURE(S_star);
            CAPTURE(v0);
            CHECK(r.penetration >= S_star * (1.0 - 1e-3));
            CHECK(r.penetration < S_prev);
            S_prev = r.penetration;
            CHECK(r.waveform.back().bearing_resistance == Approx(m.mass * m.g).epsilon(0.01));
            CHECK(r.waveform.back().bearing_resistance <=
                  core::bearing_pressure(1.0, r.penetration, gamma, k.friction_angle,
                                         m.block.dimension));
            CHECK(std::abs(r.waveform.back().velocity) < 1e-3);
        }
        // a block lighter than the surface capacity, arriving slowly: R_b is the capacity at
        // contact while it moves down (the peak, at contact: Z v0 + q_b B), then its weight
        // at rest
        m.mass = 0.5 * q0 / m.g;
        m.impact_velocity = 1.0;
        const core::FiniteCushionResult light = run(m, k, 20.0, true);
        const double Z = m.density * m.wave_speed * 1.0;
        CHECK(light.peak_block_force == Approx(q0 + Z * m.impact_velocity).epsilon(1e-9));
        CHECK(light.time_to_peak_block_force == 0.0);
        CHECK(light.waveform.back().bearing_resistance == Approx(m.mass * m.g).epsilon(0.01));
        CHECK(std::abs(light.waveform.back().velocity) < 1e-3);
    }

    TEST_CASE("the bearing: a small share of a fast light block's peak, more of a slow one") {
        // The calibrated constants with the bearing and without: the paper's type 2 block
        // (2D, 2 t/m at 28 m/s on 0.9 m) gains under 5 % of its peak F_f; the slow heavy
        // cap of the 2D study (4 t/m at 5 m/s on 1.5 m) gains more, over 5 %; and R_b at
        // the peak is no more than the capacity at the deepest S.
        const core::FiniteCushionConstants with = calibrated2d();
        core::FiniteCushionConstants without = with;
        without.bearing_factor = 0.0;
        REQUIRE(with.bearing_factor > 0.0);
        const core::ImpactModel fast = cap_scene(0.9);
        const double gain_fast =
            run(fast, with).peak_block_force / run(fast, without).peak_block_force - 1.0;
        core::ImpactModel slow = cap_scene(1.5);
        slow.mass = 4000.0, slow.impact_velocity = 5.0;
        const core::FiniteCushionResult rs = run(slow, with);
        const double gain_slow = rs.peak_block_force / run(slow, without).peak_block_force - 1.0;
        CAPTURE(gain_fast);
        CAPTURE(gain_slow);
        CHECK(gain_fast > 0.0);
        CHECK(gain_fast < 0.05);
        CHECK(gain_slow > 0.05);
        CHECK(gain_slow > 2.0 * gain_fast);
        CHECK(rs.bearing_at_peak > 0.0);
        CHECK(rs.bearing_at_peak <=
              with.bearing_factor *
                  core::bearing_pressure(1.0, rs.penetration, slow.density * slow.g,
                                         with.friction_angle, slow.block.dimension) *
                  (1.0 + 1e-12));
    }

    TEST_CASE("the flat face's returning spread β_f: weighted by the flat share of the footprint") {
        // A cap has no flat face (b_0 = 0): β_f changes nothing. A flat block's footprint is
        // its face: a narrower β_f brings more of the returning wave back onto it, raising
        // F_f where the return arrives while the block still pushes (a heavy, slow block).
        for (const core::Dimension dim :
             {core::Dimension::Plane2D, core::Dimension::Axisymmetric3D}) {
            core::FiniteCushionConstants narrow = calibrated2d(), wide = calibrated2d();
            narrow.flat_return_spread_angle = std::atan(0.2);
            wide.flat_return_spread_angle = std::atan(1.0);
            core::ImpactModel cap = cap_scene(0.7);
            cap.block.dimension = dim;
            CHECK(run(cap, narrow).peak_block_force == run(cap, wide).peak_block_force);
            core::ImpactModel flat = test::paper_scene(core::BlockProfile::flat(1.0, 0.025));
            flat.block.dimension = dim;
            flat.mass = 8000.0, flat.impact_velocity = 10.0, flat.thickness = 0.7;
            CAPTURE(static_cast<int>(dim));
            CHECK(run(flat, narrow).peak_block_force > 1.02 * run(flat, wide).peak_block_force);
        }
    }

    TEST_CASE("footprint_path_spread: the closed forms, their small-footprint limits, none") {
        const core::Dimension strip = core::Dimension::Plane2D;
        const core::Dimension disc = core::Dimension::Axisymmetric3D;
        // a = b/h = 1. 3D: u = (r/h)² uniform on [0, 1], E √(1+u) = (2/3)(2^{3/2} − 1),
        // E (1+u) = 3/2. 2D: x uniform on [0, 1], E √(1+x²) = (√2 + asinh 1)/2, E (1+x²) = 4/3.
        const double m3 = 2.0 / 3.0 * (std::pow(2.0, 1.5) - 1.0);
        CHECK(core::footprint_path_spread(0.7, 0.7, disc) ==
              Approx(std::sqrt(1.5 - m3 * m3)).epsilon(1e-12));
        const double m2 = 0.5 * (std::sqrt(2.0) + std::asinh(1.0));
        CHECK(core::footprint_path_spread(0.7, 0.7, strip) ==
              Approx(std::sqrt(4.0 / 3.0 - m2 * m2)).epsilon(1e-12));
        // Small footprints: √(h² + r²)/h − 1 ≈ (r/h)²/2, whose sd over the disc is a²/√48 and
        // over the strip a²/√45 (relative error O(a²)); continuous across the strip's switch
        // from the closed form to the series at a = 0.1.
        for (const double a : {1e-4, 1e-3, 1e-2}) {
            CHECK(core::footprint_path_spread(a, 1.0, disc) ==
                  Approx(a * a / std::sqrt(48.0)).epsilon(a));
            CHECK(core::footprint_path_spread(a, 1.0, strip) ==
                  Approx(a * a / std::sqrt(45.0)).epsilon(a));
        }
        CHECK(core::footprint_path_spread(0.1 * (1.0 - 1e-9), 1.0, strip) ==
              Approx(core::footprint_path_spread(0.1, 1.0, strip)).epsilon(1e-7));
        // It grows with b/h; no footprint, no spread; no column left, no finite spread.
        CHECK(core::footprint_path_spread(0.75, 0.6, disc) >
              core::footprint_path_spread(0.5, 0.6, disc));
        CHECK(core::footprint_path_spread(0.0, 0.9, disc) == 0.0);
        CHECK_FALSE(std::isfinite(core::footprint_path_spread(0.5, 0.0, strip)));
    }

    TEST_CASE("footprint_dispersion: κ itself when off, κ and the spread in quadrature, ≤ 1/2") {
        const core::Dimension disc = core::Dimension::Axisymmetric3D;
        CHECK(core::footprint_dispersion(0.131, 0.0, 0.75, 0.8, 0.9, disc) == 0.131);
        const double g = core::footprint_path_spread(0.75, 0.8, disc);
        CHECK(core::footprint_dispersion(0.131, 2.0, 0.75, 0.8, 0.9, disc) ==
              Approx(std::sqrt(0.131 * 0.131 + std::pow(2.0 * g * 0.8 / 0.9, 2))).epsilon(1e-14));
        CHECK(core::footprint_dispersion(0.131, 50.0, 0.75, 0.8, 0.9, disc) == 0.5);
        CHECK(core::footprint_dispersion(0.131, 1.0, 0.75, 0.0, 0.9, disc) == 0.5);
    }

    TEST_CASE("the footprint's spread: off changes nothing, a short wide pulse's F_t falls") {
        // A light wide flat block, fast (a short pulse; 3D, D = 1.5 m, 2 t, 25 m/s on 0.9 m):
        // with η > 0 its F_t falls (the kernel is wider for a spike). A narrow heavy slow
        // block on a thick cushion (a long pulse, b/h = 1/3) hardly sees it (within 1 %).
        core::FiniteCushionConstants base =
            core::calibrated_finite_cushion_constants(core::Dimension::Axisymmetric3D);
        base.dispersion = 0.131; // a narrow kernel (the 3D κ before the subsonic edge's refit)
        base.dispersion_thickness_exponent = 0.0; // on every T (κ's growth with T off)
        core::FiniteCushionConstants k = base;
        core::ImpactModel wide = test::paper_scene(core::BlockProfile::flat(1.5, 0.025));
        wide.block.dimension = core::Dimension::Axisymmetric3D;
        wide.density = 1700.0, wide.wave_speed = 65.0, wide.impact_velocity = 25.0;
        core::ImpactModel narrow = wide;
        narrow.block.profile = core::BlockProfile::flat(1.0, 0.025);
        narrow.mass = 10000.0, narrow.impact_velocity = 10.0, narrow.thickness = 1.5;
        k.flight_delay = 0.0; // the cushion's flight off: the narrow block's landing aside
        core::FiniteCushionConstants on = k;
        k.footprint_spread = 0.0;
        on.footprint_spread = 2.0;
        const core::FiniteCushionResult w0 = run(wide, k), w1 = run(wide, on);
        const core::FiniteCushionResult d0 = run(wide, base); // η as calibrated: 0
        CHECK(w0.travel_dispersion == k.dispersion);
        CHECK(w0.peak_transmitted_force == d0.peak_transmitted_force);
        CHECK(w0.peak_block_force == d0.peak_block_force);
        CHECK(w0.steps == d0.steps);
        CHECK(w1.travel_dispersion > 1.2 * k.dispersion);
        CHECK(w1.peak_transmitted_force < 0.95 * w0.peak_transmitted_force);
        const core::FiniteCushionResult n0 = run(narrow, k), n1 = run(narrow, on);
        CHECK(n1.peak_transmitted_force == Approx(n0.peak_transmitted_force).epsilon(0.01));
        CHECK(n1.peak_block_force == Approx(n0.peak_block_force).epsilon(0.01));
    }

    TEST_CASE("the subsonic edge's share: 1 at n = 0 and for an edge at Vσ or faster, M^n below") {
        CHECK(core::subsonic_edge_factor(0.2, 0.0) == 1.0);
        CHECK(core::subsonic_edge_factor(0.0, 0.0) == 1.0);
        CHECK(core::subsonic_edge_factor(1.0, 0.25) == 1.0);
        CHECK(core::subsonic_edge_factor(7.5, 3.0) == 1.0);
        CHECK(core::subsonic_edge_factor(0.0, 0.25) == 0.0);
        CHECK(core::subsonic_edge_factor(-1.0, 0.25) == 0.0);
        CHECK(core::subsonic_edge_factor(0.0625, 0.25) == Approx(0.5).epsilon(1e-15));
        CHECK(core::subsonic_edge_factor(0.25, 0.5) == Approx(0.5).epsilon(1e-15));
        // continuous at the sonic edge, and falling as the edge slows
        CHECK(core::subsonic_edge_factor(1.0 - 1e-12, 0.25) == Approx(1.0).epsilon(1e-12));
        CHECK(core::subsonic_edge_factor(0.2, 0.25) < core::subsonic_edge_factor(0.4, 0.25));
    }

    TEST_CASE(
        "the subsonic edge's share: a flat face is unchanged, a cone pushes with f ρ Vσ v A'") {
        // 3D, deep (the return never arrives), no layer, bearing, front or gravity.
        core::FiniteCushionConstants k;
        k.layer_stiffness_ratio = 0.0, k.bearing_factor = 0.0, k.damping_length = 1e5;
        core::FiniteCushionConstants on = k;
        on.subsonic_edge_exponent = 2.0;
        // A flat face without a rounded edge is wetted at once: not one element is reduced.
        core::ImpactModel flat = test::paper_scene(core::BlockProfile::flat(1.0), false);
        flat.block.dimension = core::Dimension::Axisymmetric3D;
        flat.thickness = 0.9;
        const core::FiniteCushionResult f0 = run(flat, k), f1 = run(flat, on);
        CHECK(f1.peak_block_force == f0.peak_block_force);
        CHECK(f1.peak_transmitted_force == f0.peak_transmitted_force);
        CHECK(f1.penetration == f0.penetration);
        CHECK(f1.steps == f0.steps);
        // A heavy cone (v ≈ v0 throughout its growth): the edge spreads at b' = tan(α/2), every
        // element at M_e = v tan(α/2)/Vσ, so F_f = M_e^n ρ Vσ v A'(S) exactly.
        const double apex = 2.0 * std::atan(1.5); // tan(α/2) = 1.5: M_e = 28 · 1.5/98.3 = 0.43
        core::ImpactModel cone = test::paper_scene(core::BlockProfile::cone(1.0, apex), false);
        cone.block.dimension = core::Dimension::Axisymmetric3D;
        cone.mass = 1e9, cone.thickness = 5.0; // the return after 0.1 s, the cone wet by 12 ms
        on.subsonic_edge_exponent = 0.25;
        const core::FiniteCushionResult c1 = run(cone, on, 2000.0, true);
        const double height = 0.5 / 1.5;
        int checked = 0;
        for (const core::FiniteCushionSample& s : c1.waveform) {
            if (!(s.penetration > 0.05 * height && s.penetration < 0.95 * height))
                continue;
            const double b = 1.5 * s.penetration, area = units::pi * b * b;
            const double f = std::pow(s.velocity * 1.5 / 98.3, 0.25);
            CAPTURE(s.penetration);
            CHECK(s.block_force == Approx(f * 2145.0 * 98.3 * s.velocity * area).epsilon(1e-6));
            ++checked;
        }
        CHECK(checked > 10);
        // A cone flat enough that its edge outruns the wave (M_e > 1): the paper's contact.
        const double blunt = 2.0 * std::atan(5.0); // M_e = 28 · 5/98.3 = 1.42
        cone.block.profile = core::BlockProfile::cone(1.0, blunt);
        const core::FiniteCushionResult b0 = run(cone, k, 2000.0), b1 = run(cone, on, 2000.0);
        CHECK(b1.peak_block_force == Approx(b0.peak_block_force).epsilon(1e-12));
    }

    TEST_CASE("one edge share a step: none without the edge, O(dt²) on the 3D caps") {
        const core::FiniteCushionConstants k3 =
            core::calibrated_finite_cushion_constants(core::Dimension::Axisymmetric3D);
        REQUIRE(k3.subsonic_edge_exponent > 0.0);
        const auto with = [](const core::ImpactModel& m, const core::FiniteCushionConstants& k,
                             double N, bool per_step) {
            core::FiniteCushionDefinition d;
            d.model = m, d.constants = k;
            d.settings.steps_per_travel = N;
            d.settings.edge_share_per_step = per_step;
            return core::simulate_finite_cushion(d, first_wave(m));
        };
        const auto same = [](const core::FiniteCushionResult& a,
                             const core::FiniteCushionResult& b) {
            CHECK(a.peak_block_force == b.peak_block_force);
            CHECK(a.peak_transmitted_force == b.peak_transmitted_force);
            CHECK(a.penetration == b.penetration);
            CHECK(a.steps == b.steps);
        };
        // Off in 2D (n = 0) and on a flat face without a rounded edge: nothing is kept.
        core::ImpactModel flat = test::paper_scene(core::BlockProfile::flat(1.0));
        flat.block.dimension = core::Dimension::Axisymmetric3D;
        flat.thickness = 0.9;
        same(with(flat, k3, 20.0, true), with(flat, k3, 20.0, false));
        same(with(cap_scene(0.9), calibrated2d(), 20.0, true),
             with(cap_scene(0.9), calibrated2d(), 20.0, false));
        // The 3D caps (the study's 2 t and 8 t, slow to fast): against the step's own share the
        // change is second order in the step (N doubled: a quarter, within a margin for the
        // step's other terms), and far below the step error itself at the Monte Carlo's N.
        for (const double M : {2000.0, 8000.0})
            for (const double v0 : {6.3, 19.8})
                for (const double T : {0.9, 1.5}) {
                    core::ImpactModel m = cap_scene(T);
                    m.block.dimension = core::Dimension::Axisymmetric3D;
                    m.mass = M, m.impact_velocity = v0;
                    const core::FiniteCushionResult ref = with(m, k3, 640.0, false);
                    double previous = 0.0;
                    for (const double N : {15.0, 30.0, 60.0}) {
                        const core::FiniteCushionResult a = with(m, k3, N, true),
                                                        b = with(m, k3, N, false);
                        const auto rel = [](double x, double y) { return std::abs(x / y - 1.0); };
                        const double change =
                            std::max({rel(a.peak_block_force, b.peak_block_force),
                                      rel(a.peak_transmitted_force, b.peak_transmitted_force),
                                      rel(a.penetration, b.penetration)});
                        const double step_error =
                            std::max({rel(b.peak_block_force, ref.peak_block_force),
                                      rel(b.peak_transmitted_force, ref.peak_transmitted_force),
                                      rel(b.penetration, ref.penetration)});
                        CAPTURE(M);
                        CAPTURE(v0);
                        CAPTURE(T);
                        CAPTURE(N);
                        CAPTURE(change);
                        CAPTURE(step_error);
                        if (N > 15.0)
                            CHECK(change <= previous / 3.0); // measured 3.5–4.5
                        else // at most 4.4 % of the step error measured (1.7e-4 on 7.6e-3)
                            CHECK(change <= 0.1 * step_error);
                        previous = change;
                    }
                }
    }

    TEST_CASE("the slab's reflection excess: F_t's wave part times 1 + ε_w, F_f as it was") {
        // No static load carried (c_s = c_b = 0): F_t is the wave's alone, every sample scaled.
        core::FiniteCushionConstants k =
            core::calibrated_finite_cushion_constants(core::Dimension::Axisymmetric3D);
        k.layer_stiffness_ratio = 0.0, k.bearing_factor = 0.0, k.wall_reflection_excess = 0.0;
        core::FiniteCushionConstants on = k;
        on.wall_reflection_excess = 0.25;
        core::ImpactModel m = cap_scene(0.9);
        m.block.dimension = core::Dimension::Axisymmetric3D;
        m.density = 1700.0, m.wave_speed = 73.0, m.impact_velocity = 19.8;
        const core::FiniteCushionResult r0 = run(m, k, 20.0, true), r1 = run(m, on, 20.0, true);
        CHECK(r1.peak_block_force == r0.peak_block_force);
        CHECK(r1.penetration == r0.penetration);
        CHECK(r1.peak_transmitted_force == Approx(1.25 * r0.peak_transmitted_force).epsilon(1e-12));
        REQUIRE(r1.waveform.size() == r0.waveform.size());
        for (std::size_t i = 0; i < r0.waveform.size(); i += 97)
            CHECK(r1.waveform[i].transmitted_force ==
                  Approx(1.25 * r0.waveform[i].transmitted_force).epsilon(1e-12).scale(1.0));
    }

    TEST_CASE("cushion_takes_off: n_a round trips past the wave's peak, the block moving down") {
        CHECK_FALSE(core::cushion_takes_off(1.0, 0.1, 0.0, 2.0, 0.4));    // off: no delay
        CHECK_FALSE(core::cushion_takes_off(1.0, -1.0, 0.05, 2.0, 0.4));  // no wave arrived
        CHECK_FALSE(core::cushion_takes_off(0.14, 0.1, 0.05, 2.0, 0.4));  // before the delay
        CHECK(core::cushion_takes_off(0.16, 0.1, 0.05, 2.0, 0.4));        // past it
        CHECK_FALSE(core::cushion_takes_off(0.16, 0.1, 0.05, 0.3, 0.4));  // creeping: slower
        CHECK_FALSE(core::cushion_takes_off(0.16, 0.1, 0.05, 0.0, 0.0));  // the block at rest
        CHECK_FALSE(core::cushion_takes_off(0.16, 0.1, 0.05, -1.0, 0.0)); // or moving up
    }

    TEST_CASE(
        "the cushion's flight: off changes nothing, nor for a block that has turned or creeps") {
        const core::FiniteCushionConstants k =
            core::calibrated_finite_cushion_constants(core::Dimension::Axisymmetric3D);
        core::ImpactModel heavy = test::paper_scene(core::BlockProfile::flat(1.0, 0.025));
        heavy.block.dimension = core::Dimension::Axisymmetric3D;
        heavy.density = 1700.0, heavy.wave_speed = 70.0;
        heavy.mass = 10000.0, heavy.impact_velocity = 10.0, heavy.thickness = 1.5;
        core::FiniteCushionConstants off = k, no_delay = k, no_length = k;
        off.flight_delay = off.flight_round_trips = 0.0;
        no_delay.flight_delay = 0.0;
        no_length.flight_round_trips = 0.0;
        const core::FiniteCushionResult a = run(heavy, off), b = run(heavy, no_delay),
                                        c = run(heavy, no_length);
        for (const core::FiniteCushionResult* r : {&b, &c}) { // either zero: off, bit for bit
            CHECK(r->peak_block_force == a.peak_block_force);
            CHECK(r->peak_transmitted_force == a.peak_transmitted_force);
            CHECK(r->penetration == a.penetration);
            CHECK(r->steps == a.steps);
        }
        // A 2 t block from 20 m on 0.9 m has turned (v < 0) two round trips past the peak of
        // its wave on the slab: the flight never starts, the results are the flight-off ones.
        core::ImpactModel light = heavy;
        light.mass = 2000.0, light.impact_velocity = 19.8, light.thickness = 0.9;
        // And a slow light block still creeping then (the standard 2 t weight from 2 m on 0.9 m,
        // v 0.02 v0 at the decision): below ν v0, it does not fly either.
        core::ImpactModel creep = light;
        creep.block.profile = core::BlockProfile::capped_cylinder(1.0, 0.8, 0.175);
        creep.density = 1600.0, creep.wave_speed = 154.0, creep.impact_velocity = 6.264;
        const core::FiniteCushionResult c0 = run(creep, off), c1 = run(creep, k);
        CHECK(c1.penetration == c0.penetration);
        CHECK(c1.steps == c0.steps);
        const core::FiniteCushionResult l0 = run(light, off), l1 = run(light, k);
        CHECK(l1.peak_block_force == l0.peak_block_force);
        CHECK(l1.peak_transmitted_force == l0.peak_transmitted_force);
        CHECK(l1.penetration == l0.penetration);
        CHECK(l1.steps == l0.steps);
    }

    TEST_CASE("the cushion's flight: the heavy slow block falls free for n_f round trips") {
        // The 3D DEM's 10 t flat block at 10 m/s on 1.5 m (docs/model.md): with the flight it
        // sinks deeper, falling at g with no force for n_f 2τ(0); on landing the layer's
        // reaction starts anew (R_s from 0) and the bearing mobilizes again.
        // The flight is off in the calibrated constants (with the return's floor ψ the study's
        // 10 t blocks turn before the take-off, docs/model.md): here on, at the values read
        // from the DEM's waveforms, with the 3D constants they were read with.
        CHECK(core::calibrated_finite_cushion_constants(core::Dimension::Axisymmetric3D)
                  .flight_delay == 0.0);
        core::FiniteCushionConstants k = pre_merge_3d();
        k.flight_delay = 2.0, k.flight_round_trips = 4.0;
        core::FiniteCushionConstants off = k;
        off.flight_delay = 0.0;
        core::ImpactModel m = test::paper_scene(core::BlockProfile::flat(1.0, 0.025));
        m.block.dimension = core::Dimension::Axisymmetric3D;
        m.density = 1700.0, m.wave_speed = 70.0;
        m.mass = 10000.0, m.impact_velocity = 10.0, m.thickness = 1.5;
        const core::FiniteCushionResult r0 = run(m, off), r = run(m, k, 20.0, true);
        CHECK(r.penetration > 1.3 * r0.penetration);
        // The free fall: the samples with no force while the block moves down after contact
        const std::vector<core::FiniteCushionSample>& w = r.waveform;
        std::size_t first = 0, last = 0;
        for (std::size_t i = 1; i < w.size(); ++i)
            if (w[i].block_force == 0.0 && w[i].velocity > 0.0) {
                first = first ? first : i;
                last = i;
            }
        REQUIRE(first > 0);
        const double g = m.gravity_acceleration();
        for (std::size_t i = first; i < last; ++i) { // dv = g dt, the block alone (exact)
            CHECK(w[i].block_force == 0.0);
            CHECK(w[i + 1].velocity - w[i].velocity ==
                  Approx(g * (w[i + 1].time - w[i].time)).epsilon(1e-9));
        }
        const double flight = k.flight_round_trips * 2.0 * r.travel_time;
        const double dt = w[first].time - w[first - 1].time;
        CHECK(w[last].time - w[first].time == Approx(flight).epsilon(3.0 * dt / flight));
        CHECK(w[first - 1].layer_reaction > 50e3); // the layer held the block before
        CHECK(w[last + 1].layer_reaction < 0.1 * w[first - 1].layer_reaction); // anew after
        CHECK(w[first].time > r.time_to_peak_transmitted); // past the wave's peak on the slab
        // Without the waveform and peak only: the same results (the run waits for the landing)
        const core::FiniteCushionResult a = run(m, k), p = run(m, k, 20.0, false, true);
        CHECK(a.penetration == r.penetration);
        CHECK(a.peak_block_force == r.peak_block_force);
        CHECK(p.penetration == r.penetration);
        CHECK(p.peak_transmitted_force == r.peak_transmitted_force);
    }

    TEST_CASE("travel_column: T − χ S, the geometric column T − S at χ = 1, never below 0") {
        CHECK(core::travel_column(0.9, 0.25, 1.0) == 0.9 - 0.25);
        CHECK(core::travel_column(0.9, 0.25, 0.3) == Approx(0.9 - 0.075).epsilon(1e-15));
        CHECK(core::travel_column(0.9, 0.0, 0.3) == 0.9);
        CHECK(core::travel_column(0.9, 1.2, 1.0) == 0.0);
    }

    TEST_CASE("the path's shortening χ: F_t starts when T − χ S is crossed, the return later") {
        // A flat 3D block like the DEM's (2 t, D = 1 m, 19.8 m/s on 0.9 m), with the
        // calibrated return's floor ψ (without it no second wave here). The defaults are off (χ =
        // 1, ψ = 0). The kernels' pure delay is τ(S) − 2 κ τ(0), τ(S) = (T − χ S)/(k_c Vσ): F_t is
        // exactly 0 until t = τ(S(t)) − 2 κ τ(0), so its first non-zero sample lies within two
        // steps of that time on the run's own S(t); and the second wave comes later with χ = 0.3
        // than at 1.
        CHECK(core::FiniteCushionConstants{}.path_shortening == 1.0);
        CHECK(core::FiniteCushionConstants{}.return_column_share == 0.0);
        core::FiniteCushionConstants k =
            core::calibrated_finite_cushion_constants(core::Dimension::Axisymmetric3D);
        k.path_shortening = 1.0;
        const core::ImpactModel m = dem_flat_3d(0.9);
        const core::FiniteCushionResult r0 = run(m, k, 20.0, true);
        const double speed = k.travel_speed_ratio * m.wave_speed, tau0 = m.thickness / speed;
        for (const double chi : {1.0, 0.3}) {
            core::FiniteCushionConstants kc = k;
            kc.path_shortening = chi;
            const core::FiniteCushionResult r = run(m, kc, 20.0, true);
            const auto first =
                std::find_if(r.waveform.begin(), r.waveform.end(),
                             [](const auto& s) { return s.transmitted_force > 0.0; });
            REQUIRE(first != r.waveform.end());
            REQUIRE(first != r.waveform.begin());
            const double dt = first->time - (first - 1)->time;
            const double expected =
                core::travel_column(m.thickness, first->penetration, chi) / speed -
                2.0 * k.dispersion * tau0;
            CAPTURE(chi);
            CHECK(std::abs(first->time - expected) <= 2.0 * dt);
        }
        core::FiniteCushionConstants late = k;
        late.path_shortening = 0.3;
        const core::FiniteCushionResult r3 = run(m, late, 20.0, true);
        REQUIRE(r0.second_wave_found);
        REQUIRE(r3.second_wave_found);
        // the return's path is longer by 2 (1 − χ) S: at S ≈ 0.2 m, some 3 ms
        CHECK(r3.second_wave_time > r0.second_wave_time + 1e-3);
    }

    TEST_CASE("returning_share_with_column: the spread share with the unspread one as a floor") {
        CHECK(core::returning_share_with_column(0.23, 0.0) == 0.23);
        CHECK(core::returning_share_with_column(0.0, 0.0) == 0.0);
        CHECK(core::returning_share_with_column(0.05, 0.386) == 0.386);
        CHECK(core::returning_share_with_column(0.5, 0.386) == 0.5);
        CHECK(core::returning_share_with_column(0.05, 1.0) == 1.0); // the 1D column
    }

    TEST_CASE("the return's floor ψ: a cap unchanged, a flat block's second wave on 1.5 m") {
        // ψ acts through the flat face's share f of the footprint: a cap (f = 0) is unchanged
        // to the last digit. The flat 2 t block of the 3D study on 1.5 m: its return, spread
        // over 2 (T − S) tan β_f ≈ 1.2 m against a 0.5 m radius, lifts F_f by under 1 % of
        // its peak without ψ (no second wave, the rule asks 10 %); with the calibrated floor
        // the DEM's second wave (at 43.1 ms on the DEM's cushion) is found, after the first
        // round trip 2 (T − χ S)/(k_c Vσ) past the first peak (less the kernels' spread) and
        // before two.
        const core::FiniteCushionConstants k =
            core::calibrated_finite_cushion_constants(core::Dimension::Axisymmetric3D);
        REQUIRE(k.return_column_share > 0.0);
        core::FiniteCushionConstants off = k;
        off.return_column_share = 0.0;
        off.cap_return_column_share = 0.0; // ψ's own floor (the cap's, ψ_c, tested below)
        core::ImpactModel cap = cap_scene(1.5);
        cap.block.dimension = core::Dimension::Axisymmetric3D;
        core::FiniteCushionConstants psi_only = k;
        psi_only.cap_return_column_share = 0.0;
        const core::FiniteCushionResult c0 = run(cap, off), c1 = run(cap, psi_only);
        CHECK(c1.peak_block_force == c0.peak_block_force);
        CHECK(c1.peak_transmitted_force == c0.peak_transmitted_force);
        CHECK(c1.penetration == c0.penetration);
        const core::ImpactModel flat = dem_flat_3d(1.5);
        const core::FiniteCushionResult f0 = run(flat, off, 20.0, true),
                                        f1 = run(flat, k, 20.0, true);
        CHECK_FALSE(f0.second_wave_found);
        REQUIRE(f1.second_wave_found);
        const double speed = k.travel_speed_ratio * flat.wave_speed;
        const double trip =
            2.0 * core::travel_column(1.5, f1.penetration, k.path_shortening) / speed;
        // the earliest return: each way the kernel's pure delay τ(S) − 2 κ τ(0)
        CHECK(f1.second_wave_time >
              f1.time_to_peak_block_force + trip - 4.0 * k.dispersion * 1.5 / speed);
        CHECK(f1.second_wave_time < f1.time_to_peak_block_force + 2.0 * trip);
        CHECK(f1.second_wave_peak_force < f1.peak_block_force);
    }

    TEST_CASE("thickness_dispersion: κ when off, κ (L/T)^p, its time ∝ T^(1 − p), at most 1/2") {
        CHECK(core::thickness_dispersion(0.29, 0.0, 1.5, 1.0) == 0.29);
        CHECK(core::thickness_dispersion(0.29, 0.0, 0.01, 1.0) == 0.29); // off: not even capped
        CHECK(core::thickness_dispersion(0.29, 0.7, 1.0, 1.0) == 0.29);  // T = L: κ itself
        CHECK(core::thickness_dispersion(0.29, 0.5, 1.5, 1.0) ==
              Approx(0.29 / std::sqrt(1.5)).epsilon(1e-15));
        // the spread in time, κ_eff T (τ ∝ T), grows as T^(1 − p): at p = 1/2 as √T
        const double p = 0.5, t1 = 0.6, t2 = 2.4;
        CHECK(core::thickness_dispersion(0.2, p, t2, 1.0) * t2 /
                  (core::thickness_dispersion(0.2, p, t1, 1.0) * t1) ==
              Approx(2.0).epsilon(1e-14));
        CHECK(core::thickness_dispersion(0.29, 0.5, 0.1, 1.0) == 0.5); // the kernel's bound
        CHECK(core::thickness_dispersion(0.29, 0.5, 0.0, 1.0) == 0.5); // no column: the bound
    }

    TEST_CASE("the spread's growth with T: off or T = D changes nothing, thick narrower, F_t up") {
        // p acts through κ_eff = κ (D/T)^p only: p = 0 and a column as thick as the block is
        // wide (T = D, (D/T)^p = 1) give the run without it to the last digit; on a thicker
        // column the kernel is narrower (a sharper pulse on the slab: F_t higher, F_f of the
        // first contact the same), on a thinner one wider.
        const auto [k, off] =
            calibrated3d_and_off(&core::FiniteCushionConstants::dispersion_thickness_exponent);
        REQUIRE(k.dispersion_thickness_exponent > 0.0);
        const core::FiniteCushionResult e0 = run(dem_flat_3d(1.0), off),
                                        e1 = run(dem_flat_3d(1.0), k);
        CHECK(e1.travel_dispersion == off.dispersion);
        CHECK(e1.peak_transmitted_force == e0.peak_transmitted_force);
        CHECK(e1.peak_block_force == e0.peak_block_force);
        CHECK(e1.steps == e0.steps);
        const core::FiniteCushionResult t0 = run(dem_flat_3d(1.5), off),
                                        t1 = run(dem_flat_3d(1.5), k);
        CHECK(t0.travel_dispersion == off.dispersion);
        CHECK(t1.travel_dispersion ==
              Approx(k.dispersion * std::pow(1.0 / 1.5, k.dispersion_thickness_exponent))
                  .epsilon(1e-14));
        CHECK(t1.peak_transmitted_force > 1.03 * t0.peak_transmitted_force);
        CHECK(t1.peak_block_force == Approx(t0.peak_block_force).epsilon(1e-3));
        const core::FiniteCushionResult n1 = run(dem_flat_3d(0.7), k);
        CHECK(n1.travel_dispersion > k.dispersion);
        CHECK(n1.travel_dispersion <= 0.5);
    }

    TEST_CASE("the return's floor onto a cap ψ_c: off bit for bit, nothing before the return") {
        // ψ_c floors the returning share on the footprint's part that is not flat: ψ_c = 0 is
        // the run without it to the last digit; on, F_f is the same sample for sample until the
        // reflected wave is back at the block (no return, nothing to floor), and larger after
        // it on a thick cushion, where the spread share φ_r onto a cap is below the floor.
        const auto [k, off] =
            calibrated3d_and_off(&core::FiniteCushionConstants::cap_return_column_share);
        REQUIRE(k.cap_return_column_share > 0.0);
        core::ImpactModel cap = dem_flat_3d(1.5);
        cap.block.profile = core::BlockProfile::capped_cylinder(1.0, 0.8, 0.175);
        const core::FiniteCushionResult c0 = run(cap, off, 20.0, true),
                                        c1 = run(cap, k, 20.0, true);
        REQUIRE(c1.waveform.size() > 10);
        REQUIRE(c0.waveform.size() > 10);
        // the earliest return: each way the kernel's pure delay τ(S) − 2 κ_eff τ(0), S deepest
        const double speed = k.travel_speed_ratio * cap.wave_speed;
        const double earliest =
            2.0 * ((1.5 - c1.penetration) - 2.0 * c1.travel_dispersion * 1.5) / speed;
        REQUIRE(earliest > 0.0);
        double before = 0.0, after = 0.0;
        for (std::size_t i = 0; i < std::min(c0.waveform.size(), c1.waveform.size()); ++i) {
            const double diff = c1.waveform[i].block_force - c0.waveform[i].block_force;
            if (c1.waveform[i].time < earliest)
                before = std::max(before, std::abs(diff));
            else
                after = std::max(after, diff);
        }
        CHECK(before == 0.0);
        CHECK(after > 0.05 * c0.peak_block_force);
        CHECK(c1.peak_block_force == c0.peak_block_force); // the cap's peak: its first contact
    }

    TEST_CASE("a flat face: the peak at first contact is ρ Vσ D v0, whatever T") {
        core::FiniteCushionConstants k = calibrated2d();
        k.front_rise_ratio = 0.0; // the paper's contact: the whole face at once
        for (const double T : {0.3, 0.9, 3.0}) {
            core::ImpactModel m = test::paper_scene(core::BlockProfile::flat(1.0), false);
            m.thickness = T;
            const core::FiniteCushionResult r = run(m, k);
            CHECK(r.peak_block_force >= 2145.0 * 98.3 * 1.0 * 28.0 * (1.0 - 1e-12));
        }
    }

    TEST_CASE("front_area: the mean of A' over the last δ, exact through Vd") {
        const double delta = 0.05;
        // a flat face (2D, 1 m): A' = 1 from S = 0, so A_e = min(1, S/δ)
        const core::BlockProfile flat = core::BlockProfile::flat(1.0);
        for (const double S : {0.0, 0.01, 0.03, 0.05, 0.2})
            CHECK(core::front_area(flat, core::Dimension::Plane2D, S, delta) ==
                  Approx(std::min(1.0, S / delta)).epsilon(1e-12));
        CHECK(core::front_area(flat, core::Dimension::Plane2D, -0.01, delta) == 0.0);
        // a 3D sphere cap of radius R: A' = π (2 R z − z²), ∫ over [S − δ, S] in closed form
        const double R = 0.8;
        const core::BlockProfile cap = core::BlockProfile::capped_cylinder(1.0, R, 0.175);
        const auto primitive = [R](double z) { return units::pi * (R * z * z - z * z * z / 3.0); };
        for (const double S : {0.02, 0.1, 0.15}) {
            const double lo = std::max(0.0, S - delta);
            CAPTURE(S);
            CHECK(core::front_area(cap, core::Dimension::Axisymmetric3D, S, delta) ==
                  Approx((primitive(S) - primitive(lo)) / delta).epsilon(1e-10));
        }
        // δ → 0: A' itself (the paper's contact)
        const double S = 0.1;
        const double footprint = units::pi * (2.0 * R * S - S * S);
        CHECK(core::front_area(cap, core::Dimension::Axisymmetric3D, S, 1e-7) ==
              Approx(footprint).epsilon(1e-6));
    }

    TEST_CASE("front_rise_peak_ratio: 1 − β/2 up to β = 2/3, continuous, (2/3)√(2/(3β)) beyond") {
        CHECK(core::front_rise_peak_ratio(0.0) == 1.0);
        CHECK(core::front_rise_peak_ratio(0.2) == Approx(0.9).epsilon(1e-14));
        CHECK(core::front_rise_peak_ratio(2.0 / 3.0) == Approx(2.0 / 3.0).epsilon(1e-14));
        CHECK(core::front_rise_peak_ratio(2.0 / 3.0 + 1e-9) == Approx(2.0 / 3.0).epsilon(1e-8));
        CHECK(core::front_rise_peak_ratio(6.0) == Approx(2.0 / 3.0 * std::sqrt(1.0 / 9.0)));
        // the largest of (S/δ)(1 − β (S/δ)²/2) over S ≤ δ, by a scan
        for (const double beta : {0.1, 0.5, 1.0, 3.0}) {
            double best = 0.0;
            for (int i = 0; i <= 100000; ++i) {
                const double x = i / 100000.0;
                best = std::max(best, x * (1.0 - 0.5 * beta * x * x));
            }
            CAPTURE(beta);
            CHECK(core::front_rise_peak_ratio(beta) == Approx(best).epsilon(1e-8));
        }
    }

    TEST_CASE("the front over δ: a flat face's first-contact peak is the closed form") {
        // A flat 2D block on a deep cushion (T = 1000 m: no return, no layer), no gravity and
        // no bearing: the peak of F_f is ρ Vσ D v0 R(β), β = δ/(v0 τ_b), δ = ε_r D.
        core::FiniteCushionConstants k = calibrated2d();
        k.bearing_factor = 0.0;
        k.layer_stiffness_ratio = 0.0;
        for (const double mass : {2000.0, 300.0, 60.0}) { // β 0.01, 0.06, 0.3
            core::ImpactModel m = test::paper_scene(core::BlockProfile::flat(1.0), false);
            m.thickness = 1000.0;
            m.mass = mass;
            const double Z = m.density * m.wave_speed * 1.0;
            for (const double eps : {0.0128, 0.05}) {
                k.front_rise_ratio = eps;
                const double beta = eps * 1.0 / (m.impact_velocity * m.mass / Z);
                const core::FiniteCushionResult r = run(m, k, 20.0);
                CAPTURE(mass);
                CAPTURE(eps);
                CHECK(r.peak_block_force ==
                      Approx(Z * m.impact_velocity * core::front_rise_peak_ratio(beta))
                          .epsilon(2e-3));
                CHECK(r.peak_block_force < Z * m.impact_velocity);
            }
        }
        // ε_r → 0: F_f tends to the run without the front (a flat face and a cap, on 0.9 m).
        // F_t and S do not on the flat face at a fixed step: a front thinner than a step makes
        // the kernels' first sample 0 instead of ρ Vσ A v0 (about 2 % of F_t at N = 20; the
        // cap's contact starts at 0 either way).

        for (const bool cap : {false, true}) {
            const core::ImpactModel m =
                cap ? cap_scene(0.9) : test::paper_scene(core::BlockProfile::flat(1.0, 0.025));
            core::FiniteCushionConstants off = calibrated2d();
            off.front_rise_ratio = 0.0;
            core::FiniteCushionConstants tiny = off;
            tiny.front_rise_ratio = 1e-6;
            core::ImpactModel mm = m;
            mm.thickness = 0.9;
            const core::FiniteCushionResult a = run(mm, off), b = run(mm, tiny);
            CAPTURE(cap);
            CHECK(b.peak_block_force == Approx(a.peak_block_force).epsilon(1e-4));
            if (cap) {
                CHECK(b.peak_transmitted_force == Approx(a.peak_transmitted_force).epsilon(1e-4));
                CHECK(b.penetration == Approx(a.penetration).epsilon(1e-4));
            }
        }
    }

    TEST_CASE("a long pulse on a thin cushion: the block on the layer's spring, F_t → F_f") {
        // No gravity; the energy ½ M v0² kept at 2e5 J per metre while M grows, so the
        // damping ratio of the column (a dashpot of about Z (1 + r)/(1 − r) against the
        // layer's spring, r = φ a) falls as 1/√M and the peak tends to the undamped closed
        // form: ½ M v0² = E_L A' T w(x), F = E_L A' (−ln(1 − x)), x = S_max/T. A limit of
        // the form, so c_s and the returning spread are set (c_s = 0.15, tan β_r = tan β_f =
        // 0.531: r = φ a well below 1) and M goes to 1e9 kg/m, where the damping ratio is
        // small enough for the stated 4 %; no gravity, so no bearing (q_b ∝ ρ g).
        core::FiniteCushionConstants k = calibrated2d();
        k.layer_stiffness_ratio = 0.15;
        k.return_spread_angle = k.flat_return_spread_angle = std::atan(0.531);
        const double T = 0.5, A = 1.0;
        const double E = k.layer_stiffness_ratio * 2145.0 * 98.3 * 98.3;
        double last_error = 1.0;
        for (const double M : {1e6, 1e7, 1e8, 1e9}) {
            core::ImpactModel m = test::paper_scene(core::BlockProfile::flat(1.0), false);
            m.mass = M;
            m.impact_velocity = std::sqrt(2.0 * 2e5 / M);
            m.thickness = T;
            double lo = 0.0, hi = 1.0 - 1e-12; // layer_work(x) = energy / (E A T)
            for (int i = 0; i < 200; ++i)
                (layer_work(0.5 * (lo + hi)) < 2e5 / (E * A * T) ? lo : hi) = 0.5 * (lo + hi);
            const double x = 0.5 * (lo + hi);
            const double closed = -E * A * std::log1p(-x);
            const core::FiniteCushionResult r = run(m, k);
            CAPTURE(M);
            CHECK(r.regime == core::CushionRegime::QuasiStatic);
            const double error = std::abs(r.peak_block_force / closed - 1.0);
            CHECK(error < last_error);
            last_error = error;
            CHECK(r.transmitted_to_block_ratio == Approx(1.0).epsilon(0.1));
        }
        CHECK(last_error < 0.04);
    }

    TEST_CASE("reaches_slab exactly when the block compacts the layer to h_c, with the bound") {
        const core::FiniteCushionConstants k = calibrated2d();
        core::FiniteCushionConstants thinner = k; // h_c halved: the run goes on past ζ T
        thinner.compacted_fraction = 0.5 * k.compacted_fraction;
        int reached = 0, not_reached = 0;
        for (const double T : {0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.9}) {
            core::ImpactModel m = cap_scene(T);
            m.mass = 8000.0;
            const core::FiniteCushionResult r = run(m, k);
            const core::FiniteCushionResult deeper = run(m, thinner);
            CAPTURE(T);
            const double S_lim = T * (1.0 - k.compacted_fraction);
            CHECK(std::isfinite(r.peak_block_force));
            CHECK(std::isfinite(r.peak_transmitted_force));
            if (r.regime == core::CushionRegime::ReachesSlab) {
                ++reached;
                CHECK(deeper.penetration >= S_lim); // the run with a thinner h_c went past
                CHECK(r.penetration == T);
                CHECK(r.entry_velocity <= m.impact_velocity + 9.81 * r.time_to_peak_block_force);
                const double bound = core::reaches_slab_bound(
                    m.mass, r.entry_velocity, r.entry_force, r.compacted_thickness, m.g);
                CHECK(r.peak_block_force >= bound);
                CHECK(r.peak_transmitted_force == Approx(r.peak_block_force));
                CHECK(!r.within_validated_range);
                // the closed form at its largest: entry at v0 + g t, entry force ≤ the bound
                CHECK(bound <= r.entry_force +
                                   m.mass * std::pow(28.0 + 9.81 * 1.0, 2) / r.compacted_thickness +
                                   2.0 * m.mass * m.g);
            } else {
                ++not_reached;
                CHECK(r.penetration < S_lim);
            }
        }
        CHECK(reached > 0);
        CHECK(not_reached > 0);
    }

    TEST_CASE("reaches_slab_bound: F0 + M v²/h_c + 2 M g") {
        CHECK(core::reaches_slab_bound(1000.0, 10.0, 5e5, 0.05, 9.81) ==
              Approx(5e5 + 1000.0 * 100.0 / 0.05 + 2.0 * 1000.0 * 9.81));
    }

    TEST_CASE("a heavy slow block: F_f and F_t fall and S grows as the cushion thickens") {
        double F_prev = 1e300, Ft_prev = 1e300, S_prev = 0.0;
        for (const double T : {0.5, 0.7, 0.9, 1.2, 1.5, 2.0, 3.0}) {
            core::ImpactModel m = cap_scene(T);
            m.mass = 4000.0;
            m.impact_velocity = 5.0;
            const core::FiniteCushionResult r = run(m, calibrated2d());
            CAPTURE(T);
            CHECK(r.peak_block_force < F_prev);
            CHECK(r.peak_transmitted_force < Ft_prev);
            CHECK(r.penetration > S_prev);
            F_prev = r.peak_block_force, Ft_prev = r.peak_transmitted_force, S_prev = r.penetration;
        }
    }

    TEST_CASE("second order in the step: peak F_t and F_f converge at order near 2") {
        // Without the contact front (ε_r = 0): F_t at order above 1.7. With the calibrated 2D
        // front (δ = 1.3 cm on a 1 m face) the kink of A_e at S = δ is located within the step
        // for F_f, but the kernels sample N_d at the steps: F_t's measured order is about 1.65
        // on the flat face (docs/model.md), near 2 on the cap; F_f converges too.
        for (const bool front : {false, true})
            for (const bool cap : {false, true}) {
                core::ImpactModel m =
                    cap ? cap_scene(0.7) : test::paper_scene(core::BlockProfile::flat(1.0, 0.025));
                m.thickness = 0.7;
                core::FiniteCushionConstants k = calibrated2d();
                REQUIRE(k.front_rise_ratio > 0.0);
                if (!front)
                    k.front_rise_ratio = 0.0;
                const core::FiniteCushionResult ref = run(m, k, 1280.0);
                std::vector<double> e, ef;
                for (const double N : {40.0, 80.0, 160.0}) {
                    const core::FiniteCushionResult r = run(m, k, N);
                    e.push_back(
                        std::abs(r.peak_transmitted_force / ref.peak_transmitted_force - 1.0));
                    ef.push_back(std::abs(r.peak_block_force / ref.peak_block_force - 1.0));
                }
                CAPTURE(front);
                CAPTURE(cap);
                CAPTURE(e[0]);
                CAPTURE(e[1]);
                CAPTURE(e[2]);
                CHECK(e[2] < e[1]);
                CHECK(e[1] < e[0]);
                CHECK(std::log2(e[0] / e[2]) / 2.0 > (front ? 1.5 : 1.7));
                CHECK(e[0] < 5e-3); // N = 40
                if (front) {
                    CHECK(ef[0] < 5e-3); // F_f at N = 40
                    CHECK(ef[2] < ef[0]);
                }
            }
    }

    TEST_CASE("without the waveform, and peak only: the same results as the full run") {
        // 72 scenes: flat and capped, 2D and 3D, light to heavy, slow and fast, thin to thick.
        for (const core::Dimension dim :
             {core::Dimension::Plane2D, core::Dimension::Axisymmetric3D})
            for (const bool cap : {false, true})
                for (const double M : {300.0, 2000.0, 8000.0})
                    for (const double v0 : {5.0, 28.0})
                        for (const double T : {0.5, 0.9, 1.5}) {
                            core::ImpactModel m =
                                cap ? cap_scene(T)
                                    : test::paper_scene(core::BlockProfile::flat(1.0, 0.025));
                            m.block.dimension = dim;
                            m.thickness = T;
                            m.mass = M;
                            m.impact_velocity = v0;
                            const core::FiniteCushionResult a = run(m, calibrated2d(), 20.0, false);
                            const core::FiniteCushionResult b = run(m, calibrated2d(), 20.0, true);
                            CAPTURE(static_cast<int>(dim));
                            CAPTURE(cap);
                            CAPTURE(T);
                            CAPTURE(M);
                            CAPTURE(v0);
                            CHECK(a.steps <= b.steps);
                            CHECK(a.peak_block_force == b.peak_block_force);
                            CHECK(a.peak_transmitted_force == b.peak_transmitted_force);
                            CHECK(a.time_to_peak_transmitted == b.time_to_peak_transmitted);
                            CHECK(a.penetration == b.penetration);
                            CHECK(a.second_wave_found == b.second_wave_found);
                            CHECK(a.second_wave_time == b.second_wave_time);
                            CHECK(a.regime == b.regime);
                            const core::FiniteCushionResult c =
                                run(m, calibrated2d(), 20.0, false, true);
                            CHECK(c.steps <= a.steps);
                            CHECK(c.peak_block_force == b.peak_block_force);
                            CHECK(c.peak_transmitted_force == b.peak_transmitted_force);
                            CHECK(c.penetration == b.penetration);
                            CHECK(c.regime == b.regime);
                        }
    }

    TEST_CASE("the step doubled after the pulse: within the stated step error on hard cases") {
        // Against a fixed step 32 times finer (N = 640, no doubling): the whole case's step
        // (N = 20, doubled after the pulse) within the errors stated for it
        // (bench/results/finite_cushion.md: 1.2e-2 on F_f, 4.1e-3 on F_t, 1e-3 on S; 2.5e-3
        // with the subsonic edge's share in 3D), the
        // Monte Carlo's run (N = 15, peaks only) within its 2.3 %; and the doubling's own
        // change against the same N at a fixed step below 1e-3 of F_f, F_t and S.
        struct Hard {
            std::string what;
            core::Dimension dim;
            double mass, v0, T;
        };
        const core::Dimension d2 = core::Dimension::Plane2D, d3 = core::Dimension::Axisymmetric3D;
        for (const Hard& h :
             {Hard{"creeping heavy block", d3, 8000.0, 5.0, 1.5},
              Hard{"creeping heavy block", d3, 2000.0, 6.3, 0.9},
              Hard{"thin cushion", d2, 2000.0, 20.0, 0.5},
              Hard{"thin cushion", d3, 2000.0, 20.0, 0.5},
              Hard{"reaches_slab", d2, 8000.0, 28.0, 0.3},
              Hard{"reaches_slab", d3, 8000.0, 28.0, 0.3}, Hard{"long pulse", d2, 8000.0, 6.0, 0.5},
              Hard{"long pulse", d3, 8000.0, 6.0, 0.5}}) {
            core::ImpactModel m = cap_scene(h.T);
            m.block.dimension = h.dim;
            m.mass = h.mass;
            m.impact_velocity = h.v0;
            const core::ImpactSummary fw = first_wave(m);
            core::FiniteCushionSettings fine, fixed, monte_carlo;
            fine.steps_per_travel = 640.0;
            fine.tail_step_doublings = fixed.tail_step_doublings = 0;
            monte_carlo.steps_per_travel = 15.0;
            monte_carlo.peak_only = true;
            monte_carlo.edge_share_per_step = true; // as the Monte Carlo runs it
            const core::FiniteCushionResult ref = core::finite_cushion(m, fw, fine);
            const core::FiniteCushionResult r = core::finite_cushion(m, fw, {});
            const core::FiniteCushionResult same_n = core::finite_cushion(m, fw, fixed);
            const core::FiniteCushionResult mc = core::finite_cushion(m, fw, monte_carlo);
            const auto err = [](double a, double b) { return std::abs(a / b - 1.0); };
            CAPTURE(h.what);
            CAPTURE(static_cast<int>(h.dim));
            CAPTURE(r.steps);
            CAPTURE(same_n.steps);
            // The regime is a threshold on the peak: where the peak lies on a threshold it may
            // flip with the step. The creeping 8 t cap's peak (the 3D constants with κ's growth
            // with T) is within 0.5 % of two round trips 4τ(S) (56.25 ms at N = 20 against
            // 56.55 ms; 56.70 against 56.49 ms at N = 640): Reflected at N = 20, quasi_static
            // from N = 40 on. So: the reference's regime at N = 20, or else at N = 40.
            core::FiniteCushionSettings n40;
            n40.steps_per_travel = 40.0;
            CHECK(
                (r.regime == ref.regime || core::finite_cushion(m, fw, n40).regime == ref.regime));
            CHECK(r.steps <= same_n.steps);
            CHECK(err(r.peak_block_force, ref.peak_block_force) <= 1.2e-2);
            CHECK(err(r.peak_transmitted_force, ref.peak_transmitted_force) <= 4.1e-3);
            // In 3D the subsonic edge's share M_e^n of a rounded face changes fast for a slow
            // block: S's step error at N = 20 is larger there (bench/results/finite_cushion.md:
            // 2.3e-3 on the creeping 8 t cap) and second order in the step, so N = 40 brings it
            // to at most a third of N = 20's.
            const bool edge =
                core::calibrated_finite_cushion_constants(h.dim).subsonic_edge_exponent > 0.0;
            const double e_s = err(r.penetration, ref.penetration);
            CHECK(e_s <= (edge ? 2.5e-3 : 1e-3));
            if (edge && e_s > 1e-3) {
                CHECK(err(core::finite_cushion(m, fw, n40).penetration, ref.penetration) <=
                      e_s / 3.0);
            }
            for (const double e : {err(r.peak_block_force, same_n.peak_block_force),
                                   err(r.peak_transmitted_force, same_n.peak_transmitted_force),
                                   err(r.penetration, same_n.penetration)})
                CHECK(e <= 1e-3);
            for (const double e : {err(mc.peak_block_force, ref.peak_block_force),
                                   err(mc.peak_transmitted_force, ref.peak_transmitted_force),
                                   err(mc.penetration, ref.penetration)})
                CHECK(e <= 2.3e-2);
        }
    }

    TEST_CASE("hard cases: tiny T, a huge mass, T barely above S: finite and reported") {
        struct Hard {
            double T, mass, v0;
            bool outside; ///< outside the validated range (else: inside, a number to trust)
        };
        // T = 0.33 m is barely above the first wave's final S (0.32 m): the layer stops the
        // block before the slab and the case is inside the calibrated ranges.
        for (const Hard h : {Hard{1e-4, 2000.0, 28.0, true}, Hard{0.9, 1e9, 28.0, true},
                             Hard{0.9, 1e9, 0.01, true}, Hard{0.33, 2000.0, 28.0, false},
                             Hard{0.9, 1.0, 28.0, true}, Hard{50.0, 2000.0, 28.0, true}})
            for (const core::Dimension dim :
                 {core::Dimension::Plane2D, core::Dimension::Axisymmetric3D}) {
                core::ImpactModel m = cap_scene(h.T);
                m.block.dimension = dim;
                m.mass = h.mass;
                m.impact_velocity = h.v0;
                CAPTURE(h.T);
                CAPTURE(h.mass);
                CAPTURE(h.v0);
                const core::FiniteCushionResult r =
                    core::finite_cushion(m, first_wave(m), core::FiniteCushionSettings{});
                for (const double x :
                     {r.peak_block_force, r.peak_transmitted_force, r.penetration, r.radius_50,
                      r.radius_90, r.axis_pressure, r.transmitted_to_block_ratio})
                    CHECK(std::isfinite(x));
                CHECK(r.peak_block_force > 0.0);
                // Outside the validated range (the bound, t_pulse < 5 ms, D/T, Π), and saying
                // why; the case barely thicker than S stays off the slab, in range.
                CHECK(r.within_validated_range == !h.outside);
                CHECK(r.warnings.empty() == !h.outside);
                if (!h.outside)
                    CHECK(r.penetration < h.T * (1.0 - r.compacted_thickness / h.T));
            }
    }

    TEST_CASE("the block's mass per footprint: above the DEM-confirmed μ, S is flagged") {
        // μ = M/(ρ A'max D) from its definition; the 3D study's 10 t flat block at 10 m/s on
        // 1.5 m (μ 7.45, data/slab3d/scenes.csv: DEM S 1.332 m) is flagged, its 5 t block on
        // 0.5 m (μ 3.76, the heaviest whose S the study confirms) and the 2 t block are not.
        const auto run = [](double mass, double v0, double T) {
            core::ImpactModel m = dem_flat_3d(T);
            m.mass = mass, m.impact_velocity = v0;
            return core::finite_cushion(m, first_wave(m), core::FiniteCushionSettings{});
        };
        const auto flagged = [](const core::FiniteCushionResult& r) {
            return std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
                return w.find("mass per footprint") != std::string::npos;
            });
        };
        const double footprint = units::pi * 0.25; // A'max of the D = 1 m flat block [m²]
        const core::FiniteCushionResult heavy = run(10000.0, 10.0, 1.5);
        CHECK(heavy.mass_ratio == doctest::Approx(10000.0 / (1700.0 * footprint * 1.0)));
        CHECK(flagged(heavy));
        CHECK_FALSE(heavy.within_validated_range);
        const core::FiniteCushionResult confirmed = run(5000.0, 10.0, 0.5);
        CHECK(confirmed.mass_ratio <
              core::finite_cushion_validity(core::Dimension::Axisymmetric3D).max_mass_ratio);
        CHECK_FALSE(flagged(confirmed));
        CHECK_FALSE(flagged(run(2000.0, 19.8, 0.9)));
    }

    TEST_CASE("bad input: T <= 0 and constants out of range are refused naming the key") {
        core::ImpactModel m = cap_scene(0.9);
        const core::ImpactSummary fw = first_wave(m);
        m.thickness = 0.0;
        core::FiniteCushionDefinition d;
        d.model = m;
        CHECK_THROWS_AS(core::simulate_finite_cushion(d, fw), ParameterError);
        d.model.thickness = 0.9;
        d.constants.compacted_fraction = 1.0;
        CHECK_THROWS_WITH_AS(core::simulate_finite_cushion(d, fw),
                             doctest::Contains("compacted_fraction"), ParameterError);
        d.constants = calibrated2d();
        d.constants.layer_stiffness_ratio = -0.1;
        CHECK_THROWS_WITH_AS(core::simulate_finite_cushion(d, fw),
                             doctest::Contains("layer_stiffness_ratio"), ParameterError);
        d.constants = calibrated2d();
        d.constants.friction_angle = 0.5 * units::pi;
        CHECK_THROWS_WITH_AS(core::simulate_finite_cushion(d, fw),
                             doctest::Contains("friction_angle"), ParameterError);
        d.constants = calibrated2d();
        d.constants.bearing_factor = -1.0;
        CHECK_THROWS_WITH_AS(core::simulate_finite_cushion(d, fw),
                             doctest::Contains("bearing_factor"), ParameterError);
        d.constants = calibrated2d();
        d.constants.footprint_spread = -0.5;
        CHECK_THROWS_WITH_AS(core::simulate_finite_cushion(d, fw),
                             doctest::Contains("footprint_spread"), ParameterError);
        d.constants = calibrated2d();
        d.constants.subsonic_edge_exponent = -0.25;
        CHECK_THROWS_WITH_AS(core::simulate_finite_cushion(d, fw),
                             doctest::Contains("subsonic_edge_exponent"), ParameterError);
        d.constants = calibrated2d();
        d.constants.wall_reflection_excess = 1.0;
        CHECK_THROWS_WITH_AS(core::simulate_finite_cushion(d, fw),
                             doctest::Contains("wall_reflection_excess"), ParameterError);
        d.constants = calibrated2d();
        d.constants.flight_delay = -1.0;
        CHECK_THROWS_WITH_AS(core::simulate_finite_cushion(d, fw),
                             doctest::Contains("flight_delay"), ParameterError);
        d.constants = calibrated2d();
        d.constants.flight_round_trips = -1.0;
        CHECK_THROWS_WITH_AS(core::simulate_finite_cushion(d, fw),
                             doctest::Contains("flight_round_trips"), ParameterError);
        d.constants = calibrated2d();
        d.constants.flight_speed_ratio = 1.0;
        CHECK_THROWS_WITH_AS(core::simulate_finite_cushion(d, fw),
                             doctest::Contains("flight_speed_ratio"), ParameterError);
        d.constants = calibrated2d();
        d.constants.dispersion_thickness_exponent = 1.0; // [0, 1): the spread would not grow
        CHECK_THROWS_WITH_AS(
            core::simulate_finite_cushion(d, fw),
            doctest::Contains("dispersion_thickness_exponent = 1 must be in [0, 1)"),
            ParameterError);
        d.constants = calibrated2d();
        d.constants.cap_return_column_share = 1.5;
        CHECK_THROWS_WITH_AS(core::simulate_finite_cushion(d, fw),
                             doctest::Contains("cap_return_column_share = 1.5 must be in [0, 1]"),
                             ParameterError);
        for (const double chi : {0.0, 1.5}) {
            d.constants = calibrated2d();
            d.constants.path_shortening = chi;
            CHECK_THROWS_WITH_AS(core::simulate_finite_cushion(d, fw),
                                 doctest::Contains("path_shortening"), ParameterError);
            d.constants = calibrated2d();
            d.constants.return_column_share = chi > 1.0 ? chi : chi - 0.5; // 1.5, −0.5
            CHECK_THROWS_WITH_AS(core::simulate_finite_cushion(d, fw),
                                 doctest::Contains("return_column_share"), ParameterError);
        }
    }
}
