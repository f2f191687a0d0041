#pragma once
// The report of speed against error (rockshed::studies, studies/speed_error.hpp; its
// scenes from case files: input/speed_error_scenes.hpp).
#include "rockshed/plot/figure.hpp"
#include "rockshed/report/report_format.hpp"
#include "rockshed/report/report_table.hpp"
#include "rockshed/studies/speed_error.hpp"

#include <set>
#include <string>
#include <vector>

namespace rockshed::report {

/// The table, and where its DEM packings came from.
struct SpeedErrorReport {
    studies::SpeedErrorTable table;
    /// dem::packing_key of the DEM rows' packings taken from the cache (the others were
    /// generated for this run).
    std::set<std::string> packings_from_cache;
};

/// One line of the table's progress ("type2: DEM fine (d 0.01–0.02 m): packing").
std::string speed_error_progress_line(const studies::SpeedErrorProgress& p);

/// The table as a report document; a refused or not-run method says so in every format.
report::Document speed_error_document(const SpeedErrorReport& result, const std::string& machine);
std::string format_speed_error(const SpeedErrorReport& result, ReportFormat format,
                               const std::string& machine);

/// Error against runtime, log–log, one series per method family and reference.
plot::Figure speed_error_figure(const studies::SpeedErrorTable& table);

} // namespace rockshed::report
