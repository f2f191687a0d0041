// The contact law alone (a pure function), then the two-disc collision through the
// world against the closed form of the linear spring–dashpot.
#include "rockshed/dem/contact_law.hpp"
#include "rockshed/dem/world.hpp"

#include "error_key.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rockshed::dem;
using doctest::Approx;

namespace {

ContactCoefficients coefficients(double kn, double ks, double cn, double cs, double mu) {
    ContactCoefficients c;
    c.kn = kn, c.ks = ks, c.cn = cn, c.cs = cs, c.mu = mu;
    return c;
}

} // namespace

TEST_SUITE("dem/contact_law") {
    TEST_CASE("normal force is k_n δ + c_n dδ/dt and never tensile") {
        const ContactCoefficients c = coefficients(2e7, 5e6, 1000.0, 0.0, 0.5);
        ContactHistory h;
        ContactForce f = linear_spring_dashpot(c, {1e-4, 0.5, 0.0, 1e-5}, h);
        CHECK(f.normal == Approx(2e7 * 1e-4 + 1000.0 * 0.5));
        // Separating fast: k_n δ + c_n dδ/dt < 0 is clamped to 0 (no-tension divider).
        f = linear_spring_dashpot(c, {1e-5, -10.0, 0.0, 1e-5}, h);
        CHECK(f.normal == 0.0);
        ContactCoefficients spring_only = c;
        spring_only.clamp_total = false;
        f = linear_spring_dashpot(spring_only, {1e-5, -10.0, 0.0, 1e-5}, h);
        CHECK(f.normal == Approx(2e7 * 1e-5 - 1000.0 * 10.0));
    }

    TEST_CASE("the shear spring is incremental and kept in the history") {
        const ContactCoefficients c = coefficients(2e7, 5e6, 0.0, 0.0, 0.5);
        ContactHistory h;
        for (int k = 0; k < 10; ++k)
            linear_spring_dashpot(c, {1e-4, 0.0, 0.01, 1e-5}, h);
        // 10 increments of k_s v Δt; well below μ F_n = 1000 N.
        CHECK(h.shear_spring_force == Approx(10 * 5e6 * 0.01 * 1e-5));
        // Reversing the slip unloads it.
        for (int k = 0; k < 10; ++k)
            linear_spring_dashpot(c, {1e-4, 0.0, -0.01, 1e-5}, h);
        CHECK(std::abs(h.shear_spring_force) < 1e-9);
    }

    TEST_CASE("Coulomb cap: |F_s| <= μ F_n and the stored spring is rescaled") {
        const ContactCoefficients c = coefficients(2e7, 5e6, 0.0, 300.0, 0.5);
        ContactHistory h;
        ContactForce f;
        for (int k = 0; k < 100; ++k)
            f = linear_spring_dashpot(c, {1e-4, 0.0, 1.0, 1e-5}, h);
        const double cap = 0.5 * 2e7 * 1e-4;
        CHECK(f.sliding);
        CHECK(f.shear == Approx(cap));
        CHECK(h.shear_spring_force == Approx(cap)); // history consistent with the slider
        // Reversal unloads elastically from μ F_n, not from the larger unclamped sum.
        f = linear_spring_dashpot(c, {1e-4, 0.0, -1.0, 1e-5}, h);
        CHECK_FALSE(f.sliding);
        CHECK(h.shear_spring_force == Approx(cap - 5e6 * 1e-5));
        CHECK(f.shear == Approx(cap - 5e6 * 1e-5 - 300.0)); // shear dashpot when sticking
    }

    TEST_CASE("dashpot coefficient and effective mass") {
        CHECK(dashpot_coefficient(1.0, 2.0, 2e7) == Approx(2.0 * std::sqrt(2.0 * 2e7)));
        CHECK(effective_mass(1.0 / 2.0, 1.0 / 2.0) == Approx(1.0));
        CHECK(effective_mass(1.0 / 3.0, 0.0) == Approx(3.0)); // immovable partner
        CHECK(effective_mass(0.0, 0.0) == 0.0);
    }

    TEST_CASE("material validation names the field") {
        ContactMaterial m;
        m.normal_stiffness = -1.0;
        CHECK_THROWS_WITH_AS(validate(m), "must be > 0 N/m, got -1", rockshed::ParameterError);
        CHECK(rockshed::test::error_key([&] { validate(m); }) == "normal_stiffness");
        m = {};
        m.friction_coefficient = -0.1;
        CHECK(rockshed::test::error_key([&] { validate(m); }) == "friction_coefficient");
    }
}

// --- two-disc collisions through the world ---------------------------------------

namespace {

struct Collision {
    double peak_force = 0.0; ///< [N]
    double duration = 0.0;   ///< time with F_n > 0 [s]
    double restitution = 0.0;
    double final_overlap = 0.0;
};

// Two equal discs (r = 0.01 m, ρ = 2650) approach head-on at relative speed v0, or one
// disc hits a fixed one. ω0 Δt = 2e-3, so the O(ω0 Δt) errors of the scheme are ~0.2 %.
Collision collide(double h, bool fixed_partner, NoTension mode, double v0, double run_periods) {
    const double r = 0.01;
    const double m = 2650.0 * rockshed::units::pi * r * r;
    const double m_eff = fixed_partner ? m : 0.5 * m;
    WorldSettings s;
    s.gravity_y = 0.0;
    s.material.normal_damping_ratio = h;
    s.material.shear_damping_ratio = 0.0;
    s.material.no_tension = mode;
    const double w0 = std::sqrt(s.material.normal_stiffness / m_eff);
    s.time_step = 2e-3 / w0;
    World w(s);
    const double gap = 5.0 * v0 * s.time_step;
    BodyDef a;
    a.discs = {{0.0, 0.0, r}};
    a.motion = fixed_partner ? Motion::Fixed : Motion::Free;
    a.vx = fixed_partner ? 0.0 : 0.5 * v0;
    BodyDef b;
    b.discs = {{2 * r + gap, 0.0, r}};
    b.vx = fixed_partner ? -v0 : -0.5 * v0;
    w.add_body(a);
    const auto ib = w.add_body(b);
    Collision c;
    double first = -1.0, last = -1.0;
    const auto steps = static_cast<long long>(run_periods * rockshed::units::pi / w0 / s.time_step);
    for (long long k = 0; k < steps; ++k) {
        w.step();
        const double f = std::abs(w.body_contact_force_x(ib));
        if (f > 0.0) {
            if (first < 0.0)
                first = w.time();
            last = w.time();
        }
        c.peak_force = std::max(c.peak_force, f);
    }
    c.duration = last - first + s.time_step;
    const double v_rel =
        fixed_partner ? w.body_state(ib).vx : w.body_state(ib).vx - w.body_state(0).vx;
    c.restitution = v_rel / v0;
    c.final_overlap = 2 * r - (w.body_state(ib).x - w.body_state(0).x);
    return c;
}

// Closed form of the linear spring–dashpot with the no-tension clamp on the total
// force: the contact ends when k δ + c dδ/dt = 0 (Schwager & Pöschel 2007, Granular
// Matter 9:465, Sect. 3). Returns {peak / (m_eff v0 ω0), t_c ω0, e}.
struct ClosedForm {
    double peak = 0.0, duration = 0.0, restitution = 0.0;
};

ClosedForm clamped_closed_form(double z) {
    // Units ω0 = 1, v0 = 1, m_eff = 1: δ'' + 2z δ' + δ = 0, δ(0) = 0, δ'(0) = 1.
    ClosedForm cf;
    if (z < 1.0) {
        const double wd = std::sqrt(1.0 - z * z);
        const double ts = (rockshed::units::pi - std::atan2(2 * z * wd, 1 - 2 * z * z)) / wd;
        const auto delta = [&](double t) { return std::exp(-z * t) * std::sin(wd * t) / wd; };
        const auto rate = [&](double t) {
            return std::exp(-z * t) * (std::cos(wd * t) - z / wd * std::sin(wd * t));
        };
        const auto force = [&](double t) { return delta(t) + 2 * z * rate(t); };
        // dF/dt = 0: F = e^{−zt}(A sin + B cos) with A = (1−2z²)/wd, B = 2z.
        const double A = (1 - 2 * z * z) / wd, B = 2 * z;
        double tp = std::atan2(wd * A - z * B, z * A + wd * B) / wd;
        if (tp < 0)
            tp += rockshed::units::pi / wd;
        cf.peak = std::max(force(0.0), tp < ts ? force(tp) : 0.0);
        cf.duration = ts;
        cf.restitution = -rate(ts);
    } else if (z == 1.0) {
        // δ = t e^{−t}, F = e^{−t}(2 − t): ends at t = 2, e = e^{−2}; peak F(0) = 2.
        cf.peak = 2.0;
        cf.duration = 2.0;
        cf.restitution = std::exp(-2.0);
    } else {
        const double s = std::sqrt(z * z - 1), l1 = z - s, l2 = z + s;
        // F ∝ λ2² e^{−λ2 t} − λ1² e^{−λ1 t} = 0 at t = 2 ln(λ2/λ1)/(λ2 − λ1).
        const double ts = 2 * std::log(l2 / l1) / (l2 - l1);
        // F(0) = c v0 = 2z; F' ∝ λ1³e^{−λ1 t} − λ2³e^{−λ2 t} vanishes only at
        // t = 3 ln(λ2/λ1)/(λ2 − λ1) > t*, so F decreases on [0, t*]: the peak is F(0).
        cf.peak = 2 * z;
        cf.duration = ts;
        cf.restitution = -(-l1 * std::exp(-l1 * ts) + l2 * std::exp(-l2 * ts)) / (2 * s);
    }
    return cf;
}

void check_against_closed_form(double h, bool fixed_partner) {
    const double r = 0.01, v0 = 1.0;
    const double m = 2650.0 * rockshed::units::pi * r * r;
    const double m_eff = fixed_partner ? m : 0.5 * m;
    const double w0 = std::sqrt(2e7 / m_eff);
    const Collision c = collide(h, fixed_partner, NoTension::TotalForce, v0, 3.0);
    const ClosedForm cf = clamped_closed_form(h);
    CAPTURE(h);
    CHECK(c.peak_force == Approx(cf.peak * m_eff * v0 * w0).epsilon(0.01));
    CHECK(c.duration == Approx(cf.duration / w0).epsilon(0.01));
    CHECK(c.restitution == Approx(cf.restitution).epsilon(0.01));
}

} // namespace

TEST_SUITE("dem/contact_law") {
    TEST_CASE("elastic head-on collision: peak v0 √(k m_eff), duration π/ω0, e = 1") {
        check_against_closed_form(0.0, false);
        const double m_eff = 0.5 * 2650.0 * rockshed::units::pi * 1e-4;
        const Collision c = collide(0.0, false, NoTension::TotalForce, 1.0, 3.0);
        CHECK(c.peak_force == Approx(1.0 * std::sqrt(2e7 * m_eff)).epsilon(0.005));
        CHECK(c.duration == Approx(rockshed::units::pi * std::sqrt(m_eff / 2e7)).epsilon(0.005));
        CHECK(c.restitution == Approx(1.0).epsilon(0.005));
    }

    TEST_CASE("damped head-on collisions (h < 1) match the clamped closed form") {
        for (double h : {0.05, 0.2, 0.5, 0.9})
            check_against_closed_form(h, false);
    }

    TEST_CASE("underdamped restitution without the clamp is exp(−hπ/√(1−h²))") {
        // SpringOnly: the contact lasts until δ = 0, the classical result.
        for (double h : {0.1, 0.3}) {
            const Collision c = collide(h, false, NoTension::SpringOnly, 1.0, 3.0);
            CHECK(c.restitution ==
                  Approx(std::exp(-h * rockshed::units::pi / std::sqrt(1 - h * h))).epsilon(0.01));
        }
    }

    TEST_CASE("h >= 1: no rebound without tension clamp, the clamp's small rebound") {
        // With the dashpot allowed to pull (SpringOnly), an over/critically damped pair
        // never separates: the relative velocity decays to zero in contact.
        for (double h : {1.0, 2.0}) {
            const Collision c = collide(h, false, NoTension::SpringOnly, 1.0, 8.0);
            CAPTURE(h);
            CHECK(std::abs(c.restitution) < 1e-3);
            CHECK(c.final_overlap > 0.0);
        }
        // With the no-tension divider on the total force (the default, Fig. 2a), the
        // force reaches zero at finite time with δ > 0 and the discs part slowly:
        // e = e^{−2} at h = 1 (closed form), smaller for h = 2.
        check_against_closed_form(1.0, false);
        check_against_closed_form(2.0, false);
    }

    TEST_CASE("a disc hits a fixed disc: m_eff is the free disc's mass") {
        check_against_closed_form(0.0, true);
        check_against_closed_form(0.5, true);
    }
}
