// DEM impact run against the analytical model (docs/validation.md "Runtime"): the seed paper's
// type-2 free-fall scene (Sect. 5.2: cap D = 1 m, 2000 kg/m, 28 m/s onto the 5.0 m x
// 0.9 m cushion, packing from the cache), 100 ms simulated, one thread; medians of
// repeated runs, with the machine, compiler and flags named, as Markdown.
//
//   bench_dem_impact [REPEATS=5] [CACHE_DIR]   (from the repository root)
#include "bench_common.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/dem_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#ifndef ROCKSHED_BENCH_FLAGS
#define ROCKSHED_BENCH_FLAGS "unknown"
#endif

using namespace rockshed;

namespace {

using rockshed::bench::cpu_model;
using rockshed::core::median;

} // namespace

int main(int argc, char** argv) {
    const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
    const std::string cache = argc > 2 ? argv[2] : input::default_dem_cache_dir();
    input::DemRunCase c =
        *input::read_case_file("examples/dem_paper_5_2_type2.toml", {.dem_run = true}).dem_run;
    c.scene.duration = 0.1; // 100 ms, the paper's analytical run length (Sect. 5.1)
    const auto tp = std::chrono::steady_clock::now();
    const files::CachedPacking pk = input::dem_run_packing(c, cache, false);
    const double pack_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - tp).count();

    std::vector<double> dem_s, model_s;
    dem::DemRunResult last;
    for (int k = 0; k < repeats; ++k) {
        last = dem::run_scene(c.scene, c.envelope, pk.packing, c.dem.world);
        dem_s.push_back(last.summary.runtime_s);
        fmt::print(stderr, "bench_dem_impact: DEM run {}: {:.3f} s\n", k + 1,
                   last.summary.runtime_s);
    }
    core::ImpactModel m = c.model.impact_model;
    m.block.profile = c.envelope;
    for (const auto& [name, solver] :
         {std::pair{"adaptive DP5(4)", c.model.solver},
          std::pair{"paper scheme (dt = 0.05 ms, 2000 steps)",
                    core::SolverSettings{core::Integrator::Paper, 5e-5, 0.1}}}) {
        std::vector<double> t;
        for (int k = 0; k < 200; ++k) {
            const auto t0 = std::chrono::steady_clock::now();
            const core::ImpactResult r = core::simulate_impact(m, solver);
            t.push_back(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            if (r.waveform.empty())
                return 1;
        }
        model_s.push_back(median(t));
        (void)name;
    }
    const double steps = static_cast<double>(last.summary.steps);
    const double discs =
        static_cast<double>(last.scene.sand_discs + last.scene.boundary_discs +
                            last.scene.block.surface_discs + last.scene.block.interior_discs);
    std::string out;
    out += "# DEM impact run against the analytical model (bench/bench_dem_impact.cpp)\n\n";
    out += fmt::format("- machine: {}, one thread (the machine was shared with other jobs)\n",
                       cpu_model());
#if defined(__clang__)
    const char* compiler = "Clang ";
#elif defined(__GNUC__)
    const char* compiler = "GCC ";
#else
    const char* compiler = "";
#endif
    out += fmt::format("- compiler: {}{}; flags: `{}`; load average at the end: {}\n", compiler,
                       __VERSION__, ROCKSHED_BENCH_FLAGS, [] {
                           std::ifstream f("/proc/loadavg");
                           std::string a, b, c2;
                           f >> a >> b >> c2;
                           return a + " " + b + " " + c2;
                       }());
    out += fmt::format(
        "- scene: seed paper Sect. 5.2 type 2 (cap D = 1 m, 2000 kg/m, {:.2f} m/s) on the 5.0 m x "
        "0.9 m "
        "cushion ({} clumps, {} discs with boundary and block), packing {} ({:.2f} s)\n",
        c.scene.velocity, last.scene.clumps, static_cast<long long>(discs),
        pk.from_cache ? "from the cache" : "generated", pack_s);
    out += fmt::format("- medians of {} DEM runs and of 200 model runs\n\n", repeats);
    out += "| run | simulated | median wall clock | per simulated 100 ms | steps/s | disc-steps/s "
           "|\n|---|---|---|---|---|---|\n";
    const double dm = median(dem_s);
    out += fmt::format(
        "| DEM free fall (Δt = 2e-5 s) | {:.0f} ms | {:.3f} s | {:.3f} s | {:.0f} | {:.3g} |\n",
        last.summary.duration * 1e3, dm, dm * 0.1 / last.summary.duration, steps / dm,
        steps * discs / dm);
    out += fmt::format(
        "| model, adaptive DP5(4) (first wave) | first wave | {:.3f} ms | – | – | – |\n",
        model_s[0] * 1e3);
    out += fmt::format(
        "| model, paper scheme (2000 steps) | 100 ms | {:.3f} ms | {:.3f} ms | – | – |\n",
        model_s[1] * 1e3, model_s[1] * 1e3);
    out += "\nTime per stage of the last DEM run (World::step's profile; the rest is the probes: "
           "forces every step,\n"
           "stresses and samples every 0.5 ms):\n\n| stage | s | share |\n|---|---|---|\n";
    const dem::StepProfile& pr = last.summary.profile;
    for (dem::StepStage st : dem::StepProfile::stages)
        out += fmt::format("| {} | {:.3f} | {:.0f} % |\n", dem::StepProfile::name(st), pr[st],
                           100.0 * pr[st] / last.summary.runtime_s);
    out += fmt::format("| probes and bookkeeping | {:.3f} | {:.0f} % |\n",
                       last.summary.runtime_s - pr.total(),
                       100.0 * (last.summary.runtime_s - pr.total()) / last.summary.runtime_s);
    out += fmt::format("\nDEM / model (paper scheme) runtime ratio: {:.0f}x. Target: the "
                       "DEM's 100 ms under 2 s: {}.\n",
                       dm / model_s[1], dm * 0.1 / last.summary.duration < 2.0 ? "met" : "NOT met");
    fmt::print("{}", out);
    return 0;
}
