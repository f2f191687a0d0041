#pragma once
// The adaptive integrator's step: Dormand–Prince 5(4) on the analytical model's equations
// (impact_equations.hpp), with its continuous extension (dense output). Private to
// rockshed::core (adaptive_integrator.cpp; tests/core/test_dormand_prince.cpp).
#include "impact_equations.hpp"

#include <cstddef>
#include <type_traits>

namespace rockshed::core::model_detail {

// ---------------------------------------------------------------------------------
// Dormand–Prince 5(4) (Dormand & Prince 1980, J. Comp. Appl. Math. 6:19–26; tableau
// as in Hairer, Nørsett & Wanner, Solving ODEs I, Table II.5.2). The 5th-order
// solution is propagated; the embedded 4th-order one gives the error estimate.
// ---------------------------------------------------------------------------------
struct DpStep {
    State y;
    State err;
    State k7; ///< the rate at y (the 7th stage, with the error only): the next step's k1
    State k3, k4, k5, k6; ///< the stages the dense output needs (with the error only)
};

/// One step of h from y, k1 the rate at y (eq.rate(y, seg): the previous step's k7, or the
/// same for every trial step of an event): with its error estimate, its 7th stage and the
/// stages of the dense output (DpStep), or (WithError false: an event's trial step) the
/// solution only.
template <bool WithError = true>
inline std::conditional_t<WithError, DpStep, State>
dormand_prince(const Equations& eq, const State& y, const State& k1, double h, std::size_t seg) {
    static constexpr double a21 = 1.0 / 5.0;
    static constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
    static constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
    static constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                            a54 = -212.0 / 729.0;
    static constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0,
                            a64 = 49.0 / 176.0, a65 = -5103.0 / 18656.0;
    static constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0,
                            b5 = -2187.0 / 6784.0, b6 = 11.0 / 84.0;
    // e = b(5th) − b(4th)
    static constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0,
                            e5 = -17253.0 / 339200.0, e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
    const State k2 = eq.rate(y + (h * a21) * k1, seg);
    const State k3 = eq.rate(y + (h * a31) * k1 + (h * a32) * k2, seg);
    const State k4 = eq.rate(y + (h * a41) * k1 + (h * a42) * k2 + (h * a43) * k3, seg);
    const State k5 =
        eq.rate(y + (h * a51) * k1 + (h * a52) * k2 + (h * a53) * k3 + (h * a54) * k4, seg);
    const State k6 = eq.rate(y + (h * a61) * k1 + (h * a62) * k2 + (h * a63) * k3 + (h * a64) * k4 +
                                 (h * a65) * k5,
                             seg);
    const State y5 =
        y + (h * b1) * k1 + (h * b3) * k3 + (h * b4) * k4 + (h * b5) * k5 + (h * b6) * k6;
    if constexpr (!WithError)
        return y5; // an event's trial step: the solution only
    else {
        const State k7 = eq.rate(y5, seg);
        const State err = (h * e1) * k1 + (h * e3) * k3 + (h * e4) * k4 + (h * e5) * k5 +
                          (h * e6) * k6 + (h * e7) * k7;
        return DpStep{y5, err, k7, k3, k4, k5, k6};
    }
}

/// The step's continuous extension of order 4 (Hairer, Nørsett & Wanner, Solving ODEs I,
/// Sect. II.6, the dense output of DOPRI5): y(θ h) for θ in [0, 1] from the step's stages,
/// in Horner form y0 + θ (c2 + (1 − θ)(c3 + θ (c4 + (1 − θ) c5))), which gives y0 at θ = 0
/// and y1 (to round-off) at θ = 1, with the rates k1 and k7 at both ends.
class DenseOutput {
  public:
    /// From a step of `h` from y0 with the rate k1 at y0 (a step with its error stage).
    DenseOutput(const State& y0, const State& k1, const DpStep& st, double h)
        : h_(h), y0_(y0), c2_(st.y + (-1.0) * y0) {
        // d_i (Hairer, Nørsett & Wanner, Sect. II.6, the dense output of DOPRI5)
        static constexpr double d1 = -12715105075.0 / 11282082432.0,
                                d3 = 87487479700.0 / 32700410799.0,
                                d4 = -10690763975.0 / 1880347072.0,
                                d5 = 701980252875.0 / 199316789632.0,
                                d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
        c3_ = h * k1 + (-1.0) * c2_;
        c4_ = c2_ + (-h) * st.k7 + (-1.0) * c3_;
        c5_ = h * (d1 * k1 + d3 * st.k3 + d4 * st.k4 + d5 * st.k5 + d6 * st.k6 + d7 * st.k7);
    }
    /// The state at hh in [0, h] from the step's start.
    State at(double hh) const {
        const double th = hh / h_, th1 = 1.0 - th;
        return y0_ + th * (c2_ + th1 * (c3_ + th * (c4_ + th1 * c5_)));
    }
    double step() const { return h_; }

  private:
    double h_;
    State y0_, c2_, c3_{}, c4_{}, c5_{};
};

} // namespace rockshed::core::model_detail
