#pragma once
// The report of `rockshed dem pack` as a report document (report/report_table.hpp): the
// packed cushion's size, void ratio and 2D dry density, how it was packed, and the
// time steps. Text and Markdown for a reader; CSV and JSON in SI.
#include "rockshed/dem/packing.hpp"
#include "rockshed/files/packing_cache.hpp"
#include "rockshed/input/dem_case.hpp"
#include "rockshed/report/report_table.hpp"

namespace rockshed::report {

/// `runtime_s`: of the whole command [s]; `stable_time_step`: of the run's world [s].
report::Document dem_pack_document(const files::CachedPacking& packing, const input::DemCase& c,
                                   double runtime_s, double stable_time_step);

} // namespace rockshed::report
