// The scenes of speed against error from case files, each file read once.
#include "rockshed/input/speed_error_scenes.hpp"

#include "rockshed/input/case.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/dem_run.hpp"
#include "rockshed/input/design_scenario.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

namespace rockshed::input {

SpeedErrorScenes read_speed_error_scenes(const std::vector<std::string>& case_files, bool dem,
                                         const std::string& cache_dir) {
    SpeedErrorScenes out;
    // The packings are asked for while the table runs, by several threads at once.
    auto m = std::make_shared<std::mutex>();
    auto record = [set = out.packings_from_cache, m](const files::CachedPacking& pk) {
        const std::lock_guard<std::mutex> lock(*m);
        if (pk.from_cache)
            set->insert(dem::packing_key(pk.packing.params));
    };
    for (const auto& path : case_files) {
        const CaseDocument doc = CaseDocument::from_file(path);
        const Case c = read_case(doc);
        studies::SpeedErrorScene s;
        s.name = std::filesystem::path(path).stem().string();
        s.model = c.impact_model;
        s.formulas = design_scenario(c);
        s.codes = c.codes;
        if (dem && c.impact_model.block.dimension == core::Dimension::Plane2D &&
            doc.has_table("dem")) {
            const DemRunCase run = read_dem_run_case(doc, c, read_dem_case(doc, c));
            s.dem = scene_case(run);
            s.packings = packing_source(run, cache_dir, false, {}, record);
        }
        out.scenes.push_back(std::move(s));
    }
    return out;
}

std::string machine_description() {
    std::ifstream cpu("/proc/cpuinfo");
    std::string line, model = "unknown CPU";
    while (std::getline(cpu, line))
        if (line.rfind("model name", 0) == 0) {
            model = line.substr(line.find(':') + 2);
            break;
        }
    return fmt::format("{}, {} online cores, {} {}, build type {}", model,
                       std::thread::hardware_concurrency(),
#if defined(__clang__)
                       "clang",
#else
                       "g++",
#endif
                       __VERSION__, ROCKSHED_BUILD_TYPE);
}

} // namespace rockshed::input
