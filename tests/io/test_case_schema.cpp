// The case schema: its tables hang together, it agrees with core's tables, and
// docs/case-keys.md is generated from it.
#include "rockshed/io/case_schema.hpp"

#include "rockshed/core/study_parameters.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

using rockshed::io::case_schema;
using rockshed::io::InputError;
using rockshed::io::Quantity;
using rockshed::io::ValueType;

namespace {

const std::string source_dir = ROCKSHED_SOURCE_DIR;

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

TEST_SUITE("io/case_schema") {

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
              5); // particles, contact, packing, scene, calibration
    }

    TEST_CASE("every number has a quantity with a unit, angles are in degrees") {
        CHECK(rockshed::io::unit_of(Quantity::Mass) == "kg");
        CHECK(rockshed::io::unit_of(Quantity::Density) == "kg/m³");
        CHECK(rockshed::io::unit_of(Quantity::Angle) == "deg");
        CHECK(rockshed::io::unit_of(Quantity::Dimensionless).empty());
        const auto& block = *case_schema().table("block");
        CHECK(block.key("mass")->quantity == Quantity::Mass);
        CHECK(block.key("apex_angle")->unit() == "deg");
        CHECK(case_schema().table("dem.contact")->key("normal_stiffness")->unit() == "N/m");
        CHECK(case_schema().table("codes")->key("unit_weight")->unit() == "N/m³");
        CHECK(case_schema().table("uncertainty.mass")->key("std")->unit() == "kg");
        CHECK(case_schema().table("uncertainty.wave_speed.predictor")->key("mean")->unit() == "%");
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

    TEST_CASE("conditional keys say which shapes need them") {
        const auto& block = *case_schema().table("block");
        CHECK(block.key("cap_radius")->doc.find("(shape cap)") != std::string::npos);
        CHECK(block.key("diameter")->doc.find("(shapes flat, cap, hemisphere, cone)") !=
              std::string::npos);
        CHECK(block.has_required_key("mass"));
        CHECK_FALSE(block.has_required_key("diameter"));
    }

    TEST_CASE("docs/case-keys.md is the schema's reference") {
        // ROCKSHED_WRITE_CASE_KEYS=1 test_io -ts=io/case_schema rewrites it after a schema change.
        const std::string path = source_dir + "/docs/case-keys.md";
        const std::string generated = case_schema().markdown();
        if (const char* w = std::getenv("ROCKSHED_WRITE_CASE_KEYS"); w && std::string(w) == "1")
            std::ofstream(path, std::ios::binary) << generated;
        CHECK(read_text(path) == generated);
        CHECK(generated.find("| `mass` | number | kg | > 0 | required |") != std::string::npos);
        CHECK(generated.find("## [dem.scene]") != std::string::npos);
    }
}
