// A hand-made output folder (tests/data/lammps_run, its README gives the values) read
// back, and the error paths of an incomplete or broken folder.
#include "lammps_fixtures.hpp"
#include "rockshed/core/error.hpp"
#include "rockshed/lammps/export.hpp"
#include "rockshed/lammps/import.hpp"

#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

using namespace rockshed;

namespace {

std::string read(const std::string& name) {
    std::ifstream in(std::string(ROCKSHED_SOURCE_DIR) + "/tests/data/lammps_run/" + name);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The hand-made outputs with the manifest of the small scene exported for 100 steps.
lammps::RunOutputs hand_made() {
    lammps::ExportSettings es;
    es.end_time = 100 * dem::WorldSettings{}.time_step;
    const lammps::ExportedRun run = lammps::export_run(test::lammps_scene(), test::small_envelope(),
                                                       test::small_cushion(), {}, es);
    lammps::RunOutputs out;
    out.folder = "lammps_run";
    out.files[lammps::manifest_file] = test::run_file(run, lammps::manifest_file);
    for (const char* name : {lammps::steps_output, lammps::bins_output, lammps::done_output})
        out.files[name] = read(name);
    return out;
}

dem::DemRunResult import(const lammps::RunOutputs& out) {
    return lammps::import_run(out, test::lammps_scene(), test::small_envelope(),
                              test::small_cushion(), {});
}

// `text` with the first occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

} // namespace

TEST_SUITE("lammps") {
    TEST_CASE("import: the samples of the hand-made folder, by the embedded probe's rule") {
        const dem::DemRunResult r = import(hand_made());
        // The contact starts at step 5 (the 5.68e-12 N/m of steps 0-4 is round-off, not a
        // contact): t = 0 at step 4 = 8e-5 s; samples end at steps 29, 54, 79 (25 steps each).
        REQUIRE(r.samples.size() == 3);
        CHECK(r.summary.contact_time == doctest::Approx(8e-5));
        CHECK(r.samples[0].time == doctest::Approx(5e-4));
        CHECK(r.samples[2].time == doctest::Approx(1.5e-3));
        // Sample 0, trapezoid over steps 5..29: (0.5 (0 + 1000) + 24 x 1000) / 25 = 980 N/m;
        // F_t: (0.5 (4000 + 5000) + 24 x 5000) / 25 = 4980 N/m.
        CHECK(r.samples[0].impact_force == doctest::Approx(980.0));
        CHECK(r.samples[1].impact_force == doctest::Approx(1000.0));
        CHECK(r.samples[0].transmitted_force == doctest::Approx(4980.0));
        // S at the sample's last step: 1e-4 x (29 - 4); v = 4 m/s downward.
        CHECK(r.samples[0].penetration == doctest::Approx(0.0025));
        CHECK(r.samples[2].penetration == doctest::Approx(0.0075));
        CHECK(r.samples[1].velocity == doctest::Approx(4.0));
        // Moving average over [t - 0.5 ms, t + 0.5 ms]: the interval means j and j + 1
        // (scene_samples.hpp), so (980 + 1000) / 2 = 990, then 1000 from sample 1 on.
        CHECK(r.samples[0].impact_force_avg == doctest::Approx(990.0));
        CHECK(r.samples[1].impact_force_avg == doctest::Approx(1000.0));
        CHECK(r.summary.peak_impact_force == doctest::Approx(1000.0));
        CHECK(r.summary.time_to_peak == doctest::Approx(1e-3));
        CHECK(r.summary.static_transmitted_force == doctest::Approx(4000.0));
        CHECK(r.summary.peak_transmitted_dynamic == doctest::Approx(1000.0));
        CHECK(r.summary.force_ratio == doctest::Approx(1.0));
        // Impulse over steps 1..79: 2e-5 x (500 + 74 x 1000) = 1.49 N s/m.
        CHECK(r.summary.impulse == doctest::Approx(1.49));
        CHECK(r.summary.duration == doctest::Approx(79 * 2e-5));
        // F_t rises by 1000 N/m (the threshold) at step 5: t_p = one step.
        CHECK(r.summary.arrival_found);
        CHECK(r.summary.arrival_time == doctest::Approx(2e-5));
    }

    TEST_CASE("import: the base strips, the line pressure and the spread around x = 0.45 m") {
        const dem::DemRunResult r = import(hand_made());
        REQUIRE(r.base_force.count == 10);
        CHECK(r.base_force.bin_width == doctest::Approx(0.1));
        CHECK(r.base_force.static_force[4] == doctest::Approx(400.0));
        // Strip 5 in sample 0: (0.5 (400 + 1400) + 24 x 1400) / 25 = 1380 N/m.
        CHECK(r.base_force.interval_force[4] == doctest::Approx(1380.0));
        CHECK(r.base_force.interval_force[3] == doctest::Approx(400.0));
        // At the peak F_t (sample 1, averaged with sample 2): p = 1400 / 0.1 Pa, over
        // static 1000 / 0.1 Pa.
        CHECK(r.summary.peak_line_pressure == doctest::Approx(14000.0));
        CHECK(r.summary.peak_line_pressure_dynamic == doctest::Approx(10000.0));
        // The dynamic load is uniform on [0.4, 0.5] m around x_c = 0.45 m: a = q x 0.05 m.
        CHECK(r.summary.impact_point_x == doctest::Approx(0.45));
        CHECK(r.summary.load_spread_half_width_50 == doctest::Approx(0.025));
        CHECK(r.summary.load_spread_half_width_90 == doctest::Approx(0.045));
    }

    TEST_CASE("import: a run that ends before the stop rule says so") {
        const dem::DemRunResult r = import(hand_made());
        CHECK(r.summary.end_reason == "the end of the LAMMPS run");
        bool warned = false;
        for (const std::string& w : r.summary.warnings)
            warned = warned || w.find("the exported end") != std::string::npos;
        CHECK(warned);
    }

    TEST_CASE("import: an incomplete folder is an error naming the file, never a result") {
        lammps::RunOutputs out = hand_made();
        out.files.erase(lammps::done_output);
        CHECK_THROWS_WITH_AS(import(out),
                             "lammps_run/done.txt: missing: the run folder is incomplete",
                             ComputationError);
        out = hand_made();
        out.files[lammps::done_output] = "";
        CHECK_THROWS_WITH_AS(import(out), doctest::Contains("did not complete the run"),
                             ComputationError);
        out = hand_made();
        std::string& steps = out.files[lammps::steps_output];
        steps = steps.substr(0, steps.find("\n91 ") + 1); // steps 0..90 only
        CHECK_THROWS_WITH_AS(import(out),
                             "lammps_run/steps.txt:93: 90 steps, the run was exported with 100: "
                             "incomplete",
                             ComputationError);
    }

    TEST_CASE("import: NaN, text and misplaced rows are errors with file and line") {
        lammps::RunOutputs out = hand_made();
        out.files[lammps::steps_output] =
            replaced(out.files[lammps::steps_output], "\n7 1000 5000", "\n7 -nan 5000");
        CHECK_THROWS_WITH_AS(import(out),
                             "lammps_run/steps.txt:10: a non-finite value (-nan): the LAMMPS run "
                             "diverged",
                             ComputationError);
        out = hand_made();
        out.files[lammps::bins_output] =
            replaced(out.files[lammps::bins_output], "\n3 -400\n", "\n3 x\n");
        CHECK_THROWS_WITH_AS(import(out), "lammps_run/bins.txt:7: not a number: 'x'",
                             ComputationError);
        out = hand_made();
        out.files[lammps::steps_output] =
            replaced(out.files[lammps::steps_output], "\n7 1000", "\n8 1000");
        CHECK_THROWS_WITH_AS(import(out), "lammps_run/steps.txt:10: step 8, expected 7",
                             ComputationError);
    }

    TEST_CASE("import: the physics guards of the embedded DEM") {
        lammps::RunOutputs out = hand_made();
        out.files[lammps::steps_output] =
            replaced(out.files[lammps::steps_output], "\n50 1000 5000 0 0.45 0.3",
                     "\n50 1000 5000 0 0.45 -3");
        CHECK_THROWS_WITH_AS(import(out), doctest::Contains("step 50: the block left the box"),
                             ComputationError);
        out = hand_made();
        out.files[lammps::steps_output] =
            replaced(out.files[lammps::steps_output], "\n60 1000 5000 0 0.45 0.3 -4 0.0056 1000",
                     "\n60 1000 5000 0 0.45 0.3 -4 0.0056 2001");
        CHECK_THROWS_WITH_AS(import(out),
                             doctest::Contains("step 60: the energy of the free bodies grew from "
                                               "1000 to 2001 J/m"),
                             ComputationError);
    }

    TEST_CASE("import: a folder of another packing or time step is refused") {
        lammps::RunOutputs out = hand_made();
        out.files[lammps::manifest_file] =
            replaced(out.files[lammps::manifest_file], "packing_key ", "packing_key 0");
        CHECK_THROWS_WITH_AS(import(out),
                             doctest::Contains("the folder was exported from another case"),
                             ComputationError);
    }

    TEST_CASE("import: a folder of another scene is refused, naming every key that differs") {
        // Exported at 4 m/s; the case now says 5 m/s and another k_n: both named, with the
        // folder's value and the case's.
        dem::SceneParams other = test::lammps_scene();
        other.velocity = 5.0;
        dem::WorldSettings ws;
        ws.material.normal_stiffness *= 2.0;
        CHECK_THROWS_WITH_AS(
            lammps::import_run(hand_made(), other, test::small_envelope(), test::small_cushion(),
                               ws),
            doctest::Contains("lammps_run/rockshed.run: the folder was exported from another case "
                              "or scene: normal_stiffness 20000000 (the case: 40000000); "
                              "velocity 4 (the case: 5)"),
            ComputationError);
        // manifest_differences itself: a key one side lacks is "none"; ignored keys are not
        // compared.
        const std::vector<std::string> d =
            lammps::manifest_differences("rockshed-lammps-run 1\na 1\nb 2\nsteps 10\n",
                                         "rockshed-lammps-run 1\na 1\nc 3\nsteps 20\n", {"steps"});
        CHECK(d == std::vector<std::string>{"b 2 (the case: none)", "c none (the case: 3)"});
    }

    TEST_CASE("lammps_error_line: LAMMPS's first ERROR line") {
        CHECK(
            lammps::lammps_error_line("a\nERROR: Lost atoms: original 10 current 9 (src/x.cpp:1)\n"
                                      "Last command: run 10\n") ==
            "ERROR: Lost atoms: original 10 current 9 (src/x.cpp:1)");
        CHECK(lammps::lammps_error_line("ERROR on proc 0: bad\n") == "ERROR on proc 0: bad");
        CHECK(lammps::lammps_error_line("no error here\n").empty());
    }
}
