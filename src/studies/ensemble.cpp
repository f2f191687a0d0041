// Many DEM scenes in parallel, and statistics over packing seeds.
#include "rockshed/studies/ensemble.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/parallel.hpp"
#include "rockshed/core/wave_speed_regression.hpp"

#include <cmath>
#include <map>
#include <mutex>

namespace rockshed::studies {

std::vector<std::uint64_t> packing_seeds(std::uint64_t first, std::size_t count) {
    std::vector<std::uint64_t> seeds(count);
    for (std::size_t i = 0; i < count; ++i)
        seeds[i] = first + i;
    return seeds;
}

SceneCase with_packing_seed(SceneCase c, std::uint64_t seed) {
    c.packing.seed = seed;
    return c;
}

namespace {

// Calls `progress` from one thread at a time.
struct SerialProgress {
    const EnsembleProgress& progress;
    std::mutex mutex;
    void operator()(std::size_t index, const char* stage) {
        if (!progress)
            return;
        const std::lock_guard<std::mutex> lock(mutex);
        progress(index, stage);
    }
};

} // namespace

std::vector<dem::DemRunResult> run_scenes(const std::vector<SceneCase>& scenes,
                                          const PackingSource& packings, unsigned jobs,
                                          const EnsembleProgress& progress) {
    SerialProgress report{progress, {}};
    // One packing per distinct key, fetched before any run (the first scene asking
    // for it names it in the progress).
    std::map<std::string, std::size_t> slot_of_key;
    std::vector<std::size_t> slot(scenes.size()), first_scene;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        const auto [it, added] =
            slot_of_key.emplace(dem::packing_key(scenes[i].packing), first_scene.size());
        if (added)
            first_scene.push_back(i);
        slot[i] = it->second;
    }
    std::vector<dem::Packing> packed(first_scene.size());
    core::parallel_for(first_scene.size(), jobs, [&](std::size_t k) {
        report(first_scene[k], "packing");
        packed[k] = packings(scenes[first_scene[k]].packing);
    });
    std::vector<dem::DemRunResult> results(scenes.size());
    core::parallel_for(scenes.size(), jobs, [&](std::size_t i) {
        report(i, "run");
        const SceneCase& c = scenes[i];
        results[i] = c.engine ? c.engine(c, packed[slot[i]])
                              : dem::run_scene(c.scene, c.envelope, packed[slot[i]], c.world);
        report(i, "done");
    });
    return results;
}

SeedStatistics seed_statistics(std::vector<double> values, double confidence) {
    if (values.empty())
        throw ParameterError("values", "no values to take statistics of");
    if (!(confidence > 0.0 && confidence < 1.0))
        throw ParameterError("confidence", "must be in (0, 1)");
    SeedStatistics s;
    s.count = values.size();
    s.confidence = confidence;
    double sum = 0.0;
    for (const double v : values) {
        if (!std::isfinite(v))
            throw ParameterError("values", "a value is not finite");
        sum += v;
    }
    s.mean = sum / static_cast<double>(s.count);
    s.interval_low = s.interval_high = s.mean;
    if (s.count > 1) {
        double ss = 0.0;
        for (const double v : values)
            ss += (v - s.mean) * (v - s.mean);
        const double n = static_cast<double>(s.count);
        s.stddev = std::sqrt(ss / (n - 1.0));
        // Two-sided interval of the mean with Student's t, n − 1 degrees of freedom.
        const double t = core::student_t_quantile(0.5 * (1.0 + confidence), n - 1.0);
        s.interval_low = s.mean - t * s.stddev / std::sqrt(n);
        s.interval_high = s.mean + t * s.stddev / std::sqrt(n);
    }
    s.values = std::move(values);
    return s;
}

} // namespace rockshed::studies
