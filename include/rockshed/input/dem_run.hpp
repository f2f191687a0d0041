#pragma once
// DEM impact and loading runs from a case file: the analytical case ([block],
// [impact], [cushion]), the DEM cushion ([dem], [dem.particles], [dem.contact],
// [dem.packing]; input/dem_case.hpp) and the run itself: [dem.scene] (how the block of
// discs is built and moves, how long the run lasts, what is sampled) and
// [dem.calibration] (the loading velocities and the Vσ search). docs/case-keys.md lists
// every key with its unit and range. Errors: "FILE:LINE: [table] key: what".
#include "rockshed/dem/calibration.hpp"
#include "rockshed/dem/scene.hpp"
#include "rockshed/files/packing_cache.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/input/dem_case.hpp"
#include "rockshed/studies/scene_case.hpp"

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rockshed::input {

/// [dem.calibration]: the loading velocities (the defaults filled in) and the k_n search.
using DemCalibrationSettings = studies::CalibrationSettings;

struct DemRunCase {
    Case model;             ///< the analytical case (same block, impact, cushion)
    DemCase dem;            ///< cushion, contact law, packing
    dem::SceneParams scene; ///< the run
    core::BlockProfile envelope = core::BlockProfile::flat(1.0); ///< A'(S) of the block of discs
    DemCalibrationSettings calibration;
    std::vector<std::string> choices; ///< what was chosen and why (printed)
    std::vector<std::string> warnings;
};

class CaseDocument; // input/case_file.hpp

/// The DEM run part of a parsed case file, on the model and the DEM cushion read from
/// the same document (read_case, and read_dem_case on that model, which sizes the
/// cushion for the block). Throws InputError naming file, line and key. A command reads
/// it as the dem_run part of read_case_file (input/case_file.hpp).
DemRunCase read_dem_run_case(const CaseDocument& doc, Case model, DemCase cushion);

/// The definition of a keyword ("arrival", "loading", "waveform"); throws
/// std::invalid_argument for another.
dem::WaveSpeedDefinition wave_speed_definition(std::string_view keyword);

/// The packing of the case: from the cache (or generated); `cache_dir` "" = the case's.
files::CachedPacking dem_run_packing(const DemRunCase& c, const std::string& cache_dir,
                                     bool no_cache, const dem::ProgressCallback& progress = {});

/// The DEM scene and its model as the workflows take them (rockshed::studies).
studies::SceneCase scene_case(const DemRunCase& c);

/// The packings a workflow asks for, from the case's cache by dem_run_packing's rules
/// (generated and cached when absent); `loaded`, if set, is told of each one (whether
/// it came from the cache, and its file). Several threads may ask at once for packings
/// of different parameters (each has its own cache file).
studies::PackingSource packing_source(const DemRunCase& c, const std::string& cache_dir,
                                      bool no_cache, const dem::ProgressCallback& progress = {},
                                      std::function<void(const files::CachedPacking&)> loaded = {});

} // namespace rockshed::input
