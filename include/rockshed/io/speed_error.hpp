#pragma once
// Speed against error: on a set of scenes, the runtime and the error of each
// method — the design formulas, the analytical model (the paper's scheme at several δt,
// the adaptive integrator), the DEM at two resolutions — against the finest DEM of the
// scene and against the adaptive integrator at a tight tolerance (rtol 1e-13).
//
// A scene is a case file. A 2D case with [dem] tables gets the DEM rows (its own
// packing per resolution, from the cache); a 3D case with [codes] gets the design
// formula rows. For the formulas and for the model against the DEM the "error" is a
// difference between models, not a numerical error; the table says which reference
// each row is measured against.
#include "rockshed/io/report_format.hpp"
#include "rockshed/io/report_table.hpp"
#include "rockshed/plot/figure.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rockshed::io {

struct SpeedErrorOptions {
    bool dem = true;          ///< run the DEM rows (2D cases with [dem])
    bool finest_dem = true;   ///< run the finest DEM (the DEM reference); else the paper's resolution is the reference
    int repeats = 101;        ///< timing repeats of the analytical methods and formulas (median)
    std::string cache_dir;    ///< packing cache ("" = the default of the DEM case)
    std::function<void(const std::string&)> progress; ///< one line per step, optional
};

struct SpeedErrorRow {
    std::string scene;            ///< case file stem
    std::string family;           ///< "formula" | "model" | "dem"
    std::string method;           ///< e.g. "paper dt 0.05 ms", "DEM d 0.02–0.04 m"
    double runtime_s = 0.0;       ///< median wall-clock of one evaluation [s]
    double peak_force = 0.0;      ///< [N] (3D) or [N/m] (2D)
    double time_to_peak = 0.0;    ///< [s] (0 if the method gives none)
    std::optional<double> error_vs_tight;       ///< |F − F_tight| / F_tight
    std::optional<double> error_vs_finest_dem;  ///< |F − F_DEM,finest| / F_DEM,finest
    std::string note;
    report::Status status; ///< refused (unstable scheme) or not run (an input missing): no numbers
};

struct SpeedErrorTable {
    std::vector<SpeedErrorRow> rows;
    std::vector<std::string> notes;
};

SpeedErrorTable run_speed_error(const std::vector<std::string>& case_files, const SpeedErrorOptions& options);

/// The table as a report document; a refused or not-run method says so in every format.
report::Document speed_error_document(const SpeedErrorTable& table, const std::string& machine);
std::string format_speed_error(const SpeedErrorTable& table, ReportFormat format,
                               const std::string& machine);

/// Error against runtime, log–log, one series per method family and reference.
plot::Figure speed_error_figure(const SpeedErrorTable& table);

/// The machine, compiler and flags, for the record.
std::string machine_description();

} // namespace rockshed::io
