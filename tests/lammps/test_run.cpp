// Running a folder: the command line, the thermo lines, the errors; and one real LAMMPS
// run of the small scene (skipped with a message when `lmp` is absent).
#include "lammps_fixtures.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/lammps/export.hpp"
#include "rockshed/lammps/import.hpp"
#include "rockshed/lammps/run.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

using namespace rockshed;

namespace {

// A folder of its own for a test's temporary run folders, and what is left in it.
struct Parent {
    std::filesystem::path path;
    explicit Parent(const std::string& name)
        : path(std::filesystem::temp_directory_path() /
               ("rockshed-test-lammps-" + name + "-" + std::to_string(::getpid()))) {
        std::filesystem::create_directories(path);
    }
    ~Parent() { std::filesystem::remove_all(path); }
    int left() const {
        int n = 0;
        for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(path))
            ++n;
        return n;
    }
};

bool have_lammps() {
    try {
        lammps::find_lammps();
        return true;
    } catch (const ComputationError&) {
        return false;
    }
}

lammps::ExportedRun short_run() {
    lammps::ExportSettings es;
    es.end_time = 0.03;     // past the small scene's rebound (about 20 ms)
    es.settle_time = 0.002; // a short settling: this test checks balances, not the cushion
    return lammps::export_run(test::lammps_scene(), test::small_envelope(), test::small_cushion(),
                              {}, es);
}

} // namespace

TEST_SUITE("lammps") {
    TEST_CASE("lammps_command: one rank runs lmp itself, more through mpirun") {
        using V = std::vector<std::string>;
        CHECK(lammps::lammps_command("lmp", 1, true) ==
              V{"lmp", "-in", "in.rockshed", "-log", "log.lammps"});
        CHECK(lammps::lammps_command("/x/lmp", 2, false) == V{"mpirun", "--oversubscribe", "-np",
                                                              "2", "/x/lmp", "-in", "in.rockshed",
                                                              "-log", "log.lammps"});
        CHECK(lammps::lammps_command("lmp", 4, true)[1] == "--allow-run-as-root");
        // The 3D scene's two stages: another script and log.
        CHECK(lammps::lammps_command("lmp", 1, false, "pour.in", "pour.log") ==
              V{"lmp", "-in", "pour.in", "-log", "pour.log"});
    }

    TEST_CASE("parse_thermo_line: the six numbers of in.rockshed's thermo_style only") {
        lammps::ThermoLine t;
        REQUIRE(lammps::parse_thermo_line("     250        0.005    55478.633  0.016307873   "
                                          "-2.6325812    87870.463 ",
                                          t));
        CHECK(t.step == 250);
        CHECK(t.time == 0.005);
        CHECK(t.impact_force == 55478.633);
        CHECK(t.penetration == 0.016307873);
        CHECK(t.velocity == -2.6325812);
        CHECK(t.transmitted_force == 87870.463);
        CHECK_FALSE(lammps::parse_thermo_line("Loop time of 0.15 on 1 procs for 2500 steps", t));
        CHECK_FALSE(lammps::parse_thermo_line("     100 0.002", t));
        CHECK_FALSE(lammps::parse_thermo_line("1 2 3 4 5 6 7", t));
    }

    TEST_CASE("run_lammps_stages: the stages in order in one folder, restart files left out") {
        // A stand-in for lmp (ROCKSHED_LAMMPS): each stage appends its script's name to
        // stages.txt; pour.in leaves a restart file; a script named fail.in fails.
        Parent parent("stages");
        const std::string fake = (parent.path / "fake-lmp").string();
        {
            std::ofstream f(fake);
            f << R"(#!/bin/sh
[ "$2" = fail.in ] && { echo 'ERROR: no such fix'; exit 3; }
echo "$2" >> stages.txt
echo binary > settled.restart
echo "step $2"
)";
        }
        std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
        ::setenv("ROCKSHED_LAMMPS", fake.c_str(), 1);
        struct Unset { // whatever happens: the other tests' real runs need the real lmp
            ~Unset() { ::unsetenv("ROCKSHED_LAMMPS"); }
        } unset;
        lammps::RunOptions ro;
        ro.temporary_parent = (parent.path).string();
        ro.skip_suffix = ".restart";
        std::vector<std::string> lines;
        ro.screen = [&](const std::string& l) { lines.push_back(l); };
        const std::vector<lammps::RunFile> files{{"pour.in", "# pour"}, {"impact.in", "# impact"}};
        const lammps::RunOutputs out = lammps::run_lammps_stages(
            files, {{"pour.in", "pour.log"}, {"impact.in", "impact.log"}}, ro);
        CHECK(out.files.at("stages.txt") == "pour.in\nimpact.in\n");
        CHECK(out.files.at("pour.in") == "# pour");
        CHECK(out.files.count("settled.restart") == 0);
        CHECK(lines == std::vector<std::string>{"step pour.in", "step impact.in"});
        CHECK_THROWS_WITH_AS(lammps::run_lammps_stages(
                                 files, {{"pour.in", "pour.log"}, {"fail.in", "fail.log"}}, ro),
                             "LAMMPS failed on fail.in (exit status 3): ERROR: no such fix",
                             ComputationError);
        CHECK(parent.left() == 1); // the stand-in only: both temporary folders removed
    }

    TEST_CASE("find_lammps: ROCKSHED_LAMMPS must name an executable") {
        ::setenv("ROCKSHED_LAMMPS", "/nonexistent/lmp", 1);
        CHECK_THROWS_WITH_AS(lammps::find_lammps(),
                             "ROCKSHED_LAMMPS = /nonexistent/lmp is not an executable file",
                             ComputationError);
        ::unsetenv("ROCKSHED_LAMMPS");
        const char* path = std::getenv("PATH");
        const std::string saved = path ? path : "";
        ::setenv("PATH", "/nonexistent", 1);
        CHECK_THROWS_WITH_AS(lammps::find_lammps(), doctest::Contains("Debian package `lammps`"),
                             ComputationError);
        ::setenv("PATH", saved.c_str(), 1);
    }

    TEST_CASE("run_lammps: LAMMPS's ERROR line in the error, and no folder left behind") {
        if (!have_lammps()) {
            MESSAGE("skipped: no LAMMPS (install the Debian package lammps)");
            return;
        }
        lammps::ExportedRun run = short_run();
        for (lammps::RunFile& f : run.files)
            if (f.name == lammps::input_script)
                f.text = "units si\nnot_a_command 1\n";
        const Parent parent("error");
        lammps::RunOptions opt;
        opt.temporary_parent = parent.path.string();
        CHECK_THROWS_WITH_AS(lammps::run_lammps(run, opt),
                             doctest::Contains("ERROR: Unknown command: not_a_command 1"),
                             ComputationError);
        CHECK(parent.left() == 0);
    }

    TEST_CASE("run_lammps: a progress callback that throws stops LAMMPS and leaves nothing") {
        if (!have_lammps()) {
            MESSAGE("skipped: no LAMMPS (install the Debian package lammps)");
            return;
        }
        const Parent parent("throw");
        lammps::RunOptions opt;
        opt.temporary_parent = parent.path.string();
        opt.progress = [](const lammps::ThermoLine&) { throw std::runtime_error("stop here"); };
        CHECK_THROWS_WITH_AS(lammps::run_lammps(short_run(), opt), "stop here", std::runtime_error);
        CHECK(parent.left() == 0);
    }

    TEST_CASE("run_lammps: the small scene run by LAMMPS keeps the block's momentum balance") {
        if (!have_lammps()) {
            MESSAGE("skipped: no LAMMPS (install the Debian package lammps)");
            return;
        }
        const Parent parent("run");
        int thermo = 0;
        lammps::RunOptions opt;
        opt.temporary_parent = parent.path.string();
        opt.progress = [&](const lammps::ThermoLine&) { ++thermo; };
        const lammps::RunOutputs out = lammps::run_lammps(short_run(), opt);
        CHECK(parent.left() == 0);
        CHECK(thermo == 7); // every 5 ms of 30 ms, and the first line
        const dem::DemRunResult r = lammps::import_run(
            out, test::lammps_scene(), test::small_envelope(), test::small_cushion(), {});
        const dem::DemRunSummary& s = r.summary;
        REQUIRE(r.samples.size() > 10);
        CHECK(s.peak_impact_force > 0.0);
        CHECK(s.max_penetration > 0.0);
        // Velocity Verlet (fix rigid/small) changes M v by the trapezoid of the forces, so
        // over the run M (v0 - v_end) + M g t = the impulse of F_f, to round-off.
        const double M = r.scene.block.mass, g = 9.80665;
        CHECK(s.impulse ==
              doctest::Approx(M * 4.0 - s.final_momentum + M * g * s.duration).epsilon(1e-6));
        // The block starts 1 mm above the highest grain under it at 4 m/s: the first
        // contact after 4 t + g t^2 / 2 = 1e-3 m, t = 2.4985e-4 s, within a step.
        CHECK(std::abs(s.contact_time - 2.4985e-4) <= 2e-5);
    }
}
