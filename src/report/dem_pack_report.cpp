// `rockshed dem pack`: a packing and its case mapped to a report document.
#include "rockshed/report/dem_pack_report.hpp"

#include "rockshed/files/file_name.hpp"

#include <fmt/format.h>

namespace rockshed::report {

namespace {

namespace show = report::show;
using report::Cell;
using report::quantity;
using report::text_column;

report::Column significant(std::string label, std::string unit, std::string key, int digits,
                           report::Show shown = show::all) {
    report::Column c =
        quantity(std::move(label), std::move(unit), std::move(key), 0, nullptr, shown);
    c.precision = Precision::significant(digits);
    return c;
}

Cell count(std::size_t n) {
    return Cell::integer(static_cast<long long>(n));
}

// A measuring window: JSON and the reader only (its keys repeat between windows).
report::Object window(const char* key, const char* caption, const dem::WindowMeasure& m) {
    report::Record r{"", {}, show::human | show::json};
    r.add(quantity("x from", "m", "x0_m", 3), Cell::number(m.x0))
        .add(quantity("x to", "m", "x1_m", 3), Cell::number(m.x1))
        .add(quantity("y from", "m", "y0_m", 3), Cell::number(m.y0))
        .add(quantity("y to", "m", "y1_m", 3), Cell::number(m.y1))
        .add(quantity("solid area (per metre of depth)", "m²", "solid_area_m2", 4),
             Cell::number(m.solid_area))
        .add(quantity("void ratio", "", "void_ratio", 4), Cell::number(m.void_ratio))
        .add(quantity("dry density (2D, per metre of depth)", "kg/m3", "dry_density_kg_m3", 1),
             Cell::number(m.dry_density));
    return {key, caption, {r}, show::human | show::json};
}

} // namespace

report::Document dem_pack_document(const files::CachedPacking& c, const input::DemCase& dc,
                                   double runtime_s, double stable_time_step) {
    const dem::PackingReport& r = c.packing.report;
    const dem::PackingParams& p = c.packing.params;
    report::Document doc;
    doc.title = fmt::format("DEM packing of {} ({})", dc.file,
                            c.from_cache ? "from the cache" : "generated");
    doc.meta = {fmt::format("clumps of 3 discs, d in [{}, {}] m", format_significant(p.d_min),
                            format_significant(p.d_max)),
                fmt::format("void ratio interior {}, box {} (target {})",
                            format_number(r.interior.void_ratio, 4, "void_ratio_interior"),
                            format_number(r.box.void_ratio, 4, "void_ratio_box"),
                            format_significant(p.target_void_ratio)),
                "cache: " + (c.path.empty() ? std::string("off") : files::printable(c.path))};
    doc.csv_fields = report::CsvFields::KeyValueRows;
    report::Record box{"Cushion", {}, show::all};
    box.add(text_column("case", "case", show::machine), Cell::text(dc.file))
        .add(text_column("cache key", "key", show::machine), Cell::text(dem::packing_key(p)))
        .add(text_column("from the cache", "from_cache", show::machine), Cell::flag(c.from_cache))
        .add(text_column("cache file", "cache_file", show::machine),
             Cell::text(files::printable(c.path)))
        .add(significant("width W", "m", "width_m", 6), Cell::number(p.width))
        .add(significant("thickness T", "m", "thickness_m", 6), Cell::number(p.thickness))
        .add(text_column("discs (boundary included)", "discs"), count(r.discs))
        .add(text_column("clumps", "clumps"), count(r.clumps))
        .add(text_column("boundary discs", "boundary_discs"), count(r.boundary_discs))
        .add(quantity("void ratio, interior window", "", "void_ratio_interior", 4),
             Cell::number(r.interior.void_ratio))
        .add(
            quantity("dry density, interior window (2D)", "kg/m3", "dry_density_interior_kg_m3", 1),
            Cell::number(r.interior.dry_density))
        .add(quantity("void ratio, box", "", "void_ratio_box", 4), Cell::number(r.box.void_ratio))
        .add(quantity("dry density, box (2D)", "kg/m3", "dry_density_box_kg_m3", 1),
             Cell::number(r.box.dry_density))
        .add(significant("target void ratio", "", "target_void_ratio", 6),
             Cell::number(p.target_void_ratio))
        .add(
            quantity("surface height (mean top over columns of d_max)", "m", "surface_height_m", 4),
            Cell::number(r.surface_height));
    doc.add(box);
    doc.add(window("interior", "Interior window", r.interior));
    doc.add(window("box", "Box", r.box));
    report::Record how{"Packing", {}, show::all};
    how.add(significant("deposition friction coefficient mu", "", "deposition_friction_coefficient",
                        4),
            Cell::number(r.deposition_friction_used))
        .add(text_column("packings generated", "calibration_runs"),
             Cell::integer(r.calibration_runs))
        .add(text_column("void ratio within its tolerance of the target", "target_reached"),
             Cell::flag(r.target_reached))
        .add(significant("production friction coefficient mu", "", "friction_coefficient", 4),
             Cell::number(p.material.friction_coefficient))
        .add(quantity("deposition, simulated", "s", "deposition_time_s", 3),
             Cell::number(r.deposition_time))
        .add(quantity("settling, simulated", "s", "settle_time_s", 3), Cell::number(r.settle_time))
        .add(text_column("deposition at rest", "deposition_at_rest"),
             Cell::flag(r.deposition_at_rest))
        .add(text_column("settled at rest", "settled_at_rest"), Cell::flag(r.settled_at_rest))
        .add(significant("fastest clump at the end", "m/s", "max_speed_m_s", 3),
             Cell::number(r.max_speed))
        .add(quantity("largest overlap / smaller radius", "", "max_overlap_ratio", 3),
             Cell::number(r.max_overlap_ratio))
        .add(significant("packing time step", "s", "packing_time_step_s", 6),
             Cell::number(p.time_step))
        .add(significant("run time step", "s", "time_step_s", 6), Cell::number(dc.world.time_step))
        .add(significant("stable limit of the run's time step", "s", "stable_time_step_s", 4),
             Cell::number(stable_time_step))
        .add(quantity("generation runtime", "s", "generation_runtime_s", 2),
             Cell::number(r.runtime_s))
        .add(quantity("runtime", "s", "runtime_s", 2), Cell::number(runtime_s));
    doc.add(how);
    if (!dc.warnings.empty())
        doc.add(report::warnings_list(dc.warnings));
    return doc;
}

} // namespace rockshed::report
