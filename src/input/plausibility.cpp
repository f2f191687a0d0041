// The plausibility rules of case-file values and their warnings. Each bound is a value
// rarely met in rockfall practice, chosen so that the common unit slip lands outside it.
#include "rockshed/input/plausibility.hpp"

#include "rockshed/core/units.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace rockshed::input {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::string g(double x) {
    return fmt::format("{:.4g}", x);
}

// The likely slip behind an implausible value, as a hint "(did you mean ...)".
std::string likely_slip(const PlausibilityRule& r, double x, bool small) {
    const std::string key(r.key);
    if (key == "mass" || key == "block_mass")
        return small ? fmt::format(" (did you mean \"{} t\"?)", g(x))
                     : fmt::format(" (did you mean \"{} kg\"? a mass in kg given in t)",
                                   g(x / units::kg_per_t));
    if (key == "height") // 25 mm is most likely 25 m given in mm; 4000 m is 40 m in cm
        return small ? fmt::format(" (did you mean \"{} m\"?)", g(x * 1e3))
                     : fmt::format(" (did you mean \"{} cm\"? a free fall of {} m hits at {} m/s)",
                                   g(x), g(x), g(std::sqrt(2.0 * units::standard_gravity * x)));
    if (key == "density" || key == "max_dry_density") {
        if (!small)
            return x > 5000.0 ? fmt::format(" (a unit weight in N/m³? {} N/m³ is a density of {} "
                                            "kg/m³)",
                                            g(x), g(x / units::standard_gravity))
                              : " (a wet or grain density? the cushion's dry density is asked)";
        if (x < 10.0)
            return fmt::format(" (did you mean \"{} t/m3\"?)", g(x));
        if (x < 30.0)
            return fmt::format(" (a unit weight in kN/m³? {} kN/m³ is a density of {} kg/m³)", g(x),
                               g(x * 1e3 / units::standard_gravity));
        return "";
    }
    if (key == "rock_density") {
        if (!small)
            return fmt::format(" (an ore or a metal? rock, sandstone to peridotite, is {} to {} "
                               "kg/m³)",
                               g(r.low), g(r.high));
        if (x < 10.0)
            return fmt::format(" (did you mean \"{} t/m3\"?)", g(x));
        if (x < 40.0) // 26.5 kN/m³ of granite: ρ = γ/g
            return fmt::format(" (a unit weight in kN/m³? {} kN/m³ is a density of {} kg/m³)", g(x),
                               g(x * 1e3 / units::standard_gravity));
        return "";
    }
    if (key == "lame_constant" || key == "plate_load_modulus" || key == "contact_modulus")
        return small ? fmt::format(" (did you mean \"{} kN/m2\"?)", g(x)) : "";
    if (key == "unit_weight")
        return small ? fmt::format(" (did you mean \"{} kN/m3\"?)", g(x)) : "";
    if (key == "friction_angle")
        return small
                   ? fmt::format(" (radians? \"{} rad\" is {} deg)", g(x), g(units::rad_to_deg(x)))
                   : "";
    if (key == "thickness")
        return small ? "" : fmt::format(" (did you mean \"{} mm\"?)", g(x));
    if (key == "velocity")
        return small ? "" : fmt::format(" (did you mean \"{} km/h\"?)", g(x));
    return "";
}

} // namespace

const std::vector<PlausibilityRule>& plausibility_rules() {
    // The bounds of practice (mass, density, λ, φ) and their analogues for the other keys:
    // the seed paper's test blocks weigh 2 to 10 t (Table 2); dry sand and gravel cushions
    // lie between 1000 and 2700 kg/m³ (quartz grains about 2650 kg/m³); the usual λ for
    // sand is 1000 kN/m² (docs/wave-speed-and-design-formulas.md, the Japan manual's
    // check value); a granular cushion's friction angle is tens of degrees, so one below
    // 5 is most likely in radians; cushions are a few metres thick at most; rockfall
    // impact speeds stay below about 60 m/s (a 180 m free fall), and a fall of less than
    // 0.5 m is no rockfall (25 mm is 25 m given in mm); rock-shed design blocks stay below
    // 1000 t (the largest design blocks are some hundred tonnes), so 5000 t is most likely
    // 5000 kg given in t; a Proctor maximum dry density lies where the dry density does.
    static const std::vector<PlausibilityRule> rules{
        {"block", "mass", 100.0, 1.0e6, "for a rockfall block"},
        {"cushion", "density", 1000.0, 2700.0, "for the dry density of a sand or gravel cushion"},
        {"cushion", "thickness", 0.0, 5.0, "for a cushion"},
        {"impact", "velocity", 0.0, 60.0, "for a rockfall impact"},
        {"impact", "height", 0.5, 180.0, "for a rockfall's fall height"},
        {"cushion", "max_dry_density", 1000.0, 2700.0,
         "for the Proctor maximum dry density of a sand or gravel"},
        {"codes", "lame_constant", 1e5, inf, "for the Lamé constant of a cushion"},
        {"codes", "plate_load_modulus", 1e5, inf, "for a cushion's modulus"},
        {"codes", "contact_modulus", 1e5, inf, "for a cushion's modulus"},
        {"codes", "friction_angle", 5.0, inf, "for the friction angle of a granular cushion"},
        {"codes", "unit_weight", 1000.0, inf, "for the unit weight of a cushion"},
        {"codes", "block_mass", 100.0, 1.0e6, "for a rockfall block"},
        {"dem.particles", "density", 1000.0, inf, "for the density of grains"},
        // Rock is 2200 (sandstone) to 3400 kg/m³ (peridotite), granite 2600-2700, basalt
        // 2800-3000 (A. Alden, "Densities of common rock types", geology.about.com, table
        // of specific gravities; coal, 1100-1400, is no rockfall block); the low end less a
        // margin for porous rock. 2.7 is t/m³ given as kg/m³, 26.5 a unit weight in kN/m³.
        {"block", "rock_density", 2000.0, 3400.0, "for the density of rock"},
    };
    return rules;
}

std::string plausibility_warning(const PlausibilityRule& r, double x) {
    const bool small = x < r.low;
    if (!small && !(x > r.high))
        return "";
    const KeySpec* spec = case_schema().table(r.table)->key(r.key);
    const std::string unit(spec->unit());
    return fmt::format("[{}] {} {} {} is unusually {} {}{}", r.table, r.key, g(x), unit,
                       small ? "small" : "large", r.what, likely_slip(r, x, small));
}

std::vector<std::string> plausibility_warnings(const toml::table& root, CasePart part) {
    std::vector<std::string> out;
    for (const auto& r : plausibility_rules()) {
        const TableSpec* t = case_schema().table(r.table);
        if (t->part != part)
            continue;
        const toml::node* node =
            root.at_path(std::string(r.table) + "." + std::string(r.key)).node();
        if (!node)
            continue;
        double x = 0.0;
        if (auto f = node->value<double>())
            x = *f; // integers too
        else if (auto s = node->value_exact<std::string>())
            x = parse_quantity(*s, t->key(r.key)->quantity); // read (and checked) already
        else
            continue;
        if (std::string w = plausibility_warning(r, x); !w.empty())
            out.push_back(std::move(w));
    }
    return out;
}

std::string velocity_above_wave_speed_warning(double impact_velocity, double wave_speed) {
    if (impact_velocity < wave_speed)
        return "";
    return fmt::format("the impact velocity v0 = {} m/s is not below the stress-wave velocity "
                       "Vσ = {} m/s: the model's front runs ahead of the block only while "
                       "Vσ > v0 (docs/model.md); check the units of [impact] and [cushion] "
                       "wave_speed",
                       g(impact_velocity), g(wave_speed));
}

} // namespace rockshed::input
