// The report of a 3D LAMMPS run: the hand-made output of tests/data/lammps3d/ (its
// README.md gives every value by construction) read through its case file, every value
// computed here by hand from those files.
#include "rockshed/report/dem3d_report.hpp"

#include "rockshed/input/case_file.hpp"
#include "rockshed/input/dem3d_case.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace input = rockshed::input;
namespace lammps = rockshed::lammps;
namespace report = rockshed::report;
using report::ReportFormat;

namespace {

const std::filesystem::path dir =
    std::filesystem::path(ROCKSHED_SOURCE_DIR) / "tests/data/lammps3d";

std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

struct Loaded {
    input::Dem3dCase c;
    lammps::Scene3dRun run;
    lammps::Scene3dReadout r;
};

Loaded load() {
    Loaded l{*input::read_case_file((dir / "case.toml").string(), {.dem3d = true}).dem3d, {}, {}};
    const auto f = [](const char* n) { return lammps::OutputText{n, read_text(dir / n)}; };
    l.run = lammps::parse_run_output({f("samples.txt"), f("rings.txt"), f("forces_step.txt"),
                                      f("complete.txt"), f("settle_report.txt")},
                                     l.c.scene);
    l.r = lammps::read_run(l.run, l.c.scene);
    return l;
}

// The number after "key": in a JSON text (NaN if the key is absent or not a number).
double json_number(const std::string& json, const std::string& key) {
    const auto at = json.find("\"" + key + "\": ");
    if (at == std::string::npos)
        return std::nan("");
    const char* p = json.c_str() + at + key.size() + 4;
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    return end == p ? std::nan("") : v;
}

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

} // namespace

TEST_SUITE("report/dem3d_report") {

    TEST_CASE("the hand-made run: forces, times, spread, p(r) and S_max in JSON (SI)") {
        const Loaded l = load();
        const std::string json =
            report::dem3d_run_report(l.c, l.run, l.r, ReportFormat::Json, "9.9");
        // Samples every 0.5 ms, 1 ms moving average = the mean of 3 samples (2 at the ends).
        // F_f samples 0, 1.1e5, 1.6e5, 1.6e5 N: the last average (1.6e5 + 1.6e5)/2 is the peak,
        // at 2 ms; the contact is step 12 (t = 0.6 ms).
        CHECK(json_number(json, "peak_impact_force_N") == doctest::Approx(1.6e5));
        CHECK(json_number(json, "time_to_peak_s") == doctest::Approx(2.0e-3 - 6.0e-4));
        // F_t samples 1000, 1050, 2600, 3000 N: peak (2600 + 3000)/2 = 2800 N at 2 ms; static
        // 1000 N (the first step).
        CHECK(json_number(json, "peak_transmitted_force_N") == doctest::Approx(2800.0));
        CHECK(json_number(json, "static_transmitted_force_N") == doctest::Approx(1000.0));
        CHECK(json_number(json, "peak_transmitted_dynamic_N") == doctest::Approx(1800.0));
        CHECK(json_number(json, "time_to_peak_transmitted_s") == doctest::Approx(1.4e-3));
        // t_p: F_t = 2000 N halfway between steps 21 and 22: 1.075 ms − 0.6 ms.
        CHECK(json_number(json, "arrival_time_s") == doctest::Approx(4.75e-4).epsilon(1e-3));
        CHECK(json_number(json, "wave_speed_arrival_m_s") ==
              doctest::Approx(0.9 / 4.75e-4).epsilon(1e-3));
        // S_max: z_low 0.938 m at the contact, lowest 0.95 − 20 × 0.002 = 0.91 m.
        CHECK(json_number(json, "max_penetration_m") == doctest::Approx(0.028).epsilon(1e-3));
        // Still moving down at the deepest (last) sample: no rebound; no trough, no second wave.
        CHECK(json_number(json, "rebound_velocity_m_s") == 0.0);
        CHECK(has(json, "\"second_wave_found\": false"));
        CHECK(has(json, "\"second_wave_time_s\": null"));
        // Rings of Δr = (W/√2)/3 over the 3 m base. At the peak (the last sample, averaged with
        // the one before): (1300+1500)/2 − 500 = 900, (780+900)/2 − 300 = 540, (520+600)/2 − 200
        // = 360 N. 50 % (900 N) fills ring 1: r50 = Δr; 90 % (1620 N) lies half-way in ring 3.
        const double dr = 3.0 / std::sqrt(2.0) / 3.0;
        CHECK(json_number(json, "slab_pressure_radius_50_m") == doctest::Approx(dr).epsilon(1e-3));
        CHECK(json_number(json, "slab_pressure_radius_90_m") ==
              doctest::Approx(2.5 * dr).epsilon(1e-3));
        // p(r): ring 1 a disc π Δr², ring 2 an annulus inside the square (2 Δr = 1.41 < 1.5 m),
        // ring 3 the rest of the 3 m × 3 m base.
        const double pi = 3.14159265358979323846;
        const double a1 = pi * dr * dr, a2 = pi * (4.0 - 1.0) * dr * dr, a3 = 9.0 - a1 - a2;
        const auto rows = json.find("\"slab_pressure_at_peak\"");
        REQUIRE(rows != std::string::npos);
        const std::string table = json.substr(rows);
        CHECK(json_number(table, "pressure_Pa") == doctest::Approx(900.0 / a1).epsilon(1e-3));
        const std::string row2 = table.substr(table.find("}") + 1);
        CHECK(json_number(row2, "pressure_Pa") == doctest::Approx(540.0 / a2).epsilon(1e-3));
        const std::string row3 = row2.substr(row2.find("}") + 1);
        CHECK(json_number(row3, "pressure_Pa") == doctest::Approx(360.0 / a3).epsilon(1e-3));
        CHECK(json_number(row3, "r_outer_m") == doctest::Approx(3.0 * dr).epsilon(1e-3));
        // The settled cushion as settle_report.txt gives it.
        CHECK(json_number(json, "sand_spheres") == 1425.0);
        CHECK(json_number(json, "void_ratio") == doctest::Approx(0.606));
    }

    TEST_CASE("every format renders: text in kN and ms, CSV in SI") {
        const Loaded l = load();
        const std::string text =
            report::dem3d_run_report(l.c, l.run, l.r, ReportFormat::Text, "9.9");
        CHECK(has(text, "peak impact force F_f (1 ms moving average)"));
        CHECK(has(text, "160.0 kN"));
        CHECK(has(text, "Base pressure over static at the peak of F_t"));
        const std::string md =
            report::dem3d_run_report(l.c, l.run, l.r, ReportFormat::Markdown, "9.9");
        CHECK(has(md, "| r from [m] |"));
        const std::string csv = report::dem3d_run_report(l.c, l.run, l.r, ReportFormat::Csv, "9.9");
        CHECK(has(csv, "peak_impact_force_N,160000"));
        CHECK(has(csv, "slab_pressure_radius_90_m,"));
        // p(r) as fields: ring 1's 900 N over π Δr², Δr = (3/√2)/3 m.
        const double dr = 1.0 / std::sqrt(2.0);
        CHECK(has(csv, "slab_pressure_ring_3_r_outer_m,"));
        const auto at = csv.find("slab_pressure_ring_1_Pa,");
        REQUIRE(at != std::string::npos);
        CHECK(std::strtod(csv.c_str() + at + 24, nullptr) ==
              doctest::Approx(900.0 / (3.14159265358979323846 * dr * dr)).epsilon(1e-9));
    }

    TEST_CASE("grains dropped by ignore_lost_grains: a warning with their number, else a note") {
        Loaded l = load();
        const auto text = [&] {
            return report::dem3d_run_report(l.c, l.run, l.r, ReportFormat::Text, "9.9");
        };
        CHECK_FALSE(has(text(), "left the box")); // -1: not counted
        CHECK_FALSE(has(text(), "no grain left the box"));
        l.run.grains_lost = 0;
        CHECK(has(text(), "ignore_lost_grains: no grain left the box (impact_end.txt)"));
        l.run.grains_lost = 37;
        CHECK(has(text(), "37 grains left the box in the impact and were dropped"));
        CHECK_FALSE(has(text(), "no grain left the box"));
    }
} // TEST_SUITE
