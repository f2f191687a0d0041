#include "rockshed/core/design_formulas.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"

#include "reference_data.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace rockshed::core;
namespace units = rockshed::units;

namespace {

constexpr double g = units::standard_gravity;
constexpr double pi = units::pi;

// |a − b| within half a unit of the last printed digit of the reference's check value.
void check_printed(double value, double printed, double half_unit) {
    CAPTURE(value);
    CAPTURE(printed);
    CHECK(std::fabs(value - printed) <= half_unit);
}

DesignScenario scenario(double mass, double velocity, double radius, double diameter,
                        double thickness) {
    DesignScenario s;
    s.mass.value = mass;
    s.impact_velocity.value = velocity;
    s.block_radius.value = radius;
    s.block_radius.origin = "[block] diameter / 2";
    s.block_diameter.value = diameter;
    s.cushion_thickness.value = thickness;
    return s;
}

const FormulaOutcome& outcome(const std::vector<FormulaOutcome>& all, DesignFormula kind) {
    for (const auto& o : all)
        if (o.kind == kind)
            return o;
    throw std::logic_error("formula missing from the outcomes");
}

} // namespace

TEST_SUITE("core/design_formulas") {

    TEST_CASE("Japan manual: the reference's check value, in N, m in kg inside SI") {
        // m = 2 t, H = 10 m, λ = 1000 kN/m², α = 1 → P ≈ 967 kN (the reference §1).
        const double p = japan_manual_force(units::from_t(2.0), 10.0, 1000.0e3, 1.0, g);
        check_printed(units::to_kN(p), 967.0, 0.5);
        // Units pinned: the result is in N (not kN), and a mass in kg is not taken for t:
        // 2 kg would give 100× less (mass exponent 2/3 over a factor 1000).
        CHECK(p > 9.0e5);
        CHECK(japan_manual_force(2.0, 10.0, 1000.0e3, 1.0, g) == doctest::Approx(p / 100.0));
        CHECK(japan_manual_force(units::from_t(2.0), 10.0, 1000.0e3, 1.3, g) ==
              doctest::Approx(1.3 * p));
    }

    TEST_CASE(
        "Japan manual: 2.108 derived from Hertz (ν = 1/4, 2.6 t/m³ sphere), 2.455 in tf units") {
        // ν = 1/4: E = λ (1 + ν)(1 − 2ν)/ν = 2.5 λ, E* = E/(1 − ν²) = 8λ/3.
        const double nu = 0.25;
        const double e_over_lambda = (1 + nu) * (1 - 2 * nu) / nu;
        CHECK(e_over_lambda / (1 - nu * nu) == doctest::Approx(8.0 / 3.0));
        // P = (4/3 E* √R)^(2/5) (5/4 m v²)^(3/5) with m v² = 2 W H and W = γr (4/3) π R³:
        // P = c W^(2/3) λ^(2/5) H^(3/5) with c = (32/9)^(2/5) (5/2)^(3/5) (3/(4π γr))^(1/15).
        auto coefficient = [](double rock_unit_weight) {
            return std::pow(32.0 / 9.0, 0.4) * std::pow(2.5, 0.6) *
                   std::pow(3.0 / (4.0 * pi * rock_unit_weight), 1.0 / 15.0);
        };
        check_printed(coefficient(2.6 * g), 2.108, 0.0005); // kN, kN/m², γr = 25.5 kN/m³
        check_printed(coefficient(2.6), 2.455, 0.0005);     // tf, tf/m², γr = 2.6 tf/m³
        CHECK(coefficient(2.6) / coefficient(2.6 * g) == doctest::Approx(std::pow(g, 1.0 / 15.0)));
        // Mixing the two by hand is 16 % off.
        CHECK(2.455 / 2.108 - 1.0 == doctest::Approx(0.165).epsilon(0.01));
    }

    TEST_CASE("Japan manual coincides with general Hertz for E* = 8λ/3 and a 2.6 t/m³ sphere") {
        for (double mass : {500.0, 2000.0, 10000.0}) {
            const double lambda = 1.0e6, h = 12.0;
            const double radius = std::cbrt(3.0 * mass / (4.0 * pi * 2600.0));
            const ImpactEstimate hertz =
                hertz_impact(mass, std::sqrt(2 * g * h), radius, 8.0 * lambda / 3.0);
            // Only the printed rounding of 2.108 (the exact value is 2.10806…) separates them.
            CHECK(japan_manual_force(mass, h, lambda, 1.0, g) ==
                  doctest::Approx(hertz.peak_force).epsilon(1e-4));
        }
    }

    TEST_CASE("thin-cushion amplification α (recalled forms)") {
        CHECK(thin_cushion_amplification(AlphaRule::SqrtDOverT, 1.0, 0.5) ==
              doctest::Approx(std::sqrt(2.0)));
        CHECK(thin_cushion_amplification(AlphaRule::TOverDPower, 1.0, 0.5) ==
              doctest::Approx(std::pow(2.0, 0.58)));
        CHECK(thin_cushion_amplification(AlphaRule::SqrtDOverT, 1.0, 1.2) ==
              1.0); // T/D >= 1: not applied
        CHECK(thin_cushion_amplification(AlphaRule::Default, 1.0, 0.1) == 1.0);
    }

    TEST_CASE("Labiouse 1996: check value and Hertz with E* = (π/4) M_E") {
        // m = 1 t, h = 10 m, R = 0.45 m, M_E = 10 000 kN/m² → F ≈ 938 kN (the reference §2).
        const double f = labiouse_force(units::from_t(1.0), 10.0, 0.45, 10000.0e3, g);
        check_printed(units::to_kN(f), 938.0, 0.5);
        // 1.765 = (4/3 · π/4)^(2/5) (5/4 · 2)^(3/5) = 1.76513…
        CHECK(std::pow(pi / 3.0, 0.4) * std::pow(2.5, 0.6) == doctest::Approx(1.765).epsilon(1e-4));
        const ImpactEstimate hertz =
            hertz_impact(1000.0, std::sqrt(2 * g * 10.0), 0.45, pi / 4.0 * 10000.0e3);
        CHECK(f == doctest::Approx(hertz.peak_force).epsilon(1e-4));
        // M_E read as N/m² where kN/m² is meant would be 1000^(2/5) = 15.8× off: pinned in Pa.
        CHECK(labiouse_force(1000.0, 10.0, 0.45, 10000.0, g) ==
              doctest::Approx(f / std::pow(1000.0, 0.4)));
    }

    TEST_CASE("ASTRA 2008 (recalled): check value, and Labiouse × 1.59 tan φ (r/e)^0.5") {
        // e = 1.0 m, r = 0.45 m, φ = 35°, M_E = 10 000 kN/m², m = 1 t, v = √(2g·10) → F_k ≈ 699 kN.
        const double phi = units::deg_to_rad(35.0);
        const double v = std::sqrt(2 * g * 10.0);
        const double fk = astra_force(units::from_t(1.0), v, 1.0, 0.45, 10000.0e3, phi);
        check_printed(units::to_kN(fk), 699.0, 0.5);
        const double labiouse = labiouse_force(1000.0, 10.0, 0.45, 10000.0e3, g);
        for (double e : {0.5, 1.0, 2.0})
            CHECK(astra_force(1000.0, v, e, 0.45, 10000.0e3, phi) ==
                  doctest::Approx(labiouse * 2.8 / 1.765 * std::tan(phi) * std::sqrt(0.45 / e))
                      .epsilon(1e-12));
        check_printed(2.8 / 1.765, 1.59, 0.005); // printed to 3 figures
    }

    TEST_CASE("general Hertz: peak and penetration satisfy the energy balance") {
        const double m = 2000.0, v = 14.0, r = 0.5, estar = 2.0e6;
        const ImpactEstimate est = hertz_impact(m, v, r, estar);
        const double k = 4.0 / 3.0 * estar * std::sqrt(r);
        CHECK(est.peak_force == doctest::Approx(k * std::pow(est.penetration, 1.5)).epsilon(1e-12));
        CHECK(0.4 * k * std::pow(est.penetration, 2.5) ==
              doctest::Approx(0.5 * m * v * v).epsilon(1e-12));
    }

    TEST_CASE("Chinese tunnel manual (recalled): check value and energy balance") {
        // Q = 19.6 kN, v = 14.0 m/s, γ = 18 kN/m³, φ = 35°, R = 0.5 m → Z ≈ 0.73 m, P ≈ 539 kN.
        const double mass = units::from_kN(19.6) / g;
        const ImpactEstimate est =
            chinese_tunnel_impact(mass, 14.0, 18.0e3, units::deg_to_rad(35.0), 0.5, g);
        check_printed(est.penetration, 0.73, 0.005);
        check_printed(units::to_kN(est.peak_force), 539.0, 0.5);
        // Resistance 2 γ k F z grows linearly with depth: its work γ k F Z² is ½ m v².
        const double k = 2.0 * std::pow(std::tan(units::deg_to_rad(45.0 + 17.5)), 4) - 1.0;
        const double area = pi * 0.25;
        CHECK(18.0e3 * k * area * est.penetration * est.penetration ==
              doctest::Approx(0.5 * mass * 14.0 * 14.0));
        // Homogeneous: the same inputs in kN and kN/m³ give the same Z and a force in kN.
        const ImpactEstimate in_kN =
            chinese_tunnel_impact(mass / 1000.0, 14.0, 18.0, units::deg_to_rad(35.0), 0.5, g);
        CHECK(in_kN.penetration == doctest::Approx(est.penetration));
        CHECK(in_kN.peak_force == doctest::Approx(units::to_kN(est.peak_force)));
    }

    TEST_CASE("one table: keywords unique, every formula has source, confidence and keys") {
        const auto& table = design_formula_table();
        CHECK(table.size() == 5);
        for (std::size_t i = 0; i < table.size(); ++i) {
            CHECK_FALSE(table[i].source.empty());
            CHECK_FALSE(table[i].keys.empty());
            for (std::size_t j = i + 1; j < table.size(); ++j)
                CHECK(table[i].keyword != table[j].keyword);
        }
        CHECK(design_formula_entry(DesignFormula::Astra2008).confidence ==
              Confidence::SourceNotChecked);
        CHECK(design_formula_entry(DesignFormula::ChineseTunnel).confidence ==
              Confidence::SourceNotChecked);
        CHECK(design_formula_entry(DesignFormula::JapanManual).confidence == Confidence::Checked);
        CHECK(confidence_label(Confidence::Checked) == "checked");
        CHECK(confidence_label(Confidence::SourceNotChecked) == "source not checked");
    }

    TEST_CASE("missing inputs are listed as needs, never run on a default") {
        const auto all =
            evaluate_design_formulas(scenario(2000, 14, 0.5, 1.0, 1.0), DesignInputs{});
        CHECK(all.size() == 5);
        for (const auto& o : all) {
            CHECK_FALSE(o.evaluated);
            CHECK(o.peak_force == 0.0);
            CHECK(o.inputs.empty());
        }
        CHECK(outcome(all, DesignFormula::JapanManual).needs ==
              std::vector<std::string>{"λ ([codes] lame_constant)"});
        CHECK(outcome(all, DesignFormula::Astra2008).needs ==
              std::vector<std::string>{"M_E ([codes] plate_load_modulus)",
                                       "φ ([codes] friction_angle)"});
        CHECK(outcome(all, DesignFormula::ChineseTunnel).needs ==
              std::vector<std::string>{"γ ([codes] unit_weight)", "φ ([codes] friction_angle)"});

        // A 2D case has no 3D block mass unless [codes] block_mass gives it.
        DesignScenario s2d = scenario(2000, 14, 0.5, 1.0, 1.0);
        s2d.mass.value.reset();
        s2d.mass.origin = "[codes] block_mass";
        DesignInputs codes;
        codes.lame_constant = 1.0e6;
        const auto japan =
            outcome(evaluate_design_formulas(s2d, codes), DesignFormula::JapanManual);
        CHECK_FALSE(japan.evaluated);
        CHECK(japan.needs == std::vector<std::string>{"m ([codes] block_mass)"});
    }

    TEST_CASE("all inputs given: every formula runs on the reference's check inputs") {
        DesignInputs codes;
        codes.lame_constant = 1000.0e3;
        codes.plate_load_modulus = 10000.0e3;
        codes.friction_angle = units::deg_to_rad(35.0);
        codes.unit_weight = 18.0e3;
        codes.contact_modulus = 8.0 / 3.0 * 1000.0e3;
        const auto all = evaluate_design_formulas(
            scenario(1000.0, std::sqrt(2 * g * 10.0), 0.45, 0.9, 1.0), codes);
        for (const auto& o : all) {
            CAPTURE(static_cast<int>(o.kind));
            CHECK(o.evaluated);
            CHECK(o.needs.empty());
            CHECK(o.peak_force > 0.0);
        }
        check_printed(units::to_kN(outcome(all, DesignFormula::Labiouse1996).peak_force), 938.0,
                      0.5);
        check_printed(units::to_kN(outcome(all, DesignFormula::Astra2008).peak_force), 699.0, 0.5);
        CHECK(outcome(all, DesignFormula::Astra2008).confidence == Confidence::SourceNotChecked);
        CHECK(outcome(all, DesignFormula::JapanManual).confidence == Confidence::Checked);
        CHECK(outcome(all, DesignFormula::Hertz).penetration.has_value());
        CHECK(outcome(all, DesignFormula::ChineseTunnel).penetration.has_value());
        CHECK_FALSE(outcome(all, DesignFormula::Labiouse1996).penetration.has_value());
        // The Japanese result lists α = 1 as the manual's default, not silently.
        const auto& japan = outcome(all, DesignFormula::JapanManual);
        bool alpha_listed = false;
        for (const auto& q : japan.inputs)
            if (q.symbol == "α")
                alpha_listed = q.value == 1.0 && q.origin.find("default") != std::string::npos;
        CHECK(alpha_listed);
        CHECK(japan.notes.empty()); // T = 1.0 m ≥ D = 0.9 m: no thin-cushion warning
        // On a thin cushion (T < D) the default α = 1 carries a warning.
        const auto thin = evaluate_design_formulas(scenario(1000.0, 14.0, 0.45, 0.9, 0.5), codes);
        CHECK(outcome(thin, DesignFormula::JapanManual).notes ==
              std::vector<std::string>{
                  "T/D < 1: the manual amplifies the force on a thin cushion (α > 1); "
                  "set [codes] alpha or alpha_form"});
        // ... and α = 1 is not called the thick-cushion default there.
        for (const auto& q : outcome(thin, DesignFormula::JapanManual).inputs)
            if (q.symbol == "α") {
                CHECK(q.origin == "[codes] alpha not given: α = 1 is the thick-cushion value, here "
                                  "T/D = 0.56 < 1");
                CHECK(q.origin.find("default") == std::string::npos);
            }
    }

    TEST_CASE("a named α form flags the Japanese result as source not checked") {
        DesignInputs codes;
        codes.lame_constant = 1000.0e3;
        codes.alpha_rule = AlphaRule::SqrtDOverT;
        const double v = std::sqrt(2 * g * 10.0);
        const auto japan =
            outcome(evaluate_design_formulas(scenario(2000.0, v, 0.5, 1.0, 0.5), codes),
                    DesignFormula::JapanManual);
        CHECK(japan.evaluated);
        CHECK(japan.confidence == Confidence::SourceNotChecked);
        CHECK(japan.peak_force ==
              doctest::Approx(std::sqrt(2.0) * japan_manual_force(2000.0, 10.0, 1.0e6, 1.0, g)));
        // Without a cushion thickness the form cannot be evaluated.
        DesignScenario s = scenario(2000.0, v, 0.5, 1.0, 0.5);
        s.cushion_thickness.value.reset();
        const auto without =
            outcome(evaluate_design_formulas(s, codes), DesignFormula::JapanManual);
        CHECK_FALSE(without.evaluated);
        CHECK(without.needs == std::vector<std::string>{"T ([cushion] thickness)"});
    }

    TEST_CASE("bad arguments to the formula functions are parameter errors") {
        CHECK_THROWS_AS(japan_manual_force(2000.0, 10.0, -1.0, 1.0), rockshed::ParameterError);
        CHECK_THROWS_AS(labiouse_force(-1.0, 10.0, 0.45, 1e7), rockshed::ParameterError);
        CHECK(hertz_impact(1000.0, 0.0, 0.5, 1e6).peak_force == 0.0); // no velocity, no force
    }

    TEST_CASE("reference data: the check values of tests/data/design_formula_check_values.csv") {
        const auto rows =
            rockshed::test::read_reference("tests/data/design_formula_check_values.csv");
        CHECK(rows.size() == 5);
        for (const auto& row : rows) {
            CAPTURE(row.where());
            const std::string formula = row.text("formula");
            const double mass =
                row.has("mass_kg") ? row.number("mass_kg") : row.number("weight_N") / g;
            const double v = row.has("velocity_m_s")
                                 ? row.number("velocity_m_s")
                                 : std::sqrt(2.0 * g * row.number("fall_height_m"));
            const auto phi = [&] { return units::deg_to_rad(row.number("friction_angle_deg")); };
            ImpactEstimate est;
            if (formula == "japan-manual")
                est.peak_force =
                    japan_manual_force(mass, row.number("fall_height_m"),
                                       row.number("lame_constant_Pa"), row.number("alpha"), g);
            else if (formula == "labiouse-1996")
                est.peak_force =
                    labiouse_force(mass, row.number("fall_height_m"), row.number("radius_m"),
                                   row.number("plate_load_modulus_Pa"), g);
            else if (formula == "astra-2008")
                est.peak_force =
                    astra_force(mass, v, row.number("thickness_m"), row.number("radius_m"),
                                row.number("plate_load_modulus_Pa"), phi());
            else if (formula == "chinese-tunnel")
                est = chinese_tunnel_impact(mass, v, row.number("unit_weight_N_m3"), phi(),
                                            row.number("radius_m"), g);
            else
                FAIL("unknown formula " << formula);
            const std::string quantity = row.text("quantity");
            const double value = quantity == "penetration" ? est.penetration : est.peak_force;
            const double in_unit = row.text("unit") == "kN" ? units::to_kN(value) : value;
            check_printed(in_unit, row.number("expected"), row.number("tolerance"));
        }
    }

} // TEST_SUITE
