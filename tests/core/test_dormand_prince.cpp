// The adaptive integrator's Dormand–Prince step and its dense output, against the closed
// form of a constant-area segment: v = v_c + (v0 − v_c) e^{−t/τ} (seed paper Sect. 5.1;
// docs/model.md).
#include "../../src/core/dormand_prince.hpp"

#include "model_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rockshed::core;
using namespace rockshed::core::model_detail;
using rockshed::test::paper_scene;

namespace {

/// The flat block (A' = D per metre, constant) and its exact state at t.
struct WallScene {
    ImpactModel model = paper_scene(BlockProfile::flat(1.0, 0.0), true);
    double c_area = model.density * model.wave_speed * 1.0; // ρ Vσ A', A' = D = 1 m
    double tau = model.mass / c_area;                       // M/(ρ Vσ A')
    double v_c = model.gravity_acceleration() * tau;        // g τ
    State exact(double t) const {
        const double v0 = model.impact_velocity;
        State s;
        s.v = v_c + (v0 - v_c) * std::exp(-t / tau);
        s.S = v_c * t + (v0 - v_c) * tau * -std::expm1(-t / tau);
        s.J = c_area * s.S; // ∫ ρ Vσ A' v dt
        return s;
    }
};

/// The largest error of the dense output of one step of h from t = 0, over θ = 0.1 … 0.9,
/// relative to v0 (v) and v0 τ (S).
double dense_error(const WallScene& w, double h) {
    const Equations eq(w.model);
    const State y0 = w.exact(0.0);
    const State k1 = eq.rate(y0, 0);
    const DpStep st = dormand_prince(eq, y0, k1, h, 0);
    const DenseOutput dense(y0, k1, st, h);
    double worst = 0.0;
    for (int i = 1; i < 10; ++i) {
        const double t = 0.1 * i * h;
        const State d = dense.at(t), x = w.exact(t);
        // Against fixed scales (v0; v0 τ for S): a local error, not relative to S ∝ t.
        const double v0 = w.model.impact_velocity;
        worst = std::max({worst, std::abs(d.v - x.v) / v0, std::abs(d.S - x.S) / (v0 * w.tau)});
    }
    return worst;
}

} // namespace

TEST_SUITE("core/dormand_prince") {

    TEST_CASE("a step is fifth order against the closed form of a wall") {
        const WallScene w;
        const Equations eq(w.model);
        const State y0 = w.exact(0.0);
        double previous = 0.0;
        for (double h : {0.05 * w.tau, 0.025 * w.tau}) {
            const DpStep st = dormand_prince(eq, y0, eq.rate(y0, 0), h, 0);
            const double error = std::abs(st.y.v - w.exact(h).v) / w.exact(h).v;
            if (previous > 0.0)
                CHECK(previous / error == doctest::Approx(64.0).epsilon(0.1)); // local O(h^6)
            previous = error;
            // A trial step (the solution only) is the same step.
            const State trial = dormand_prince<false>(eq, y0, eq.rate(y0, 0), h, 0);
            CHECK(trial.v == st.y.v);
            CHECK(trial.S == st.y.S);
            CHECK(trial.J == st.y.J);
            // The 7th stage is the rate at the step's end (first same as last).
            const State k7 = eq.rate(st.y, 0);
            CHECK(st.k7.v == k7.v);
            CHECK(st.k7.S == k7.S);
        }
    }

    TEST_CASE("the dense output passes through both ends of the step") {
        const WallScene w;
        const Equations eq(w.model);
        const State y0 = w.exact(0.0);
        const State k1 = eq.rate(y0, 0);
        const double h = 0.3 * w.tau;
        const DpStep st = dormand_prince(eq, y0, k1, h, 0);
        const DenseOutput dense(y0, k1, st, h);
        CHECK(dense.at(0.0).v == y0.v);
        CHECK(dense.at(0.0).S == y0.S);
        CHECK(dense.at(h).v == doctest::Approx(st.y.v).epsilon(1e-15));
        CHECK(dense.at(h).S == doctest::Approx(st.y.S).epsilon(1e-15));
        CHECK(dense.at(h).J == doctest::Approx(st.y.J).epsilon(1e-15));
        // Its slope at both ends is the rate there: k1 and k7 (a central difference).
        const double e = 1e-6 * h;
        CHECK((dense.at(e).S - dense.at(0.0).S) / e == doctest::Approx(k1.S).epsilon(1e-5));
        CHECK((dense.at(h).v - dense.at(h - e).v) / e == doctest::Approx(st.k7.v).epsilon(1e-5));
    }

    TEST_CASE("the dense output is of order 4: its error falls 32 times when h halves") {
        const WallScene w;
        const double coarse = dense_error(w, 0.1 * w.tau), fine = dense_error(w, 0.05 * w.tau);
        CHECK(coarse > 1e-9); // above round-off, so the ratio measures the order
        // Local error O(h^5): 2^5 = 32 (a cubic Hermite through the ends would give 16).
        CHECK(coarse / fine == doctest::Approx(32.0).epsilon(0.1));
        CHECK(fine < 1e-9);
    }
}
