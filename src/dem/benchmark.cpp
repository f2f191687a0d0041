#include "rockshed/dem/benchmark.hpp"

#include <chrono>

namespace rockshed::dem {

BenchmarkResult run_cushion_benchmark(const BenchmarkSettings& s,
                                      const ProgressCallback& progress) {
    BenchmarkResult r;
    const Packing pk = generate_packing(s.packing, progress);
    r.pack_runtime_s = pk.report.runtime_s;
    r.packing = pk.report;
    World w = make_world(pk, s.world);
    w.step(); // first step outside the timing: stability check and first neighbour build
    w.reset_profile();
    w.reset_stats();
    const auto t0 = std::chrono::steady_clock::now();
    w.run(s.steps);
    r.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.steps = s.steps;
    r.discs = w.disc_count();
    r.clumps = pk.report.clumps;
    r.disc_steps_per_s = static_cast<double>(r.discs) * static_cast<double>(r.steps) / r.runtime_s;
    r.profile = w.profile();
    r.contacts_per_step =
        static_cast<double>(r.profile.contact_evaluations) / static_cast<double>(r.steps);
    r.max_overlap_ratio = w.stats().max_overlap_ratio;
    r.neighbour_pairs = w.neighbour_pair_count();
    return r;
}

} // namespace rockshed::dem
