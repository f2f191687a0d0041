#include "rockshed/core/finite_cushion.hpp"

#include "impact_equations.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/transmitted_force.hpp"
#include "wave_column.hpp"

#include <algorithm>
#include <cmath>

namespace rockshed::core {

using model_detail::num;
using units::pi;

const std::vector<CushionRegimeEntry>& cushion_regime_table() {
    static const std::vector<CushionRegimeEntry> table = {
        {CushionRegime::FirstWave, "first_wave",
         "the peak is the paper's first wave (the returning wave, the layer and the bearing "
         "add < 10 %)"},
        {CushionRegime::Reflected, "reflected",
         "the wave reflected from the slab raises the peak by 10 % or more"},
        {CushionRegime::QuasiStatic, "quasi_static",
         "the layer's reaction and the sand's bearing carry half the peak or more (a long "
         "pulse on the layer)"},
        {CushionRegime::ReachesSlab, "reaches_slab",
         "the block compacts the layer under it to h_c: a bounding force, not a prediction"},
    };
    return table;
}

const CushionRegimeEntry& cushion_regime_entry(CushionRegime kind) {
    for (const CushionRegimeEntry& e : cushion_regime_table())
        if (e.kind == kind)
            return e;
    throw ComputationError("unknown cushion regime");
}

namespace {

void check_constant(const char* key, double v, double lo, double hi, bool lo_closed,
                    bool hi_closed = false) {
    if (!((lo_closed ? v >= lo : v > lo) && (hi_closed ? v <= hi : v < hi)))
        throw ParameterError(key, std::string("finite-cushion constant ") + key + " = " + num(v) +
                                      " must be in " + (lo_closed ? "[" : "(") + num(lo) + ", " +
                                      num(hi) + (hi_closed ? "]" : ")"));
}

} // namespace

void FiniteCushionConstants::validate() const {
    check_constant("travel_speed_ratio", travel_speed_ratio, 0.0, 100.0, false);
    check_constant("dispersion", dispersion, 0.0, 0.5, false);
    check_constant("damping_length", damping_length, 0.0, 1e6, false);
    check_constant("spread_angle", spread_angle, 0.0, 0.5 * pi, false);
    check_constant("return_spread_angle", return_spread_angle, 0.0, 0.5 * pi, false);
    check_constant("flat_return_spread_angle", flat_return_spread_angle, 0.0, 0.5 * pi, false);
    check_constant("layer_stiffness_ratio", layer_stiffness_ratio, 0.0, 1e3, true);
    check_constant("compacted_fraction", compacted_fraction, 0.0, 1.0, false);
    check_constant("layer_lag", layer_lag, 0.0, 100.0, true);
    check_constant("friction_angle", friction_angle, 0.0, 0.5 * pi, true);
    check_constant("bearing_factor", bearing_factor, 0.0, 1e3, true);
    check_constant("bearing_mobilization", bearing_mobilization, 0.0, 10.0, true);
    check_constant("front_rise_ratio", front_rise_ratio, 0.0, 1.0, true);
    check_constant("footprint_spread", footprint_spread, 0.0, 100.0, true);
    check_constant("dispersion_thickness_exponent", dispersion_thickness_exponent, 0.0, 1.0, true);
    check_constant("subsonic_edge_exponent", subsonic_edge_exponent, 0.0, 10.0, true);
    check_constant("wall_reflection_excess", wall_reflection_excess, 0.0, 1.0, true);
    check_constant("flight_delay", flight_delay, 0.0, 100.0, true);
    check_constant("flight_round_trips", flight_round_trips, 0.0, 100.0, true);
    check_constant("flight_speed_ratio", flight_speed_ratio, 0.0, 1.0, true);
    check_constant("return_column_share", return_column_share, 0.0, 1.0, true, true);
    check_constant("path_shortening", path_shortening, 0.0, 1.0, false, true);
    check_constant("cap_return_column_share", cap_return_column_share, 0.0, 1.0, true, true);
}

FiniteCushionConstants calibrated_finite_cushion_constants(Dimension dim) {
    // bench/finite_cushion_fit --fit (docs/model.md, "The finite cushion"): 2D on
    // docs/slab/scenes.csv; 3D on data/slab3d/scenes.csv (the stiffer cushion, c = 100 m/s),
    // every constant but ζ, ℓ, φ, c_b and ε_m fitted there (docs/model.md: why they differ
    // from 2D), with the bearing resistance and the flat face's return β_f in the model; the
    // front's depth ε_r fitted in 2D with the others, 0 in 3D (there the loading Vσ is measured
    // on each cushion's flat block, which absorbs it: the fit gains nothing from it).
    FiniteCushionConstants c;
    c.compacted_fraction = 0.1; // ζ: a choice (no DEM scene calibrates it)
    c.layer_lag = 0.0;          // ℓ: none (one round trip fitted worse)
    // The bearing resistance (docs/model.md, "The bearing resistance"): the textbook
    // capacity (c_b = 1, no multiplier), mobilized linearly up to S = 0.1 B (Vesić 1973:
    // the settlement at the ultimate load of a loose-to-medium sand is about 5–15 % of B).
    c.bearing_factor = 1.0;       // c_b
    c.bearing_mobilization = 0.1; // ε_m
    // η: the footprint's spread of path lengths, off in both (docs/model.md, "The footprint's
    // spread of path lengths": the refits did not fix the short wide pulses it was meant for)
    c.footprint_spread = 0.0;
    if (dim == Dimension::Plane2D) {
        // φ: the sand of clumps of three discs (the grains' angle 25°, Table 1), loose
        c.friction_angle = 28.0 * pi / 180.0;             // φ [rad]
        c.travel_speed_ratio = 0.75104;                   // k_c
        c.dispersion = 0.21921;                           // κ
        c.damping_length = 1805.61;                       // λ [m]
        c.return_spread_angle = std::atan(0.363415);      // β_r
        c.flat_return_spread_angle = std::atan(0.268495); // β_f
        c.spread_angle = std::atan(0.652667); // β (median of the scenes' 90 % half-widths)
        c.layer_stiffness_ratio = 0.0254636;  // c_s
        c.front_rise_ratio = 0.0126301;       // ε_r: the front forms over δ = ε_r D
    } else {
        // φ: the sand of single spheres without rolling resistance (μ = tan 25°), loose
        c.friction_angle = 23.0 * pi / 180.0; // φ [rad]
        // One fit of every 3D constant below with the terms of the first contact, the slab's
        // reflection and the return, n held at its measured 1/4 (finite_cushion_fit --fit
        // --hold-edge: docs/model.md, "Calibration and validation: 3D"); χ stays off (a
        // constant χ keeps the return slow under a deep block), the cushion's flight off (it
        // acts on no scene of the study with these constants)
        c.travel_speed_ratio = 0.908788423;                 // k_c: the front over the loading Vσ
        c.dispersion = 0.291775028;                         // κ: on a column as thick as D is wide
        c.damping_length = 2485.64243;                      // λ [m]
        c.return_spread_angle = std::atan(0.473281264);     // β_r
        c.flat_return_spread_angle = std::atan(0.25667725); // β_f
        c.spread_angle = std::atan(1.20293056);             // β (median of the scenes' 90 % radii)
        c.layer_stiffness_ratio = 0.0291880302;             // c_s
        // n: the subsonic edge's share, measured on the DEM's caps while their contact grows
        // (scripts/first_wave_3d.py; docs/model.md "The first contact's impedance in 3D"); free
        // in the fit it goes to 0.276 for the same counts
        c.subsonic_edge_exponent = 0.25;
        c.wall_reflection_excess = 0.260040571; // ε_w: the slab's reflection over the doubling
        c.return_column_share = 0.511414618;    // ψ: the flat face's unspread share of the return
        // p: the travel time's spread grows as T^(1 − p), κ (D/T)^p; ψ_c: the return's floor
        // on the footprint that is not flat (a cap's); both fitted with the others (docs/model.md,
        // "The travel time's spread grows slower than the travel", "The return onto a cap")
        c.dispersion_thickness_exponent = 0.890036957;
        c.cap_return_column_share = 0.321667867;
    }
    return c;
}

FiniteCushionValidity finite_cushion_validity(Dimension dim) {
    FiniteCushionValidity v; // the calibrated scenes' ranges (docs/model.md)
    v.max_pulse_ratio = 5.0;
    v.min_pulse_duration = 5e-3;
    v.min_size_ratio = 0.5;
    v.max_size_ratio = 4.0;
    // μ: the heaviest block whose S each study confirms (docs/model.md, "Validity"): 2D the
    // study's largest, sect3_D0.5 (6.94; its S on the safe side); 3D the 5 t flat block on
    // 0.5 m (3.76, to 3.8), the 10 t blocks (7.45–7.49) sinking 1.5–2.6 times deeper
    v.max_mass_ratio = dim == Dimension::Plane2D ? 6.94 : 3.8;
    v.calibrated = true;
    return v;
}

namespace {

/// The bearing capacity's factors for one sand and dimension (docs/model.md, "The bearing
/// resistance"), so that q_b = gamma_term B + depth_term S (1 + depth_coefficient k(S/B)).
struct BearingFactors {
    double gamma_term = 0.0;        ///< ½ γ N_γ s_γ [N/m³]
    double depth_term = 0.0;        ///< γ N_q s_q [N/m³]
    double depth_coefficient = 0.0; ///< 2 tan φ (1 − sin φ)² [-]

    double mobilization = 0.0; ///< ε_m: S/B at which q_b is mobilized [-] (0: at once)

    /// q_b [Pa] of a footing B [m] wide at the depth S [m].
    double pressure(double B, double S) const {
        if (!(B > 0.0))
            return 0.0;
        const double r = std::max(S, 0.0) / B;
        const double k = r <= 1.0 ? r : std::atan(r); // Hansen (1970): S/B, atan(S/B) beyond B
        return gamma_term * B + depth_term * std::max(S, 0.0) * (1.0 + depth_coefficient * k);
    }
    /// The mobilized share m of q_b at the depth S [m] under a footing B [m] wide: linear
    /// in S/B up to ε_m, then all of it [-].
    double mobilized(double B, double S) const {
        return mobilization > 0.0 ? std::min(1.0, std::max(S, 0.0) / (mobilization * B)) : 1.0;
    }
};

BearingFactors bearing_factors(double unit_weight, double phi, Dimension dim) {
    const double t = std::tan(phi);
    const double sq = std::tan(0.25 * pi + 0.5 * phi);
    const double Nq = std::exp(pi * t) * sq * sq; // Prandtl–Reissner N_q (Vesić 1973)
    const double Ng = 2.0 * (Nq + 1.0) * t;       // Vesić (1973): N_γ = 2 (N_q + 1) tan φ
    // De Beer (1970) shape factors, B/L = 1 for a circle, 0 for a strip (Vesić 1975)
    const bool circle = dim == Dimension::Axisymmetric3D;
    const double s_q = circle ? 1.0 + t : 1.0;
    const double s_g = circle ? 0.6 : 1.0;
    const double one_minus_sin = 1.0 - std::sin(phi);
    BearingFactors f;
    f.gamma_term = 0.5 * unit_weight * Ng * s_g; // ½ γ B N_γ s_γ d_γ, d_γ = 1
    f.depth_term = unit_weight * Nq * s_q;       // γ S N_q s_q d_q (Terzaghi 1943)
    f.depth_coefficient = 2.0 * t * one_minus_sin * one_minus_sin; // Hansen (1970) d_q
    return f;
}

} // namespace

double bearing_pressure(double width, double depth, double unit_weight, double friction_angle,
                        Dimension dim) {
    return bearing_factors(unit_weight, friction_angle, dim).pressure(width, depth);
}

double front_area(const BlockProfile& profile, Dimension dim, double penetration, double depth) {
    if (!(penetration > 0.0))
        return 0.0;
    // A_e = (Vd(S) − Vd(S − δ))/δ: each element's push ramps up linearly over δ past its touch
    const double trail = penetration - depth;
    const double behind = trail > 0.0 ? profile.displaced_volume(trail, dim) : 0.0;
    return (profile.displaced_volume(penetration, dim) - behind) / depth;
}

double front_rise_peak_ratio(double beta) {
    if (!(beta > 0.0))
        return 1.0;
    // F/(ρ Vσ v0 A) = (S/δ)(1 − β (S/δ)²/2) up to S = δ, then ρ Vσ A v falling: the peak at
    // S = δ when its slope 1 − (3/2) β (S/δ)² is still ≥ 0 there (β ≤ 2/3), else inside.
    if (beta <= 2.0 / 3.0)
        return 1.0 - 0.5 * beta;
    return 2.0 / 3.0 * std::sqrt(2.0 / (3.0 * beta));
}

double subsonic_edge_factor(double edge_mach, double exponent) {
    if (!(exponent > 0.0) || edge_mach >= 1.0)
        return 1.0; // off, or the acoustic stage: the edge outruns the wave (ρ Vσ v)
    if (!(edge_mach > 0.0))
        return 0.0;
    // M^n; the calibrated n = 1/4 as two square roots (within an ulp of pow, a fifth of its
    // time: the Monte Carlo pays it twice a step while a rounded contact grows)
    return exponent == 0.25 ? std::sqrt(std::sqrt(edge_mach)) : std::pow(edge_mach, exponent);
}

double footprint_path_spread(double half_width, double column, Dimension dim) {
    if (!(half_width > 0.0))
        return 0.0;
    if (!(column > 0.0))
        return HUGE_VAL; // no column left: every path is infinitely longer than h
    const double a = half_width / column;
    if (dim == Dimension::Axisymmetric3D) {
        // r² uniform on [0, b²]: Var √(1 + u) for u uniform on [0, q], in a form without
        // cancellation: q² (s² + 4 s + 1) / (18 (s + 1)⁴), s = √(1 + q)
        const double q = a * a, s = std::sqrt(1.0 + q);
        return q * std::sqrt(s * s + 4.0 * s + 1.0) / (std::sqrt(18.0) * (s + 1.0) * (s + 1.0));
    }
    // r uniform on [0, b]: E f = (a √(1 + a²) + asinh a)/(2a), E f² = 1 + a²/3; below
    // a = 0.1 the series a⁴/45 − a⁶/105 + 8 a⁸/1575 (the difference loses its digits there)
    const double a2 = a * a;
    if (a < 0.1)
        return std::sqrt(a2 * a2 * (1.0 / 45.0 - a2 / 105.0 + 8.0 * a2 * a2 / 1575.0));
    const double mean = (a * std::sqrt(1.0 + a2) + std::asinh(a)) / (2.0 * a);
    return std::sqrt(std::max(0.0, 1.0 + a2 / 3.0 - mean * mean));
}

double footprint_dispersion(double kappa, double eta, double half_width, double column,
                            double thickness, Dimension dim) {
    if (!(eta > 0.0))
        return kappa; // off: the kernel's κ alone
    // The footprint's spread as a time, g τ(S) = g h/(k_c Vσ), over τ(0) = T/(k_c Vσ)
    const double geometric =
        eta * footprint_path_spread(half_width, column, dim) * std::max(column, 0.0) / thickness;
    if (!std::isfinite(geometric))
        return 0.5;
    return std::min(0.5, std::hypot(kappa, geometric));
}

double thickness_dispersion(double kappa, double exponent, double thickness, double reference) {
    if (!(exponent > 0.0))
        return kappa; // off: the spread ∝ τ on every column
    // sd τ(0) κ (L/T)^p ∝ T^(1 − p): p = 1/2 the central limit, a variance ∝ the layers crossed
    const double k = kappa * std::pow(reference / thickness, exponent);
    return std::isfinite(k) ? std::min(0.5, k) : 0.5;
}

bool cushion_takes_off(double time, double wave_peak_time, double delay, double velocity,
                       double min_velocity) {
    // The layer has unloaded (its wave n_a round trips past its peak on the slab) under a block
    // still moving down: the cushion's elastic rebound has lifted it off the slab (the 3D DEM's
    // base force falls to a few per cent of the cushion's weight), and an airborne layer without
    // confinement carries nothing (a granular medium's strength needs its confining stress:
    // the bearing capacity's γ terms, Terzaghi 1943, vanish with the effective stress).
    return delay > 0.0 && wave_peak_time >= 0.0 && velocity > 0.0 && velocity > min_velocity &&
           time >= wave_peak_time + delay;
}

double travel_column(double thickness, double penetration, double path_shortening) {
    // The column crossed: T less the share χ of S that the block's descent takes off the path
    // (χ = 1: the geometric column T − S; χ < 1: the compacted sand carried down with the
    // face is crossed too, as in a 1D column where the wave crosses the same mass, T, at any S)
    return std::max(thickness - path_shortening * penetration, 0.0);
}

double returning_share_with_column(double spread_share, double column_share) {
    // The share that comes back along the column under the face is not spread on the way:
    // the spread share φ never falls below it (ψ = 0: φ ≥ 0 itself, exact)
    return std::max(spread_share, column_share);
}

double reaches_slab_bound(double mass, double velocity, double entry_force, double compacted,
                          double g) {
    // ½ (F_b − F0) h_c = ½ M v² + M g h_c, the F0 h_c work left out (so an upper bound of a
    // linear rise from F0): F_b = F0 + M v²/h_c + 2 M g.
    return entry_force + mass * velocity * velocity / compacted + 2.0 * mass * g;
}

namespace {

using wave_detail::KernelShape;
using wave_detail::relaxation_weight;
using wave_detail::TravelKernel;

/// The step and the run's length (docs/model.md): dt ≤ τ(0)/N, ≤ 15 θ/N, ≤ τ_b/N and
/// ≤ π/(N ω_c), ω_c the layer's angular frequency at its stiffest (T − S = h_c).
struct FiniteStep {
    double dt = 0.0;
    std::size_t steps = 0;
    double second_wave_end = 0.0;
    bool truncated = false; ///< the run is cut at max_steps
    double creep_end = 0.0; ///< a block still moving down may end the run from then [s]
    double t_end = 0.0;     ///< the run's end [s] (its last sample lies up to a step past it)
};

FiniteStep finite_step(const FiniteCushionDefinition& d, const ImpactSummary& fw, double tau0,
                       const KernelShape& kernel) {
    const ImpactModel& m = d.model;
    const FiniteCushionConstants& k = d.constants;
    const double N = d.settings.steps_per_travel;
    const double a_max = m.block.profile.max_projected_area(m.block.dimension);
    const double E = k.layer_stiffness_ratio * m.density * m.wave_speed * m.wave_speed;
    const double hc = k.compacted_fraction * m.thickness;
    const double omega_c = std::sqrt(E * a_max / (hc * m.mass));
    const double tau_b = m.mass / (m.density * m.wave_speed * a_max);
    FiniteStep st;
    st.dt = std::min({tau0 / N, 15.0 * kernel.lag_time / N, tau_b / N});
    if (omega_c > 0.0)
        st.dt = std::min(st.dt, pi / (N * omega_c));
    // Long enough for the first wave and two round trips after it; and, where the layer can
    // carry a peak (its quasi-static peak v0 √(k0 M) at least half the first wave's), for
    // its quarter period too (3 √(M/k0) > π/2 √(M/k0)). Otherwise a block still creeping
    // then (as the paper's first wave does) ends there: nothing later can reach the peaks.
    const double k0 = E * a_max / m.thickness;
    double t_end = fw.first_wave_duration + 4.0 * tau0;
    st.creep_end = t_end;
    if (k0 > 0.0 && m.impact_velocity * std::sqrt(k0 * m.mass) >= 0.5 * fw.peak_force) {
        t_end = std::max(t_end, 3.0 * std::sqrt(m.mass / k0));
        st.creep_end = HUGE_VAL;
    }
    const double steps_needed = std::ceil(t_end / st.dt);
    // A run longer than the bound is cut there and says so (the block is then still moving
    // after max_steps steps: a case far outside the calibrated range).
    st.truncated = !(steps_needed <= static_cast<double>(d.settings.max_steps));
    st.steps = st.truncated ? static_cast<std::size_t>(d.settings.max_steps)
                            : static_cast<std::size_t>(steps_needed);
    st.second_wave_end = fw.time_to_peak + 4.0 * tau0;
    st.t_end = t_end;
    return st;
}

/// The block on the shortening wave column and the layer's reaction.
class FiniteColumn {
  public:
    struct Forces {
        double block = 0.0, layer = 0.0, wave_part = 0.0, returning = 0.0, transmitted = 0.0;
        double bearing = 0.0;          ///< R_b
        double transmitted_wave = 0.0; ///< F_t's part from the wave (without K ∗ R_s)
    };

    FiniteColumn(const FiniteCushionDefinition& d, const KernelShape& kernel, double tau0,
                 double dt, std::size_t steps)
        : profile_(d.model.block.profile), dim_(d.model.block.dimension),
          c_(d.model.density * d.model.wave_speed), // Z = ρ Vσ A' (Sect. 5.1)
          E_(d.constants.layer_stiffness_ratio * d.model.density * d.model.wave_speed *
             d.model.wave_speed), // E_L = c_s ρ Vσ²
          T_(d.model.thickness), g_(d.model.gravity_acceleration()),
          inverse_mass_(1.0 / d.model.mass), mass_(d.model.mass),
          amplitude_(std::exp(-d.model.thickness / d.constants.damping_length)),
          tan_beta_(std::tan(d.constants.return_spread_angle)),
          tan_beta_flat_(std::tan(d.constants.flat_return_spread_angle)),
          lag_round_trips_(d.constants.layer_lag),
          wall_gain_(1.0 + d.constants.wall_reflection_excess), dt_(dt),
          speed_(d.constants.travel_speed_ratio * d.model.wave_speed),
          lag_total_(tau0 - kernel.delay), shortening_(d.constants.path_shortening),
          column_top_(T_ / shortening_), column_share_(d.constants.return_column_share),
          cap_share_(d.constants.cap_return_column_share),
          down_(kernel.delay, kernel.lag_time, dt, steps + 1),
          static_(kernel.delay, kernel.lag_time, dt, steps + 1),
          up_(kernel.delay, kernel.lag_time, dt, steps + 1), v_(d.model.impact_velocity) {
        const double cb = d.constants.bearing_factor;
        bearing_on_ = cb > 0.0;
        if (bearing_on_) { // R_b = c_b q_b A': the factors scaled by c_b once
            bearing_ = bearing_factors(d.model.density * g_, d.constants.friction_angle, dim_);
            bearing_.gamma_term *= cb, bearing_.depth_term *= cb;
            bearing_.mobilization = d.constants.bearing_mobilization;
        }
        static_on_ = layer_ || bearing_on_;
        // n: the contact's elements wetted behind a subsonic edge push with M_e^n of ρ Vσ v
        edge_exponent_ = d.constants.subsonic_edge_exponent;
        edge_on_ = edge_exponent_ > 0.0;
        share_per_step_ = d.settings.edge_share_per_step;
        inverse_wave_speed_ = 1.0 / d.model.wave_speed;
        edge_area_ = here_.area; // a flat face is wetted at once: all of it pushes
        set_delay_scale();
        // δ = ε_r D: the front's depth, from the block's width (2D: A'max; 3D: its diameter)
        const double a_max = profile_.max_projected_area(dim_);
        rise_depth_ = d.constants.front_rise_ratio *
                      (dim_ == Dimension::Plane2D ? a_max : 2.0 * std::sqrt(a_max / pi));
        rise_on_ = rise_depth_ > 0.0;
        if (rise_on_) // A_e's kinks: δ below each step of A' (the flat face at S = 0 among them)
            for (std::size_t i = 0; i < profile_.segments().size(); ++i)
                if (const double z = profile_kink(i);
                    contact_at(z).area - (z > 0.0 ? contact_at(z - 1e-9 * T_).area : 0.0) >
                    1e-9 * a_max) {
                    if (z > 0.0)
                        front_kinks_.push_back(z); // the step itself (A_e's slope jumps up)
                    front_kinks_.push_back(z + rise_depth_);
                }
        std::sort(front_kinks_.begin(), front_kinks_.end());
    }

    /// The forces at step n (time n dt) from the block's state and the kernels' history.
    [[gnu::always_inline]] Forces forces_at(std::size_t n) const { // inline: in the steps
        const Contact here = here_;
        // The three kernels are fed in lockstep: one look-up for all three.
        const TravelKernel::Tap now = down_.tap(wave_detail::step_position(n), delay_steps(S_));
        Forces f;
        f.transmitted_wave = 2.0 * amplitude_ * down_.at(now);
        // The slab's load of the wave, (1 + ε_w) times the doubling (exactly it when ε_w = 0)
        const double wall = f.transmitted_wave * wall_gain_;
        if (airborne_) [[unlikely]] { // the cushion in flight: no contact force on the block
            f.transmitted = static_on_ ? wall + static_.at(now) : wall;
            return f;
        }
        // Without a layer (c_s = 0) R_s and its kernel stay 0: neither is computed.
        f.transmitted = static_on_ ? wall + static_.at(now) : wall;
        f.returning = returning(up_.at(now), S_, here.radius);
        f.layer = R_;
        f.bearing = bearing(v_, S_, here, 2.0 * f.returning + R_);
        const double Z = c_ * (rise_on_ ? front_ * edge_ratio_ : edge_on_ ? edge_area_ : here.area);
        f.wave_part = std::max(0.0, Z * v_ + 2.0 * f.returning);
        f.block = std::max(0.0, f.wave_part + f.layer + f.bearing);
        return f;
    }

    /// The forces at step n, fed into the kernels.
    Forces step_forces(std::size_t n) {
        const Forces f = forces_at(n);
        down_.push(std::max(0.0, f.wave_part - f.returning));
        if (static_on_)
            static_.push(f.layer + f.bearing); // carried, not reflected
        up_.push(0.5 * f.transmitted_wave);
        return f;
    }

    /// M dv/dt = M g − Z v − 2 N_u − R_s − R_b over the step, exact for Z, N_u, R_s, R_b
    /// held at the step's midpoint (second order); S by the trapezoidal rule, P likewise.
    void advance_block(std::size_t n) {
        const double v_old = v_, S_old = S_;
        const double S_mid = S_ + 0.5 * v_ * dt_;
        const Contact mid = contact_at(S_mid);
        const Contact old = here_;     // the footprint at the step's start
        const double A_old = old.area; // A'(S) at the step's start
        const LayerStep layer = layer_ ? layer_step(A_old, S_mid) : LayerStep{};
        // Z over the step: c ΔVd/ΔS on the predicted path S → S + v dt, ΔVd by Simpson's
        // rule on A' (A' from the contact radius, no trigonometry).
        const double S_pred = S_ + v_ * dt_;
        const double Z_step =
            rise_on_   ? front_impedance(S_mid, S_pred) * edge_ratio_ // ρ Vσ A_e, front over δ
            : edge_on_ ? edge_impedance(A_old, mid.area, S_pred)      // ρ Vσ A_n, the edge's
            : v_ > 0.0 ? c_ * simpson_mean(A_old, mid.area, projected_area(S_pred))
                       : c_ * mid.area;
        const double Nu =
            returning(up_.delayed_by(wave_detail::step_position(n) + 0.5, delay_steps(S_mid)),
                      S_mid, mid.radius);
        const double Rs = layer.target + (R_ - layer.target) * layer.half_decay;
        const double Rb = bearing(v_, S_mid, mid, 2.0 * Nu + Rs);
        // in contact, pushing (no tension); the cushion in flight pushes nothing
        if (!airborne_ && Z_step * v_ + 2.0 * Nu + Rs + Rb > 0.0) {
            const double x = Z_step * dt_ * inverse_mass_;
            const double q = relaxation_weight(x);
            v_ = v_ * (1.0 - x * q) + (g_ - (2.0 * Nu + Rs + Rb) * inverse_mass_) * dt_ * q;
        } else {
            v_ += g_ * dt_;
        }
        S_ += 0.5 * (v_old + v_) * dt_;
        here_ = contact_at(S_);
        if (edge_on_) {
            advance_edge(old, S_old, 0.5 * (v_old + v_));
            edge_half_dv_ = 0.5 * (v_ - v_old);
        }
        if (rise_on_)
            advance_front(S_old);
        if (layer_)
            advance_layer(layer, A_old, S_old);
    }

    double penetration() const { return S_; }
    double velocity() const { return v_; }
    /// The cushion takes off: in flight the block feels no force.
    void take_off() { airborne_ = true; }
    /// The cushion lands under the block at its depth now, loosened by its flight: the layer's
    /// strain integral starts anew there (P = R_s = 0) and the bearing mobilizes again over
    /// ε_m B from there (the same settlement a footing needs, Vesić 1973); Z v acts at once.
    void land() {
        airborne_ = false;
        P_ = 0.0, R_ = 0.0;
        mobilized_from_ = S_;
    }
    /// A'(S) [m² | m]
    double projected_area(double S) const { return contact_at(S).area; }
    /// The first kink of A_e (a step of A', or one a depth δ above) in (S0, S1], or a negative
    /// value when there is none or the front is off [m].
    double front_kink_between(double S0, double S1) const {
        for (const double z : front_kinks_)
            if (z > S0 && z <= S1)
                return z;
        return -1.0;
    }
    /// ρ Vσ A_e at the depth S [kg/s | kg/(s m)] (the front on).
    double front_impedance_at(double S) const { return c_ * front(S) * edge_ratio_; }
    /// The contact's impedance now: ρ Vσ A' (ρ Vσ A_e with the front over δ, ρ Vσ A_n with the
    /// subsonic edge's share) [kg/s | kg/(s m)]
    double impedance_here() const {
        return c_ * (rise_on_ ? front_ * edge_ratio_ : edge_on_ ? edge_area_ : here_.area);
    }
    double step() const { return dt_; } ///< [s]
    /// Doubles the step from now on (the kernels keep every other sample: the step index
    /// n, even, becomes n/2).
    void double_step() {
        down_.double_step(), static_.double_step(), up_.double_step();
        dt_ *= 2.0;
        edge_half_dv_ *= 2.0; // ½ a dt at the doubled step
        set_delay_scale();
    }

  private:
    struct Contact {
        double area;   // A' (Z = ρ Vσ A') [m² | m]
        double radius; // footprint half-width (3D: radius) [m]
    };
    /// The bearing resistance R_b at the depth S, footprint `at` (rigid-plastic): the
    /// capacity c_b q_b(2 b, S) A'(S) while the block moves down; at rest or moving up what
    /// holds the block against gravity and the other forces `others`, within [0, capacity]
    /// (the sand does not pull the block down, nor push it up) [N | N/m].
    double bearing(double v, double S, const Contact& at, double others) const {
        if (!bearing_on_)
            return 0.0;
        const double B = 2.0 * at.radius;
        const double capacity =
            bearing_.pressure(B, S) * bearing_.mobilized(B, S - mobilized_from_) * at.area;
        return v > 0.0 ? capacity : std::clamp(mass_ * g_ - others, 0.0, capacity);
    }
    /// The profile's kinks (A_n's pieces, A_e's steps): the surface S = 0, then each segment's
    /// foot after the first, read in place (no list built per run) [m].
    double profile_kink(std::size_t i) const { return i == 0 ? 0.0 : profile_.segments()[i].z_lo; }
    /// Whether a kink of the profile lies in (S0, S1).
    bool edge_kink_between(double S0, double S1) const {
        for (std::size_t i = 0; i < profile_.segments().size(); ++i)
            if (profile_kink(i) > S0 && profile_kink(i) < S1)
                return true;
        return false;
    }
    /// The pushing share ∫ f dA' of the contact wetted from S0 (footprint `from`) to S1 > S0
    /// (footprint `to`) at the block's velocity v, f = subsonic_edge_factor of the edge's
    /// speed M_e = v (Δb/ΔS)/Vσ on each piece between the profile's kinks; a step of A' at a
    /// kink is wetted at once (f = 1) [m² | m].
    double edge_growth(double S0, Contact from, double S1, Contact to, double v) const {
        double sum = 0.0;
        const auto piece = [&](double z0, const Contact& c0, double z1, const Contact& c1) {
            if (c1.area > c0.area && z1 > z0)
                sum += subsonic_edge_factor(v * (c1.radius - c0.radius) / (z1 - z0) *
                                                inverse_wave_speed_,
                                            edge_exponent_) *
                       (c1.area - c0.area);
        };
        for (std::size_t i = 0; i < profile_.segments().size(); ++i) {
            const double z = profile_kink(i);
            if (!(z > S0 && z < S1))
                continue;
            const Contact left = contact_at(std::nextafter(z, 0.0)), at = contact_at(z);
            piece(S0, from, z, left);
            sum += std::max(0.0, at.area - left.area); // the step of A' at the kink
            S0 = z, from = at;
        }
        piece(S0, from, S1, to);
        return sum;
    }
    /// The mean share f̄ = ∫ f dA'/ΔA' of the elements wetted on one piece (no kink between)
    /// from the half-width b0 at S0 to b1 at S1 > S0 at the velocity v: f of M_e = v (Δb/ΔS)/Vσ,
    /// the piece's one edge speed (edge_growth's, divided by ΔA' already) [-].
    double piece_share(double S0, double b0, double S1, double b1, double v) const {
        // v/(Vσ ΔS) first: its division needs neither b1 (a square root on an arc) nor f
        return subsonic_edge_factor((b1 - b0) * (v * inverse_wave_speed_ / (S1 - S0)),
                                    edge_exponent_);
    }
    /// A_n/A' at S_ [-] (1 where nothing is wetted yet).
    double edge_ratio() const { return here_.area > 0.0 ? edge_area_ / here_.area : 1.0; }
    /// Z over the step with the subsonic edge's share: ρ Vσ (A_n + f̄ (mean A' − A'(S))) on the
    /// predicted path S → S_pred, mean A' by Simpson's rule, f̄ the mean share of the elements
    /// wetted on it; at rest or moving up ρ Vσ A_n/A' times A' at the middle. With one share a
    /// step (FiniteCushionSettings::edge_share_per_step) and no kink on the path, f̄ is kept
    /// for A_n's growth over the step (advance_edge).
    double edge_impedance(double A_old, double A_mid, double S_pred) const {
        kept_share_ = -1.0;
        if (!(v_ > 0.0))
            return c_ * edge_ratio() * A_mid;
        const Contact end = contact_at(S_pred);
        const double grown = end.area - A_old;
        if (!(grown > 0.0))
            return c_ * edge_area_;
        // the elements wetted on the step at its middle velocity, from the last step's
        // velocity change (second order; f ∝ v^n changes fast for a slow block)
        const double v_mid = std::max(0.0, v_ + edge_half_dv_);
        double share;
        if (edge_kink_between(S_, S_pred)) {
            share = edge_growth(S_, here_, S_pred, end, v_mid) / grown;
        } else {
            share = piece_share(S_, here_.radius, S_pred, end.radius, v_mid);
            if (share_per_step_)
                kept_share_ = share;
        }
        return c_ * (edge_area_ + share * (simpson_mean(A_old, A_mid, end.area) - A_old));
    }
    /// A_n to the step's end (S advanced from S_old, the footprint from `old`): the elements
    /// wetted over the step, with the predictor's share f̄ where it was kept and no kink lies on
    /// the step (the share at S − S_pred = O(dt²) off the path and v_mid's O(dt²): A_n within
    /// O(dt³) a step, second order), else edge_growth at the velocity v; a receding contact
    /// keeps its mix (A_n/A' held).
    void advance_edge(const Contact& old, double S_old, double v) {
        if (S_ > S_old && here_.area > old.area)
            edge_area_ += kept_share_ >= 0.0 && !edge_kink_between(S_old, S_)
                              ? kept_share_ * (here_.area - old.area)
                              : edge_growth(S_old, old, S_, here_, v);
        else if (here_.area < old.area)
            edge_area_ = (old.area > 0.0 ? edge_area_ / old.area : 1.0) * here_.area;
        kept_share_ = -1.0;
        if (rise_on_) // the front's A_e takes A_n/A' every step
            edge_ratio_ = edge_ratio();
    }
    /// A_e at the depth S [m² | m] (front_area: the profile's closed-form Vd, exact).
    double front(double S) const { return front_area(profile_, dim_, S, rise_depth_); }
    /// dA_e/dS = (A'(S) − A'(S − δ))/δ at the depth S where the footprint is `area` [m | -].
    double front_slope(double S, double area) const {
        return (area - (S > rise_depth_ ? projected_area(S - rise_depth_) : 0.0)) / rise_depth_;
    }
    /// A_e to the step's end: from A_e at the predicted end S_pred (front_area, exact, kept by
    /// front_impedance) and its slope, A_e(S) ≈ A_e(S_pred) + (S − S_pred) dA_e/dS (S − S_pred
    /// is O(dt²)); front_area itself where no prediction was kept or a kink lies between.
    void advance_front(double S_old) {
        const double lo = std::min(S_, predicted_S_), hi = std::max(S_, predicted_S_);
        if (predicted_from_ == S_old && front_kink_between(lo, hi) < 0.0)
            front_ = predicted_front_ + (S_ - predicted_S_) * front_slope(S_, here_.area);
        else
            front_ = front(S_);
        predicted_from_ = -1.0;
    }
    /// Z over the step with the front: ρ Vσ times Simpson's rule on A_e over the predicted path
    /// S → S_pred, A_e exact at its ends and middle (front_area); at rest or moving up A_e at
    /// the middle.
    double front_impedance(double S_mid, double S_pred) const {
        if (!(v_ > 0.0))
            return c_ * front(S_mid);
        const double Sk = front_kink_between(S_, S_pred);
        if (!(Sk > 0.0 && Sk < S_pred)) {
            const double e1 = front(S_pred);
            predicted_from_ = S_, predicted_S_ = S_pred, predicted_front_ = e1;
            return c_ * simpson_mean(front_, front(S_mid), e1);
        }
        // Simpson's rule on each side of A_e's kink (A_e smooth on each), A_e exact
        const double a_k = front(Sk), w = (Sk - S_) / (S_pred - S_);
        return c_ * (w * simpson_mean(front_, front(0.5 * (S_ + Sk)), a_k) +
                     (1.0 - w) * simpson_mean(a_k, front(0.5 * (Sk + S_pred)), front(S_pred)));
    }
    /// The layer over one step: R_s relaxes to `target` = E_L P with the lag 2τ(S) ℓ (held
    /// at the midpoint), e^{−dt/(2 lag)} per half step (0 without a lag).
    struct LayerStep {
        double target = 0.0, lag = 0.0, half_decay = 0.0;
    };
    LayerStep layer_step(double A_old, double S_mid) const {
        LayerStep l;
        l.target = E_ * (P_ + A_old / std::max(T_ - S_, 1e-12 * T_) * 0.5 * v_ *
                                  dt_); // dP/dS = A'/(T − S)
        l.lag = lag_round_trips_ * 2.0 * std::max(T_ - S_mid, 0.0) * inverse_speed_;
        l.half_decay = l.lag > 0.0 ? std::exp(-0.5 * dt_ / l.lag) : 0.0;
        return l;
    }
    /// P and R_s to the step's end (S advanced from S_old): dP = dVd/(T − S) at the step's
    /// middle depth, dVd by Simpson's rule on A'; without a lag R_s = E_L P at the step's
    /// end, else the lag over the whole step.
    void advance_layer(const LayerStep& l, double A_old, double S_old) {
        const double S_half = 0.5 * (S_old + S_);
        P_ += simpson_mean(A_old, projected_area(S_half), here_.area) * (S_ - S_old) /
              std::max(T_ - S_half, 1e-12 * T_);
        P_ = std::max(P_, 0.0);
        R_ = l.lag > 0.0 ? l.target + (R_ - l.target) * l.half_decay * l.half_decay : E_ * P_;
    }
    Contact contact_at(double depth) const {
        if (depth < 0.0) // above the surface; at S = 0 a flat face is wetted (the right limit)
            return {0.0, 0.0};
        const double b = profile_.radius_on_segment(depth, segment_holding(depth));
        return Contact{dim_ == Dimension::Plane2D ? 2.0 * b : pi * b * b, b};
    }
    /// BlockProfile::segment_index (the last segment whose foot is at or above `depth`),
    /// searched from the segment found before: the block moves little in a step.
    std::size_t segment_holding(double depth) const {
        const std::vector<ProfileSegment>& segs = profile_.segments();
        std::size_t i = segment_;
        while (i > 0 && depth < segs[i].z_lo)
            --i;
        while (i + 1 < segs.size() && depth >= segs[i + 1].z_lo)
            ++i;
        segment_ = i;
        return i;
    }
    /// The mean of A' over [a, b] by Simpson's rule from A'(a), A'((a + b)/2), A'(b) [m² | m].
    static double simpson_mean(double area_a, double area_mid, double area_b) {
        return (area_a + 4.0 * area_mid + area_b) * (1.0 / 6.0);
    }
    /// The delay line's delay for the column under the block, travel_column(T, S, χ) =
    /// T − χ S thick: τ(S) = (T − χ S)/(k_c Vσ) less the lags' fixed mean, never negative
    /// [steps]. χ is folded into the factors, (T/χ − S) χ/(k_c Vσ dt): at χ = 1 the
    /// operations of T − S (bit for bit), and no product more per step.
    double delay_steps(double depth) const {
        return std::max(0.0, std::max(column_top_ - depth, 0.0) * delay_scale_ - lag_steps_);
    }
    /// delay_steps's factors for the step dt_: χ/(k_c Vσ dt) [1/m] and the lags' mean in steps
    void set_delay_scale() {
        delay_scale_ = shortening_ / (speed_ * dt_);
        lag_steps_ = lag_total_ / dt_;
    }
    /// N_u from the up kernel's output `up` at the depth, footprint half-width `radius`.
    double returning(double up, double depth, double radius) const {
        const double raw = amplitude_ * up;
        if (!(raw > 0.0))
            return 0.0;
        // The flat face's share of the footprint, f = (b_0/b)^n (n = 1 in 2D, 2 in 3D; b_0 the
        // face's half-width at first touch; 0 for a cap, then no division): the spread onto it
        // is β_f's.
        const double r0 =
            radius > 0.0 && flat_radius_ > 0.0 ? std::min(1.0, flat_radius_ / radius) : 0.0;
        const double f = dim_ == Dimension::Plane2D ? r0 : r0 * r0;
        const double s = 2.0 * std::max(T_ - depth, 0.0) *
                         (tan_beta_ + f * (tan_beta_flat_ - tan_beta_)); // down and back
        const double phi = share_(radius, s);
        // the floor only where it can act (ψ > 0 and a flat face, or ψ_c > 0): nothing more
        // otherwise; ψ f + ψ_c (1 − f) is ψ f itself, bit for bit, when ψ_c = 0
        if (!floor_on_)
            return phi * raw;
        return returning_share_with_column(phi, column_share_ * f + cap_share_ * (1.0 - f)) * raw;
    }

    const BlockProfile& profile_;
    Dimension dim_;
    double c_, E_, T_, g_, inverse_mass_, mass_, amplitude_, tan_beta_, tan_beta_flat_,
        lag_round_trips_;
    double wall_gain_; ///< 1 + ε_w: the slab's load of the wave over the doubling [-]
    double dt_, speed_, lag_total_;
    double inverse_speed_ = 1.0 / speed_;        ///< 1/(k_c Vσ) [s/m]
    double shortening_;                          ///< χ, the share of S off the waves' path [-]
    double column_top_;                          ///< T/χ: delay_steps's column (T/χ − S) χ [m]
    double column_share_;                        ///< ψ, the return's unspread share [-]
    double cap_share_;                           ///< ψ_c, the same on the footprint's rest [-]
    double delay_scale_ = 0.0, lag_steps_ = 0.0; ///< set_delay_scale's, for the step dt_
    bool layer_ = E_ > 0.0;           ///< the layer reacts (c_s > 0): else R_s = 0 throughout
    bool bearing_on_ = false;         ///< the bearing resistance acts (c_b > 0)
    BearingFactors bearing_;          ///< its factors, times c_b
    mutable std::size_t segment_ = 0; ///< the profile segment of the last contact_at
    TravelKernel down_, static_, up_;
    wave_detail::ReturnShare share_{dim_}; ///< returning_share's table, looked up inline
    bool static_on_ = false;          ///< a static load is carried (R_s or R_b): K ∗ (R_s + R_b)
    double rise_depth_ = 0.0;         ///< δ = ε_r D, the front's depth [m]
    bool rise_on_ = false;            ///< the front forms over δ (ε_r > 0): else A_e = A'
    double front_ = 0.0;              ///< A_e at S_ (0 at first touch) [m² | m]
    bool edge_on_ = false;            ///< the subsonic edge's share acts (n > 0): else A_n = A'
    double edge_exponent_ = 0.0;      ///< n [-]
    double inverse_wave_speed_ = 0.0; ///< 1/Vσ [s/m]
    double edge_area_ = 0.0;          ///< A_n = ∫ f dA', the pushing share of A' at S_ [m² | m]
    double edge_ratio_ = 1.0;         ///< A_n/A' at S_ with the front on (1 when off: A_e as it is)
    double edge_half_dv_ = 0.0;       ///< ½ dv/dt dt: the last step's ½ Δv at the step now [m/s]
    bool share_per_step_ = false;     ///< f̄ kept from the predictor for A_n (one share a step)
    mutable double kept_share_ = -1.0; ///< edge_impedance's f̄ for advance_edge (< 0: none) [-]
    std::vector<double> front_kinks_;  ///< A_e's kinks: each step of A' and δ below it [m]
    /// A_e at the predicted end of the step (front_impedance), for advance_front [m | m² | m]
    mutable double predicted_from_ = -1.0, predicted_S_ = 0.0, predicted_front_ = 0.0;
    double S_ = 0.0, v_, P_ = 0.0, R_ = 0.0;
    bool airborne_ = false;       ///< the cushion in flight (cushion_takes_off): no contact force
    double mobilized_from_ = 0.0; ///< the bearing mobilizes from this depth (a landing's) [m]
    Contact here_ = contact_at(0.0);    ///< the contact at S_ (kept with S_)
    double flat_radius_ = here_.radius; ///< the flat face's half-width (radius) at S = 0 [m]
    /// the floor acts: ψ on a flat face, or ψ_c (on the footprint not flat)
    bool floor_on_ = (column_share_ > 0.0 && flat_radius_ > 0.0) || cap_share_ > 0.0;
};

void check_inputs(const FiniteCushionDefinition& d, const ImpactSummary& fw) {
    d.constants.validate();
    d.model.validate();
    if (!(d.model.thickness > 0.0 && std::isfinite(d.model.thickness)))
        throw ParameterError("thickness", "the finite-cushion model needs the cushion thickness "
                                          "T (cushion.thickness), a number > 0 m; got " +
                                              num(d.model.thickness));
    if (!(d.settings.steps_per_travel >= 10.0))
        throw ParameterError("steps_per_travel", "steps_per_travel must be >= 10");
    if (!(fw.peak_force > 0.0 && std::isfinite(fw.impulse)))
        throw ParameterError("mass", "the finite-cushion model needs a first wave with a peak > 0");
}

/// The regime from the peak's parts and time (docs/model.md, the regime table): the first
/// wave when the returning wave, the layer and the bearing add less than 10 % to it;
/// quasi-static when the static resistances (the layer's R_s and the bearing R_b) carry
/// half of it or more, or when the peak comes after two round trips 4 τ(S) (the load has
/// crossed the layer four times: it is the reverberated, quasi-static response); else the
/// reflected wave's.
CushionRegime classify(double peak, double static_part, double first_wave_part, double t_peak,
                       double two_round_trips) {
    if (peak - first_wave_part < 0.1 * peak)
        return CushionRegime::FirstWave;
    if (static_part >= 0.5 * peak || t_peak >= two_round_trips)
        return CushionRegime::QuasiStatic;
    return CushionRegime::Reflected;
}

void add_validity(FiniteCushionResult& r, const FiniteCushionDefinition& d,
                  const ImpactSummary& fw) {
    const FiniteCushionValidity v = finite_cushion_validity(d.model.block.dimension);
    const auto warn = [&](const std::string& w) {
        r.within_validated_range = false;
        r.warnings.push_back("finite cushion extrapolated: " + w);
    };
    if (!v.calibrated)
        warn("the constants of this dimension are not calibrated on its own DEM study");
    if (r.regime == CushionRegime::ReachesSlab)
        warn("the block compacts the layer under it to h_c = " + num(r.compacted_thickness) +
             " m (reaches_slab): the force is a bound from the remaining momentum, " +
             num(r.entry_velocity) + " m/s, decelerated over h_c");
    if (r.pulse_ratio > v.max_pulse_ratio)
        warn("the pulse ratio Pi = " + num(r.pulse_ratio) + " is above " + num(v.max_pulse_ratio));
    if (fw.impulse / fw.peak_force < v.min_pulse_duration)
        warn("the pulse t_pulse = " + num(units::to_ms(fw.impulse / fw.peak_force)) +
             " ms is shorter than " + num(units::to_ms(v.min_pulse_duration)) + " ms");
    if (r.size_ratio < v.min_size_ratio || r.size_ratio > v.max_size_ratio)
        warn("D/T = " + num(r.size_ratio) + " is outside [" + num(v.min_size_ratio) + ", " +
             num(v.max_size_ratio) + "]");
    if (r.mass_ratio > v.max_mass_ratio)
        warn("the block's mass per footprint M/(rho A' D) = " + num(r.mass_ratio) + " is above " +
             num(v.max_mass_ratio) +
             ", the heaviest whose penetration S the DEM study confirms: S may be too short "
             "(the 3D DEM's 10 t blocks at 10 m/s, 7.5, sank 1.5-2.6 times deeper), so a block "
             "shown clear of the slab may reach it");
}

} // namespace

namespace {

/// What the run keeps between steps: the peaks, the block force for the second wave, and
/// how the run ended.
struct RunTrack {
    std::vector<double> times, forces; ///< F_f up to the second wave's window end
    double peak_first = 0.0, S_at_peak = 0.0, S_at_Ft = 0.0;
    bool deepest_passed = false, reached = false, settled = false;
    double t_entry = 0.0;
    bool peak_only = false;                                        ///< no second wave's samples
    double t_prev = 0.0, S_prev = 0.0, t_last = 0.0, S_last = 0.0; ///< the last two samples
    /// The cushion's flight: the peak of F_t's wave part so far and its time (−1: none yet),
    /// whether the flight was decided (n_a round trips past that peak, or the block has turned
    /// before: no flight), whether the cushion flew, is airborne and until when
    /// [N | N/m, s, -, -, -, s]
    double wave_peak = 0.0, wave_peak_time = -1.0;
    bool decided = false, flown = false, airborne = false;
    double flight_end = 0.0;

    /// The pulse (and the flight, when on) is over: the step may double, the run may stop
    /// once the block has turned (after a landing, turned again).
    bool flight_settled(bool flight_on) const {
        return !flight_on || (decided && !airborne && (!flown || deepest_passed));
    }
};

/// The flight's times [s] and the slowest block that flies [m/s].
struct FlightTimes {
    double delay = 0.0, duration = 0.0, min_velocity = 0.0;
};

/// The cushion's flight at one step: decided once, `delay` [s] after the peak of F_t's wave
/// part (cushion_takes_off: the block still moving down then), for `duration` [s]; a block
/// that has turned before (its deepest point passed), or slowed below ν v0 once the wave is
/// on the slab, does not fly.
void update_flight(RunTrack& k, FiniteColumn& column, const FiniteColumn::Forces& f, double t,
                   double v, const FlightTimes& times, double dt) {
    const double delay = times.delay, duration = times.duration;
    // Take-off and landing at the step nearest their times (t + dt/2 past them): the flight's
    // length is then right on average, its error O(dt) either way, not always too long
    t += 0.5 * dt;
    if (k.airborne) {
        if (t >= k.flight_end) { // landed: the block sinks again until it turns
            k.airborne = false, k.deepest_passed = false;
            column.land();
        }
        return;
    }
    if (k.decided)
        return;
    if (k.deepest_passed || (k.wave_peak_time >= 0.0 && !(v > times.min_velocity))) {
        k.decided = true; // the block has turned, or slowed below ν v0 in the layer: no flight
        return;
    }
    if (f.transmitted_wave > k.wave_peak)
        k.wave_peak = f.transmitted_wave, k.wave_peak_time = t;
    if (k.wave_peak_time >= 0.0 && t >= k.wave_peak_time + delay) {
        k.decided = true;
        // still carried by its momentum, faster than ν v0 (a slower block creeps in the
        // layer, held by the bearing: it does not fly)
        if (cushion_takes_off(t, k.wave_peak_time, delay, v, times.min_velocity)) {
            k.flown = k.airborne = true, k.flight_end = t - 0.5 * dt + duration;
            column.take_off();
        }
    }
}

/// The peaks and the waveform at one step.
void record(FiniteCushionResult& r, RunTrack& k, const FiniteColumn::Forces& f, double t, double S,
            double v, double first_part, const FiniteStep& st, bool keep) {
    if (keep)
        r.waveform.push_back({t, f.block, f.layer, f.bearing, f.transmitted, S, v});
    if (t <= st.second_wave_end && !k.peak_only)
        k.times.push_back(t), k.forces.push_back(f.block);
    if (f.block > r.peak_block_force) {
        r.peak_block_force = f.block, r.time_to_peak_block_force = t;
        r.layer_reaction_at_peak = f.layer, r.bearing_at_peak = f.bearing;
        k.peak_first = first_part, k.S_at_peak = S;
    }
    if (f.transmitted > r.peak_transmitted_force)
        r.peak_transmitted_force = f.transmitted, r.time_to_peak_transmitted = t, k.S_at_Ft = S;
    r.penetration = std::max(r.penetration, S);
    k.deepest_passed = k.deepest_passed || v < 0.0;
    k.t_prev = k.t_last, k.S_prev = k.S_last, k.t_last = t, k.S_last = S;
}

/// A block still moving down when the run's clock ends (t_end, or the creep end): its S at
/// that time, linear between the last two samples (the last one lies up to a step past it,
/// more once the step has doubled: holding it would add the creep over that overshoot).
double penetration_at_end(const FiniteCushionResult& r, const RunTrack& k, const FiniteStep& st) {
    const double end = std::min(st.t_end, st.creep_end);
    if (k.deepest_passed || !(k.t_prev < end && end < k.t_last) || r.penetration != k.S_last)
        return r.penetration;
    const double f = (end - k.t_prev) / (k.t_last - k.t_prev);
    return std::max(k.S_prev, k.S_prev + f * (k.S_last - k.S_prev));
}

/// Past the pulse: the second wave's window is past (unless only the peaks are asked for),
/// both forces are below half their peaks, and two travel times have passed since the peak
/// of F_t.
bool past_pulse(const FiniteCushionResult& r, const FiniteColumn::Forces& f, double t,
                const FiniteStep& st, bool peak_only) {
    return (peak_only || t > st.second_wave_end) && f.block < 0.5 * r.peak_block_force &&
           f.transmitted < 0.5 * r.peak_transmitted_force &&
           t > r.time_to_peak_transmitted + 2.0 * r.travel_time;
}

/// The step rule after the pulse (docs/model.md): once past the pulse the step doubles, at
/// most `tail_step_doublings` times, on an even step index (the kernels keep every other
/// sample). What is left to follow is the block creeping or settling and the slow tails of
/// the waves; the step error this adds is measured in bench/results/finite_cushion.md.
struct StepClock {
    std::size_t n = 0;      ///< the column's step index (halved at each doubling)
    std::size_t fine = 0;   ///< the same time in steps of the first step
    std::size_t stride = 1; ///< first steps per step now
    int doublings = 0;

    void maybe_double(FiniteColumn& column, bool past, int max_doublings) {
        if (past && doublings < max_doublings && n % 2 == 0) {
            column.double_step();
            n /= 2, stride *= 2, ++doublings;
        }
    }
};

/// A peak of F_f at a kink of A_e inside the step just taken (the flat face's front formed,
/// S = δ): F_f there from the step's ends, linear, with its wave part Z v replaced by ρ Vσ A_e v
/// at the kink (v linear): the peak found to second order, not at the next sample.
void front_kink_peak(FiniteCushionResult& r, RunTrack& k, const FiniteColumn& column,
                     const FiniteColumn::Forces& f0, double S0, double v0, std::size_t n, double t,
                     double dt) {
    const double S1 = column.penetration();
    const double Sk = column.front_kink_between(S0, S1);
    if (!(Sk > 0.0))
        return;
    const double frac = (Sk - S0) / (S1 - S0);
    const double wave_first0 = column.front_impedance_at(S0) * v0;
    const FiniteColumn::Forces f1 = column.forces_at(n + 1);
    const double v1 = column.velocity(), vk = v0 + frac * (v1 - v0);
    const double first1 = column.impedance_here() * v1;
    const double first_k = column.front_impedance_at(Sk) * vk;
    const double lerp_first = wave_first0 + frac * (first1 - wave_first0);
    const double Fk = f0.block + frac * (f1.block - f0.block) + first_k - lerp_first;
    if (Fk > r.peak_block_force) {
        r.peak_block_force = Fk, r.time_to_peak_block_force = t + frac * dt;
        r.layer_reaction_at_peak = f0.layer + frac * (f1.layer - f0.layer);
        r.bearing_at_peak = f0.bearing + frac * (f1.bearing - f0.bearing);
        k.peak_first = first_k, k.S_at_peak = Sk;
    }
}

/// The integration: the block on the column until it settles, reaches h_c or the run ends.
void integrate(FiniteCushionResult& r, RunTrack& k, FiniteColumn& column,
               const FiniteCushionDefinition& d, const FiniteStep& st) {
    const double S_lim = d.model.thickness - r.compacted_thickness;
    const bool peak_only = d.settings.peak_only;
    FlightTimes flight;
    const double round_trip = 2.0 * r.travel_time;                                  // 2τ(0)
    flight.delay = d.constants.flight_delay * round_trip;                           // n_a 2τ(0)
    flight.duration = d.constants.flight_round_trips * round_trip;                  // n_f 2τ(0)
    flight.min_velocity = d.constants.flight_speed_ratio * d.model.impact_velocity; // ν v0
    const bool flight_on = flight.delay > 0.0 && flight.duration > 0.0; // off: no flight
    for (StepClock clock;; ++clock.n, clock.fine += clock.stride) {
        const double t = wave_detail::step_position(clock.fine) * st.dt;
        const double S = column.penetration(), v = column.velocity();
        const FiniteColumn::Forces f = column.step_forces(clock.n);
        ++r.steps;
        record(r, k, f, t, S, v, column.impedance_here() * v, st, d.settings.keep_waveform);
        if (flight_on)
            update_flight(k, column, f, t, v, flight, column.step());
        // With the flight on, the pulse is not past until the flight is decided and over (the
        // step doubles only then: the landing is a new contact)
        const bool settled_flight = k.flight_settled(flight_on);
        const bool past = past_pulse(r, f, t, st, peak_only) && settled_flight;
        // The stop rule of a run without its waveform: past the pulse, and the block has
        // turned (its deepest point, the penetration, is known) or creeps past the creep end.
        if (!d.settings.keep_waveform && past && (k.deepest_passed || t >= st.creep_end)) {
            k.settled = true;
            return; // nothing reported can change (tests: as the full run)
        }
        // The doubling waits for the second wave's window in every mode (the peak-only run
        // and the run with its waveform then take the same steps: the same results).
        clock.maybe_double(column,
                           peak_only ? past_pulse(r, f, t, st, false) && settled_flight : past,
                           d.settings.tail_step_doublings);
        const double dt = column.step();
        column.advance_block(clock.n);
        front_kink_peak(r, k, column, f, S, v, clock.n, t, dt);
        if (!std::isfinite(column.velocity()) || !std::isfinite(column.penetration()))
            throw ComputationError(
                "the finite-cushion run became non-finite at t = " + num(units::to_ms(t)) + " ms");
        const double S_new = column.penetration();
        if (S_new >= S_lim) {
            // The block compacts the layer to h_c within this step: enter at the crossing.
            const double frac = S_new > S ? (S_lim - S) / (S_new - S) : 1.0;
            r.entry_velocity = std::max(0.0, v + frac * (column.velocity() - v));
            // F_f at the crossing, linear over the step (second order, as the velocity).
            r.entry_force = f.block + frac * (column.forces_at(clock.n + 1).block - f.block);
            k.t_entry = t + frac * dt;
            k.reached = true;
            return;
        }
        if (clock.fine >= st.steps)
            return; // the run's end (finite_step)
    }
}

/// The regime, the bound or the second wave, and the load's spread, after the run.
void finish(FiniteCushionResult& r, const RunTrack& k, const FiniteColumn& column,
            const FiniteCushionDefinition& d, const FiniteStep& st) {
    const ImpactModel& m = d.model;
    const double T = m.thickness;
    double S_at_Ft = k.S_at_Ft;
    if (k.reached) {
        const double Fb = reaches_slab_bound(m.mass, r.entry_velocity, r.entry_force,
                                             r.compacted_thickness, m.gravity_acceleration());
        r.regime = CushionRegime::ReachesSlab;
        r.peak_block_force = std::max(r.peak_block_force, Fb);
        r.peak_transmitted_force = std::max(r.peak_transmitted_force, Fb);
        r.time_to_peak_block_force = r.time_to_peak_transmitted = k.t_entry;
        r.penetration = T;
        S_at_Ft = T;
    } else {
        const double tau_at_peak = travel_column(T, k.S_at_peak, d.constants.path_shortening) /
                                   (d.constants.travel_speed_ratio * m.wave_speed);
        r.regime = classify(r.peak_block_force, r.layer_reaction_at_peak + r.bearing_at_peak,
                            k.peak_first, r.time_to_peak_block_force, 4.0 * tau_at_peak);
        r.penetration = penetration_at_end(r, k, st);
        const SecondWave second = k.peak_only ? SecondWave{} : find_second_wave(k.times, k.forces);
        r.second_wave_found = second.found;
        if (second.found)
            r.second_wave_time = second.time, r.second_wave_peak_force = second.peak_force;
    }
    if (st.truncated && !k.reached && !k.settled) {
        r.within_validated_range = false;
        r.warnings.push_back("finite cushion: the run was cut at its bound of " +
                             std::to_string(d.settings.max_steps) + " steps (t = " +
                             num(units::to_ms(st.dt * static_cast<double>(st.steps))) +
                             " ms) with the block still moving; the peaks are those up to then");
    }
    r.transmitted_to_block_ratio = r.peak_transmitted_force / r.peak_block_force;
    const Dimension dim = m.block.dimension;
    const double A_at = std::max(column.projected_area(std::min(S_at_Ft, T)), 0.0);
    const double b = dim == Dimension::Plane2D ? 0.5 * A_at : std::sqrt(A_at / pi);
    const double spread_depth = k.reached ? r.compacted_thickness : T - std::min(S_at_Ft, T);
    const double sd = std::max(spread_depth, 0.0) * std::tan(d.constants.spread_angle);
    if ((b > 0.0 || sd > 0.0) && !d.settings.peak_only) {
        const LoadSpread sp = load_spread(b, sd, r.peak_transmitted_force, dim);
        r.radius_50 = sp.half_width_50, r.radius_90 = sp.half_width_90;
        r.axis_pressure = sp.axis_pressure;
    }
}

} // namespace

FiniteCushionResult simulate_finite_cushion(const FiniteCushionDefinition& d,
                                            const ImpactSummary& fw) {
    check_inputs(d, fw);
    const ImpactModel& m = d.model;
    const FiniteCushionConstants& k = d.constants;
    const Dimension dim = m.block.dimension;
    const double T = m.thickness;
    FiniteCushionResult r;
    r.travel_time = T / (k.travel_speed_ratio * m.wave_speed);
    r.pulse_ratio = fw.impulse / fw.peak_force / (2.0 * T / m.wave_speed);
    const double a_max = m.block.profile.max_projected_area(dim);
    const double width = dim == Dimension::Plane2D ? a_max : 2.0 * std::sqrt(a_max / pi);
    r.size_ratio = width / T;
    r.mass_ratio = m.mass / (m.density * a_max * width); // μ = M/(ρ A'max D) (docs/model.md)
    r.compacted_thickness = k.compacted_fraction * T;
    // The kernel's dispersion with the footprint's spread of path lengths (off at η = 0),
    // from the footprint and the column under it at the first wave's peak
    const double A_p = fw.projected_area_at_peak;
    const double b_p = dim == Dimension::Plane2D ? 0.5 * A_p : std::sqrt(std::max(A_p, 0.0) / pi);
    // The spread's growth with the column, κ (D/T)^p (off at p = 0), then the footprint's
    const double kappa_T =
        thickness_dispersion(k.dispersion, k.dispersion_thickness_exponent, T, width);
    r.travel_dispersion =
        footprint_dispersion(kappa_T, k.footprint_spread, b_p, T - fw.penetration_at_peak, T, dim);
    const KernelShape kernel = wave_detail::kernel_shape(r.travel_time, r.travel_dispersion);
    const FiniteStep st = finite_step(d, fw, r.travel_time, kernel);
    FiniteColumn column(d, kernel, r.travel_time, st.dt, st.steps);
    RunTrack track;
    track.peak_only = d.settings.peak_only;
    if (d.settings.keep_waveform)
        r.waveform.reserve(st.steps + 1);
    integrate(r, track, column, d, st);
    finish(r, track, column, d, st);
    add_validity(r, d, fw);
    return r;
}

FiniteCushionResult finite_cushion(const ImpactModel& model, const ImpactSummary& first_wave,
                                   const FiniteCushionSettings& settings) {
    FiniteCushionDefinition d;
    d.model = model;
    d.constants = calibrated_finite_cushion_constants(model.block.dimension);
    d.settings = settings;
    return simulate_finite_cushion(d, first_wave);
}

} // namespace rockshed::core
