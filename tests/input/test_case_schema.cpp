// The case schema: its tables hang together, it agrees with core's tables, and
// docs/case-keys.md is generated from it.
#include "rockshed/input/case_schema.hpp"

#include "rockshed/core/postures.hpp"
#include "rockshed/core/study_parameters.hpp"
#include "rockshed/dem/scene_fields.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

using rockshed::input::case_schema;
using rockshed::input::InputError;
using rockshed::input::Quantity;
using rockshed::input::ValueType;

namespace {

const std::string source_dir = ROCKSHED_SOURCE_DIR;

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

TEST_SUITE("input/case_schema") {

    TEST_CASE("every table has a parent, a unique path and keys with a type") {
        std::set<std::string> paths;
        for (const auto& t : case_schema().tables()) {
            CAPTURE(t.path);
            CHECK(paths.insert(t.path).second);
            std::set<std::string> keys;
            for (const auto& k : t.keys) {
                CAPTURE(k.key);
                CHECK(keys.insert(k.key).second);
                CHECK_FALSE(k.doc.empty());
                if (k.type == ValueType::Choice)
                    CHECK_FALSE(k.choices.empty());
                // A key and a sub-table of the same name only where a number may be a table.
                if (case_schema().table(t.path.empty() ? k.key : t.path + "." + k.key))
                    CHECK(k.type == ValueType::NumberOrTable);
            }
        }
        CHECK(case_schema().table("dem.scene") != nullptr);
        CHECK(case_schema().table("dem.scen") == nullptr);
        CHECK(case_schema().children("dem").size() ==
              6); // particles, contact, packing, scene, calibration, scene3d
    }

    TEST_CASE("every number has a quantity with a unit, angles are in degrees") {
        CHECK(rockshed::input::unit_of(Quantity::Mass) == "kg");
        CHECK(rockshed::input::unit_of(Quantity::Density) == "kg/m³");
        CHECK(rockshed::input::unit_of(Quantity::Angle) == "deg");
        CHECK(rockshed::input::unit_of(Quantity::Dimensionless).empty());
        const auto& block = *case_schema().table("block");
        CHECK(block.key("mass")->quantity == Quantity::Mass);
        CHECK(block.key("apex_angle")->unit() == "deg");
        CHECK(case_schema().table("dem.contact")->key("normal_stiffness")->unit() == "N/m");
        CHECK(case_schema().table("codes")->key("unit_weight")->unit() == "N/m³");
        CHECK(case_schema().table("uncertainty.mass")->key("std")->unit() == "kg");
        CHECK(case_schema().table("uncertainty.wave_speed.predictor")->key("mean")->unit() == "%");
    }

    TEST_CASE("quantities with units: the table's factors convert to the case unit") {
        using rockshed::input::parse_quantity;
        CHECK(parse_quantity("5 t", Quantity::Mass) == doctest::Approx(5000.0));
        CHECK(parse_quantity("5t", Quantity::Mass) == doctest::Approx(5000.0));
        CHECK(parse_quantity(" 250 g ", Quantity::Mass) == doctest::Approx(0.25));
        CHECK(parse_quantity("30 m", Quantity::Length) == 30.0);
        CHECK(parse_quantity("1200 mm", Quantity::Length) == doctest::Approx(1.2));
        CHECK(parse_quantity("1.6 t/m3", Quantity::Density) == doctest::Approx(1600.0));
        CHECK(parse_quantity("1.6 g/cm³", Quantity::Density) == doctest::Approx(1600.0));
        CHECK(parse_quantity("1000 kN/m2", Quantity::Pressure) == doctest::Approx(1e6));
        CHECK(parse_quantity("2 N/mm²", Quantity::Pressure) == doctest::Approx(2e6));
        CHECK(parse_quantity("16 kN/m3", Quantity::UnitWeight) == doctest::Approx(16000.0));
        CHECK(parse_quantity("35 deg", Quantity::Angle) == 35.0);
        // Angles stay in degrees, the case unit: 1 rad = 180/π deg.
        CHECK(parse_quantity("0.61 rad", Quantity::Angle) ==
              doctest::Approx(0.61 * 180.0 / 3.14159265358979323846));
        CHECK(parse_quantity("90 km/h", Quantity::Speed) == doctest::Approx(25.0));
        CHECK(parse_quantity("0.05 ms", Quantity::Time) == doctest::Approx(5e-5));
        CHECK(parse_quantity("-2e3 kg", Quantity::Mass) == -2000.0); // the range is the reader's
        CHECK(parse_quantity("88.9 %", Quantity::Percent) == doctest::Approx(88.9));
    }

    TEST_CASE("quantities with units: a wrong unit names the unit given and those accepted") {
        using rockshed::input::parse_quantity;
        CHECK_THROWS_WITH_AS(parse_quantity("2 m", Quantity::Mass),
                             "\"2 m\": m is not a unit of mass (accepted: kg, t, g); m is a unit "
                             "of length",
                             std::invalid_argument);
        CHECK_THROWS_WITH_AS(parse_quantity("1000 kn/m2", Quantity::Pressure),
                             doctest::Contains("kn/m2 is not a unit of pressure (accepted: Pa, "
                                               "kPa, MPa, GPa, N/m2"),
                             std::invalid_argument);
        CHECK_THROWS_WITH_AS(parse_quantity("1000 kn/m2", Quantity::Pressure),
                             doctest::Contains("did you mean \"kN/m2\"?"), std::invalid_argument);
        CHECK_THROWS_WITH_AS(parse_quantity("5", Quantity::Mass),
                             "\"5\": a number in a string needs its unit (kg, t, g); a plain "
                             "number 5 is in kg",
                             std::invalid_argument);
        CHECK_THROWS_WITH_AS(parse_quantity("heavy", Quantity::Mass),
                             "\"heavy\": expected a number and a unit of mass (kg, t, g)",
                             std::invalid_argument);
        CHECK_THROWS_WITH_AS(parse_quantity("inf t", Quantity::Mass), "\"inf t\": must be finite",
                             std::invalid_argument);
        CHECK_THROWS_WITH_AS(parse_quantity("0.5 m", Quantity::Dimensionless),
                             doctest::Contains("a dimensionless number takes no unit"),
                             std::invalid_argument);
    }

    TEST_CASE("every unit symbol belongs to one quantity, and its case unit is accepted") {
        using rockshed::input::quantity_table;
        std::map<std::string, double> factor_of_symbol;
        for (const auto& q : quantity_table()) {
            CAPTURE(q.name);
            bool case_unit_accepted = q.accepted.empty();
            for (const auto& u : q.accepted) {
                CHECK(u.factor > 0.0);
                if (u.factor == 1.0)
                    case_unit_accepted = true;
                // A symbol shared by two quantities (N/m: stiffness and force per metre)
                // means the same there.
                auto [it, fresh] = factor_of_symbol.emplace(std::string(u.symbol), u.factor);
                if (!fresh)
                    CHECK(it->second == u.factor);
            }
            CHECK(case_unit_accepted);
        }
    }

    TEST_CASE("the keys that studies vary have the study parameter's unit and range") {
        for (const auto& e : rockshed::core::study_parameter_table()) {
            CAPTURE(e.keyword);
            const auto* k = case_schema().table(std::string(e.table))->key(e.keyword);
            REQUIRE(k != nullptr);
            CHECK(k->unit() == e.case_unit);
            CHECK(k->range.lo == e.lower);
            CHECK(k->range.hi == e.upper);
            CHECK(k->range.lo_inclusive == e.lower_inclusive);
            const auto* u = case_schema().table("uncertainty." + std::string(e.keyword));
            REQUIRE(u != nullptr);
            CHECK(u->key("mean")->range.lo == e.lower);
            CHECK(u->key("low")->unit() == e.case_unit);
        }
    }

    TEST_CASE("[dem.scene]: the mode, then the scene's field table with its units and ranges") {
        const auto& scene = *case_schema().table("dem.scene");
        const auto& fields = rockshed::dem::scene_field_table();
        REQUIRE(scene.keys.size() == fields.size() + 1);
        CHECK(scene.keys[0].key == "mode");
        CHECK(scene.keys[0].type == ValueType::Choice);
        for (std::size_t i = 0; i < fields.size(); ++i) {
            const auto& f = fields[i];
            const auto& k = scene.keys[i + 1];
            CAPTURE(f.key);
            CHECK(k.key == f.key);
            CHECK(k.type == ValueType::Number);
            CHECK(k.unit() == f.unit);
            CHECK(k.range.lo == f.range.lo);
            CHECK(k.range.hi == f.range.hi);
            CHECK(k.range.lo_inclusive == f.range.lo_inclusive);
            CHECK(k.range.hi_inclusive == f.range.hi_inclusive);
            CHECK(k.doc == f.meaning);
        }
        CHECK(scene.key("arrival_threshold")->quantity == Quantity::LineForce);
    }

    TEST_CASE("conditional keys say which shapes need them") {
        const auto& block = *case_schema().table("block");
        CHECK(block.key("cap_radius")->doc.find("(shape cap)") != std::string::npos);
        CHECK(block.key("diameter")->doc.find("(shapes flat, cap, hemisphere, cone)") !=
              std::string::npos);
        CHECK(block.has_required_key("mass"));
        CHECK_FALSE(block.has_required_key("diameter"));
    }

    TEST_CASE("[block] posture: its text names the rules that choose the governing posture") {
        // With T the finite cushion's F_t chooses (the JSON's governing_posture_rule names
        // it); the text says so in the reports' words, and names the other two rules.
        const std::string doc = case_schema().table("block")->key("posture")->doc;
        using rockshed::core::PostureRule;
        for (const auto rule :
             {PostureRule::FiniteCushion, PostureRule::TransmittedForce, PostureRule::FirstWave}) {
            const std::string name(rockshed::core::posture_rule_name(rule));
            CAPTURE(name);
            CHECK(doc.find(name) != std::string::npos);
        }
        CHECK(doc.find("with T by the largest F_t of the finite cushion") != std::string::npos);
        CHECK(doc.find("governing_posture_rule") != std::string::npos);
    }

    TEST_CASE("docs/case-keys.md is the schema's reference") {
        // ROCKSHED_WRITE_CASE_KEYS=1 test_input -ts=input/case_schema rewrites it after a schema
        // change.
        const std::string path = source_dir + "/docs/case-keys.md";
        const std::string generated = case_schema().markdown();
        if (const char* w = std::getenv("ROCKSHED_WRITE_CASE_KEYS"); w && std::string(w) == "1")
            std::ofstream(path, std::ios::binary) << generated;
        CHECK(read_text(path) == generated);
        CHECK(generated.find("| `mass` | number | kg | > 0 | required |") != std::string::npos);
        CHECK(generated.find("## [dem.scene]") != std::string::npos);
    }

    TEST_CASE("docs/case-keys.md lists every accepted unit of the code's table") {
        const std::string generated = case_schema().markdown();
        const auto units = generated.find("## Units");
        REQUIRE(units != std::string::npos);
        for (const auto& q : rockshed::input::quantity_table())
            for (const auto& u : q.accepted) {
                CAPTURE(u.symbol);
                CHECK(generated.find("`" + std::string(u.symbol) + "`", units) !=
                      std::string::npos);
            }
        CHECK(generated.find("| mass | kg | `kg`, `t` (= 1000 kg), `g` (= 0.001 kg) |") !=
              std::string::npos);
    }

    TEST_CASE("given_with_units: the strings of one part, in file order, in case units") {
        const auto doc = rockshed::input::TomlDocument::from_string(
            "[block]\nmass = \"5 t\"\ndiameter = 1.5\n[impact]\nheight = \"30 m\"\n"
            "[codes]\nfriction_angle = \"0.6 rad\"\n[dem.particles]\ndensity = \"2.65 t/m3\"\n",
            "g.toml");
        const auto given =
            case_schema().given_with_units(doc.root(), rockshed::input::CasePart::Model);
        REQUIRE(given.size() == 3); // not the plain diameter, not the DEM's density
        CHECK(given[0].key == "[block] mass");
        CHECK(given[0].text == "5 t");
        CHECK(given[0].value == doctest::Approx(5000.0));
        CHECK(given[0].unit == "kg");
        CHECK(given[1].key == "[impact] height");
        CHECK(given[2].key == "[codes] friction_angle");
        CHECK(given[2].value == doctest::Approx(0.6 * 180.0 / 3.14159265358979323846));
        CHECK(given[2].unit == "deg");
        const auto dem =
            case_schema().given_with_units(doc.root(), rockshed::input::CasePart::DemCushion);
        REQUIRE(dem.size() == 1);
        CHECK(dem[0].value == doctest::Approx(2650.0));
    }
}
