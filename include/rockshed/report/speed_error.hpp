#pragma once
// Speed against error (rockshed::studies, studies/speed_error.hpp) from case files, and
// its report. A scene is a case file: a 2D case with [dem] tables gets the DEM rows
// (its own packing per resolution, from the cache); a 3D case with [codes] gets the
// design formula rows measured against the model.
#include "rockshed/files/packing_cache.hpp"
#include "rockshed/report/report_format.hpp"
#include "rockshed/report/report_table.hpp"
#include "rockshed/plot/figure.hpp"
#include "rockshed/studies/speed_error.hpp"

#include <functional>
#include <set>
#include <string>
#include <vector>

namespace rockshed::report {

struct SpeedErrorOptions {
    bool dem = true;        ///< run the DEM rows (2D cases with [dem])
    bool finest_dem = true; ///< run the finest DEM (the DEM reference); else the case's resolution
                            ///< is the reference
    int repeats = 101;      ///< timing repeats of the analytical methods and formulas (median)
    std::string cache_dir;  ///< packing cache ("" = the default of the DEM case)
    std::function<void(const std::string&)> progress; ///< one line per step, optional
};

/// The table, and where its DEM packings came from.
struct SpeedErrorReport {
    studies::SpeedErrorTable table;
    /// dem::packing_key of the DEM rows' packings taken from the cache (the others were
    /// generated for this run).
    std::set<std::string> packings_from_cache;
};

/// The scenes of the case files, each file parsed once: its name (the file's stem), its
/// model, its design formulas' inputs and, for a 2D case with [dem] tables when
/// `options.dem`, its DEM scene with its packings from the cache (`loaded` is told of
/// each one). Throws input::InputError naming file, line and key.
std::vector<studies::SpeedErrorScene>
read_speed_error_scenes(const std::vector<std::string>& case_files,
                        const SpeedErrorOptions& options,
                        std::function<void(const files::CachedPacking&)> loaded = {});

/// Reads the scenes and runs the table (studies::run_speed_error), the progress as lines.
SpeedErrorReport run_speed_error(const std::vector<std::string>& case_files,
                                 const SpeedErrorOptions& options);

/// The table as a report document; a refused or not-run method says so in every format.
report::Document speed_error_document(const SpeedErrorReport& result, const std::string& machine);
std::string format_speed_error(const SpeedErrorReport& result, ReportFormat format,
                               const std::string& machine);

/// Error against runtime, log–log, one series per method family and reference.
plot::Figure speed_error_figure(const studies::SpeedErrorTable& table);

/// The machine, compiler and flags, for the record.
std::string machine_description();

} // namespace rockshed::report
