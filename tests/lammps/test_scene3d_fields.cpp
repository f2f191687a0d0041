// The 3D scene's field table: every number a case sets or validate() checks once, reaching
// its member of Scene3dDefinition, with the range validate() enforces; the schema's
// [dem.scene3d] rows and the case reader follow it.
#include "rockshed/lammps/scene3d_fields.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/case_schema.hpp"
#include "rockshed/input/dem3d_case.hpp"

#include "input/dem3d_model_case.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

using namespace rockshed::lammps;
namespace input = rockshed::input;

namespace {

// A value just outside a field's range: below its lower end (the end itself when open),
// else above its upper end; where 0 means a default (and so is accepted), above the upper
// end or between 0 and the lower one.
double outside(const Scene3dField& f) {
    const rockshed::core::Range& r = f.range;
    if (!f.zero_means.empty())
        return std::isfinite(r.hi) ? 2.0 * r.hi + 1.0 : 0.5 * r.lo;
    if (std::isfinite(r.lo))
        return r.lo_inclusive ? r.lo - 1.0 : r.lo;
    return r.hi_inclusive ? r.hi + 1.0 : r.hi;
}

std::string key_of(const Scene3dDefinition& d) {
    try {
        d.validate();
    } catch (const rockshed::ParameterError& e) {
        return e.key();
    }
    return "no error";
}

// A capped cylinder D = 1 m of 2000 kg at 6.26 m/s on T = 0.9 m (lines 1-13).
const std::string& model = rockshed::test::dem3d_model_case;

} // namespace

TEST_SUITE("lammps/scene3d_fields") {

    TEST_CASE("each field reaches its own member: set through the table, read back, others kept") {
        std::set<std::string> names, keys;
        for (const Scene3dField& f : scene3d_field_table()) {
            CAPTURE(f.name);
            CHECK(names.insert(std::string(f.name)).second);
            CHECK(keys.insert(std::string(f.case_key)).second);
            CHECK_FALSE(f.meaning.empty());
            Scene3dDefinition d;
            const Scene3dDefinition before = d;
            const double v = f.kind == Scene3dFieldKind::Flag ? 1.0 - f.get(d) : f.get(d) + 3.0;
            f.set(d, v);
            CHECK(f.get(d) == v);
            for (const Scene3dField& g : scene3d_field_table())
                if (g.name != f.name)
                    CHECK(g.get(d) == g.get(before));
        }
        CHECK(scene3d_field("block.mass").get(Scene3dDefinition{}) == 2000.0);
        CHECK(scene3d_field("rings").get(Scene3dDefinition{}) == 10.0);
        CHECK(scene3d_field("ignore_lost_grains").get(Scene3dDefinition{}) == 0.0);
        CHECK_THROWS_AS(scene3d_field("sides"), std::logic_error); // a choice, not a number
    }

    TEST_CASE("every field has a unit or is dimensionless, and a range unless a flag") {
        const std::set<std::string> units = {"", "m", "s", "m/s", "kg", "kg/m^3", "N/m"};
        for (const Scene3dField& f : scene3d_field_table()) {
            CAPTURE(f.name);
            CHECK(units.count(std::string(f.unit)) == 1);
            const bool bounded = std::isfinite(f.range.lo) || std::isfinite(f.range.hi);
            CHECK(bounded == (f.kind != Scene3dFieldKind::Flag));
            if (f.kind == Scene3dFieldKind::Flag)
                CHECK(f.unit.empty());
        }
        // Lengths in m, times in s: a few fields by name.
        CHECK(scene3d_field("d_max").unit == "m");
        CHECK(scene3d_field("settle_time").unit == "s");
        CHECK(scene3d_field("block.mass").unit == "kg");
        CHECK(scene3d_field("normal_stiffness").unit == "N/m");
        CHECK(scene3d_field("friction").unit.empty()); // μ; the case gives φ in degrees
    }

    TEST_CASE(
        "the defaults lie in their ranges, and validate() refuses a value outside at its name") {
        REQUIRE_NOTHROW(Scene3dDefinition{}.validate());
        for (const Scene3dField& f : scene3d_field_table()) {
            CAPTURE(f.name);
            CHECK(scene3d_field_accepts(f, f.get(Scene3dDefinition{})));
            if (f.kind == Scene3dFieldKind::Flag)
                continue;
            Scene3dDefinition d;
            f.set(d, outside(f));
            CHECK(key_of(d) == std::string(f.name));
            if (f.kind == Scene3dFieldKind::Real) {
                f.set(d, std::numeric_limits<double>::quiet_NaN());
                CHECK(key_of(d) == std::string(f.name));
            }
        }
        CHECK(scene3d_field_requirement(scene3d_field("time_step")) ==
              "0 (automatic) or in (0, 1] s");
        CHECK(scene3d_field_requirement(scene3d_field("rings")) == "an integer in [1, 1000]");
        Scene3dDefinition d;
        d.normal_stiffness = 0.5; // 0 is "from wave_speed", (0, 1) is not
        CHECK_THROWS_WITH_AS(d.validate(),
                             "normal_stiffness = 0.5: must be 0 (from wave_speed) or in [1, "
                             "1e+12] N/m",
                             rockshed::ParameterError);
    }

    TEST_CASE("the schema's [dem.scene3d] rows are the table's [dem.scene3d] fields") {
        const input::TableSpec* t = input::case_schema().table("dem.scene3d");
        REQUIRE(t != nullptr);
        std::set<std::string> from_table;
        for (const Scene3dField& f : scene3d_field_table()) {
            CAPTURE(f.name);
            const input::KeySpec* k = t->key(f.case_key);
            if (f.table != Scene3dCaseTable::Scene3d) { // [block] mass, [cushion] thickness...
                CHECK(k == nullptr);
                continue;
            }
            from_table.insert(std::string(f.case_key));
            REQUIRE(k != nullptr);
            CHECK(k->doc.rfind(std::string(f.meaning), 0) == 0);
            if (f.kind == Scene3dFieldKind::Flag) {
                CHECK(k->type == input::ValueType::Boolean);
                continue;
            }
            CHECK(k->type == (f.kind == Scene3dFieldKind::Count ? input::ValueType::Integer
                                                                : input::ValueType::Number));
            if (f.case_key == "friction_angle") {
                CHECK(k->unit() == "deg");
                continue;
            }
            CHECK(k->unit() == (f.unit == "kg/m^3" ? "kg/m³" : f.unit));
            CHECK(k->range.hi == f.range.hi);
            CHECK(k->range.lo == (f.zero_means.empty() ? f.range.lo : 0.0));
        }
        // The rest: the two ratios and the two choices read beside the table.
        std::set<std::string> others;
        for (const input::KeySpec& k : t->keys)
            if (from_table.count(k.key) == 0)
                others.insert(k.key);
        CHECK(others == std::set<std::string>{"width_ratio", "size_ratio", "deposition", "sides"});
    }

    TEST_CASE("a key set through the reader lands in its field") {
        for (const Scene3dField& f : scene3d_field_table()) {
            if (f.table != Scene3dCaseTable::Scene3d || f.read != Scene3dRead::Plain)
                continue;
            CAPTURE(f.name);
            const Scene3dDefinition defaults;
            // A value in the range, other than the default: the default moved a little
            // within it, or the other flag.
            double v = f.get(defaults);
            std::string text;
            if (f.kind == Scene3dFieldKind::Flag) {
                v = 1.0 - v;
                text = v != 0.0 ? "true" : "false";
            } else if (f.kind == Scene3dFieldKind::Count) {
                v += 1.0;
                text = fmt::format("{}", static_cast<long long>(v));
            } else {
                v = v == 0.0 ? (std::isfinite(f.range.hi) ? 0.5 * f.range.hi : 1.0) : 0.9 * v;
                if (f.name == "time_step")
                    v = 0.0; // a given Δt must divide the output interval: its default
                if (f.name == "block.height")
                    v = 2.5;
                if (f.name == "base_sphere_diameter")
                    v = 0.05;
                if (f.name == "normal_stiffness")
                    v = 2.0e7;
                text = fmt::format("{}", v);
            }
            // The free pour's levers apply beside deposition = "free" only.
            const bool free_pour =
                f.case_key == "deposition_friction" || f.case_key == "deposition_rolling_friction";
            const std::string toml = model + "[dem.scene3d]\n" +
                                     (free_pour ? "deposition = \"free\"\n" : "") +
                                     std::string(f.case_key) + " = " + text + "\n";
            const input::Dem3dCase c =
                *input::read_case_string(toml, {.dem3d = true}, "c.toml").dem3d;
            CHECK(f.get(c.scene) == v);
        }
    }

    TEST_CASE("ignore_lost_grains: a case sets it, without it the impact stops on a lost grain") {
        const auto read = [](const std::string& more) {
            return input::read_case_string(model + more, {.dem3d = true}, "c.toml").dem3d->scene;
        };
        CHECK_FALSE(read("").ignore_lost_grains);
        CHECK(read("[dem.scene3d]\nignore_lost_grains = true\n").ignore_lost_grains);
        CHECK(impact_script(read("[dem.scene3d]\nignore_lost_grains = true\n"))
                  .find("thermo_modify   lost ignore") != std::string::npos);
        CHECK_THROWS_AS(read("[dem.scene3d]\nignore_lost_grains = 1\n"), input::InputError);
    }
}
