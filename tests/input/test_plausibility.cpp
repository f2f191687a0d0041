// Plausibility warnings: a value far outside practice is named with its likely slip.
#include "rockshed/input/plausibility.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace rockshed::input;

namespace {

const PlausibilityRule& rule(std::string_view table, std::string_view key) {
    for (const auto& r : plausibility_rules())
        if (r.table == table && r.key == key)
            return r;
    throw std::logic_error("no rule");
}

std::vector<std::string> warnings(const std::string& toml, CasePart part = CasePart::Model) {
    return plausibility_warnings(TomlDocument::from_string(toml, "p.toml").root(), part);
}

} // namespace

TEST_SUITE("input/plausibility") {

    TEST_CASE("every rule names a numeric key of the schema and a non-empty interval") {
        for (const auto& r : plausibility_rules()) {
            CAPTURE(r.key);
            const TableSpec* t = case_schema().table(r.table);
            REQUIRE(t != nullptr);
            REQUIRE(t->key(r.key) != nullptr);
            CHECK(quantity_with_unit(t->key(r.key)->unit()).has_value());
            CHECK(r.low < r.high);
        }
    }

    TEST_CASE("the common slips: mass in t, density in t/m3, lambda in kN/m2, angle in rad") {
        CHECK(plausibility_warning(rule("block", "mass"), 5.0) ==
              "[block] mass 5 kg is unusually small for a rockfall block (did you mean \"5 t\"?)");
        CHECK(plausibility_warning(rule("cushion", "density"), 1.6) ==
              "[cushion] density 1.6 kg/m³ is unusually small for the dry density of a sand or "
              "gravel cushion (did you mean \"1.6 t/m3\"?)");
        CHECK(plausibility_warning(rule("cushion", "density"), 16.0)
                  .find("a unit weight in kN/m³? 16 kN/m³ is a density of 1632 kg/m³") !=
              std::string::npos);
        CHECK(plausibility_warning(rule("cushion", "density"), 2800.0).find("unusually large") !=
              std::string::npos);
        CHECK(plausibility_warning(rule("codes", "lame_constant"), 1000.0) ==
              "[codes] lame_constant 1000 Pa is unusually small for the Lamé constant of a "
              "cushion (did you mean \"1000 kN/m2\"?)");
        CHECK(plausibility_warning(rule("codes", "friction_angle"), 0.61) ==
              "[codes] friction_angle 0.61 deg is unusually small for the friction angle of a "
              "granular cushion (radians? \"0.61 rad\" is 34.95 deg)");
    }

    TEST_CASE("unit slips of a natural block and a drop height: t/m3 as kg/m3, cm as m") {
        CHECK(plausibility_warning(rule("block", "rock_density"), 2.7) ==
              "[block] rock_density 2.7 kg/m³ is unusually small for the density of rock (did "
              "you mean \"2.7 t/m3\"?)");
        CHECK(plausibility_warning(rule("block", "rock_density"), 2650.0).empty());
        // The rock types' range: sandstone's 2200 kg/m³ less a margin for porous rock, up to
        // peridotite's 3400 kg/m³ (plausibility.cpp, the table it cites).
        CHECK(plausibility_warning(rule("block", "rock_density"), 2000.0).empty());
        CHECK(plausibility_warning(rule("block", "rock_density"), 3400.0).empty());
        CHECK(plausibility_warning(rule("block", "rock_density"), 1999.0) ==
              "[block] rock_density 1999 kg/m³ is unusually small for the density of rock");
        CHECK(plausibility_warning(rule("block", "rock_density"), 3450.0) ==
              "[block] rock_density 3450 kg/m³ is unusually large for the density of rock (an ore "
              "or a metal? rock, sandstone to peridotite, is 2000 to 3400 kg/m³)");
        // A unit weight in kN/m³ for a density: 26.5 kN/m³ is 2702 kg/m³.
        CHECK(plausibility_warning(rule("block", "rock_density"), 26.5) ==
              "[block] rock_density 26.5 kg/m³ is unusually small for the density of rock (a unit "
              "weight in kN/m³? 26.5 kN/m³ is a density of 2702 kg/m³)");
        CHECK(plausibility_warning(rule("impact", "height"), 4000.0) ==
              "[impact] height 4000 m is unusually large for a rockfall's fall height (did "
              "you mean \"4000 cm\"? a free fall of 4000 m hits at 280.1 m/s)");
        CHECK(plausibility_warning(rule("impact", "height"), 40.0).empty());
        CHECK(plausibility_warning(rule("impact", "height"), 150.0).empty());
    }

    TEST_CASE("an impact velocity at or above the stress-wave velocity is warned") {
        CHECK(velocity_above_wave_speed_warning(280.1, 98.3) ==
              "the impact velocity v0 = 280.1 m/s is not below the stress-wave velocity Vσ = "
              "98.3 m/s: the model's front runs ahead of the block only while Vσ > v0 "
              "(docs/model.md); check the units of [impact] and [cushion] wave_speed");
        CHECK_FALSE(velocity_above_wave_speed_warning(98.3, 98.3).empty());
        CHECK(velocity_above_wave_speed_warning(28.0, 98.3).empty());
    }

    TEST_CASE("upper bounds of practice: a 5000 t block, a 25 mm fall, ρ_max in t/m³") {
        // 5000 t = 5e6 kg: most likely 5000 kg given in t.
        CHECK(plausibility_warning(rule("block", "mass"), 5.0e6) ==
              "[block] mass 5e+06 kg is unusually large for a rockfall block (did you mean "
              "\"5000 kg\"? a mass in kg given in t)");
        CHECK(plausibility_warning(rule("codes", "block_mass"), 5.0e6).find("unusually large") !=
              std::string::npos);
        // 25 mm = 0.025 m: most likely 25 m given in mm.
        CHECK(plausibility_warning(rule("impact", "height"), 0.025) ==
              "[impact] height 0.025 m is unusually small for a rockfall's fall height (did you "
              "mean \"25 m\"?)");
        CHECK(plausibility_warning(rule("impact", "height"), 300.0).find("unusually large") !=
              std::string::npos);
        // A Proctor maximum of 1.8 (t/m³) written as kg/m³.
        CHECK(plausibility_warning(rule("cushion", "max_dry_density"), 1.8) ==
              "[cushion] max_dry_density 1.8 kg/m³ is unusually small for the Proctor maximum "
              "dry density of a sand or gravel (did you mean \"1.8 t/m3\"?)");
        CHECK(plausibility_warning(rule("block", "mass"), 1.0e6).empty());
        CHECK(plausibility_warning(rule("impact", "height"), 0.5).empty());
        CHECK(plausibility_warning(rule("impact", "height"), 40.0).empty());
        CHECK(plausibility_warning(rule("cushion", "max_dry_density"), 1800.0).empty());
        CHECK(warnings("[block]\nmass = \"5000 t\"\n[impact]\nheight = \"25 mm\"\n").size() == 2);
    }

    TEST_CASE("values of practice give no warning, at and inside the bounds") {
        CHECK(plausibility_warning(rule("block", "mass"), 100.0).empty());
        CHECK(plausibility_warning(rule("block", "mass"), 5000.0).empty());
        CHECK(plausibility_warning(rule("cushion", "density"), 1000.0).empty());
        CHECK(plausibility_warning(rule("cushion", "density"), 2700.0).empty());
        CHECK(plausibility_warning(rule("codes", "lame_constant"), 1e5).empty());
        CHECK(plausibility_warning(rule("codes", "friction_angle"), 35.0).empty());
        CHECK(plausibility_warning(rule("codes", "friction_angle"), 5.0).empty());
    }

    TEST_CASE("the document's values: numbers and strings with units, one part at a time") {
        const std::string toml = "[block]\nmass = 5\n[cushion]\ndensity = \"1.6 kg/m3\"\n"
                                 "thickness = 1.2\n[codes]\nfriction_angle = \"0.61 rad\"\n"
                                 "[dem.particles]\ndensity = 2.65\n";
        const auto w = warnings(toml);
        REQUIRE(w.size() == 2); // mass, density; 0.61 rad = 34.95 deg is plausible
        CHECK(w[0].find("[block] mass 5 kg") == 0);
        CHECK(w[1].find("[cushion] density 1.6 kg/m³") == 0);
        const auto dem = warnings(toml, CasePart::DemCushion);
        REQUIRE(dem.size() == 1);
        CHECK(dem[0].find("[dem.particles] density 2.65 kg/m³ is unusually small") == 0);
        CHECK(warnings("[block]\nmass = \"5 t\"\n[cushion]\ndensity = \"1.6 t/m3\"\n").empty());
    }
}
