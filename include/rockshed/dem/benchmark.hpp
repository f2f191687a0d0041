#pragma once
// The paper's scene as a benchmark (docs/dem.md "Performance"): generate the packing
// (timed), then run `steps` steps of the settled cushion under its own weight with the
// production settings, and report disc-steps per second, contacts per step and the
// time per stage. Used by bench/bench_dem.cpp and `rockshed dem bench`.
#include "rockshed/dem/packing.hpp"
#include "rockshed/dem/world.hpp"

namespace rockshed::dem {

struct BenchmarkSettings {
    PackingParams packing;  ///< the scene (seed paper: 5.0 m × 0.9 m, loose, Table 1)
    WorldSettings world;    ///< production Δt = 2e-5 s and material (Table 1)
    long long steps = 5000; ///< 100 ms at Δt = 2e-5 s
};

struct BenchmarkResult {
    double pack_runtime_s = 0.0; ///< packing generation, wall clock [s]
    double runtime_s = 0.0;      ///< the `steps` steps, wall clock [s]
    long long steps = 0;
    std::size_t discs = 0; ///< all discs, boundary included
    std::size_t clumps = 0;
    double disc_steps_per_s = 0.0;   ///< discs × steps / runtime [1/s]
    double contacts_per_step = 0.0;  ///< mean contacts in touch per step
    std::size_t neighbour_pairs = 0; ///< pairs in the Verlet list at the end
    StepProfile profile;             ///< time per stage of the run
    PackingReport packing;           ///< what was packed
    double max_overlap_ratio = 0.0;  ///< during the run [-]
};

BenchmarkResult run_cushion_benchmark(const BenchmarkSettings& settings,
                                      const ProgressCallback& progress = {});

} // namespace rockshed::dem
