#pragma once
// Speed against error (rockshed::studies, studies/speed_error.hpp) from case files: a
// scene is a case file; a 2D case with [dem] tables gets the DEM rows (its own packing
// per resolution, from the cache), a 3D case with [codes] the design formula rows. And
// the machine the figures were measured on.
#include "rockshed/studies/speed_error.hpp"

#include <memory>
#include <set>
#include <string>
#include <vector>

namespace rockshed::input {

struct SpeedErrorScenes {
    std::vector<studies::SpeedErrorScene> scenes;
    /// dem::packing_key of the DEM packings the run took from the cache (filled while the
    /// table runs; the others were generated for it).
    std::shared_ptr<std::set<std::string>> packings_from_cache =
        std::make_shared<std::set<std::string>>();
};

/// The scenes of the case files, each file parsed once: its name (the file's stem), its
/// model, its design formulas' inputs and, for a 2D case with [dem] tables when `dem`,
/// its DEM scene with its packings from the cache in `cache_dir` ("" = the case's
/// default). Throws InputError naming file, line and key.
SpeedErrorScenes read_speed_error_scenes(const std::vector<std::string>& case_files, bool dem,
                                         const std::string& cache_dir);

/// The machine, compiler and flags, for the record (reads /proc/cpuinfo).
std::string machine_description();

} // namespace rockshed::input
