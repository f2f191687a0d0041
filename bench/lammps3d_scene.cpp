// The 3D LAMMPS scenes of docs/lammps-3d.md: writes a scene's run folder, or reads a run
// folder LAMMPS has run and prints one Markdown row of its read-outs.
//
//   lammps3d_scene export DIR [--shape flat|cap] [--ratio D/d_max] [--width W/D]
//                  [--thickness T] [--mass M] [--velocity v0] [--duration s] [--rings n]
//                  [--deposition s] [--settle s] [--seed n] [--wave-speed c] [--walls] [--aimed]
//                  [--estimate]
//   lammps3d_scene read DIR [same options]   (the definition the folder was made with)
//
// D = 1 m; d_min = d_max / 2. --estimate prints the sphere counts and writes nothing.
// The run folder is written through files::OutputSet (all files or none).
#include "bench_common.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/files/output_file.hpp"
#include "rockshed/lammps/scene3d.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace rockshed;

namespace {

struct Options {
    std::string shape = "flat";
    double ratio = 12.0, width = 3.0, thickness = 0.9, mass = 2000.0, velocity = 20.0;
    double duration = 0.08, deposition = 1.5, settle = 0.5;
    double wave_speed = 0.0; ///< the chain estimate behind k_n [m/s]; 0 = the definition's default
    int rings = 10;
    unsigned seed = 1;
    bool estimate = false;
    bool walls = false; ///< fixed-sphere side walls instead of periodic sides
    bool aimed = false; ///< the pour aimed at the target e (default: the recorded tables' pour)
};

lammps::Scene3dDefinition definition(const Options& o) {
    lammps::Scene3dDefinition d;
    const double D = 1.0;
    d.block.profile = o.shape == "cap"
                          ? core::BlockProfile::capped_cylinder(D, 0.8, 0.175) // Fig. 3 type 2
                          : core::BlockProfile::flat(D);
    d.block.mass = o.mass;
    d.block.velocity = o.velocity;
    d.d_max = D / o.ratio;
    d.d_min = 0.5 * d.d_max;
    d.cushion_width = o.width * D;
    d.thickness = o.thickness;
    d.impact_duration = o.duration;
    d.deposition_time = o.deposition;
    d.settle_time = o.settle;
    d.rings = o.rings;
    if (o.wave_speed > 0.0)
        d.wave_speed = o.wave_speed;
    if (o.walls)
        d.sides = lammps::SideBoundary::FixedSpheres;
    // The pour of bench/results/lammps3d.md's tables (e = 0.52–0.58) unless --aimed.
    d.deposition = o.aimed ? lammps::Deposition::Aimed : lammps::Deposition::Free;
    d.seed = o.seed;
    return d;
}

std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p);
    if (!in)
        throw std::runtime_error(p.string() + ": cannot read");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// "Total wall time: h:mm:ss" and the largest "Per MPI rank memory allocation" of a log.
std::pair<double, double> log_figures(const std::filesystem::path& p) {
    std::istringstream in(read_text(p));
    double wall = 0.0, memory = 0.0;
    for (std::string line; std::getline(in, line);) {
        int h = 0, m = 0, s = 0;
        if (std::sscanf(line.c_str(), "Total wall time: %d:%d:%d", &h, &m, &s) == 3)
            wall = 3600.0 * h + 60.0 * m + s;
        double lo = 0, avg = 0, hi = 0;
        if (std::sscanf(line.c_str(),
                        "Per MPI rank memory allocation (min/avg/max) = %lf | %lf | %lf", &lo, &avg,
                        &hi) == 3)
            memory = std::max(memory, hi);
    }
    return {wall, memory};
}

int read_folder(const std::filesystem::path& dir, const lammps::Scene3dDefinition& d,
                const Options& o) {
    const auto f = [&](const char* n) {
        return lammps::OutputText{(dir / n).string(), read_text(dir / n)};
    };
    const lammps::Scene3dRun run =
        lammps::parse_run_output({f("samples.txt"), f("rings.txt"), f("forces_step.txt"),
                                  f("complete.txt"), f("settle_report.txt")},
                                 d);
    const lammps::Scene3dReadout r = lammps::read_run(run, d);
    const auto [pour_s, pour_mb] = log_figures(dir / "pour.log");
    const auto [impact_s, impact_mb] = log_figures(dir / "impact.log");
    const double kN = units::N_per_kN;
    // | shape | D/d_max | W/D | seed | spheres | e | F_f kN | t_Ff ms | F_t kN | F_t,stat kN |
    // F_t,dyn kN | t_p ms | T/t_p
    //   | S_max m | v_end | r50 m | r90 m | pour s | impact s | MB |
    fmt::print("| {}{} | {} | {} | {} | {} | {:.3f} | {:.0f} | {:.1f} | {:.0f} | {:.0f} | {:.0f} | "
               "{:.2f} | {:.0f} | {:.3f} | "
               "{:.2f} | {:.2f} | {:.2f} | {:.0f} | {:.0f} | {:.0f} |\n",
               o.shape, o.walls ? ", walls" : "", o.ratio, o.width, o.seed, run.settle.sand_spheres,
               run.settle.window_void_ratio, r.peak_block_force / kN,
               units::to_ms(r.time_to_peak_block), r.peak_base_force / kN, r.static_base_force / kN,
               (r.peak_base_force - r.static_base_force) / kN, units::to_ms(r.arrival_time),
               r.arrival_wave_speed, r.max_penetration, r.final_velocity, r.load_spread_radius_50,
               r.load_spread_radius_90, pour_s, impact_s, std::max(pour_mb, impact_mb));
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"The 3D LAMMPS scenes of docs/lammps-3d.md"};
    Options o;
    std::string mode, dir;
    app.add_option("mode", mode, "export or read")
        ->required()
        ->check(CLI::IsMember({"export", "read"}));
    app.add_option("dir", dir, "the run folder")->required();
    app.add_option("--shape", o.shape)->check(CLI::IsMember({"flat", "cap"}));
    app.add_option("--ratio", o.ratio, "D / d_max");
    app.add_option("--width", o.width, "W / D");
    app.add_option("--thickness", o.thickness, "T [m]");
    app.add_option("--mass", o.mass, "M [kg]");
    app.add_option("--velocity", o.velocity, "v0 [m/s]");
    app.add_option("--duration", o.duration, "impact run [s]");
    app.add_option("--deposition", o.deposition, "pour [s]");
    app.add_option("--settle", o.settle, "settling [s]");
    app.add_option("--rings", o.rings);
    app.add_option("--wave-speed", o.wave_speed, "c of k_n = pi rho d50 c^2 / 6 [m/s]");
    app.add_option("--seed", o.seed);
    app.add_flag("--estimate", o.estimate, "print the counts, write nothing");
    app.add_flag("--walls", o.walls, "fixed-sphere side walls (default: periodic)");
    app.add_flag("--aimed", o.aimed,
                 "pour aimed at the target void ratio (default: the recorded tables' pour)");
    CLI11_PARSE(app, argc, argv);
    try {
        const lammps::Scene3dDefinition d = definition(o);
        if (mode == "read")
            return read_folder(dir, d, o);
        const lammps::Scene3dDerived dv = lammps::derive(d);
        const std::size_t block = lammps::build_block_spheres(d.block).spheres.size();
        fmt::print(
            stderr,
            "{}: {} grains poured, {} base, {} wall, {} block spheres; k_n {:.4g} N/m, dt {:.4g} s "
            "(crit {:.4g}), steps {} + {} + {}\n",
            dir, dv.grains_poured, dv.base_spheres, dv.wall_spheres, block, dv.normal_stiffness,
            dv.time_step, dv.critical_time_step, dv.deposition_steps, dv.settle_steps,
            dv.impact_steps);
        if (o.estimate)
            return 0;
        files::OutputSet out;
        out.add_folder(dir);
        for (const auto& f : lammps::run_folder(d))
            out.add((std::filesystem::path(dir) / f.name).string(), f.text);
        out.commit();
        return 0;
    } catch (const std::exception& e) {
        fmt::print(stderr, "lammps3d_scene: {}\n", e.what());
        return 1;
    }
}
