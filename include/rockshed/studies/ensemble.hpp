#pragma once
// Many DEM scenes at once: the runs of a study (several packing seeds of one scene, a
// thickness study, a cross-validation) in parallel, and the statistics over seeds.
//
// Determinism: every run is independent and deterministic (dem::run_scene on a copy of
// its packing), each writes only its own slot, and the packings are fetched before the
// runs start, one per distinct packing. The results are therefore bit-identical for any
// number of threads (core::parallel_for).
#include "rockshed/dem/scene.hpp"
#include "rockshed/studies/scene_case.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rockshed::studies {

/// The packing seeds of an ensemble: first, first + 1, …, count of them.
std::vector<std::uint64_t> packing_seeds(std::uint64_t first, std::size_t count);

/// The scene on another packing realisation: the same cushion with the packing's seed
/// replaced (the grain sizes, orientations and positions are drawn anew).
SceneCase with_packing_seed(SceneCase c, std::uint64_t seed);

/// Progress of an ensemble: `index` of the scene (in input order) and what happens
/// ("packing", "run", "done"). Called from the worker threads, one call at a time.
using EnsembleProgress = std::function<void(std::size_t index, const std::string& stage)>;

/// Runs every scene on the packing its `packing` parameters ask for, on `jobs` threads
/// (0 = all cores): first each distinct packing once (in parallel), then the runs (in
/// parallel). Results in input order. A failing scene throws (the error of the lowest
/// index, whatever the thread count).
std::vector<dem::DemRunResult> run_scenes(const std::vector<SceneCase>& scenes,
                                          const PackingSource& packings, unsigned jobs,
                                          const EnsembleProgress& progress = {});

/// The statistics of one value over an ensemble of seeds: mean, sample standard
/// deviation (n − 1) and the two-sided `confidence` interval of the mean,
/// mean ± t_{(1+c)/2, n−1} s/√n (Student's t: the seeds are a small sample).
struct SeedStatistics {
    std::size_t count = 0;
    double mean = 0.0;
    double stddev = 0.0;       ///< 0 for one seed
    double confidence = 0.95;  ///< level of the interval [-]
    double interval_low = 0.0; ///< of the mean; equal to the mean for one seed
    double interval_high = 0.0;
    std::vector<double> values; ///< each seed's value, in seed order
};

/// Throws ParameterError (key "values") for an empty list or a non-finite value, and
/// (key "confidence") outside (0, 1).
SeedStatistics seed_statistics(std::vector<double> values, double confidence = 0.95);

} // namespace rockshed::studies
