// bench_dem: the seed paper's DEM scene (Table 1, W = 5.0 m x T = 0.9 m, loose), timed.
// Packing generation, then 5000 steps (100 ms) of the settled cushion under its own
// weight; each scenario is repeated and the median reported, as a Markdown table with
// the machine named (for bench/results/dem.md), or JSON.
//
//   bench_dem [--repeats N] [--steps N] [--format markdown|json]
#include "bench_common.hpp"
#include "rockshed/dem/benchmark.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

using namespace rockshed::dem;

namespace {

using rockshed::bench::cpu_model;
using rockshed::core::median;

// The hard case (docs/dem.md "Geometry and the hard case"): a kinematic flat block of discs (1 m
// wide, three rows of r = 0.025 m discs) driven at 28 m/s into the settled cushion to 0.2 m below
// its surface. Reports the time and the largest overlap / radius.
struct DriveResult {
    double runtime_s = 0.0, max_overlap_ratio = 0.0;
    long long steps = 0, rebuilds = 0, warnings = 0;
};

DriveResult drive_block(const Packing& pk, const WorldSettings& settings) {
    World w = make_world(pk, settings);
    const double x0 = 0.5 * pk.params.width - 0.5, r = 0.025;
    double top = 0.0;
    for (std::uint32_t d = 0; d < w.disc_count(); ++d)
        if (w.body_motion(w.disc_body(d)) == Motion::Free && w.disc_x(d) > x0 &&
            w.disc_x(d) < x0 + 1.0)
            top = std::max(top, w.disc_y(d) + w.disc_radius(d));
    BodyDef block;
    block.motion = Motion::Kinematic;
    block.vy = -28.0;
    for (int row = 0; row < 3; ++row)
        for (int k = 0; k < 20; ++k)
            block.discs.push_back({x0 + r + 2 * r * k, top + r + 1e-3 + 2 * r * row, r});
    w.add_body(block);
    w.step();
    w.reset_profile();
    const auto t0 = std::chrono::steady_clock::now();
    while (w.time() < (0.2 + 1e-3) / 28.0)
        w.step();
    DriveResult out;
    out.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.max_overlap_ratio = w.stats().max_overlap_ratio;
    out.steps = w.profile().steps;
    out.rebuilds = w.profile().neighbour_rebuilds;
    out.warnings = w.stats().overlap_warnings;
    return out;
}

} // namespace

int main(int argc, char** argv) {
    int repeats = 3;
    long long steps = 5000;
    std::string format = "markdown";
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a == "--repeats" && k + 1 < argc)
            repeats = std::max(1, std::atoi(argv[++k]));
        else if (a == "--steps" && k + 1 < argc)
            steps = std::max(1LL, std::atoll(argv[++k]));
        else if (a == "--format" && k + 1 < argc)
            format = argv[++k];
        else {
            fmt::print(stderr,
                       "usage: bench_dem [--repeats N] [--steps N] [--format markdown|json]\n");
            return 2;
        }
    }
    BenchmarkSettings s; // Table 1 and the paper's scene
    s.steps = steps;
    std::vector<BenchmarkResult> runs;
    std::vector<DriveResult> drives;
    const Packing settled = generate_packing(s.packing); // for the block drive
    for (int k = 0; k < repeats; ++k) {
        drives.push_back(drive_block(settled, s.world));
        runs.push_back(run_cushion_benchmark(s));
        const BenchmarkResult& r = runs.back();
        fmt::print(stderr, "run {}: pack {:.2f} s, {} steps {:.3f} s, {:.3g} disc-steps/s\n", k + 1,
                   r.pack_runtime_s, r.steps, r.runtime_s, r.disc_steps_per_s);
    }
    const auto med = [&](auto f) {
        std::vector<double> v;
        for (const BenchmarkResult& r : runs)
            v.push_back(f(r));
        return median(v);
    };
    const BenchmarkResult& r0 = runs.front(); // same scene every run (deterministic)
    const double pack = med([](const BenchmarkResult& r) { return r.pack_runtime_s; });
    const double run = med([](const BenchmarkResult& r) { return r.runtime_s; });
    const double rate = med([](const BenchmarkResult& r) { return r.disc_steps_per_s; });
    std::vector<double> stage;
    for (StepStage st : StepProfile::stages)
        stage.push_back(med([st](const BenchmarkResult& r) { return r.profile[st]; }));
    if (format == "json") {
        fmt::print("{{\"runtime_s\": {}, \"steps\": {}, \"discs\": {}, \"disc_steps_per_s\": {}, "
                   "\"pack_runtime_s\": {}, \"contacts_per_step\": {}, \"repeats\": {}}}\n",
                   run, r0.steps, r0.discs, rate, pack, r0.contacts_per_step, repeats);
        return 0;
    }
    fmt::print("## DEM benchmark: seed paper scene (W = {:g} m x T = {:g} m, loose, Table 1)\n\n",
               s.packing.width, s.packing.thickness);
    fmt::print("Machine: {}, {} hardware threads (run on one core, single-threaded); compiler: "
               "{} {}; median of {} runs.\n\n",
               cpu_model(), std::thread::hardware_concurrency(),
#if defined(__clang__)
               "clang",
#else
               "gcc",
#endif
               __VERSION__, repeats);
    fmt::print("| scenario | median | target |\n|---|---|---|\n");
    fmt::print(
        "| packing generation ({} clumps, {} discs, e interior {:.4f}) | {:.2f} s | < 10 s |\n",
        r0.clumps, r0.discs, r0.packing.interior.void_ratio, pack);
    fmt::print("| {} steps of {:g} s of the settled cushion | {:.3f} s | < 1.5 s |\n", r0.steps,
               s.world.time_step, run);
    fmt::print("| disc-steps per second | {:.4g} | |\n", rate);
    fmt::print("| contacts per step | {:.1f} | |\n", r0.contacts_per_step);
    fmt::print("| neighbour rebuilds in the run | {} | |\n", r0.profile.neighbour_rebuilds);
    std::vector<double> drive_times;
    for (const DriveResult& d : drives)
        drive_times.push_back(d.runtime_s);
    const DriveResult& d0 = drives.front();
    fmt::print(
        "| hard case: flat block 1 m at 28 m/s, 0.2 m into the cushion ({} steps, {} rebuilds) "
        "| {:.3f} s | |\n",
        d0.steps, d0.rebuilds, median(drive_times));
    fmt::print(
        "| hard case: largest overlap / smaller radius ({} contact-steps above 0.5) | {:.2f} | "
        "1.2-1.9 in an established code |\n\n",
        d0.warnings, d0.max_overlap_ratio);
    fmt::print("| stage | median time | share |\n|---|---|---|\n");
    double total = 0;
    for (double x : stage)
        total += x;
    for (std::size_t k = 0; k < stage.size(); ++k)
        fmt::print("| {} | {:.3f} s | {:.1f} % |\n", StepProfile::name(StepProfile::stages[k]),
                   stage[k], 100.0 * stage[k] / total);
    return 0;
}
