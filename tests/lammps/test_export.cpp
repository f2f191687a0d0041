// The run folder's texts carry the embedded DEM's scene: parsed back here, the script's
// contact law, time step and masses and the data file's atoms must be the case's.
#include "lammps_fixtures.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/dem/body.hpp"
#include "rockshed/dem/scene_record.hpp"
#include "rockshed/lammps/export.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <string>

using namespace rockshed;
using rockshed::test::data_section;
using rockshed::test::lines_starting;
using rockshed::test::run_file;

namespace {

const lammps::ExportedRun& small_export() {
    static const lammps::ExportedRun run = lammps::export_run(
        test::lammps_scene(), test::small_envelope(), test::small_cushion(), dem::WorldSettings{});
    return run;
}

double number(const std::string& s) {
    return std::stod(s);
}

} // namespace

TEST_SUITE("lammps") {
    TEST_CASE(
        "export: the folder holds the script, data, bodies, packing, manifest, run.sh and README") {
        std::map<std::string, int> names;
        for (const lammps::RunFile& f : small_export().files)
            ++names[f.name];
        for (const char* n : {"in.rockshed", "data.rockshed", "bodies.rockshed", "block.rockshed",
                              "packing.rockshed", "rockshed.run", "run.sh", "README.md"})
            CHECK_MESSAGE(names[n] == 1, n);
        CHECK(names.size() == 8);
    }

    TEST_CASE("export: every pair_coeff carries k_n, k_s, mu and the dashpots of Table 1") {
        const dem::ContactMaterial m; // Table 1: 2e7, 5e6 N/m, h = 1, tan 25 deg
        const auto pairs = lines_starting(run_file(small_export(), "in.rockshed"), "pair_coeff");
        const int types = small_export().info.atom_types;
        REQUIRE(pairs.size() == static_cast<std::size_t>(types * (types + 1) / 2));
        for (const auto& w : pairs) {
            // pair_coeff I J hooke k_n eta_n tangential linear_history k_t x_gamma_t mu damping
            // velocity limit_damping
            REQUIRE(w.size() == 14);
            CHECK(w[3] == "hooke");
            CHECK(number(w[4]) == m.normal_stiffness);
            CHECK(w[7] == "linear_history");
            CHECK(number(w[8]) == m.shear_stiffness);
            // c_s / c_n = h_s sqrt(k_s) / (h_n sqrt(k_n)) = sqrt(5e6 / 2e7) = 0.5
            CHECK(number(w[9]) == doctest::Approx(0.5).epsilon(1e-15));
            CHECK(number(w[10]) == m.friction_coefficient);
            CHECK(w[12] == "velocity");
            CHECK(w[13] == "limit_damping"); // NoTension::TotalForce
        }
        // Boundary (type 1, immovable) against the block (type 2): m_eff = M, so
        // eta = 2 h sqrt(M k_n) (contact_law.hpp), with M the block of discs' mass.
        const double M = small_export().info.block_mass;
        CHECK(M == doctest::Approx(150.0).epsilon(1e-12));
        for (const auto& w : pairs)
            if (w[1] == "1" && w[2] == "2")
                CHECK(number(w[5]) == doctest::Approx(2.0 * std::sqrt(M * 2e7)).epsilon(1e-14));
    }

    TEST_CASE("export: the time step, gravity and run length are the scene's") {
        const std::string& in = run_file(small_export(), "in.rockshed");
        const auto ts = lines_starting(in, "timestep");
        REQUIRE(ts.size() == 1);
        CHECK(number(ts[0][1]) == dem::WorldSettings{}.time_step);
        const auto runs = lines_starting(in, "run");
        REQUIRE(runs.size() == 2); // the settling, then the run after the launch
        // The scene's max_duration 0.2 s at 2e-5 s; the settling 0.02 s.
        CHECK(runs[0][1] == "1000");
        CHECK(runs[1][1] == "10000");
        const auto grav = lines_starting(in, "fix");
        bool found = false;
        for (const auto& w : grav)
            if (w[1] == "rockshed_gravity") {
                found = true;
                CHECK(w[2] == "mobile");
                CHECK(number(w[4]) == 9.80665);
                CHECK(number(w[7]) == -1.0);
            }
        CHECK(found);
    }

    TEST_CASE("export: the data file has every disc, and the clumps' mass is the packing's") {
        const dem::Packing& pk = test::small_cushion();
        const lammps::ExportedRun& run = small_export();
        const auto atoms = data_section(run_file(run, "data.rockshed"), "Atoms");
        const dem::SceneSetup setup = dem::setup_scene(test::lammps_scene(), test::small_envelope(),
                                                       pk, dem::WorldSettings{});
        std::size_t discs = 0;
        double cushion = 0.0;
        for (const dem::BodyDef& b : pk.bodies) {
            discs += b.discs.size();
            if (b.motion == dem::Motion::Free)
                cushion += dem::mass_properties(b.discs, b.density).mass;
        }
        CHECK(atoms.size() == discs + setup.block.discs.size());
        CHECK(run.info.atoms == atoms.size());
        // Each atom: id type diameter density x y z; the clumps are types >= 3, and the
        // script sets their mass to rho pi r^2 (set density/disc 2650).
        double mass = 0.0;
        for (const auto& a : atoms)
            if (std::stoi(a[1]) >= 3) {
                const double r = 0.5 * number(a[2]);
                mass += 2650.0 * 3.141592653589793 * r * r;
            }
        CHECK(mass == doctest::Approx(cushion).epsilon(1e-12));
        CHECK(run.info.cushion_mass == doctest::Approx(cushion).epsilon(1e-12));
        CHECK(lines_starting(run_file(run, "in.rockshed"), "set")[0][4] == "2650");
    }

    TEST_CASE("export: the rigid bodies' masses and the base bins are the embedded DEM's") {
        const lammps::ExportedRun& run = small_export();
        // bodies.rockshed: a comment, the count, then one line per clump.
        const std::string& bodies = run_file(run, "bodies.rockshed");
        const auto count = lines_starting(bodies, std::to_string(run.info.clumps));
        REQUIRE(!count.empty());
        CHECK(count[0].size() == 1);
        double mass = 0.0;
        std::istringstream in(bodies);
        std::string line;
        std::getline(in, line);
        std::getline(in, line);
        for (std::size_t k = 0; k < run.info.clumps && std::getline(in, line); ++k) {
            std::istringstream w(line);
            std::string id, m;
            w >> id >> m;
            CHECK(std::stoul(id) == k + 1); // molecule IDs 1..N
            mass += number(m);
        }
        CHECK(mass == doctest::Approx(run.info.cushion_mass).epsilon(1e-12));
        // The Molecules section: base discs in their bin (1-based), the rest bin 0.
        const dem::SceneSetup setup = dem::setup_scene(test::lammps_scene(), test::small_envelope(),
                                                       test::small_cushion(), dem::WorldSettings{});
        const auto mol = data_section(run_file(run, "data.rockshed"), "Molecules");
        for (std::size_t k = 0; k < setup.base.size(); ++k) {
            CHECK(mol[k][1] == "0");
            CHECK(std::stoul(mol[k][2]) == setup.base_bin[k] + 1);
        }
        CHECK(mol.back()[2] == "0");
        CHECK(std::stoul(mol.back()[1]) == run.info.clumps + 1); // the block
    }

    TEST_CASE(
        "export: at constant velocity the block is moved by fix move and immovable in m_eff") {
        const dem::SceneParams p = test::small_scene(dem::LoadingMode::ConstantVelocity, 2.0);
        const lammps::ExportedRun run = lammps::export_run(
            p, test::small_envelope(), test::small_cushion(), dem::WorldSettings{});
        const std::string& in = run_file(run, "in.rockshed");
        CHECK(in.find("fix rockshed_block block move linear 0 -2 0\n") != std::string::npos);
        CHECK(in.find("rockshed_block block rigid/small") == std::string::npos);
        // Boundary against block: both immovable, m_eff = 0, no dashpot; block against
        // a clump class: m_eff = the class's mass, as against the boundary.
        const auto pairs = lines_starting(in, "pair_coeff");
        std::map<std::string, std::string> eta12, eta13;
        for (const auto& w : pairs) {
            if (w[1] == "1" && w[2] == "2")
                CHECK(number(w[5]) == 0.0);
            if (w[2] == "3" && (w[1] == "1" || w[1] == "2"))
                eta13[w[1]] = w[5];
        }
        REQUIRE(eta13.size() == 2);
        CHECK(eta13["1"] == eta13["2"]);
    }

    TEST_CASE("export: impossible settings are refused") {
        lammps::ExportSettings es;
        es.mass_classes = 0;
        CHECK_THROWS_WITH_AS(lammps::export_run(test::lammps_scene(), test::small_envelope(),
                                                test::small_cushion(), dem::WorldSettings{}, es),
                             doctest::Contains("[1, 200]"), ParameterError);
    }

    TEST_CASE("export: the end time is the given one, else the duration, else max_duration") {
        dem::SceneParams p = test::lammps_scene();
        CHECK(lammps::export_end_time(p, {}) == p.max_duration);
        p.duration = 0.05;
        CHECK(lammps::export_end_time(p, {}) == 0.05);
        lammps::ExportSettings es;
        es.end_time = 0.01;
        CHECK(lammps::export_end_time(p, es) == 0.01);
        // At 2 m/s the block crosses the 1 mm gap and S = 0.05 m in 25.5 ms, + 1 ms.
        dem::SceneParams cv = test::small_scene(dem::LoadingMode::ConstantVelocity, 2.0);
        CHECK(lammps::export_end_time(cv, {}, 0.05) == doctest::Approx(0.0265));
    }
}
