#include "rockshed/core/design_formulas.hpp"

#include "rockshed/core/error.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace rockshed::core {

namespace {

void require_positive(const char* key, double x) {
    if (!(x > 0.0) || !std::isfinite(x))
        throw ParameterError(key, std::string(key) + " must be finite and > 0");
}

// Mass, height and velocity may be zero (no impact, no force), not negative.
void require_non_negative(const char* key, double x) {
    if (!(x >= 0.0) || !std::isfinite(x))
        throw ParameterError(key, std::string(key) + " must be finite and >= 0");
}

// J → kJ (= kN·m): energies enter the manuals in kJ.
constexpr double to_kJ(double joule) {
    return units::to_kN(joule);
}

// T/D for a message, two decimals ("0.80").
std::string format_ratio(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", x);
    return buf;
}

} // namespace

std::string_view load_target_label(LoadTarget t) {
    return t == LoadTarget::Block ? "force on the block" : "load on the slab";
}

std::string_view confidence_label(Confidence c) {
    return c == Confidence::Checked ? "checked" : "source not checked";
}

const std::vector<DesignFormulaEntry>& design_formula_table() {
    // One table: the compare report and `list` read it; only this table and
    // evaluate_design_formulas() need editing to add a formula.
    static const std::vector<DesignFormulaEntry> table{
        {DesignFormula::JapanManual,
         "japan-manual",
         "Japan Road Association manual",
         "Japan Road Association, Rockfall Countermeasures Manual (2000)",
         "P = 2.108 (m g)^(2/3) λ^(2/5) H^(3/5) α  [kN; m in t, λ in kN/m², H in m]",
         Confidence::Checked,
         "form and 2.108 derived from Hertz with E* = 8λ/3 and a 2.6 t/m³ sphere; the α forms are "
         "recalled",
         {"lame_constant", "alpha", "alpha_form", "block_mass"}},
        {DesignFormula::Labiouse1996,
         "labiouse-1996",
         "Labiouse, Descoeudres & Montani",
         "Labiouse, Descoeudres & Montani (1996), EPFL drop tests",
         "F = 1.765 M_E^(2/5) R^(1/5) (m g h)^(3/5)  [kN; M_E in kN/m², R in m, m g h in kJ]",
         Confidence::Checked,
         "1.765 is the Hertz coefficient with E* = (π/4) M_E",
         {"plate_load_modulus", "block_radius", "block_mass"}},
        {DesignFormula::Astra2008,
         "astra-2008",
         "FEDRO/ASTRA guideline",
         "Swiss FEDRO/ASTRA 12 006 (2008), rockfall on protection galleries",
         "F_k = 2.8 e^(−0.5) r^(0.7) M_E^(0.4) tan φ_k (m v²/2)^(0.6)  [kN; e, r in m, M_E in "
         "kN/m², kJ]",
         Confidence::SourceNotChecked,
         "recalled form; the guideline was not at hand",
         {"plate_load_modulus", "friction_angle", "block_radius", "block_mass"}},
        {DesignFormula::Hertz,
         "hertz",
         "General Hertz contact",
         "Hertz contact of a sphere on an elastic half-space (reference §1)",
         "P = (4/3 E* √R)^(2/5) (5/4 m v²)^(3/5),  δ = (15 m v² / (16 E* √R))^(2/5)  [SI]",
         Confidence::Checked,
         "closed-form elastic contact; E* and R are the user's",
         {"contact_modulus", "block_radius", "block_mass"}},
        {DesignFormula::ChineseTunnel,
         "chinese-tunnel",
         "Chinese tunnel-manual method",
         "Chinese tunnel-manual method (penetration-depth based)",
         "Z = v √(Q/(2 g γ F)) √(1/k),  P = 2 γ Z k F,  k = 2 tan⁴(45° + φ/2) − 1, F = π R²",
         Confidence::SourceNotChecked,
         "recalled form; internally consistent energy balance",
         {"unit_weight", "friction_angle", "block_radius", "block_mass"}},
    };
    return table;
}

const DesignFormulaEntry& design_formula_entry(DesignFormula kind) {
    for (const auto& e : design_formula_table())
        if (e.kind == kind)
            return e;
    throw ParameterError("formula", "unknown design formula");
}

double japan_manual_force(double mass, double fall_height, double lame_constant, double alpha,
                          double g) {
    require_non_negative("mass", mass);
    require_non_negative("fall_height", fall_height);
    require_positive("lame_constant", lame_constant);
    require_positive("alpha", alpha);
    const double weight_kN = units::to_t(mass) * g; // m in t, so m·g is in kN (the reference §1)
    const double lame_kN_m2 = units::to_kPa(lame_constant); // Pa → kN/m²
    // Japan Road Association manual (2000): P = 2.108 (m g)^(2/3) λ^(2/5) H^(3/5) α [kN] — checked
    // (the reference §1: Hertz with E* = 8λ/3 and a 2.6 t/m³ sphere gives 2.108 in kN units)
    const double force_kN = 2.108 * std::pow(weight_kN, 2.0 / 3.0) * std::pow(lame_kN_m2, 0.4) *
                            std::pow(fall_height, 0.6) * alpha;
    return units::from_kN(force_kN);
}

double thin_cushion_amplification(AlphaRule rule, double block_diameter, double cushion_thickness) {
    if (rule == AlphaRule::Default || rule == AlphaRule::Given)
        return 1.0;
    require_positive("block diameter", block_diameter);
    require_positive("thickness", cushion_thickness);
    const double ratio = cushion_thickness / block_diameter;
    if (ratio >= 1.0)
        return 1.0; // applied when T/D < 1 (recalled, the reference §1)
    // recalled, source not checked: α = (D/T)^0.5 or α = (T/D)^−0.58 (the reference §1)
    return rule == AlphaRule::SqrtDOverT ? std::pow(1.0 / ratio, 0.5) : std::pow(ratio, -0.58);
}

double labiouse_force(double mass, double fall_height, double block_radius,
                      double plate_load_modulus, double g) {
    require_non_negative("mass", mass);
    require_non_negative("fall_height", fall_height);
    require_positive("block_radius", block_radius);
    require_positive("plate_load_modulus", plate_load_modulus);
    const double energy_kJ = to_kJ(mass * g * fall_height); // m g h in kJ
    const double modulus_kN_m2 = units::to_kPa(plate_load_modulus);
    // Labiouse et al. (1996): F = 1.765 M_E^(2/5) R^(1/5) (m g h)^(3/5) [kN] — checked
    // (the reference §2: 1.765 is the Hertz coefficient with E* = (π/4) M_E)
    const double force_kN = 1.765 * std::pow(modulus_kN_m2, 0.4) * std::pow(block_radius, 0.2) *
                            std::pow(energy_kJ, 0.6);
    return units::from_kN(force_kN);
}

double astra_force(double mass, double impact_velocity, double cushion_thickness,
                   double block_radius, double plate_load_modulus, double friction_angle) {
    require_non_negative("mass", mass);
    require_non_negative("impact_velocity", impact_velocity);
    require_positive("thickness", cushion_thickness);
    require_positive("block_radius", block_radius);
    require_positive("plate_load_modulus", plate_load_modulus);
    require_positive("friction_angle", friction_angle);
    const double energy_kJ = to_kJ(0.5 * mass * impact_velocity * impact_velocity); // m v²/2 in kJ
    const double modulus_kN_m2 = units::to_kPa(plate_load_modulus);
    // FEDRO/ASTRA 12 006 (2008) (the reference §3), recalled — source not checked:
    // F_k = 2.8 e^−0.5 r^0.7 M_E^0.4 tan φ_k (m v²/2)^0.6 [kN]
    const double force_kN = 2.8 * std::pow(cushion_thickness, -0.5) * std::pow(block_radius, 0.7) *
                            std::pow(modulus_kN_m2, 0.4) * std::tan(friction_angle) *
                            std::pow(energy_kJ, 0.6);
    return units::from_kN(force_kN);
}

ImpactEstimate hertz_impact(double mass, double impact_velocity, double block_radius,
                            double contact_modulus) {
    require_non_negative("mass", mass);
    require_non_negative("impact_velocity", impact_velocity);
    require_positive("block_radius", block_radius);
    require_positive("contact_modulus", contact_modulus);
    const double stiffness =
        4.0 / 3.0 * contact_modulus * std::sqrt(block_radius); // P = k δ^(3/2), Hertz
    const double mv2 = mass * impact_velocity * impact_velocity;
    ImpactEstimate out;
    // General Hertz (the reference §1) — checked: the energy balance ½ m v² = (2/5) k δ^(5/2)
    // gives δ, and P = k δ^(3/2).
    out.peak_force = std::pow(stiffness, 0.4) * std::pow(1.25 * mv2, 0.6);
    out.penetration =
        std::pow(15.0 * mv2 / (16.0 * contact_modulus * std::sqrt(block_radius)), 0.4);
    return out;
}

ImpactEstimate chinese_tunnel_impact(double mass, double impact_velocity, double unit_weight,
                                     double friction_angle, double block_radius, double g) {
    require_non_negative("mass", mass);
    require_non_negative("impact_velocity", impact_velocity);
    require_positive("unit_weight", unit_weight);
    require_positive("friction_angle", friction_angle);
    require_positive("block_radius", block_radius);
    const double weight = mass * g;                              // Q [N]
    const double area = units::pi * block_radius * block_radius; // F = π R²
    const double passive =
        std::pow(std::tan(units::pi / 4.0 + 0.5 * friction_angle), 4); // tan⁴(45° + φ/2)
    const double k = 2.0 * passive - 1.0;
    ImpactEstimate out;
    // Chinese tunnel manual (the reference §4), recalled — source not checked:
    // Z = v √(Q/(2 g γ F)) √(1/k),  P = 2 γ Z k F (homogeneous, so SI throughout)
    out.penetration =
        impact_velocity * std::sqrt(weight / (2.0 * g * unit_weight * area)) * std::sqrt(1.0 / k);
    out.peak_force = 2.0 * unit_weight * out.penetration * k * area;
    return out;
}

namespace {

// Collects inputs and missing inputs for one formula.
class Gather {
  public:
    explicit Gather(FormulaOutcome& out) : out_(out) {}
    /// Records q as used if it has a value, as needed otherwise; returns its value or 0.
    double use(const DesignQuantity& q) {
        if (q.value) {
            out_.inputs.push_back(q);
            return *q.value;
        }
        out_.needs.push_back(q.symbol + " (" + q.origin + ")");
        return 0.0;
    }
    bool complete() const { return out_.needs.empty(); }

  private:
    FormulaOutcome& out_;
};

DesignQuantity from_codes(const char* symbol, const std::optional<double>& v, const char* unit,
                          const char* key) {
    return {symbol, v, unit, std::string("[codes] ") + key};
}

/// The inputs every formula draws from: the scenario, the [codes] values, H from v.
struct FormulaInputs {
    const DesignScenario& s;
    const DesignInputs& codes;
    double v;              ///< impact velocity [m/s] (0 when not given)
    DesignQuantity height; ///< H = v²/(2g)
    DesignQuantity lame, modulus, phi, gamma, estar;
};

/// α of the Japan manual: given, the thick-cushion default, or a recalled form of T/D.
double japan_manual_alpha(Gather& g, FormulaOutcome& out, const FormulaInputs& in) {
    const DesignScenario& s = in.s;
    const DesignInputs& codes = in.codes;
    double alpha = 1.0;
    if (codes.alpha_rule == AlphaRule::Given) {
        alpha = g.use({"α", codes.alpha, "-", "[codes] alpha"});
    } else if (codes.alpha_rule == AlphaRule::Default) {
        // α = 1 is the manual's value for a thick cushion (T/D >= 1) only: on a thin
        // one it is not a default but an unset amplification (the reference §1).
        const bool thin = s.block_diameter.value && s.cushion_thickness.value &&
                          *s.cushion_thickness.value < *s.block_diameter.value;
        out.inputs.push_back(
            {"α", 1.0, "-",
             thin ? "[codes] alpha not given: α = 1 is the thick-cushion value, "
                    "here T/D = " +
                        format_ratio(*s.cushion_thickness.value / *s.block_diameter.value) + " < 1"
                  : "manual default for a thick cushion (T/D >= 1 or T not given); [codes] "
                    "alpha not given"});
        if (thin)
            out.notes.push_back(
                "T/D < 1: the manual amplifies the force on a thin cushion (α > 1); "
                "set [codes] alpha or alpha_form");
    } else {
        const double d = g.use(s.block_diameter);
        const double t = g.use(s.cushion_thickness);
        if (g.complete()) {
            alpha = thin_cushion_amplification(codes.alpha_rule, d, t);
            out.inputs.push_back({"α", alpha, "-",
                                  codes.alpha_rule == AlphaRule::SqrtDOverT
                                      ? "[codes] alpha_form: (D/T)^0.5 if T/D < 1, else 1"
                                      : "[codes] alpha_form: (T/D)^-0.58 if T/D < 1, else 1"});
        }
        out.confidence = Confidence::SourceNotChecked; // the α forms are recalled
        out.notes.push_back("α form recalled, source not checked");
    }
    return alpha;
}

void japan_manual(Gather& g, FormulaOutcome& out, const FormulaInputs& in) {
    const double m = g.use(in.s.mass);
    const double h = g.use(in.height);
    const double l = g.use(in.lame);
    const double alpha = japan_manual_alpha(g, out, in);
    if (g.complete())
        out.peak_force = japan_manual_force(m, h, l, alpha, in.s.g);
}

void labiouse(Gather& g, FormulaOutcome& out, const FormulaInputs& in) {
    const double m = g.use(in.s.mass);
    const double h = g.use(in.height);
    const double r = g.use(in.s.block_radius);
    const double me = g.use(in.modulus);
    if (g.complete())
        out.peak_force = labiouse_force(m, h, r, me, in.s.g);
}

void astra(Gather& g, FormulaOutcome& out, const FormulaInputs& in) {
    const double m = g.use(in.s.mass);
    g.use(in.s.impact_velocity);
    const double e = g.use(in.s.cushion_thickness);
    const double r = g.use(in.s.block_radius);
    const double me = g.use(in.modulus);
    const double f = g.use(in.phi);
    if (g.complete())
        out.peak_force = astra_force(m, in.v, e, r, me, f);
    out.notes.push_back("the guideline's penetration, static equivalent force and load spreading "
                        "are not implemented (not at hand)");
}

void hertz(Gather& g, FormulaOutcome& out, const FormulaInputs& in) {
    const double m = g.use(in.s.mass);
    g.use(in.s.impact_velocity);
    const double r = g.use(in.s.block_radius);
    const double e = g.use(in.estar);
    if (g.complete()) {
        const ImpactEstimate est = hertz_impact(m, in.v, r, e);
        out.peak_force = est.peak_force;
        out.penetration = est.penetration;
    }
}

void chinese_tunnel(Gather& g, FormulaOutcome& out, const FormulaInputs& in) {
    const double m = g.use(in.s.mass);
    g.use(in.s.impact_velocity);
    const double gm = g.use(in.gamma);
    const double f = g.use(in.phi);
    const double r = g.use(in.s.block_radius);
    if (g.complete()) {
        const ImpactEstimate est = chinese_tunnel_impact(m, in.v, gm, f, r, in.s.g);
        out.peak_force = est.peak_force;
        out.penetration = est.penetration;
    }
}

} // namespace

std::vector<FormulaOutcome> evaluate_design_formulas(const DesignScenario& s,
                                                     const DesignInputs& codes) {
    const double v = s.impact_velocity.value.value_or(0.0);
    const FormulaInputs in{
        s,
        codes,
        v,
        {"H", s.impact_velocity.value ? std::optional<double>(v * v / (2.0 * s.g)) : std::nullopt,
         "m", "H = v²/(2g) from [impact]"},
        from_codes("λ", codes.lame_constant, "Pa", "lame_constant"),
        from_codes("M_E", codes.plate_load_modulus, "Pa", "plate_load_modulus"),
        from_codes("φ", codes.friction_angle, "rad", "friction_angle"),
        from_codes("γ", codes.unit_weight, "N/m³", "unit_weight"),
        from_codes("E*", codes.contact_modulus, "Pa", "contact_modulus")};
    std::vector<FormulaOutcome> outcomes;
    for (const auto& entry : design_formula_table()) {
        FormulaOutcome out;
        out.kind = entry.kind;
        out.confidence = entry.confidence;
        Gather g(out);
        switch (entry.kind) {
        case DesignFormula::JapanManual:
            japan_manual(g, out, in);
            break;
        case DesignFormula::Labiouse1996:
            labiouse(g, out, in);
            break;
        case DesignFormula::Astra2008:
            astra(g, out, in);
            break;
        case DesignFormula::Hertz:
            hertz(g, out, in);
            break;
        case DesignFormula::ChineseTunnel:
            chinese_tunnel(g, out, in);
            break;
        }
        out.evaluated = g.complete();
        if (!out.evaluated)
            out.inputs.clear(); // a formula not run reports what it needs, not a partial list
        outcomes.push_back(std::move(out));
    }
    return outcomes;
}

} // namespace rockshed::core
