#pragma once
// The finite-cushion model: the block's force, its penetration and the load on the slab
// when the cushion has a base (docs/model.md, "The finite cushion"). The seed paper's
// first wave (core::simulate_impact, Sect. 5.1) has no base; this model adds, on the same
// block and cushion,
//   - the wave reflected from the rigid slab (the coupled column of transmitted_force.hpp:
//     F_w = Z v + 2 N_u, Z = ρ Vσ A'(S)), over a column that shortens as the block
//     penetrates: travel time τ(S) = (T − S)/(k_c Vσ); the returning wave's spread onto the
//     footprint from β_r, and from β_f over the flat face's share of it;
//   - the stiffness of the layer left under the block, E_L = c_s ρ Vσ² (the constrained
//     modulus of the 1D wave relation σ = ρ Vσ v, Vσ² = E/ρ): the layer reaction
//     R_s = E_L P(S), P(S) = ∫₀^S A'(s)/(T − s) ds (stiffness E_L A'/(T − S));
//   - the bearing resistance of the sand under the footprint, rigid-plastic and
//     independent of the rate: R_b = c_b q_b(B, S) A'(S), q_b the bearing capacity
//     (Terzaghi's form with Vesić's N_γ, De Beer's shape and Hansen's depth factors) of a
//     footing B = 2 b wide at the depth S, from the cushion's friction angle φ;
//   - the block reaching the slab: when the layer under the block is compacted to
//     h_c = ζ T, a bounding force for the remaining momentum decelerated over h_c.
// The block:  M dv/dt = M g − F_f,  F_f = Z v + 2 N_u + R_s + R_b  (F_f ≥ 0, no tension);
// the slab:   F_t = 2 (1 + ε_w) a (K ∗ N_d) + K ∗ (R_s + R_b),  N_d = Z v + N_u  (over the
// static load; ε_w the slab's reflection excess). n > 0: Z sees the share A_n of the footprint
// wetted behind an edge faster than Vσ (subsonic_edge_factor); both off in the calibrated set.
// T → ∞ gives the paper's first wave plus the bearing R_b (R_s → 0, the return never
// arrives; with c_b = 0 the paper's first wave itself); a long pulse on a thin cushion
// tends to the block on the layer's spring, F_t → F_f (quasi-static).
#include "rockshed/core/impact_model.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace rockshed::core {

/// Which physics set the peak of the block force (docs/model.md, the regime table).
enum class CushionRegime {
    FirstWave,   ///< the peak is the paper's first wave (the return and the layer add < 10 %)
    Reflected,   ///< the peak is raised by the wave reflected from the slab
    QuasiStatic, ///< R_s carries half the peak, or the peak comes after two round trips
    ReachesSlab, ///< the block compacts the layer to h_c: a bounding force, not a prediction
};

struct CushionRegimeEntry {
    CushionRegime kind;
    std::string_view keyword; ///< first_wave | reflected | quasi_static | reaches_slab
    std::string_view meaning;
};
/// The one table of the regimes (keyword, meaning).
const std::vector<CushionRegimeEntry>& cushion_regime_table();
const CushionRegimeEntry& cushion_regime_entry(CushionRegime kind);

/// The model's constants (calibrated per dimension, docs/model.md). Dimensionless unless
/// a unit is given.
struct FiniteCushionConstants {
    double travel_speed_ratio = 1.0;  ///< k_c: mean speed of the wave's body over Vσ [-], > 0
    double dispersion = 0.25;         ///< κ: sd of the travel time over its mean [-], (0, 0.5)
    double damping_length = 30.0;     ///< λ: amplitude a = e^{−T/λ} per crossing [m], > 0
    double spread_angle = 0.5;        ///< β: the load spreads with sd z tan β [rad], (0, π/2)
    double return_spread_angle = 0.5; ///< β_r: the returning wave's spread, φ [rad], (0, π/2)
    /// β_f: the returning wave's spread onto a flat face, weighted by the flat face's share of
    /// the footprint (a plane front comes back onto the face it left) [rad], (0, π/2)
    double flat_return_spread_angle = 0.5;
    double layer_stiffness_ratio = 0.5; ///< c_s: layer modulus E_L over ρ Vσ² [-], ≥ 0
    double compacted_fraction = 0.1;    ///< ζ: the layer is compacted at h_c = ζ T [-], (0, 1)
    double layer_lag = 0.0; ///< ℓ: R_s lags E_L P by ℓ round trips 2τ(S) [-], ≥ 0 (0: none)
    /// φ: the cushion's angle of internal friction, for the bearing resistance [rad], [0, π/2)
    double friction_angle = 0.0;
    double bearing_factor = 0.0; ///< c_b: R_b over the textbook bearing capacity [-], ≥ 0 (0: off)
    /// ε_m: the capacity is mobilized linearly up to the penetration S = ε_m B [-], ≥ 0 (0: at
    /// once)
    double bearing_mobilization = 0.0;
    /// ε_r: the contact's front forms over the penetration δ = ε_r D (D the block's width):
    /// the impedance Z = ρ Vσ A_e sees the mean A_e of A' over the last δ (front_area) [-],
    /// [0, 1) (0: off, A_e = A', the paper's contact)
    double front_rise_ratio = 0.0;
    /// η: the footprint's spread of path lengths added to the travel time's dispersion,
    /// κ_eff² = κ² + (η g (T − S_p)/T)², g = footprint_path_spread [-], ≥ 0 (0: off, κ alone)
    double footprint_spread = 0.0;
    /// p: the travel time's spread grows as T^(1 − p), not as T: κ_eff = κ (D/T)^p, κ the spread
    /// on a column as thick as the block is wide, D (thickness_dispersion; p = 1/2: independent
    /// grain-scale delays summed, their variance ∝ T) [-], [0, 1) (0: off, κ on every T)
    double dispersion_thickness_exponent = 0.0;
    /// n: an element of the contact wetted while the contact's edge spreads slower than Vσ
    /// pushes with the share M_e^n of ρ Vσ v, M_e = v (db/dS)/Vσ the edge's speed over Vσ at
    /// its wetting (subsonic_edge_factor; the element keeps it) [-], [0, 10) (0: off, the
    /// paper's contact; a flat face, wetted at once, is never reduced)
    double subsonic_edge_exponent = 0.0;
    /// ε_w: the slab's reflection raises the wave's load by 1 + ε_w over the elastic doubling,
    /// F_t's wave part 2 (1 + ε_w) a (K ∗ N_d) (a compacting sand stiffens as the reflection
    /// stops it; the wave coming back is left as it was) [-], [0, 1) (0: off, the doubling)
    double wall_reflection_excess = 0.0;
    /// n_a: the cushion's flight. The layer has unloaded n_a round trips 2τ(0) = 2T/(k_c Vσ)
    /// after the peak of F_t's wave part; a block still moving down then finds the cushion
    /// airborne (the 3D DEM's base force falls to nothing) and falls free [-], ≥ 0 (0: off)
    double flight_delay = 0.0;
    /// n_f: the flight lasts n_f round trips 2τ(0) [-], ≥ 0 (0: off, no flight)
    double flight_round_trips = 0.0;
    /// ν: only a block still faster than ν v0 then flies (carried by its momentum; a slower
    /// one creeps in the layer, held by the bearing) [-], [0, 1)
    double flight_speed_ratio = 0.1;
    /// χ: the share of the penetration S that shortens the waves' path through the column,
    /// τ(S) = (T − χ S)/(k_c Vσ) (travel_column); 0 < χ < 1: the sand under the footprint is
    /// compacted and carried down, not all pushed aside, so more than T − S of it is crossed
    /// [-], (0, 1] (1: off, the column T − S)
    double path_shortening = 1.0;
    /// ψ: the share of the returning wave that comes back onto a flat face unspread (the sand
    /// column under the face), a floor to the spread share: φ_eff = max(φ_r, ψ f), f the flat
    /// face's share of the footprint (returning_share_with_column) [-], [0, 1] (0: off, φ_r)
    double return_column_share = 0.0;
    /// ψ_c: the same floor on the rest of the footprint (a cap's, the part not flat):
    /// φ_eff = max(φ_r, ψ f + ψ_c (1 − f)) (the sand plug under an immersed cap carries its
    /// share back along the column too) [-], [0, 1] (0: off, the floor on the flat face alone)
    double cap_return_column_share = 0.0;
    void validate() const; ///< ParameterError naming the constant
};

/// The calibrated constants for a dimension (2D: docs/slab/scenes.csv; 3D:
/// data/slab3d/scenes.csv, the stiffer-cushion study, every constant but ζ and ℓ refitted).
FiniteCushionConstants calibrated_finite_cushion_constants(Dimension dim);

/// The calibrated range: outside it a result is computed and warned, never refused.
struct FiniteCushionValidity {
    double max_pulse_ratio = 0.0;    ///< Π = t_pulse / (2T/Vσ) [-]
    double min_pulse_duration = 0.0; ///< t_pulse of the first wave [s]
    double min_size_ratio = 0.0;     ///< D/T [-]
    double max_size_ratio = 0.0;     ///< D/T [-]
    /// μ = M/(ρ A'max D): the heaviest block per footprint whose S the dimension's DEM study
    /// confirms (above it S is not validated: the 3D DEM's heavier blocks sank deeper) [-]
    double max_mass_ratio = 0.0;
    bool calibrated = false; ///< the dimension's constants come from its own DEM study
};
FiniteCushionValidity finite_cushion_validity(Dimension dim);

/// How to integrate (fixed step, second order).
struct FiniteCushionSettings {
    double steps_per_travel = 20.0; ///< N: dt ≤ τ(0)/N and the block's and layer's times/N [-]
    long max_steps = 2'000'000;     ///< a longer run is refused before it starts [-]
    bool keep_waveform = false;     ///< store the samples (else stop once results settle)
    /// Past the pulse (F_t's peak 2τ(0) behind, F_f and F_t below half their peaks, the
    /// second wave's window past) the step doubles, at most this many times, for the block
    /// creeping or settling (0: τ(0)/N to the end) [-]
    int tail_step_doublings = 3;
    /// Only the peaks, the penetration and the regime (Monte Carlo): no second wave and no
    /// load spread, and the run does not wait for the second wave's window.
    bool peak_only = false;
    /// With the subsonic edge's share (n > 0): the share f̄ of the elements wetted on a step
    /// taken once, on the predicted path, for both Z over the step and A_n's growth (the Monte
    /// Carlo: half the edge's work a step, a change of O(dt²) in the results measured in
    /// bench/results/uncertainty.md); false: A_n's growth from the step's own path [-].
    bool edge_share_per_step = false;
};

/// One case: the block and cushion (with T > 0), the constants and the settings.
struct FiniteCushionDefinition {
    ImpactModel model; ///< block, M [kg | kg/m], v0 [m/s], ρ [kg/m³], Vσ [m/s], T [m]
    FiniteCushionConstants constants; ///< see above (units per field)
    FiniteCushionSettings settings;   ///< see above (units per field)
};

/// One instant. 2D values per metre of depth.
struct FiniteCushionSample {
    double time = 0.0;               ///< t [s] from first contact
    double block_force = 0.0;        ///< F_f [N | N/m]
    double layer_reaction = 0.0;     ///< R_s, part of F_f [N | N/m]
    double bearing_resistance = 0.0; ///< R_b, part of F_f [N | N/m]
    double transmitted_force = 0.0;  ///< F_t over the static load [N | N/m]
    double penetration = 0.0;        ///< S [m]
    double velocity = 0.0;           ///< v [m/s], downward positive
};

struct FiniteCushionResult {
    CushionRegime regime = CushionRegime::FirstWave;
    double peak_block_force = 0.0;         ///< max F_f [N | N/m] (reaches_slab: the bound)
    double time_to_peak_block_force = 0.0; ///< [s]
    double penetration = 0.0;              ///< deepest S [m] (reaches_slab: T)
    double peak_transmitted_force = 0.0;   ///< max F_t over static [N | N/m] (reaches_slab: bound)
    double time_to_peak_transmitted = 0.0; ///< [s]
    double transmitted_to_block_ratio = 0.0; ///< F_t / F_f of this model [-]
    double radius_50 = 0.0;                  ///< 3D radius (2D half-width) holding 50 % of F_t [m]
    double radius_90 = 0.0;                  ///< the same for 90 % [m]
    double axis_pressure = 0.0; ///< slab pressure under the impact point [Pa] (2D: N/m per m)
    double layer_reaction_at_peak = 0.0; ///< R_s at the peak of F_f [N | N/m]
    double bearing_at_peak = 0.0;        ///< R_b at the peak of F_f [N | N/m]
    bool second_wave_found = false;      ///< else the two below are 0
    double second_wave_time = 0.0;       ///< [s]
    double second_wave_peak_force = 0.0; ///< [N | N/m]
    double pulse_ratio = 0.0;            ///< Π of the first wave [-]
    double size_ratio = 0.0;             ///< D/T [-]
    double mass_ratio = 0.0;            ///< μ = M/(ρ A'max D), the block's mass per footprint [-]
    double travel_time = 0.0;           ///< τ(0) = T/(k_c Vσ) [s]
    double travel_dispersion = 0.0;     ///< κ_eff: the kernel's sd over τ(0) [-]
    double compacted_thickness = 0.0;   ///< h_c = ζ T [m]
    double entry_velocity = 0.0;        ///< reaches_slab: v when T − S = h_c [m/s], else 0
    double entry_force = 0.0;           ///< reaches_slab: F_f then [N | N/m], else 0
    bool within_validated_range = true; ///< false: extrapolated (the warnings say why)
    long steps = 0;                     ///< steps taken [-]
    std::vector<std::string> warnings;
    std::vector<FiniteCushionSample> waveform; ///< when settings.keep_waveform
};

/// Runs the model. `first_wave` is simulate_impact's summary of the same model (for Π and
/// the run length). ParameterError on T ≤ 0 or bad constants; never NaN or inf.
FiniteCushionResult simulate_finite_cushion(const FiniteCushionDefinition& definition,
                                            const ImpactSummary& first_wave);

/// The same with the calibrated constants of the model's dimension.
FiniteCushionResult finite_cushion(const ImpactModel& model, const ImpactSummary& first_wave,
                                   const FiniteCushionSettings& settings = {});

/// The bearing capacity q_b [Pa] of the sand under a footing B [m] wide (2D: a strip; 3D: a
/// circle of diameter B) at the depth S [m], unit weight γ = ρ g [N/m³], friction angle φ
/// [rad] (docs/model.md, "The bearing resistance"):
///   q_b = ½ γ B N_γ s_γ + γ S N_q s_q d_q,
///   N_q = e^{π tan φ} tan²(π/4 + φ/2), N_γ = 2 (N_q + 1) tan φ,
///   strip s_q = s_γ = 1; circle s_q = 1 + tan φ, s_γ = 0.6;
///   d_q = 1 + 2 tan φ (1 − sin φ)² k, k = S/B (S ≤ B), atan(S/B) beyond.
double bearing_pressure(double width, double depth, double unit_weight, double friction_angle,
                        Dimension dim);

/// The contact with its front formed over the depth δ (docs/model.md, "The contact front
/// forms over a depth"): each element of the face pushes with ρ Vσ v once the face has moved δ
/// past the depth where it touched, in proportion before that, so that the impedance sees
///   A_e(S) = (Vd(S) − Vd(max(S − δ, 0)))/δ,
/// the mean of A' over the last δ of penetration (Vd = ∫₀^S A' dS, closed form) [m² | m].
/// δ [m] > 0; S < 0 gives 0.
double front_area(const BlockProfile& profile, Dimension dim, double penetration, double depth);

/// The flat face's first-contact peak with that front, over ρ Vσ v0 A (no gravity), β =
/// δ/(v0 τ_b), τ_b = M/(ρ Vσ A): M v dv/dS = −ρ Vσ A (S/δ) v up to S = δ gives
/// v = v0 (1 − β (S/δ)²/2), so the peak is 1 − β/2 at S = δ for β ≤ 2/3, else (2/3) √(2/(3β))
/// inside the ramp [-]; 1 at β = 0.
double front_rise_peak_ratio(double beta);

/// The share of ρ Vσ v with which an element of the contact pushes when the contact's edge
/// swept over it at M_e = v (db/dS)/Vσ (docs/model.md, "The first contact's impedance in 3D:
/// the contact's edge"): 1 while the edge spreads at Vσ or faster (the acoustic stage of a
/// blunt body's impact, Korobkin & Pukhnachov 1988: the medium ahead of the edge is not yet
/// disturbed), M_e^n below (the sand ahead of a slower edge escapes sideways; n calibrated)
/// [-]; 1 at n = 0; 0 for M_e ≤ 0 with n > 0.
double subsonic_edge_factor(double edge_mach, double exponent);

/// The spread of the path lengths from a footprint of half-width (3D: radius) b [m] to the
/// slab point under its centre, h [m] below (docs/model.md, "The footprint's spread of path
/// lengths"): the standard deviation of √(h² + r²)/h over the footprint, r uniform across
/// the strip (2D) or over the disc's area (3D) [-]. With a = b/h:
///   3D: g = q √(s² + 4 s + 1) / (√18 (s + 1)²), q = a², s = √(1 + q)   (→ a²/√48)
///   2D: g² = 1 + a²/3 − [(a √(1 + a²) + asinh a)/(2a)]²                  (→ a²/√45)
double footprint_path_spread(double half_width, double column, Dimension dim);

/// The travel kernel's dispersion with the footprint's spread added to κ in quadrature, as
/// times: κ_eff = √(κ² + (η g(b, h) h/T)²), at most 1/2 (the kernel without a pure delay)
/// [-]; κ itself when η = 0 (bit for bit).
double footprint_dispersion(double kappa, double eta, double half_width, double column,
                            double thickness, Dimension dim);

/// The travel time's spread over its mean on a column T [m] thick when the spread's variance
/// grows as T^(2 − 2p) rather than as T² (docs/model.md, "The travel time's spread grows
/// slower than the travel"): κ_eff = κ (L/T)^p, κ that of a column L [m] thick, at most 1/2
/// (the kernel without a pure delay) [-]; κ itself when p = 0 (bit for bit). p = 1/2 is the
/// central limit of a sum of independent delays (the variance ∝ the number crossed ∝ T).
double thickness_dispersion(double kappa, double exponent, double thickness, double reference);

/// The cushion's flight (docs/model.md, "Heavy slow blocks: the cushion's flight"): true when
/// the layer has unloaded, t [s] at least `delay` [s] (n_a 2τ(0)) past the peak of F_t's
/// wave part at `wave_peak_time` [s], while the block still moves down faster than
/// `min_velocity` [m/s] (the run: ν v0) and > 0;
/// never with delay ≤ 0 or before that wave has arrived (wave_peak_time < 0).
bool cushion_takes_off(double time, double wave_peak_time, double delay, double velocity,
                       double min_velocity);

/// The bounding force of the reaches_slab regime [N | N/m]: the block entering the
/// compacted layer h_c [m] at velocity v [m/s] under the force F0 [N], decelerated to rest
/// by a force rising linearly from F0 over h_c without the F0 work counted:
/// F_b = F0 + M v²/h_c + 2 M g.
double reaches_slab_bound(double mass, double velocity, double entry_force, double compacted,
                          double g);

/// The column the waves cross under a block at the penetration S [m] in a cushion T [m]
/// thick (docs/model.md, "The returning wave's path and amplitude"): T − χ S, never below
/// 0 [m]; T − S at χ = 1 (bit for bit).
double travel_column(double thickness, double penetration, double path_shortening);

/// The share of the returning wave that meets the footprint (docs/model.md, "The returning
/// wave's path and amplitude"): max(φ, ψ), φ the spread share (returning_share's) and ψ the
/// share that comes back unspread (the model passes ψ f) [-]; φ itself at ψ = 0 (bit for
/// bit), 1 at ψ = 1 (the 1D column: the whole reflected wave back on the face).
double returning_share_with_column(double spread_share, double column_share);

} // namespace rockshed::core
