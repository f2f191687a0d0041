// The 3D LAMMPS scene (src/lammps/scene3d*.cpp): the definition's checks, the scripts'
// values read back from their text, the block of spheres against the profile, the rings,
// the parser on the hand-made output in tests/data/lammps3d/, and one tiny run of `lmp`.
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/lammps/scene3d.hpp"
#include "temp_dir.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

using namespace rockshed;
using lammps::Scene3dDefinition;

namespace {

constexpr double pi = rockshed::units::pi;

/// The whitespace-separated words of the first line of `text` starting with `prefix`
/// after `skip` earlier matches; empty if none.
std::vector<std::string> line_words(const std::string& text, const std::string& prefix,
                                    int skip = 0) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind(prefix, 0) != 0 || skip-- > 0)
            continue;
        std::istringstream w(line);
        std::vector<std::string> out;
        for (std::string s; w >> s;)
            out.push_back(s);
        return out;
    }
    return {};
}

int count_lines(const std::string& text, const std::string& prefix) {
    std::istringstream in(text);
    int n = 0;
    for (std::string line; std::getline(in, line);)
        n += line.rfind(prefix, 0) == 0 ? 1 : 0;
    return n;
}

double as_double(const std::string& s) {
    return std::stod(s);
}

std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The definition of the hand-made output in tests/data/lammps3d/ (its README.md).
Scene3dDefinition parser_definition() {
    Scene3dDefinition d;
    d.rings = 3;
    d.impact_duration = 2.0e-3;
    d.time_step = 5.0e-5;
    return d;
}

lammps::RunOutputTexts load_outputs(const std::filesystem::path& dir) {
    const auto f = [&](const char* name) {
        return lammps::OutputText{name, read_text(dir / name)};
    };
    lammps::RunOutputTexts t{f("samples.txt"),  f("rings.txt"),         f("forces_step.txt"),
                             f("complete.txt"), f("settle_report.txt"), {}};
    if (std::filesystem::exists(dir / lammps::scene3d_guards_file))
        t.guards = f(lammps::scene3d_guards_file);
    return t;
}

const std::filesystem::path data_dir =
    std::filesystem::path(ROCKSHED_SOURCE_DIR) / "tests/data/lammps3d";

/// Distance from (r, z) to the outline of `profile` made here from its own radius r(z)
/// (BlockProfile::at), independent of the library's outline: the base at z = 0, r(z) on
/// a fine grid up to H (denser near the bottom, where caps are steep), the top at H.
double distance_to_profile(const core::BlockProfile& profile, double H, double r, double z) {
    static std::vector<std::pair<double, double>> pts;
    static const core::BlockProfile* cached = nullptr;
    static double cached_h = 0.0;
    if (cached != &profile || cached_h != H) {
        pts.clear();
        pts.emplace_back(0.0, 0.0);
        const int n = 20000;
        for (int i = 0; i <= n; ++i) {
            const double u = static_cast<double>(i) / n, zi = H * u * u;
            const double a = profile.at(zi, core::Dimension::Axisymmetric3D).projected_area;
            pts.emplace_back(std::sqrt(a / pi), zi);
        }
        pts.emplace_back(0.0, H);
        cached = &profile;
        cached_h = H;
    }
    double best = 1e300;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const double ar = pts[i].first, az = pts[i].second, er = pts[i + 1].first - ar,
                     ez = pts[i + 1].second - az;
        const double l2 = er * er + ez * ez;
        const double t = l2 > 0 ? std::clamp(((r - ar) * er + (z - az) * ez) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, std::hypot(r - ar - t * er, z - az - t * ez));
    }
    return best;
}

bool lmp_available() {
    return std::system("command -v lmp > /dev/null 2>&1") == 0;
}

} // namespace

TEST_SUITE("lammps") {

    TEST_CASE("scene3d: the default definition is valid and resolves to the documented values") {
        const Scene3dDefinition d;
        CHECK_NOTHROW(d.validate());
        const lammps::Scene3dDerived dv = lammps::derive(d);
        // k_n = π ρ d50 c² / 6 with d50 = (1/24 + 1/12)/2 = 0.0625 m, c = 33 m/s.
        CHECK(dv.normal_stiffness ==
              doctest::Approx(pi * 2650.0 * 0.0625 * 33.0 * 33.0 / 6.0).epsilon(1e-12));
        CHECK(dv.shear_stiffness == doctest::Approx(0.25 * dv.normal_stiffness).epsilon(1e-12));
        // Δt <= 0.2 Δt_crit and an integer number of steps per 0.5 ms sample.
        CHECK(dv.time_step <= 0.2 * dv.critical_time_step);
        CHECK(dv.time_step * dv.steps_per_sample == doctest::Approx(5.0e-4).epsilon(1e-12));
        CHECK(5.0e-4 / (dv.steps_per_sample - 1) >
              0.2 * dv.critical_time_step); // the largest such step
        // Δt_crit by hand: lightest class d = d_min + (d_max − d_min)/10; ω² = max(2k/m, 7 k_s/m).
        const double m = 2650.0 * pi * std::pow(d.d_min + 0.1 * (d.d_max - d.d_min), 3) / 6.0;
        double mean = 0.0;
        for (double dd : dv.class_diameters)
            mean += 2650.0 * pi * dd * dd * dd / 6.0;
        mean /= 5.0;
        const double h = std::sqrt((0.5 * m) / (0.5 * mean));
        const double w =
            std::sqrt(std::max(2.0 * dv.normal_stiffness / m, 7.0 * dv.shear_stiffness / m));
        CHECK(dv.critical_time_step ==
              doctest::Approx(2.0 / w * (std::sqrt(1 + h * h) - h)).epsilon(1e-12));
        // η_n0 m_ref = 2 h √(m_ref k_n): the mean pair gets exactly the paper's dashpot.
        CHECK(dv.normal_damping * dv.reference_mass ==
              doctest::Approx(2.0 * std::sqrt(dv.reference_mass * dv.normal_stiffness))
                  .epsilon(1e-12));
        CHECK(lammps::default_cushion_width_3d(1.0) == doctest::Approx(3.0));
        CHECK(lammps::default_cushion_width_3d(1.25) == doctest::Approx(3.8));
    }

    TEST_CASE("scene3d: validate() names the field and its valid range") {
        struct Bad {
            std::function<void(Scene3dDefinition&)> set;
            const char* key;
            const char* range;
        };
        const std::vector<Bad> cases = {
            {[](auto& d) { d.cushion_width = 1.2; }, "cushion_width", "in [D + 4 d_max = 1.333"},
            {[](auto& d) { d.thickness = 0.2; }, "thickness", "in [3 d_max = 0.25, 100] m"},
            {[](auto& d) { d.d_min = -1.0; }, "d_min", "in [0.0001, 10] m"},
            {[](auto& d) { d.d_max = 0.03; }, "d_max", "in [d_min = 0.041666"},
            {[](auto& d) { d.size_classes = 0; }, "size_classes", "an integer in [1, 20]"},
            {[](auto& d) { d.grain_density = std::nan(""); }, "grain_density",
             "in [1, 100000] kg/m^3"},
            {[](auto& d) { d.target_void_ratio = 0.1; }, "target_void_ratio", "in [0.2, 3]"},
            {[](auto& d) { d.deposition_friction = 0.5; }, "deposition_friction",
             "in [0, friction = 0.466]"},
            {[](auto& d) { d.deposition_rolling_friction = 1.5; }, "deposition_rolling_friction",
             "in [0, 1]"},
            {[](auto& d) { d.damping_ratio = -1.0; }, "damping_ratio", "in [0, 5]"},
            {[](auto& d) { d.stiffness_ratio = 0.0; }, "stiffness_ratio", "in (0, 1]"},
            {[](auto& d) { d.time_step = 1.0e-3; }, "time_step",
             "<= time_step_safety x critical step"},
            {[](auto& d) { d.time_step = 3.0e-5; }, "time_step",
             "a divisor of output_interval = 0.0005 s"},
            {[](auto& d) { d.deposition_time = 0.5; }, "deposition_time",
             ">= the free fall of the pour's top"},
            {[](auto& d) { d.rings = 0; }, "rings", "an integer in [1, 1000]"},
            {[](auto& d) { d.seed = 0; }, "seed", ">= 1"},
            {[](auto& d) { d.block.mass = 0.0; }, "block.mass", "in (0, 1e+07] kg"},
            {[](auto& d) { d.block.velocity = 300.0; }, "block.velocity", "in (0, 200] m/s"},
            {[](auto& d) { d.block.sphere_diameter = 0.3; }, "block.sphere_diameter",
             "in (0, D/4 = 0.25] m"},
            {[](auto& d) { d.block.spacing_ratio = 2.5; }, "block.spacing_ratio", "in (0, 2]"},
            {[](auto& d) { d.block.height = 0.01; }, "block.height",
             "0 (profile height + D) or in [0.05, 100] m"},
            {[](auto& d) { d.d_min = d.d_max = 0.002; }, "d_min", "below 20000000 spheres"},
        };
        for (const Bad& c : cases) {
            const std::string key = c.key;
            CAPTURE(key);
            Scene3dDefinition d;
            c.set(d);
            try {
                d.validate();
                FAIL("no error for ", c.key);
            } catch (const ParameterError& e) {
                CHECK(e.key() == c.key);
                CHECK(std::string(e.what()).find(c.range) != std::string::npos);
                CHECK(std::string(e.what()).rfind(std::string(c.key) + " = ", 0) == 0);
            }
        }
    }

    TEST_CASE("scene3d: the pour script carries the definition's values") {
        Scene3dDefinition d;
        d.size_classes = 3;
        d.seed = 7;
        const lammps::Scene3dDerived dv = lammps::derive(d);
        const std::string s = lammps::pour_script(d);
        // Contact law: the deposition friction first, then the production friction.
        for (int pass = 0; pass < 2; ++pass) {
            const auto w = line_words(s, "pair_coeff ", pass);
            REQUIRE(w.size() == 16);
            CHECK(as_double(w[15]) == d.d_max);
            CHECK(as_double(w[4]) == dv.normal_stiffness);
            CHECK(as_double(w[5]) == dv.normal_damping);
            CHECK(as_double(w[8]) == dv.shear_stiffness);
            CHECK(as_double(w[9]) == doctest::Approx(0.5).epsilon(1e-15)); // √(k_s/k_n)
            CHECK(as_double(w[10]) == (pass == 0 ? dv.deposition.friction : d.friction));
            CHECK(w[12] == "mass_velocity");
        }
        CHECK(as_double(line_words(s, "timestep ")[1]) == dv.time_step);
        CHECK(line_words(s, "create_box ")[1] == "6"); // 3 classes, base, walls, block
        CHECK(line_words(s, "boundary ")[1] == "p");
        for (int k = 1; k <= 3; ++k) {
            const auto w = line_words(s, "set             type " + std::to_string(k) + " diameter");
            REQUIRE(w.size() == 5);
            CHECK(as_double(w[4]) == dv.class_diameters[k - 1]);
            CHECK(dv.class_diameters[k - 1] ==
                  doctest::Approx(d.d_min + (k - 0.5) * (d.d_max - d.d_min) / 3).epsilon(1e-14));
        }
        // Equal class counts: 2/3 of class 1 moves on, then 1/2 of class 2.
        CHECK(as_double(line_words(s, "set             type 1 type/fraction")[5]) ==
              doctest::Approx(2.0 / 3.0));
        CHECK(line_words(s, "set             type 1 type/fraction")[6] == "8"); // seed + 1
        CHECK(as_double(line_words(s, "set             group sand density")[4]) == 2650.0);
        // The runs: deposition, then settling; the trim at T.
        CHECK(std::stoll(line_words(s, "run ", 0)[1]) == dv.deposition_steps);
        CHECK(std::stoll(line_words(s, "run ", 1)[1]) == dv.settle_steps);
        CHECK(static_cast<double>(dv.deposition_steps) * dv.time_step ==
              doctest::Approx(d.deposition_time).epsilon(1e-3));
        CHECK(as_double(line_words(s, "region          above")[7]) == d.thickness);
        CHECK(line_words(s, "write_restart")[1] == "settled.restart");
        // The pour lattice holds the grains the target void ratio needs, times fill_factor.
        const auto fill = line_words(s, "region          fill");
        CHECK(as_double(fill[8]) == doctest::Approx(dv.fill_height));
        double v = 0.0;
        for (double dd : dv.class_diameters)
            v += pi * dd * dd * dd / 6.0;
        const double needed = 1.15 * 9.0 * 0.9 / 1.65 / (v / 3.0);
        CHECK(static_cast<double>(dv.grains_poured) >= needed);
        CHECK(static_cast<double>(dv.grains_poured) <
              needed + static_cast<double>(dv.grain_columns * dv.grain_columns));
    }

    TEST_CASE("scene3d: the aimed pour's levers from the measured curve of e") {
        // The curve (docs/lammps-3d.md "Void ratio"): e rises along it, μ_dep first, then μ_R.
        const auto& c = lammps::deposition_curve();
        REQUIRE(c.size() >= 2);
        for (std::size_t i = 0; i + 1 < c.size(); ++i) {
            CHECK(c[i + 1].void_ratio > c[i].void_ratio);
            CHECK(c[i + 1].levers.friction >= c[i].levers.friction);
            CHECK(c[i + 1].levers.rolling_friction >= c[i].levers.rolling_friction);
        }
        for (const lammps::DepositionPoint& p : c) { // each point gives its own levers
            const lammps::DepositionLevers l = lammps::aimed_deposition(p.void_ratio, 0.466);
            CHECK(l.friction == doctest::Approx(p.levers.friction).epsilon(1e-12));
            CHECK(l.rolling_friction == doctest::Approx(p.levers.rolling_friction).epsilon(1e-12));
        }
        // The default target 0.65 between (0.2, 0) at e = 0.600 and (0.466, 0) at 0.660:
        // 5/6 of the way, μ_dep = 0.2 + 5/6 × 0.266 = 0.42167, no rolling resistance.
        const lammps::DepositionLevers d = lammps::aimed_deposition(0.65, 0.466);
        CHECK(d.friction == doctest::Approx(0.2 + 0.266 * 5.0 / 6.0).epsilon(1e-9));
        CHECK(d.rolling_friction == 0.0);
        // 0.70 between μ_R 0.05 at 0.688 and 0.1 at 0.708: 0.6 of the way, μ_R = 0.08.
        const lammps::DepositionLevers r = lammps::aimed_deposition(0.70, 0.466);
        CHECK(r.friction == doctest::Approx(0.466));
        CHECK(r.rolling_friction == doctest::Approx(0.08).epsilon(1e-9));
        // Within the tolerance past an end: that end; μ_dep never above the friction.
        CHECK(lammps::aimed_deposition(0.52, 0.466).friction == doctest::Approx(0.06));
        CHECK(lammps::aimed_deposition(0.75, 0.466).rolling_friction == doctest::Approx(0.1));
        CHECK(lammps::aimed_deposition(0.65, 0.3).friction == doctest::Approx(0.3));
        // Further out: an error with the reachable range.
        for (double e : {0.5, 0.76}) {
            try {
                (void)lammps::aimed_deposition(e, 0.466);
                FAIL("no error for target ", e);
            } catch (const ParameterError& err) {
                CHECK(err.key() == "target_void_ratio");
                CHECK(std::string(err.what())
                          .find("within 0.05 of the e the aimed pour reaches, "
                                "0.551 to 0.708") != std::string::npos);
                CHECK(std::string(err.what()).find("in [0.501, 0.758]") != std::string::npos);
            }
        }
        Scene3dDefinition def;
        def.target_void_ratio = 0.9;
        CHECK_THROWS_AS(def.validate(), ParameterError);
        def.deposition = lammps::Deposition::Free; // the free pour takes any target
        CHECK_NOTHROW(def.validate());
    }

    TEST_CASE("scene3d: the pour's rolling resistance, and the free pour's script") {
        Scene3dDefinition d;
        d.target_void_ratio = 0.70; // aimed: μ_dep = μ, μ_R = 0.08 (above)
        const lammps::Scene3dDerived dv = lammps::derive(d);
        const std::string s = lammps::pour_script(d);
        // The deposition: rolling sds k_R = k_s, γ_R = x_γ,t η_n0 m_ref, μ_R; the settling
        // without it.
        const auto w = line_words(s, "pair_coeff ", 0);
        REQUIRE(w.size() == 21);
        CHECK(as_double(w[10]) == doctest::Approx(0.466));
        CHECK(w[11] == "rolling");
        CHECK(w[12] == "sds");
        CHECK(as_double(w[13]) == dv.shear_stiffness);
        CHECK(as_double(w[14]) ==
              doctest::Approx(0.5 * dv.normal_damping * dv.reference_mass).epsilon(1e-12));
        CHECK(as_double(w[15]) == doctest::Approx(0.08).epsilon(1e-9));
        CHECK(line_words(s, "pair_coeff ", 1).size() == 16);
        CHECK(s.find("aimed at e = 0.7") != std::string::npos);
        // The free pour at its defaults: μ_dep = 0.06 and no rolling resistance, in the
        // words of the pour before the aimed one.
        d.deposition = lammps::Deposition::Free;
        const std::string f = lammps::pour_script(d);
        CHECK(f.find("rolling") == std::string::npos);
        CHECK(as_double(line_words(f, "pair_coeff ", 0)[10]) == 0.06);
        CHECK(f.find("# deposition with the friction lowered to mu_dep (1.5 s)\n") !=
              std::string::npos);
        // Free with a rolling resistance: as given.
        d.deposition_rolling_friction = 0.2;
        d.deposition_friction = 0.3;
        const auto g = line_words(lammps::pour_script(d), "pair_coeff ", 0);
        REQUIRE(g.size() == 21);
        CHECK(as_double(g[10]) == 0.3);
        CHECK(as_double(g[15]) == 0.2);
    }

    TEST_CASE("scene3d: the re-settle script ramps c geometrically to the definition's") {
        Scene3dDefinition d;
        d.wave_speed = 100.0;
        d.settle_time = 0.1;
        lammps::ResettleRamp ramp;
        ramp.from_wave_speed = 25.0; // a ratio of 4: stage i has c = 25 · 4^(i/N)
        ramp.stages = 4;
        ramp.time = 0.02;
        ramp.hold_time = 0.01;
        const lammps::Scene3dDerived dv = lammps::derive(d);
        const std::string s = lammps::resettle_script(d, ramp);
        CHECK(line_words(s, "read_restart ")[1] == "soft.restart");
        CHECK(line_words(s, "write_restart ")[1] == "settled.restart");
        CHECK(as_double(line_words(s, "timestep ")[1]) == dv.time_step);
        // The first pair_coeff sets the final stiffness before any step (no step is run
        // before the ramp's first stage sets its own), then one per stage, the last = d's.
        REQUIRE(count_lines(s, "pair_coeff ") == ramp.stages + 1);
        for (int i = 1; i <= ramp.stages; ++i) {
            Scene3dDefinition e = d;
            e.wave_speed = 25.0 * std::pow(4.0, i / 4.0);
            const lammps::Scene3dDerived de = lammps::derive(e);
            const auto w = line_words(s, "pair_coeff ", i);
            REQUIRE(w.size() == 16);
            CAPTURE(i);
            // k_n ∝ c² (stiffness_for_wave_speed): the ratio to the final is 4^(2(i−N)/N).
            CHECK(as_double(w[4]) == doctest::Approx(de.normal_stiffness).epsilon(1e-14));
            CHECK(as_double(w[4]) ==
                  doctest::Approx(dv.normal_stiffness * std::pow(4.0, 2.0 * (i - 4) / 4.0)));
            CHECK(as_double(w[5]) == doctest::Approx(de.normal_damping).epsilon(1e-14));
            CHECK(as_double(w[10]) == d.friction);
        }
        // The drag during ramp and hold: γ = mean grain mass (2 m_ref) / damping_time.
        const auto drag = line_words(s, "fix             damp ");
        REQUIRE(drag.size() == 5);
        CHECK(as_double(drag[4]) ==
              doctest::Approx(2.0 * dv.reference_mass / ramp.damping_time).epsilon(1e-14));
        // Runs: 4 stages of 0.005 s, the hold, the drag removed, then the settle of d.
        std::vector<long long> runs;
        for (int i = 0; i < count_lines(s, "run "); ++i)
            runs.push_back(std::stoll(line_words(s, "run ", i)[1]));
        REQUIRE(runs.size() == 6);
        for (int i = 0; i < 4; ++i)
            CHECK(runs[i] == std::llround(0.005 / dv.time_step));
        CHECK(runs[4] == std::llround(0.01 / dv.time_step));
        CHECK(runs[5] == dv.settle_steps);
        CHECK(s.find("unfix           damp") <
              s.find("run             " + std::to_string(dv.settle_steps)));
        // The settle report, line for line as the pour's (the rest and density checks read it).
        CHECK(count_lines(s, "print ") == count_lines(lammps::pour_script(d), "print "));
        CHECK(count_lines(s, "print ") >= 10);
    }

    TEST_CASE("scene3d: fixed-sphere walls close the box on four sides up to T + d_max") {
        Scene3dDefinition d;
        d.sides = lammps::SideBoundary::FixedSpheres;
        const lammps::Scene3dDerived dv = lammps::derive(d);
        const std::string s = lammps::pour_script(d);
        const auto b = line_words(s, "boundary ");
        REQUIRE(b.size() == 4);
        CHECK((b[1] == "f" && b[2] == "f" && b[3] == "f"));
        CHECK(line_words(s, "create_atoms    7 region walls").size() == 4); // type K + 2
        // The box and the base reach one fixed sphere beyond [0, W] on each side.
        CHECK(as_double(line_words(s, "region          box")[3]) == -dv.base_spacing);
        CHECK(as_double(line_words(s, "region          box")[4]) ==
              doctest::Approx(3.0 + dv.base_spacing));
        CHECK(as_double(line_words(s, "region          wallabove")[7]) == d.thickness + d.d_max);
        // The interior window of the report keeps 0.1 m (or d_max) off the walls.
        CHECK(s.find("(x>=0.1)*(x<2.9)") != std::string::npos);
        // 72 base spheres across W plus one each side; walls up to T + d_max.
        CHECK(dv.base_spheres == 74u * 74u);
        const std::size_t layers =
            static_cast<std::size_t>(std::ceil((0.9 + d.d_max) / dv.base_spacing - 0.5));
        CHECK(dv.wall_spheres == layers * (2 * 74 + 2 * 72));
    }

    TEST_CASE("scene3d: the impact script carries the block, its mass and the probes") {
        Scene3dDefinition d;
        d.block.profile = core::BlockProfile::capped_cylinder(1.0, 0.8, 0.175);
        d.block.mass = 2000.0;
        d.block.velocity = 20.0;
        d.rings = 7;
        const lammps::Scene3dDerived dv = lammps::derive(d);
        const std::string s = lammps::impact_script(d);
        const lammps::BlockSpheres b = lammps::build_block_spheres(d.block);
        // One create_atoms line per block sphere, of the block's type (5 classes + 3).
        CHECK(count_lines(s, "create_atoms    8 single") == static_cast<int>(b.spheres.size()));
        // Their masses from the written diameter and density add up to M exactly.
        const double dia = as_double(line_words(s, "set             group block diameter")[4]);
        const double rho = as_double(line_words(s, "set             group block density")[4]);
        const double r = 0.5 * dia;
        CHECK(static_cast<double>(b.spheres.size()) * rho * 4.0 / 3.0 * pi * r * r * r ==
              doctest::Approx(2000.0).epsilon(1e-13));
        CHECK(line_words(s, "velocity        block")[5] == "-20");
        CHECK(line_words(s, "fix             body")[3] == "rigid");
        CHECK(line_words(s, "fix             body")[4] == "single");
        CHECK(as_double(line_words(s, "timestep ")[1]) == dv.time_step);
        // Probes every steps_per_sample: interval means, the sample line, the rings.
        const std::string n = std::to_string(dv.steps_per_sample);
        CHECK(line_words(s, "fix             fmean")[5] == n);
        CHECK(line_words(s, "fix             samples")[4] == n);
        const auto rings = line_words(s, "compute         rings");
        REQUIRE(rings.size() == 17);
        CHECK(as_double(rings[8]) == 1.5); // axis at W/2
        CHECK(as_double(rings[10]) == 0.0);
        CHECK(as_double(rings[11]) == doctest::Approx(1.5 * std::sqrt(2.0)).epsilon(1e-15));
        CHECK(rings[12] == "7");
        CHECK(std::stoll(line_words(s, "run ", 1)[1]) == dv.impact_steps);
        CHECK(dv.impact_steps == static_cast<long long>(dv.samples) * dv.steps_per_sample);
        CHECK(dv.samples == 160); // 80 ms / 0.5 ms
        // The block's lowest point: its centroid less the height of the spheres' mean centre.
        CHECK(as_double(line_words(s, "variable        zlow")[3].substr(13)) == b.centroid_height);
    }

    TEST_CASE("scene3d: lost grains stop the impact unless ignore_lost_grains, then counted") {
        Scene3dDefinition d;
        const std::string strict = lammps::impact_script(d);
        CHECK(count_lines(strict, "thermo_modify   lost ignore") == 0);
        CHECK(strict.find("impact_end.txt") == std::string::npos);
        d.ignore_lost_grains = true;
        const std::string s = lammps::impact_script(d);
        CHECK(count_lines(s, "thermo_modify   lost ignore") == 1);
        // Set before the run, the count printed after it (after complete.txt).
        CHECK(s.find("thermo_modify   lost ignore") <
              s.rfind("\nrun             ")); // the impact run
        const std::size_t count = s.find("print           \"sand_spheres_end $(count(sand))\"");
        REQUIRE(count != std::string::npos);
        CHECK(count > s.find("rockshed-lammps3d-complete"));
        // Nothing else changes: the pour is the same.
        Scene3dDefinition e = d;
        e.ignore_lost_grains = false;
        CHECK(lammps::pour_script(d) == lammps::pour_script(e));
    }

    TEST_CASE("scene3d: the block's spheres touch the profile from inside at every height") {
        struct Shape {
            const char* name;
            core::BlockProfile profile;
        };
        const std::vector<Shape> shapes = {
            {"flat", core::BlockProfile::flat(1.0)},
            {"flat rounded", core::BlockProfile::flat(1.0, 0.1)},
            {"cap", core::BlockProfile::capped_cylinder(1.0, 0.8, 0.175)},
            {"hemisphere", core::BlockProfile::hemisphere(1.0)},
            {"cone", core::BlockProfile::cone(1.0, pi / 2.0)},
            {"profile", core::BlockProfile::polyline({{0.2, 0.0}, {0.4, 0.05}, {0.5, 0.2}})},
        };
        for (const Shape& sh : shapes) {
            const std::string name = sh.name;
            CAPTURE(name);
            lammps::Scene3dBlock blk;
            blk.profile = sh.profile;
            blk.mass = 1234.5;
            const lammps::BlockSpheres b = lammps::build_block_spheres(blk);
            const double rs = 0.025, spacing = 0.025;
            REQUIRE(b.meridian.size() > 10);
            double worst = 0.0;
            for (const lammps::SpherePosition& p : b.meridian) {
                // At distance d_b/2 from the outline: the envelope reproduces r(z) where it
                // touches.
                worst = std::max(
                    worst, std::abs(distance_to_profile(sh.profile, b.height, p.x, p.z) - rs));
            }
            // Within 0.1 mm (0.4 % of d_b/2): the library keeps centres up to 1e-3 d_b/2 past a
            // corner; this test's outline is exact to 1e-5 m.
            CHECK(worst < 1.0e-4);
            // The meridian runs from the axis at the bottom to the axis at the top, no gap
            // wider than the spacing.
            CHECK(b.meridian.front().x < 0.5 * spacing);
            CHECK(b.meridian.back().x < 0.5 * spacing);
            CHECK(b.meridian.back().z == doctest::Approx(b.height - rs).epsilon(1e-6));
            for (std::size_t i = 1; i < b.meridian.size(); ++i)
                CHECK(std::hypot(b.meridian[i].x - b.meridian[i - 1].x,
                                 b.meridian[i].z - b.meridian[i - 1].z) <= spacing * (1 + 1e-9));
            // Every sphere sits on a meridian point's circle.
            for (const lammps::SpherePosition& p : b.spheres) {
                const double rho = std::hypot(p.x, p.y);
                const bool on =
                    std::any_of(b.meridian.begin(), b.meridian.end(), [&](const auto& m) {
                        return std::abs(m.z - p.z) < 1e-12 &&
                               (std::abs(m.x - rho) < 1e-9 || (m.x < 0.5 * spacing && rho == 0.0));
                    });
                CHECK(on);
            }
            // Mass: n equal spheres of the set density weigh M.
            CHECK(static_cast<double>(b.spheres.size()) * b.density * pi * std::pow(b.diameter, 3) /
                      6.0 ==
                  doctest::Approx(1234.5).epsilon(1e-13));
        }
        // Flat: the base spheres rest at z = d_b/2 and the wall ones at r = D/2 − d_b/2.
        lammps::Scene3dBlock flat;
        const lammps::BlockSpheres b = lammps::build_block_spheres(flat);
        CHECK(b.meridian.front().z == doctest::Approx(0.025).epsilon(1e-9));
        const auto wall = std::find_if(b.meridian.begin(), b.meridian.end(),
                                       [](const auto& p) { return p.z > 0.3; });
        CHECK(wall->x == doctest::Approx(0.475).epsilon(1e-9));
    }

    TEST_CASE("scene3d: the rings cover the base") {
        for (const lammps::SideBoundary sides :
             {lammps::SideBoundary::Periodic, lammps::SideBoundary::FixedSpheres}) {
            Scene3dDefinition d;
            d.sides = sides;
            d.rings = 12;
            const lammps::Scene3dDerived dv = lammps::derive(d);
            const double half =
                0.5 * d.cushion_width +
                (sides == lammps::SideBoundary::FixedSpheres ? dv.base_spacing : 0.0);
            // The farthest base sphere centre (a corner) is inside the last ring.
            const double corner = (half - 0.5 * dv.base_spacing) * std::sqrt(2.0);
            CHECK(corner < dv.ring_outer_radius);
            CHECK(dv.ring_width * d.rings == doctest::Approx(dv.ring_outer_radius).epsilon(1e-14));
            // The ring areas of the base square add up to the square.
            double area = 0.0;
            for (int i = 0; i < d.rings; ++i)
                area += lammps::ring_area_in_square(i * dv.ring_width, (i + 1) * dv.ring_width,
                                                    2.0 * half);
            CHECK(area == doctest::Approx(4.0 * half * half).epsilon(1e-12));
        }
        // Closed forms: inside the inscribed circle an annulus; the corner band by hand.
        CHECK(lammps::ring_area_in_square(0.5, 1.0, 3.0) ==
              doctest::Approx(pi * 0.75).epsilon(1e-14));
        CHECK(lammps::ring_area_in_square(0.0, 1.5 * std::sqrt(2.0), 3.0) ==
              doctest::Approx(9.0).epsilon(1e-14));
        // r = a √2 / ... : a disc of radius 2 in a square of half-side 1.5 loses four
        // segments of 4 acos(0.75) − 1.5 √1.75 each.
        const double seg = 4.0 * std::acos(0.75) - 1.5 * std::sqrt(1.75);
        CHECK(lammps::ring_area_in_square(0.0, 2.0, 3.0) ==
              doctest::Approx(4.0 * pi - 4.0 * seg).epsilon(1e-14));
    }

    TEST_CASE("scene3d: the run folder holds the scripts, the README and run.sh") {
        const Scene3dDefinition d;
        const auto files = lammps::run_folder(d);
        REQUIRE(files.size() == 4);
        CHECK(files[0].name == "pour.in");
        CHECK(files[1].name == "impact.in");
        CHECK(files[2].text.find("samples.txt      # comment line, then: step time_s F_block_N") !=
              std::string::npos);
        CHECK(files[2].text.find("GRANULAR and RIGID") != std::string::npos);
        CHECK(files[3].text.find("mpirun -np ${N:-1} ${MPIRUN_FLAGS:-} lmp -in impact.in") !=
              std::string::npos);
    }

    TEST_CASE("scene3d: the parser reads the hand-made output") {
        const Scene3dDefinition d = parser_definition();
        const lammps::Scene3dRun run = lammps::parse_run_output(load_outputs(data_dir), d);
        REQUIRE(run.samples.size() == 4);
        CHECK(run.steps.size() == 41);
        CHECK(run.samples[2].time == 1.5e-3);
        CHECK(run.samples[2].block_force == 1.6e5);
        CHECK(run.samples[2].base_force == 2600.0);
        CHECK(run.samples[3].block_velocity == 14.0);
        REQUIRE(run.samples[1].ring_force.size() == 3);
        CHECK(run.samples[1].ring_force[0] == 525.0);
        CHECK(run.samples[1].ring_force[2] == 210.0);
        CHECK(run.ring_spheres == std::vector<std::size_t>{12, 40, 52});
        CHECK(run.settle.sand_spheres == 1425);
        CHECK(run.settle.window_void_ratio == 0.606);
        const lammps::Scene3dReadout r = lammps::read_run(run, d);
        CHECK(r.contact_time == doctest::Approx(6e-4).epsilon(1e-12));
        CHECK(r.static_base_force == 1000.0);
        CHECK(r.arrival_found);
        CHECK(r.arrival_time == doctest::Approx(4.75e-4).epsilon(1e-9));
        CHECK(r.arrival_wave_speed == doctest::Approx(0.9 / 4.75e-4).epsilon(1e-9));
        // Moving averages of 3 samples (2 at the ends): F_f peaks at the last, 1.6e5.
        CHECK(r.peak_block_force == doctest::Approx(1.6e5));
        CHECK(r.time_to_peak_block == doctest::Approx(2e-3 - 6e-4));
        CHECK(r.peak_base_force == doctest::Approx(2800.0));
        CHECK(r.max_penetration == doctest::Approx(0.938 - 0.91).epsilon(1e-9));
        CHECK(r.final_velocity == 14.0);
        // The rings hold 50/30/20 % of every sample, so of the force over static too: 50 % at
        // the first ring's edge, 90 % halfway through the third. Δr = (W/√2)/3.
        const double dr = 1.5 * std::sqrt(2.0) / 3.0;
        CHECK(r.load_spread_found);
        CHECK(r.load_spread_radius_50 == doctest::Approx(dr).epsilon(1e-12));
        CHECK(r.load_spread_radius_90 == doctest::Approx(2.5 * dr).epsilon(1e-12));
        // The rings over static at the peak (the last two samples' mean less the first's):
        // 1400 − 500, 840 − 300, 560 − 200 N; p = F / the ring's share of the 3 m square
        // (π Δr², the annulus to 2 Δr = 1.41 m < 1.5 m, the rest of the 9 m²).
        CHECK(r.peak_base_force_over_static == doctest::Approx(1800.0));
        CHECK(r.ring_width == doctest::Approx(dr).epsilon(1e-12));
        REQUIRE(r.peak_ring_force.size() == 3);
        CHECK(r.peak_ring_force[0] == doctest::Approx(900.0));
        CHECK(r.peak_ring_force[1] == doctest::Approx(540.0));
        CHECK(r.peak_ring_force[2] == doctest::Approx(360.0));
        REQUIRE(r.peak_ring_pressure.size() == 3);
        const double a1 = pi * dr * dr, a2 = 3.0 * pi * dr * dr;
        CHECK(r.peak_ring_pressure[0] == doctest::Approx(900.0 / a1).epsilon(1e-9));
        CHECK(r.peak_ring_pressure[1] == doctest::Approx(540.0 / a2).epsilon(1e-9));
        CHECK(r.peak_ring_pressure[2] == doctest::Approx(360.0 / (9.0 - a1 - a2)).epsilon(1e-9));
        // Still going down at the deepest (last) sample, F_f rising to the end: neither a
        // rebound nor a second wave.
        CHECK(r.rebound_velocity == 0.0);
        CHECK_FALSE(r.second_wave_found);
        // One wave: its peak is the overall one.
        CHECK(r.first_wave_peak_block_force == r.peak_block_force);
        CHECK(r.first_wave_time_to_peak == r.time_to_peak_block);
        // The guards (guards.txt): the run stayed within them, their measures kept.
        CHECK(run.guards_measured);
        CHECK(run.min_contact_distance == 0.028);
        CHECK(run.min_grain_distance == 0.038);
        CHECK(run.start_energy == 4e5);
        CHECK(run.max_energy == 4e5);
        CHECK(run.lateral_measured);
        CHECK(run.max_lateral_offset == doctest::Approx(0.04).epsilon(1e-12));
        // The settle report without kinetic_energy_J (an older folder): not measured, and
        // e = 0.606 within 0.05 of the target 0.65: no warning.
        CHECK(run.settle.kinetic_energy < 0.0);
        CHECK(lammps::settle_energy_ratio(run.settle, d) < 0.0);
        CHECK(lammps::settle_warnings(run.settle, d).empty());
    }

    TEST_CASE("scene3d: the settled cushion's rest and density warnings") {
        const Scene3dDefinition d = parser_definition(); // T = 0.9 m, target e = 0.65
        lammps::SettleReport s;
        s.sand_mass = 1000.0;
        s.window_void_ratio = 0.62;
        // m g T/2 = 1000 × 9.80665 × 0.45 = 4413 J: at rest below 1e-5 of it, 0.0441 J.
        s.kinetic_energy = 0.04;
        CHECK(lammps::settle_energy_ratio(s, d) == doctest::Approx(0.04 / 4412.9925));
        CHECK(lammps::settle_warnings(s, d).empty());
        s.kinetic_energy = 0.05;
        REQUIRE(lammps::settle_warnings(s, d).size() == 1);
        CHECK(lammps::settle_warnings(s, d)[0].find("not at rest") != std::string::npos);
        s.kinetic_energy = 0.0;
        s.window_void_ratio = 0.53; // the pour's usual e: 0.12 from the target
        REQUIRE(lammps::settle_warnings(s, d).size() == 1);
        CHECK(lammps::settle_warnings(s, d)[0].find("e = 0.530 (interior window) is -0.120 from "
                                                    "the target 0.65") != std::string::npos);
    }

    TEST_CASE("scene3d: read_run finds the second wave and the rebound") {
        const Scene3dDefinition d = parser_definition();
        lammps::Scene3dRun run = lammps::parse_run_output(load_outputs(data_dir), d);
        // Eight samples every 0.5 ms (contact at 0.6 ms, from forces_step.txt): F_f 0, 100,
        // 100, 20, 20, 60, 60, 0 kN, so 1 ms averages 50, 66.7, 73.3, 46.7, 33.3, 46.7, 40,
        // 30 kN: the peak at 1.5 ms, the trough at 2.5 ms, a rise above 33.3 + 7.33 at 3 ms,
        // the second peak 46.7 kN there (40 kN is not 7.33 below it, 30 kN is).
        const double ff[] = {0, 100, 100, 20, 20, 60, 60, 0};
        const double z[] = {0.94, 0.93, 0.92, 0.915, 0.91, 0.912, 0.915, 0.92};
        const double v[] = {19, 15, 10, 5, 0.5, -2, -3, -1};
        const lammps::Scene3dSample first = run.samples.front();
        run.samples.clear();
        for (int k = 0; k < 8; ++k) {
            lammps::Scene3dSample s = first;
            s.time = 5e-4 * (k + 1);
            s.block_force = 1e3 * ff[k];
            s.block_bottom = z[k];
            s.block_velocity = v[k];
            run.samples.push_back(s);
        }
        const lammps::Scene3dReadout r = lammps::read_run(run, d);
        CHECK(r.peak_block_force == doctest::Approx(220e3 / 3.0));
        CHECK(r.second_wave_found);
        CHECK(r.second_wave_time == doctest::Approx(3e-3 - 6e-4));
        CHECK(r.second_wave_peak_force == doctest::Approx(140e3 / 3.0));
        // The deepest sample is the fifth (0.91 m): the largest upward speed after it, 3 m/s.
        CHECK(r.rebound_velocity == doctest::Approx(3.0));
        CHECK(r.first_wave_peak_block_force == doctest::Approx(220e3 / 3.0));
        // A later, larger wave (the strike on the base): F_f 0, 60, 60, 10, 10, 100, 100,
        // 0 kN, averages 30, 40, 43.3, 26.7, 40, 70, 66.7, 50 kN. The overall peak is 70 kN
        // at 3 ms; 26.7 is 16.7 below the running peak 43.3 and 40 rises 13.3 (> 7) above
        // it, so the first wave's peak is 43.3 kN at 1.5 ms.
        const double late[] = {0, 60, 60, 10, 10, 100, 100, 0};
        for (int k = 0; k < 8; ++k)
            run.samples[static_cast<std::size_t>(k)].block_force = 1e3 * late[k];
        const lammps::Scene3dReadout l = lammps::read_run(run, d);
        CHECK(l.peak_block_force == doctest::Approx(70e3));
        CHECK(l.time_to_peak_block == doctest::Approx(3e-3 - 6e-4));
        CHECK(l.first_wave_peak_block_force == doctest::Approx(130e3 / 3.0));
        CHECK(l.first_wave_time_to_peak == doctest::Approx(1.5e-3 - 6e-4));
    }

    TEST_CASE("scene3d: incomplete or broken output is an error naming file and line") {
        const Scene3dDefinition d = parser_definition();
        const lammps::RunOutputTexts good = load_outputs(data_dir);
        const auto expect_error = [&](lammps::RunOutputTexts t, const std::string& where) {
            try {
                (void)lammps::parse_run_output(t, d);
                FAIL("no error, expected ", where);
            } catch (const ComputationError& e) {
                CAPTURE(e.what());
                CHECK(std::string(e.what()).rfind(where, 0) == 0);
            }
        };
        auto t = good;
        t.samples.text.replace(t.samples.text.find(" 16\n"), 3, " nan");
        expect_error(t, "samples.txt:5: v_down_m_s is nan");
        t = good;
        t.complete.text.clear();
        expect_error(t, "complete.txt:1: expected 'rockshed-lammps3d-complete 40'");
        t = good;
        t.samples.text.resize(t.samples.text.rfind("40 "));
        expect_error(t, "samples.txt:5: 3 samples, the run has 4");
        t = good;
        t.rings.text.resize(t.rings.text.rfind("3 600"));
        expect_error(t, "rings.txt:16: the block of step 40 ends before its 3 rows");
        t = good;
        t.steps.text.replace(t.steps.text.find("\n7 "), 3, "\n7 x");
        expect_error(t, "forces_step.txt:10: time_s 'x0.00035' is not a number");
        t = good;
        t.settle.text.replace(t.settle.text.find("end"), 3, "");
        expect_error(t, "settle_report.txt:9: no 'end' line");
        // The physics guards: an overlap past 75 % of the smallest diameter (1/24 m: centres
        // closer than 0.0104 m), the energy past twice its start, the block through the base
        // (its lowest point below -d_b/2 - 2 d_max = -0.1875 m).
        t = good;
        t.guards.text.replace(t.guards.text.find(" 0.03 "), 6, " 0.01 ");
        expect_error(t, "guards.txt:5: step 30: two spheres in contact have their centres 0.01 m "
                        "apart, below (1 - 0.75) x the smallest diameter 0.04167 m");
        t = good;
        t.guards.text.replace(t.guards.text.find(" 0.039 "), 7, " 0.0104 ");
        expect_error(t, "guards.txt:5: step 30: two grains in contact have their centres 0.0104 m "
                        "apart, below (1 - 0.75) x the smallest diameter 0.04167 m");
        t = good;
        t.guards.text.replace(t.guards.text.find(" 397000"), 7, " 800001");
        expect_error(t, "guards.txt:5: step 30: the energy of the moving bodies grew from 400000 "
                        "to 800001 J, past 2 x its start");
        t = good;
        t.samples.text.replace(t.samples.text.find(" 0.92 16"), 8, " -0.19 16");
        expect_error(t,
                     "samples.txt:5: the block's lowest point is at z = -0.19 m, below the base");
        // Within the limits, just: centres 0.0105 m apart, the energy at twice its start.
        t = good;
        t.guards.text.replace(t.guards.text.find(" 0.03 "), 6, " 0.0105 ");
        t.guards.text.replace(t.guards.text.find(" 397000"), 7, " 800000");
        CHECK_NOTHROW((void)lammps::parse_run_output(t, d));
        // The block's axis sideways: (W − D)/2 = 1 m from the centre 1.5 m in x or y (the
        // rim at the box's side) is the limit; 1.0 m off in y passes, 1.01 m does not.
        CHECK(lammps::lateral_escape_limit(d, {}) == doctest::Approx(1.0).epsilon(1e-12));
        const auto guards_with = [&](const std::string& from, const std::string& to) {
            lammps::RunOutputTexts e = good;
            e.guards.text.replace(e.guards.text.find(from), from.size(), to);
            return e;
        };
        CHECK(lammps::parse_run_output(guards_with(" 1.47\n", " 0.5\n"), d).max_lateral_offset ==
              doctest::Approx(1.0));
        expect_error(guards_with(" 1.47\n", " 0.49\n"),
                     "guards.txt:5: step 30: the block's axis is 0.02 m from the box's centre in x "
                     "and -1.01 m in y, past the lateral limit 1 m");
        expect_error(guards_with(" 1.52 ", " 2.52 "),
                     "guards.txt:5: step 30: the block's axis is 1.02 m from the box's centre in x "
                     "and -0.03 m in y, past the lateral limit 1 m");
        // Unwrapped across a periodic side: x = 3.2 m is 1.7 m off, not 0.2 m off its image.
        expect_error(guards_with(" 1.53 ", " 3.2 "),
                     "guards.txt:6: step 40: the block's axis is 1.7 m from the box's centre");
        // A guards.txt of five columns (an older rockshed): the other guards, not the lateral.
        t = good;
        {
            std::istringstream in(good.guards.text);
            std::string five;
            for (std::string line; std::getline(in, line);) {
                std::istringstream w(line);
                std::vector<std::string> f;
                for (std::string x; w >> x;)
                    f.push_back(x);
                if (f.front() != "#")
                    f.resize(5);
                for (std::size_t i = 0; i < f.size(); ++i)
                    five += (i ? " " : "") + f[i];
                five += "\n";
            }
            t.guards.text = five;
        }
        const lammps::Scene3dRun older = lammps::parse_run_output(t, d);
        CHECK(older.guards_measured);
        CHECK_FALSE(older.lateral_measured);
        CHECK(older.min_contact_distance == 0.028);
        // A folder without guards.txt (an older rockshed): not applied, said so.
        t = good;
        t.guards = {};
        CHECK_FALSE(lammps::parse_run_output(t, d).guards_measured);
    }

    TEST_CASE("scene3d: a tiny cushion poured, settled and hit by LAMMPS") {
        if (!lmp_available()) {
            MESSAGE("skipped: `lmp` (LAMMPS with GRANULAR and RIGID) is not on PATH");
            return;
        }
        Scene3dDefinition d;
        d.cushion_width = 1.2;
        d.thickness = 0.4;
        d.d_min = 0.05;
        d.d_max = 0.1;
        d.deposition_time = 0.8;
        d.settle_time = 1.0;
        d.impact_duration = 0.03;
        d.block.profile = core::BlockProfile::flat(0.5);
        d.block.mass = 250.0;
        d.block.velocity = 20.0;
        d.rings = 5;
        // A folder of this process's own: two build trees testing at once shared the fixed
        // name before, and one run read the other's half-written outputs.
        const std::filesystem::path dir = rockshed::test::unique_temp_dir("lammps3d");
        for (const auto& f : lammps::run_folder(d))
            std::ofstream(dir / f.name) << f.text;
        const std::string cd = "cd '" + dir.string() + "' && ";
        REQUIRE(std::system((cd + "lmp -in pour.in -log pour.log > pour.out 2>&1").c_str()) == 0);
        REQUIRE(std::system((cd + "lmp -in impact.in -log impact.log > impact.out 2>&1").c_str()) ==
                0);
        const lammps::Scene3dRun run = lammps::parse_run_output(load_outputs(dir), d);
        const lammps::Scene3dReadout r = lammps::read_run(run, d);
        // Settled: the base carries the cushion's weight (periodic sides, no wall friction)
        // within 2 % (measured: 0.1 %), and no grain moves faster than 0.2 m/s.
        const double weight = run.settle.sand_mass * rockshed::units::standard_gravity;
        CHECK(run.settle.base_force == doctest::Approx(weight).epsilon(0.02));
        CHECK(run.settle.max_speed < 0.2);
        // The aimed pour (the default) reached the target e = 0.65 within the tolerance, and
        // the cushion is at rest: no warning (measured: e = 0.619, seed 1).
        CHECK(std::abs(run.settle.window_void_ratio - d.target_void_ratio) <=
              lammps::void_ratio_tolerance_3d);
        CHECK(lammps::settle_warnings(run.settle, d).empty());
        // The restart carried the contacts and the periodic images: the base force of every
        // step before the contact is the settled one within 0.5 % (measured: 0.1 %; without
        // the pair cutoff after read_restart it fell by 9 % before the block arrived).
        for (const lammps::StepForce& st : run.steps)
            if (st.time < r.contact_time)
                CHECK(st.base_force == doctest::Approx(run.settle.base_force).epsilon(0.005));
        // The rings hold every base sphere (24 × 24) and add up to the base force.
        std::size_t spheres = 0;
        for (std::size_t n : run.ring_spheres)
            spheres += n;
        CHECK(spheres == 24 * 24);
        for (const auto& s : run.samples) {
            double sum = 0.0;
            for (double f : s.ring_force)
                sum += f;
            CHECK(sum == doctest::Approx(s.base_force).epsilon(1e-6).scale(1.0));
        }
        // The block hits and slows down: a force far above its weight, a lower speed at the end.
        CHECK(r.peak_block_force > 10.0 * 250.0 * rockshed::units::standard_gravity);
        CHECK(r.final_velocity < 0.5 * 20.0);
        CHECK(r.max_penetration > 0.0);
        CHECK(r.peak_base_force > r.static_base_force);
        // The guards were measured by the run (guards.txt) and it stayed within them; the
        // settle report has the grains' kinetic energy.
        CHECK(run.guards_measured);
        CHECK(run.min_contact_distance > 0.25 * lammps::smallest_sphere_diameter(d));
        CHECK(run.min_grain_distance > 0.25 * d.d_min);
        CHECK(run.max_energy <= 2.0 * run.start_energy);
        // The block hit the middle and stayed there: its axis tracked, within d_max of the
        // centre (the limit is (W − D)/2 = 0.35 m).
        CHECK(run.lateral_measured);
        CHECK(run.max_lateral_offset < d.d_max);
        CHECK(run.settle.kinetic_energy >= 0.0);
        MESSAGE("tiny cushion: e = ", run.settle.window_void_ratio,
                ", kinetic / (m g T/2) = ", lammps::settle_energy_ratio(run.settle, d),
                ", smallest contact distance ", run.min_contact_distance, " m, of two grains ",
                run.min_grain_distance, " m (d_min ", d.d_min, " m), energy growth ",
                run.max_energy / run.start_energy, ", block axis off the centre by at most ",
                run.max_lateral_offset, " m");
    }

} // TEST_SUITE
