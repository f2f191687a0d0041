#pragma once
// Design formulas of practice for the maximum impact force of a block on a granular
// cushion (the manuals and papers named in the table, "the reference" below; the
// derivations and check values are in docs/wave-speed-and-design-formulas.md), printed beside the
// seed paper's model by `rockshed compare`.
//
// Every formula function takes SI and returns SI; each converts to the formula's own
// units (t, kN, kN/m², kJ) inside, on the line that needs it. One table lists them
// (keyword, name, source, confidence, the [codes] keys each reads); the compare
// report and `list` read it. A formula whose inputs are missing is not run: its
// outcome lists what it needs.
#include "rockshed/core/units.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rockshed::core {

/// The thin-cushion amplification α of the Japanese manual (the reference §1).
enum class AlphaRule {
    Default,     ///< α = 1, the reference's default (thick cushion); shown as such
    Given,       ///< α given in [codes] alpha
    SqrtDOverT,  ///< α = (D/T)^0.5 when T/D < 1, else 1 — recalled, source not checked
    TOverDPower, ///< α = (T/D)^−0.58 when T/D < 1, else 1 — recalled, source not checked
};

/// Inputs of the design formulas, read from [codes]. Absent = not given: a formula
/// that needs it is listed as "needs: …", never run on a default.
struct DesignInputs {
    std::optional<double>
        lame_constant; ///< λ [Pa] (Japan manual; 1000 kN/m² = 1e6 Pa is usual for sand)
    AlphaRule alpha_rule = AlphaRule::Default;
    double alpha = 1.0;                       ///< α [-], >= 1, used when alpha_rule == Given
    std::optional<double> plate_load_modulus; ///< M_E [Pa] (Labiouse, ASTRA)
    std::optional<double> friction_angle;  ///< φ [rad] of the cushion (ASTRA φ_k, Chinese manual)
    std::optional<double> unit_weight;     ///< γ [N/m³] of the cushion (Chinese manual)
    std::optional<double> contact_modulus; ///< E* = E/(1 − ν²) [Pa] (general Hertz)
    std::optional<double> block_radius;    ///< R [m]; if absent the case's block gives D/2
    std::optional<double> block_mass;      ///< m [kg] of the real block; required for 2D cases
};

/// A value a formula used or needs, in SI, with where it came from (or, if it is
/// missing, what to set).
struct DesignQuantity {
    std::string symbol;          ///< "λ", "M_E", "m" …
    std::optional<double> value; ///< SI; empty = not given
    std::string unit;            ///< SI unit of `value` ("Pa", "kg", "rad", "-")
    std::string origin;          ///< "[codes] lame_constant", "[block] mass", "v²/(2g)" …
};

/// What the formulas take from the case itself (SI). The I/O layer fills it from a
/// case, with origins; a missing value carries the key to set in its origin.
struct DesignScenario {
    DesignQuantity mass{"m", std::nullopt, "kg", "[block] mass"};
    DesignQuantity impact_velocity{"v", std::nullopt, "m/s", "[impact]"};
    DesignQuantity block_radius{"R", std::nullopt, "m", "[codes] block_radius"};
    DesignQuantity block_diameter{"D", std::nullopt, "m", "[block] diameter"};
    DesignQuantity cushion_thickness{"T", std::nullopt, "m", "[cushion] thickness"};
    double g = units::standard_gravity; ///< [m/s²]
};

enum class Confidence {
    Checked,          ///< form confirmed by an independent derivation (the reference)
    SourceNotChecked, ///< recalled form: the original document was not at hand
};
std::string_view confidence_label(Confidence c); ///< "checked" | "source not checked"

enum class DesignFormula { JapanManual, Labiouse1996, Astra2008, Hertz, ChineseTunnel };

/// What a method's force acts on: the block on top of the cushion, or the slab below it.
enum class LoadTarget {
    Block, ///< the maximum impact force on the block ("weight impact force")
    Slab,  ///< the force transmitted to the slab (the program's transmitted-force model)
};
std::string_view load_target_label(LoadTarget t); ///< "force on the block" | "load on the slab"

struct DesignFormulaEntry {
    DesignFormula kind;
    std::string_view keyword;           ///< "japan-manual" …
    std::string_view name;              ///< human name
    std::string_view source;            ///< document and clause
    std::string_view formula;           ///< the formula as printed, in its own units
    Confidence confidence;              ///< of the formula itself
    std::string_view confidence_note;   ///< why
    std::vector<std::string_view> keys; ///< [codes] keys it reads
    /// Every formula of the table gives the force on the block
    /// (../shared/reference/design-formulas.md, its opening paragraph; ASTRA's static
    /// equivalent force on the slab was not at hand, its Sect. 3).
    LoadTarget gives = LoadTarget::Block;
};

/// The one table of design formulas.
const std::vector<DesignFormulaEntry>& design_formula_table();
const DesignFormulaEntry& design_formula_entry(DesignFormula kind);

/// The result of one formula on one scenario.
struct FormulaOutcome {
    DesignFormula kind = DesignFormula::JapanManual;
    bool evaluated = false;            ///< false: `needs` lists the missing inputs
    std::vector<std::string> needs;    ///< "λ ([codes] lame_constant)" …
    double peak_force = 0.0;           ///< maximum impact force on the block [N]
    std::optional<double> penetration; ///< [m], where the method gives one
    Confidence confidence =
        Confidence::Checked;            ///< of this result (a recalled α makes it unchecked)
    std::vector<DesignQuantity> inputs; ///< every input used, SI, with origin
    std::vector<std::string> notes;     ///< conditions the report must show
};

/// Runs every formula of the table on the scenario (in table order).
std::vector<FormulaOutcome> evaluate_design_formulas(const DesignScenario& scenario,
                                                     const DesignInputs& codes);

// ---- The formulas themselves: SI in, SI out ------------------------------------

/// Japan Road Association, Rockfall Countermeasures Manual (2000):
/// P = 2.108 (m g)^(2/3) λ^(2/5) H^(3/5) α, in kN with m in t, λ in kN/m², H in m.
double japan_manual_force(double mass, double fall_height, double lame_constant, double alpha,
                          double g = units::standard_gravity); ///< [N]

/// α of the manual for a block of diameter D on a cushion of thickness T (recalled).
double thin_cushion_amplification(AlphaRule rule, double block_diameter, double cushion_thickness);

/// Labiouse, Descoeudres & Montani (1996): F = 1.765 M_E^(2/5) R^(1/5) (m g h)^(3/5),
/// in kN with M_E in kN/m², R in m, m g h in kJ.
double labiouse_force(double mass, double fall_height, double block_radius,
                      double plate_load_modulus,
                      double g = units::standard_gravity); ///< [N]

/// FEDRO/ASTRA 12 006 (2008), recalled: F_k = 2.8 e^−0.5 r^0.7 M_E^0.4 tan φ (m v²/2)^0.6,
/// in kN with e, r in m, M_E in kN/m², m v²/2 in kJ.
double astra_force(double mass, double impact_velocity, double cushion_thickness,
                   double block_radius, double plate_load_modulus, double friction_angle); ///< [N]

struct ImpactEstimate {
    double peak_force = 0.0;  ///< [N]
    double penetration = 0.0; ///< [m]
};

/// Hertz contact of a sphere of radius R on an elastic half-space of modulus E*:
/// P = (4/3 E* √R)^(2/5) (5/4 m v²)^(3/5), δ = (15 m v² / (16 E* √R))^(2/5).
ImpactEstimate hertz_impact(double mass, double impact_velocity, double block_radius,
                            double contact_modulus);

/// Chinese tunnel-manual method (recalled): with k = 2 tan⁴(45° + φ/2) − 1 and F = π R²,
/// Z = v √(Q / (2 g γ F)) √(1/k), P = 2 γ Z k F (homogeneous: SI in, SI out).
ImpactEstimate chinese_tunnel_impact(double mass, double impact_velocity, double unit_weight,
                                     double friction_angle, double block_radius,
                                     double g = units::standard_gravity);

} // namespace rockshed::core
