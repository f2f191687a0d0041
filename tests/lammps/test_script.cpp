// The texts of the run folder besides the data: run.sh, the README, the manifest, and the
// physics guards' box.
#include "lammps/run_folder.hpp"
#include "lammps_fixtures.hpp"
#include "rockshed/lammps/export.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace rockshed;

TEST_SUITE("lammps") {
    TEST_CASE("run.sh: the binary from ROCKSHED_LAMMPS, N ranks through mpirun") {
        const std::string sh = lammps::run_script_text();
        CHECK(sh.rfind("#!/bin/sh\n", 0) == 0);
        CHECK(sh.find("LMP=${ROCKSHED_LAMMPS:-lmp}") != std::string::npos);
        CHECK(sh.find("N=${N:-1}") != std::string::npos);
        CHECK(sh.find("mpirun $extra -np \"$N\" \"$LMP\" -in in.rockshed") != std::string::npos);
        CHECK(sh.find("--allow-run-as-root") != std::string::npos);
    }

    TEST_CASE("README: packages, units and the columns of the outputs") {
        const lammps::ExportedRun run = lammps::export_run(
            test::lammps_scene(), test::small_envelope(), test::small_cushion(), {});
        const std::string& readme = test::run_file(run, "README.md");
        for (const char* s :
             {"GRANULAR", "RIGID", "MOLECULE", "`units si`", "steps.txt columns",
              "block contact force F_f [N/m]", "penetration S [m]", "bins.txt", "strips of 0.1 m"})
            CHECK_MESSAGE(readme.find(s) != std::string::npos, s);
        const std::string& manifest = test::run_file(run, "rockshed.run");
        CHECK(manifest.find("packing_key " + dem::packing_key(test::small_cushion().params)) !=
              std::string::npos);
        CHECK(manifest.find("\nsteps 10000\n") != std::string::npos);
    }

    TEST_CASE("guard_box: the fixed bodies' extreme centres and 2 largest disc diameters") {
        const dem::Packing& pk = test::small_cushion();
        dem::BodyDef block;
        block.discs = {{0.5, 0.5, 0.03}}; // a disc larger than the grains' 0.04 m diameter
        const lammps::GuardBox box = lammps::guard_box(pk, block);
        // The base discs' centres at y = -r_b = -0.01 m; the side walls at x = -0.01 and
        // 1.01 m (docs/dem.md "Particles"); margin 2 x 0.06 m.
        CHECK(box.y_lo == doctest::Approx(-0.01));
        CHECK(box.x_lo == doctest::Approx(-0.01));
        CHECK(box.x_hi == doctest::Approx(1.01));
        CHECK(box.margin == doctest::Approx(0.12));
        CHECK(box.floor() == doctest::Approx(-0.13));
    }
}
