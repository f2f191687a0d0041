// Reference data: every shipped case file of the seed paper's DEM scenes
// (examples/dem_paper_*.toml), read through the case reader, has the DEM parameters of
// the paper's Table 1 (data/seed_paper_table1.csv, see data/README.md).
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/dem_case.hpp"

#include "reference_data.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using doctest::Approx;

namespace {

std::vector<fs::path> paper_dem_examples() {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(fs::path(ROCKSHED_SOURCE_DIR) / "examples")) {
        const std::string name = e.path().filename().string();
        if (name.rfind("dem_paper_", 0) == 0 && e.path().extension() == ".toml")
            out.push_back(e.path());
    }
    return out;
}

/// Table 1's values by symbol, in SI (the printed units are SI but for the angle).
std::map<std::string, double> table1() {
    std::map<std::string, double> t;
    for (const auto& row : rockshed::test::read_reference("data/seed_paper_table1.csv")) {
        const double v = row.number("value");
        t[row.text("symbol")] = row.text("unit") == "deg" ? v * std::acos(-1.0) / 180.0 : v;
    }
    return t;
}

} // namespace

TEST_SUITE("input/paper_examples") {

    TEST_CASE(
        "every examples/dem_paper_*.toml has the DEM parameters of the seed paper's Table 1") {
        const std::map<std::string, double> t = table1();
        REQUIRE(t.size() == 9);
        const std::vector<fs::path> cases = paper_dem_examples();
        CHECK(cases.size() >= 9);
        for (const fs::path& p : cases) {
            CAPTURE(p.filename().string());
            const rockshed::input::DemCase c =
                *rockshed::input::read_case_file(p.string(), {.dem_cushion = true}).dem_cushion;
            CHECK(c.packing.d_max == Approx(t.at("D_max")).epsilon(1e-12));
            CHECK(c.packing.d_min == Approx(t.at("D_min")).epsilon(1e-12));
            // diameters are uniform in [d_min, d_max] (docs/dem.md): their mean is D_50
            CHECK(0.5 * (c.packing.d_min + c.packing.d_max) == Approx(t.at("D_50")).epsilon(1e-12));
            CHECK(c.packing.density == Approx(t.at("rho_s")).epsilon(1e-12));
            for (const rockshed::dem::ContactMaterial* m :
                 {&c.world.material, &c.packing.material}) {
                CHECK(m->normal_stiffness == Approx(t.at("k_n")).epsilon(1e-12));
                CHECK(m->shear_stiffness == Approx(t.at("k_s")).epsilon(1e-12));
                CHECK(m->normal_damping_ratio == Approx(t.at("h_n")).epsilon(1e-12));
                CHECK(m->shear_damping_ratio == Approx(t.at("h_s")).epsilon(1e-12));
                CHECK(std::atan(m->friction_coefficient) == Approx(t.at("phi_mu")).epsilon(1e-12));
            }
        }
    }

} // TEST_SUITE
