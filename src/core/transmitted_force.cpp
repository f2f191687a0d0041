#include "rockshed/core/transmitted_force.hpp"

#include "impact_equations.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/core/normal_distribution.hpp"
#include "wave_column.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace rockshed::core {

using model_detail::num;
using wave_detail::kernel_shape;
using wave_detail::KernelShape;
using wave_detail::relaxation_weight;
using wave_detail::TravelKernel;

namespace {

using units::pi;

/// 2D: the share of a strip |x| ≤ b, uniformly loaded and smeared with a Gaussian of sd
/// s, that lies in |x| ≤ R: (1/2b) ∫_{−b}^{b} [Φ((R−x)/s) − Φ((−R−x)/s)] dx, in closed
/// form through ∫Φ.
double strip_share_within(double b, double s, double R) {
    if (s <= 0.0)
        return std::min(R / b, 1.0);
    if (b <= 0.0)
        return 2.0 * normal_cdf(R / s) - 1.0;
    return s / (2.0 * b) *
           (normal_cdf_integral((R + b) / s) - normal_cdf_integral((R - b) / s) -
            normal_cdf_integral((b - R) / s) + normal_cdf_integral((-R - b) / s));
}

/// 3D: the share of a disc of radius b, uniformly loaded and smeared with an isotropic
/// Gaussian of sd s, that lands back on the disc, as a function of u = b/s:
/// φ(u) = (2/b²) ∫_0^b r P(r) dr, P(r) = ∫_0^b (ρ/s²) e^{−(ρ²+r²)/2s²} I0(rρ/s²) dρ
/// (the Rice distribution of the landing radius). Tabulated once by Gauss–Legendre
/// quadrature on u in [0, 12]; above, the edge loss 2/(√(2π) u) (the strip's too).
constexpr int disc_table_points = 97;
constexpr double disc_table_max = wave_detail::ReturnShare::table_max;

double disc_return_share_quadrature(double u) {
    // 24-point Gauss–Legendre on [0, 1] in each of r/b and ρ/b (s = 1, b = u).
    static const std::array<double, 12> x = {
        0.0640568928626056, 0.1911188674736163, 0.3150426796961634, 0.4337935076260451,
        0.5454214713888396, 0.6480936519369755, 0.7401241915785544, 0.8200019859739029,
        0.8864155270044011, 0.9382745520027328, 0.9747285559713095, 0.9951872199970214};
    static const std::array<double, 12> w = {
        0.1279381953467522, 0.1258374563468283, 0.1216704729278034, 0.1155056680537256,
        0.1074442701159656, 0.0976186521041139, 0.0861901615319533, 0.0733464814110803,
        0.0592985849154368, 0.0442774388174198, 0.0285313886289337, 0.0123412297999872};
    std::array<double, 24> node{}, weight{};
    for (int i = 0; i < 12; ++i) {
        node[2 * i] = 0.5 * (1.0 - x[i]), node[2 * i + 1] = 0.5 * (1.0 + x[i]);
        weight[2 * i] = weight[2 * i + 1] = 0.5 * w[i];
    }
    double phi = 0.0;
    for (int i = 0; i < 24; ++i) {
        const double r = u * node[i];
        double P = 0.0;
        for (int j = 0; j < 24; ++j) {
            const double rho = u * node[j], arg = r * rho;
            // e^{−(ρ²+r²)/2} I0(rρ) = e^{−(ρ−r)²/2} · [I0(rρ) e^{−rρ}]
            const double scaled_i0 = std::cyl_bessel_i(0.0, arg) * std::exp(-arg);
            P += weight[j] * u * rho * std::exp(-0.5 * (rho - r) * (rho - r)) * scaled_i0;
        }
        phi += weight[i] * u * r * P;
    }
    return std::clamp(2.0 / (u * u) * phi, 0.0, 1.0);
}

/// A share tabulated once on u in [0, table_max], `Points` points; looked up (linear
/// interpolation, and beyond the table the disc's edge loss 2/(√(2π) u): its perimeter 2πb
/// times s/√(2π) over its area πb²) by wave_detail::ReturnShare. Built on first use as a
/// function-local static (thread-safe, no lock afterwards).
template <int Points> class ShareTable {
  public:
    template <typename F> explicit ShareTable(F exact) {
        for (int k = 0; k < Points; ++k)
            value_[k] = exact(disc_table_max * k / (Points - 1));
    }
    const double* values() const { return value_.data(); }

  private:
    std::array<double, Points> value_{};
};

/// The disc's table, built on first use.
const ShareTable<disc_table_points>& disc_share_table() {
    static const ShareTable<disc_table_points> table(
        [](double x) { return x == 0.0 ? 0.0 : disc_return_share_quadrature(x); });
    return table;
}

/// 2D, u = b/s: strip_share_within(b, s, b) in closed form, with w = 2b/s = 2u:
/// φ = erf(w/√2) − 2 (1 − e^{−w²/2}) / (w √(2π)) (docs/model.md); tabulated on 8193
/// points (interpolation error below 3e-6 of φ), with the strip's edge loss
/// 1/(√(2π) u) beyond the table.
double strip_return_share_exact(double u) {
    if (u <= 0.0)
        return 0.0;
    const double w = 2.0 * u;
    return std::clamp(std::erf(w / std::sqrt(2.0)) -
                          2.0 * (1.0 - std::exp(-0.5 * w * w)) / (w * std::sqrt(2.0 * pi)),
                      0.0, 1.0);
}

constexpr int strip_table_points = 8193;

const ShareTable<strip_table_points>& strip_share_table() {
    static const ShareTable<strip_table_points> table(strip_return_share_exact);
    return table;
}

/// The footprint's half-width (3D: radius) from the projected area A'.
double footprint_half_width(double projected_area, Dimension dim) {
    return dim == Dimension::Plane2D ? 0.5 * projected_area : std::sqrt(projected_area / pi);
}

void check_range(const char* key, double v, double lo, double hi, const char* what) {
    if (!(v > lo && v < hi))
        throw ParameterError(key, std::string("transmission constant ") + key + " (" + what +
                                      ") = " + num(v) + " must be in (" + num(lo) + ", " + num(hi) +
                                      ")");
}

} // namespace

namespace wave_detail {

ReturnShare::ReturnShare(Dimension dim) : strip_(dim == Dimension::Plane2D) {
    const int points = strip_ ? strip_table_points : disc_table_points;
    values_ = strip_ ? strip_share_table().values() : disc_share_table().values();
    scale_ = (points - 1) / disc_table_max;
    last_interval_ = points - 2;
}

double ReturnShare::strip_share_beyond(double u) {
    return strip_return_share_exact(u);
}

} // namespace wave_detail

void TransmissionConstants::validate() const {
    check_range("travel_speed_ratio", travel_speed_ratio, 0.0, 100.0, "k_c");
    check_range("dispersion", dispersion, 0.0, 0.5, "kappa");
    check_range("damping_length", damping_length, 0.0, 1e6, "lambda [m]");
    check_range("spread_angle", spread_angle, 0.0, 0.5 * pi, "beta [rad]");
}

TransmissionConstants calibrated_transmission_constants() {
    TransmissionConstants c; // bench/slab_model_fit on docs/slab/scenes.csv (docs/slab-load.md)
    c.travel_speed_ratio = 1.112;      // k_c
    c.dispersion = 0.275;              // κ
    c.damping_length = 33.09;          // λ [m]
    c.spread_angle = std::atan(0.548); // β = 28.7°
    return c;
}

TransmissionValidity transmission_validity() {
    TransmissionValidity v; // the calibrated scenes' ranges (docs/slab-load.md)
    v.min_pulse_ratio = 0.2;
    v.max_pulse_ratio = 1.7;
    v.min_size_ratio = 0.5;
    v.max_size_ratio = 4.0;
    v.min_pulse_duration = 5e-3;
    v.min_impact_velocity = 10.0;
    v.max_penetration_ratio = 0.5;
    return v;
}

double returning_share(double b, double s, Dimension dim) {
    if (b <= 0.0)
        return 0.0;
    if (s <= 0.0)
        return 1.0;
    return wave_detail::ReturnShare(dim).of(b / s);
}

LoadSpread load_spread(double b, double s, double force, Dimension dim) {
    LoadSpread out;
    out.footprint_half_width = b;
    out.spread_sd = s;
    if (dim == Dimension::Plane2D) {
        // The half-width R holding a share q: Newton on share(R) − q, whose slope is
        // [Φ((R+b)/s) − Φ((R−b)/s)] / b (the smeared strip's pressure over F/2), kept inside
        // a bracket that bisects where a Newton step would leave it; started from the
        // Gaussian of the same variance s² + b²/3 (a uniform strip has b²/3).
        const auto radius_holding = [&](double q, double z_q) { // z_q = Φ⁻¹((1+q)/2)
            if (s <= 0.0)
                return q * b;
            double lo = 0.0, hi = b + 10.0 * s; // share(hi) > 1 − 1e-20
            double R = z_q * std::sqrt(s * s + b * b / 3.0);
            for (int i = 0; i < 60; ++i) {
                const double f = strip_share_within(b, s, R) - q;
                (f < 0.0 ? lo : hi) = R;
                const double slope = b > 0.0
                                         ? (normal_cdf((R + b) / s) - normal_cdf((R - b) / s)) / b
                                         : 2.0 * normal_pdf(R / s) / s;
                const double next = slope > 0.0 ? R - f / slope : 0.5 * (lo + hi);
                const double R_new = next > lo && next < hi ? next : 0.5 * (lo + hi);
                if (std::abs(R_new - R) <= 1e-12 * (b + s))
                    return R_new;
                R = R_new;
            }
            return R;
        };
        out.half_width_50 = radius_holding(0.5, 0.6744897501960817);
        out.half_width_90 = radius_holding(0.9, 1.6448536269514722);
        // p(0) = F [Φ(b/s) − Φ(−b/s)] / (2b): the strip's load smeared, at its centre.
        if (b <= 0.0)
            out.axis_pressure = force * normal_pdf(0.0) / s;
        else
            out.axis_pressure =
                force * (s > 0.0 ? std::erf(b / (s * std::sqrt(2.0))) : 1.0) / (2.0 * b);
        return out;
    }
    // 3D: the disc ⊛ Gaussian replaced by the Gaussian of the same second moment,
    // s_eq² = s² + b²/4 (a uniform disc has b²/4 per axis): share within R is
    // 1 − exp(−R²/2 s_eq²) (docs/model.md states this approximation and its error).
    const double s_eq = std::sqrt(s * s + 0.25 * b * b);
    out.half_width_50 = s_eq * std::sqrt(-2.0 * std::log(0.5));
    out.half_width_90 = s_eq * std::sqrt(-2.0 * std::log(0.1));
    out.axis_pressure = force / (2.0 * pi * s_eq * s_eq);
    return out;
}

double slab_pressure(const LoadSpread& sp, double force, double x, Dimension dim) {
    const double b = sp.footprint_half_width, s = sp.spread_sd;
    if (dim == Dimension::Plane2D) {
        if (b <= 0.0)
            return force * normal_pdf(x / s) / s;
        if (s <= 0.0)
            return std::abs(x) <= b ? force / (2.0 * b) : 0.0;
        return force / (2.0 * b) * (normal_cdf((b - x) / s) - normal_cdf((-b - x) / s));
    }
    const double s_eq2 = s * s + 0.25 * b * b;
    return force / (2.0 * pi * s_eq2) * std::exp(-0.5 * x * x / s_eq2);
}

std::optional<TransmissionResult> slab_load(const ImpactModel& model,
                                            const ImpactSummary& first_wave,
                                            const TransmissionSettings& settings) {
    if (!(model.thickness > 0.0))
        return std::nullopt; // "not run (needs: cushion.thickness)"
    return simulate_transmission(model, first_wave, calibrated_transmission_constants(), settings);
}

TransmissionSample sample_at(const std::vector<TransmissionSample>& w, double t) {
    const auto it = std::lower_bound(
        w.begin(), w.end(), t, [](const TransmissionSample& s, double x) { return s.time < x; });
    if (it == w.begin())
        return w.front();
    if (it == w.end())
        return w.back();
    const TransmissionSample &a = *(it - 1), &b = *it;
    const double f = (t - a.time) / (b.time - a.time);
    const auto lerp = [f](double x, double y) { return x + f * (y - x); };
    return {t, lerp(a.block_force, b.block_force), lerp(a.transmitted_force, b.transmitted_force),
            lerp(a.penetration, b.penetration), lerp(a.velocity, b.velocity)};
}

SecondWave find_second_wave(const std::vector<double>& time, const std::vector<double>& force) {
    SecondWave w;
    const std::size_t n = std::min(time.size(), force.size());
    if (n < 3)
        return w;
    const std::size_t peak = static_cast<std::size_t>(
        std::max_element(force.begin(), force.begin() + n) - force.begin());
    const double rise = 0.1 * force[peak]; // 10 % of the first peak (docs/dem.md)
    // The trough: the running minimum after the peak, confirmed by a rise of `rise`.
    std::size_t low = peak;
    std::size_t trough = n;
    for (std::size_t i = peak + 1; i < n; ++i) {
        if (force[i] < force[low])
            low = i;
        else if (force[i] >= force[low] + rise) {
            trough = low;
            break;
        }
    }
    if (trough == n)
        return w;
    w.found = true;
    w.trough_time = time[trough];
    w.time = time[trough];
    w.peak_force = force[trough];
    for (std::size_t i = trough + 1; i < n; ++i) {
        if (force[i] > w.peak_force)
            w.peak_force = force[i], w.time = time[i];
        else if (force[i] < w.peak_force - rise)
            break;
    }
    return w;
}

namespace {

/// The run's fixed step and its length.
struct TransmissionStep {
    double dt = 0.0;              ///< [s]
    std::size_t steps = 0;        ///< steps to t_end
    double second_wave_end = 0.0; ///< end of the second wave's window [s]
};

/// N steps per travel time τ, at least N/15 per lag time θ, and 20 per block time constant
/// τ_b (the short pulse of a light block); tests/core: the convergence order. Runs to the
/// first wave's end plus `round_trips_after_first_wave` round trips 2τ.
TransmissionStep transmission_step(double travel_time, double lag_time,
                                   const ImpactSummary& first_wave,
                                   const TransmissionSettings& settings) {
    const double N = settings.steps_per_travel;
    TransmissionStep st;
    st.dt = std::min(
        {travel_time / N, 15.0 * lag_time / N, 0.05 * std::max(first_wave.time_constant, 1e-9)});
    const double t_end =
        first_wave.first_wave_duration + settings.round_trips_after_first_wave * 2.0 * travel_time;
    const double steps_needed = std::ceil(t_end / st.dt);
    if (!(steps_needed <= static_cast<double>(settings.max_steps)))
        throw ComputationError("the transmitted-force run would take " + num(steps_needed) +
                               " steps (bound " + std::to_string(settings.max_steps) +
                               "): the first wave (" + num(units::to_ms(t_end)) +
                               " ms) is too long against the block's time constant");
    st.steps = static_cast<std::size_t>(steps_needed);
    // The second wave is the first reflection's return: searched from the first wave's peak
    // to 4τ after it (the round trip 2τ, and 2τ more for its spread and the pulse's length).
    st.second_wave_end = first_wave.time_to_peak + 4.0 * travel_time;
    return st;
}

/// The block on the wave column: the block's state (S, v), the wave going down to the slab
/// and the wave coming back, each through a travel kernel, amplitude a = e^{−T/λ} per
/// crossing, and the share φ of the returning wave that meets the block's footprint.
class CoupledColumn {
  public:
    /// The forces at one step (2D: per metre of depth).
    struct Forces {
        double block = 0.0;       ///< F_f [N]
        double transmitted = 0.0; ///< F_t [N]
    };

    CoupledColumn(const ImpactModel& model, const TransmissionConstants& k,
                  const KernelShape& kernel, double dt, std::size_t steps)
        : profile_(model.block.profile), dim_(model.block.dimension),
          c_(model.density * model.wave_speed), // ρ Vσ: σ = ρ Vσ v (Sect. 5.1)
          g_(model.gravity_acceleration()), inverse_mass_(1.0 / model.mass),
          amplitude_(std::exp(-model.thickness / k.damping_length)), // a = e^{−T/λ} per crossing
          // φ's spread down and back: sd 2 T tan β
          inverse_return_sd_(1.0 / (2.0 * model.thickness * std::tan(k.spread_angle))), dt_(dt),
          down_(kernel.delay, kernel.lag_time, dt, steps + 1),
          up_(kernel.delay, kernel.lag_time, dt, steps + 1), v_(model.impact_velocity) {}

    /// The forces at step n, fed into both kernels.
    Forces step_forces(std::size_t n) {
        const double step = wave_detail::step_position(n);
        const Contact here = contact_at(S_);
        // Both kernels have the same shape and are fed in lockstep: one look-up for both.
        const TravelKernel::Tap now = down_.tap(step, down_.delay_steps());
        const double Ft = 2.0 * amplitude_ * down_.at(now); // rigid slab: stress doubled
        const double Nu = returning(up_.at(now), here.radius);
        const double Ff = std::max(0.0, here.impedance * v_ + 2.0 * Nu); // no tension at the block
        const double Nd = std::max(0.0, Ff - Nu);
        down_.push(Nd);
        up_.push(0.5 * Ft);
        return {Ff, Ft};
    }

    /// The block over the step from n: M dv/dt = M g − Z v − 2 N_u, exact over the step
    /// for Z and N_u held at the step's midpoint (S + v dt/2, t + dt/2): second order in dt.
    void advance_block(std::size_t n, double block_force) {
        const double v_old = v_;
        const Contact mid = contact_at(S_ + 0.5 * v_ * dt_);
        if (block_force > 0.0 && mid.impedance > 0.0) {
            const double Nu_mid =
                returning(up_.delayed(wave_detail::step_position(n) + 0.5), mid.radius);
            // v relaxes to (M g − 2 N_u)/Z: v' = v e^{−x} + (g − 2 N_u/M) dt q, x = Z dt/M,
            // q = (1 − e^{−x})/x, e^{−x} = 1 − x q.
            const double x = mid.impedance * dt_ * inverse_mass_;
            const double q = relaxation_weight(x);
            v_ = v_ * (1.0 - x * q) + (g_ - 2.0 * Nu_mid * inverse_mass_) * dt_ * q;
        } else {
            v_ += g_ * dt_;
        }
        S_ += 0.5 * (v_old + v_) * dt_;
    }

    double penetration() const { return S_; }
    double velocity() const { return v_; }

  private:
    struct Contact {
        double impedance; // Z = ρ Vσ A' [N s/m | N s/m²]
        double radius;    // r: the footprint's half-width (3D: radius) b [m]
    };
    /// What the cushion offers the block at penetration S (the radius only: no trigonometry).
    Contact contact_at(double depth) const {
        const double b = profile_.radius_on_segment(depth, profile_.segment_index(depth));
        return Contact{c_ * (dim_ == Dimension::Plane2D ? 2.0 * b : pi * b * b), b};
    }
    /// N_u: the returning wave on the footprint from the up kernel's output `up`, the share
    /// φ (returning_share(b, 2 T tan β, dim)) needed only once a returning wave is there.
    double returning(double up, double radius) const {
        const double Nu_raw = amplitude_ * up;
        return Nu_raw > 0.0 ? share_.of(radius * inverse_return_sd_) * Nu_raw : 0.0;
    }

    const BlockProfile& profile_;
    Dimension dim_;
    double c_, g_, inverse_mass_, amplitude_, inverse_return_sd_, dt_;
    TravelKernel down_, up_;
    wave_detail::ReturnShare share_{dim_}; ///< φ's table
    double S_ = 0.0, v_;
};

/// The stop rule of a run without its waveform: nothing it reports changes once F_t has
/// fallen below half its peak 2τ after both that peak and the first wave's peak, and
/// (unless only the peak is asked for) past the second wave's window.
bool nothing_more_to_report(const TransmissionResult& r, double Ft, double t,
                            const ImpactSummary& first_wave, const TransmissionSettings& settings,
                            double second_wave_end) {
    return !settings.keep_waveform && Ft < 0.5 * r.peak_transmitted_force &&
           t > std::max(r.time_to_peak_transmitted, first_wave.time_to_peak) +
                   2.0 * r.travel_time &&
           (settings.peak_only || t > second_wave_end);
}

/// Validity (docs/slab-load.md): the block must stay off the slab; outside the calibrated
/// ranges the figures are extrapolated and say so (the text only if `text`).
void add_validity_warnings(TransmissionResult& r, const ImpactModel& model,
                           const ImpactSummary& first_wave, bool text) {
    const double T = model.thickness;
    const auto warn = [&](auto&& make_text) {
        if (text)
            r.warnings.push_back(make_text());
    };
    if (first_wave.penetration_at_end >= T) {
        r.valid = false;
        warn([&] {
            return "the block reaches the slab (penetration " + num(first_wave.penetration_at_end) +
                   " m >= T = " + num(T) +
                   " m): no transmitted force is computed for a block striking the slab";
        });
    }
    const TransmissionValidity range = transmission_validity();
    const auto extrapolated = [&](auto&& why) {
        r.extrapolated = true;
        warn([&] { return "transmitted force extrapolated: " + why(); });
    };
    const auto outside = [&](const char* what, double x, double lo, double hi) {
        if (x < lo || x > hi)
            extrapolated([&] {
                return std::string(what) + " = " + num(x) + " is outside the calibrated range [" +
                       num(lo) + ", " + num(hi) + "] (docs/slab-load.md)";
            });
    };
    outside("the pulse ratio Pi = t_pulse/(2T/Vsigma)", r.pulse_ratio, range.min_pulse_ratio,
            range.max_pulse_ratio);
    outside("D/T", r.size_ratio, range.min_size_ratio, range.max_size_ratio);
    const double pulse = first_wave.impulse / first_wave.peak_force;
    if (pulse < range.min_pulse_duration)
        extrapolated([&] {
            return "the pulse t_pulse = " + num(units::to_ms(pulse)) + " ms is shorter than " +
                   num(units::to_ms(range.min_pulse_duration)) +
                   " ms, where the calibration could not be checked (docs/slab-load.md)";
        });
    if (model.impact_velocity < range.min_impact_velocity)
        extrapolated([&] {
            return "the impact velocity " + num(model.impact_velocity) + " m/s is below " +
                   num(range.min_impact_velocity) +
                   " m/s, where the first-wave model misses the cushion's bearing "
                   "(docs/slab-load.md)";
        });
    if (r.valid && first_wave.penetration_at_end > range.max_penetration_ratio * T)
        extrapolated(
            [&] { return "the penetration exceeds " + num(range.max_penetration_ratio) + " T"; });
    if (model.block.dimension == Dimension::Axisymmetric3D)
        warn([] {
            return std::string("3D transmitted force: the axisymmetric form of the 2D calibration, "
                               "a plausibility estimate (docs/model.md)");
        });
}

void check_transmission_inputs(const ImpactModel& model, const ImpactSummary& first_wave,
                               const TransmissionConstants& k,
                               const TransmissionSettings& settings) {
    k.validate();
    if (!(model.thickness > 0.0 && std::isfinite(model.thickness)))
        throw ParameterError("thickness", "the transmitted force needs the cushion thickness T "
                                          "(cushion.thickness), a number > 0 m; got " +
                                              num(model.thickness));
    if (!(settings.steps_per_travel >= 10.0))
        throw ParameterError("steps_per_travel", "steps_per_travel must be >= 10");
    if (!(first_wave.peak_force > 0.0))
        throw ParameterError("mass", "the transmitted force needs a first wave with a peak > 0");
}

} // namespace

TransmissionResult simulate_transmission(const ImpactModel& model, const ImpactSummary& first_wave,
                                         const TransmissionConstants& k,
                                         const TransmissionSettings& settings) {
    check_transmission_inputs(model, first_wave, k, settings);
    const double T = model.thickness;
    const Dimension dim = model.block.dimension;
    TransmissionResult r;
    r.travel_time = T / (k.travel_speed_ratio * model.wave_speed); // τ = T/(k_c Vσ)
    const double round_trip = 2.0 * T / model.wave_speed;          // 2T/Vσ, the Π of the study
    r.pulse_ratio = first_wave.impulse / first_wave.peak_force / round_trip;
    const double width =
        2.0 * footprint_half_width(model.block.profile.max_projected_area(dim), dim);
    r.size_ratio = width / T;

    const KernelShape kernel = kernel_shape(r.travel_time, k.dispersion);
    const TransmissionStep st =
        transmission_step(r.travel_time, kernel.lag_time, first_wave, settings);
    CoupledColumn column(model, k, kernel, st.dt, st.steps);
    std::vector<double> times, block_forces; // F_f over the second wave's window
    if (!settings.peak_only)
        times.reserve(st.steps + 1), block_forces.reserve(st.steps + 1);
    if (settings.keep_waveform)
        r.waveform.reserve(st.steps + 1);
    for (std::size_t n = 0; n <= st.steps; ++n) {
        const double t = wave_detail::step_position(n) * st.dt;
        const double S = column.penetration(), v = column.velocity();
        const CoupledColumn::Forces f = column.step_forces(n);
        r.steps = static_cast<long>(n) + 1;
        if (!settings.peak_only && t <= st.second_wave_end)
            times.push_back(t), block_forces.push_back(f.block);
        if (settings.keep_waveform)
            r.waveform.push_back({t, f.block, f.transmitted, S, v});
        if (f.transmitted > r.peak_transmitted_force)
            r.peak_transmitted_force = f.transmitted, r.time_to_peak_transmitted = t;
        else if (nothing_more_to_report(r, f.transmitted, t, first_wave, settings,
                                        st.second_wave_end))
            break; // tests: the same results as the full run
        column.advance_block(n, f.block);
        if (!std::isfinite(column.velocity()) || !std::isfinite(column.penetration()))
            throw ComputationError("the transmitted-force run became non-finite at t = " +
                                   num(units::to_ms(t)) + " ms");
    }
    r.transmitted_to_impact_ratio = r.peak_transmitted_force / first_wave.peak_force;
    if (!settings.peak_only) {
        r.spread = load_spread(footprint_half_width(first_wave.projected_area_at_peak, dim),
                               T * std::tan(k.spread_angle), r.peak_transmitted_force, dim);
        const SecondWave second = find_second_wave(times, block_forces);
        r.second_wave_found = second.found;
        if (second.found)
            r.second_wave_time = second.time, r.second_wave_peak_force = second.peak_force;
    }
    add_validity_warnings(r, model, first_wave, settings.warning_text);
    return r;
}

} // namespace rockshed::core
