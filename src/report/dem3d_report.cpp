// The 3D LAMMPS run mapped to a report document (docs/lammps-3d.md "Read-outs").
#include "rockshed/report/dem3d_report.hpp"

#include "dem_report_parts.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/report/column_table.hpp"

#include <fmt/format.h>

namespace rockshed::report {

namespace {

using namespace dem_report;

// A quantity in kN (3D: forces are N, not N/m).
report::Column kN(std::string label, const char* key) {
    return quantity(std::move(label), "kN", key, 1, u::to_kN);
}
report::Column ms(std::string label, const char* key) {
    return quantity(std::move(label), "ms", key, 2, u::to_ms);
}
// A value the run may not have: "–" in text, null in JSON, never a 0.
report::Column maybe(report::Column c) {
    c.null_if_absent = true;
    return c;
}
Cell found(bool ok, double si) {
    return ok ? Cell::number(si) : Cell();
}

report::Record results(const input::Dem3dCase& c, const lammps::Scene3dReadout& r) {
    report::Record q{"Results", {}, show::all};
    q.add(quantity("impact velocity v0", "m/s", "velocity_m_s", 2),
          Cell::number(c.scene.block.velocity))
        .add(kN("peak impact force F_f (1 ms moving average)", "peak_impact_force_N"),
             Cell::number(r.peak_block_force))
        .add(ms("time to peak (from first contact)", "time_to_peak_s"),
             Cell::number(r.time_to_peak_block))
        .add(kN("first-wave peak of F_f (before a later, larger wave; else the peak)",
                "first_wave_peak_impact_force_N"),
             Cell::number(r.first_wave_peak_block_force))
        .add(ms("time to the first-wave peak", "first_wave_time_to_peak_s"),
             Cell::number(r.first_wave_time_to_peak))
        .add(kN("peak transmitted force F_t (static included)", "peak_transmitted_force_N"),
             Cell::number(r.peak_base_force))
        .add(kN("peak transmitted force over static", "peak_transmitted_dynamic_N"),
             Cell::number(r.peak_base_force_over_static))
        .add(kN("static transmitted force (before impact)", "static_transmitted_force_N"),
             Cell::number(r.static_base_force))
        .add(ms("time to peak transmitted force", "time_to_peak_transmitted_s"),
             Cell::number(r.time_to_peak_base))
        .add(maybe(ms("t_p: first contact to F_t = static + 1 kN", "arrival_time_s")),
             found(r.arrival_found, r.arrival_time))
        .add(maybe(quantity("wave speed, arrival T/t_p (Sect. 2.4)", "m/s",
                            "wave_speed_arrival_m_s", 1)),
             found(r.arrival_found, r.arrival_wave_speed))
        .add(quantity("max penetration S_max", "m", "max_penetration_m", 4),
             Cell::number(r.max_penetration))
        .add(quantity("rebound velocity (largest upward speed after the deepest sample)", "m/s",
                      "rebound_velocity_m_s", 3),
             Cell::number(r.rebound_velocity))
        .add(quantity("block velocity at the end (downward)", "m/s", "final_velocity_m_s", 3),
             Cell::number(r.final_velocity))
        .add(text_column("second wave on the block (a rise after the first trough)",
                         "second_wave_found"),
             Cell::flag(r.second_wave_found))
        .add(maybe(ms("time of the second impact-force peak", "second_wave_time_s")),
             found(r.second_wave_found, r.second_wave_time))
        .add(maybe(kN("second impact-force peak", "second_wave_peak_force_N")),
             found(r.second_wave_found, r.second_wave_peak_force))
        .add(maybe(quantity("radius holding 50 % of F_t over static at its peak", "m",
                            "slab_pressure_radius_50_m", 3)),
             found(r.load_spread_found, r.load_spread_radius_50))
        .add(maybe(quantity("radius holding 90 % of F_t over static at its peak", "m",
                            "slab_pressure_radius_90_m", 3)),
             found(r.load_spread_found, r.load_spread_radius_90));
    return q;
}

// p(r) over static at the peak of F_t: one row per ring.
report::Table pressure_table(const lammps::Scene3dReadout& r) {
    std::vector<std::size_t> rings(r.peak_ring_force.size());
    for (std::size_t i = 0; i < rings.size(); ++i)
        rings[i] = i;
    report::ColumnTable<std::size_t> cols;
    cols.number(quantity("r from", "m", "r_inner_m", 3),
                [&r](std::size_t i) { return r.ring_width * static_cast<double>(i); })
        .number(quantity("r to", "m", "r_outer_m", 3),
                [&r](std::size_t i) { return r.ring_width * static_cast<double>(i + 1); })
        .number(quantity("force over static", "kN", "force_N", 2, u::to_kN),
                [&r](std::size_t i) { return r.peak_ring_force[i]; })
        .number(quantity("mean pressure p(r)", "kPa", "pressure_Pa", 2, u::to_kPa),
                [&r](std::size_t i) { return r.peak_ring_pressure[i]; });
    return cols.table({"slab_pressure_at_peak",
                       "Base pressure over static at the peak of F_t, by ring about the axis",
                       {},
                       {},
                       {},
                       show::human | show::json},
                      rings);
}

// The same rings in CSV, whose rows are the records' fields: ring k's outer radius and p.
report::Record pressure_fields(const lammps::Scene3dReadout& r) {
    report::Record q{"", {}, show::csv};
    for (std::size_t i = 0; i < r.peak_ring_force.size(); ++i) {
        q.add(quantity("", "m", fmt::format("slab_pressure_ring_{}_r_outer_m", i + 1), 3),
              Cell::number(r.ring_width * static_cast<double>(i + 1)))
            .add(quantity("", "kPa", fmt::format("slab_pressure_ring_{}_Pa", i + 1), 2, u::to_kPa),
                 Cell::number(r.peak_ring_pressure[i]));
    }
    return q;
}

report::Record settled(const lammps::SettleReport& s, const lammps::Scene3dDefinition& def,
                       std::string title) {
    report::Record q{std::move(title), {}, show::all};
    q.add(text_column("grains", "sand_spheres"),
          Cell::integer(static_cast<long long>(s.sand_spheres)))
        .add(quantity("grain mass", "t", "sand_mass_kg", 3, u::to_t), Cell::number(s.sand_mass))
        .add(kN("static base force after settling", "settled_base_force_N"),
             Cell::number(s.base_force))
        .add(quantity("surface height", "m", "surface_height_m", 3), Cell::number(s.surface_height))
        .add(quantity("dry density (interior window)", "kg/m3", "dry_density_kg_m3", 0),
             Cell::number(s.window_dry_density))
        .add(quantity("void ratio (interior window)", "", "void_ratio", 3),
             Cell::number(s.window_void_ratio))
        .add(quantity("fastest grain after settling", "m/s", "settled_max_speed_m_s", 4),
             Cell::number(s.max_speed))
        .add(quantity("target void ratio of the pour (warning past +/- " +
                          format_significant(lammps::void_ratio_tolerance_3d) + ")",
                      "", "target_void_ratio", 3),
             Cell::number(def.target_void_ratio));
    const double ratio = lammps::settle_energy_ratio(s, def);
    q.add(maybe(quantity("grains' kinetic energy after settling", "J", "settled_kinetic_energy_J",
                         4)),
          ratio < 0.0 ? Cell() : Cell::number(s.kinetic_energy))
        .add(maybe(quantity("kinetic / potential energy m g T/2 after settling (at rest below " +
                                fmt::format("{:.0e}", lammps::settle_rest_energy_ratio) + ")",
                            "", "settled_energy_ratio", 8)),
             ratio < 0.0 ? Cell() : Cell::number(ratio));
    return q;
}

// The physics guards' measures (guards.txt), whose limits the run passed.
report::Record guards(const input::Dem3dCase& c, const lammps::Scene3dRun& run) {
    const lammps::Scene3dGuardLimits lim;
    const double d = lammps::smallest_sphere_diameter(c.scene);
    report::Record q{
        "Physics guards (guards.txt; docs/lammps-3d.md \"Physics guards\")", {}, show::all};
    q.add(quantity("smallest centre distance of two spheres in contact", "m",
                   "min_contact_distance_m", 4),
          Cell::number(run.min_contact_distance))
        .add(maybe(quantity("smallest centre distance of two grains in contact", "m",
                            "min_grain_distance_m", 4)),
             run.min_grain_distance < 1e19 ? Cell::number(run.min_grain_distance) : Cell())
        .add(quantity("largest overlap / smaller diameter, at least (limit " +
                          format_significant(lim.overlap_diameter_ratio) + ")",
                      "", "overlap_diameter_ratio_min", 3),
             Cell::number(std::max({0.0, 1.0 - run.min_contact_distance / d,
                                    run.min_grain_distance < 1e19
                                        ? 1.0 - run.min_grain_distance / c.scene.d_min
                                        : 0.0})))
        .add(quantity("energy of the moving bodies at the release", "J", "start_energy_J", 0),
             Cell::number(run.start_energy))
        .add(quantity("largest energy / at the release (limit " +
                          format_significant(lim.energy_growth) + ")",
                      "", "energy_growth", 4),
             Cell::number(run.start_energy > 0.0 ? run.max_energy / run.start_energy : 0.0));
    return q;
}

std::vector<std::string> scene_lines(const input::Dem3dCase& c) {
    const lammps::Scene3dDefinition& d = c.scene;
    const lammps::Scene3dDerived dv = lammps::derive(d);
    std::vector<std::string> l{
        fmt::format("case {}{}", c.model.file, c.model.title.empty() ? "" : " — " + c.model.title)};
    l.push_back(fmt::format(
        "3D DEM (LAMMPS), spheres; cushion W = {} m x {} m x T = {} m, sides {}; block M = {} kg, "
        "D = {} m, v0 = {} m/s",
        format_significant(d.cushion_width), format_significant(d.cushion_width),
        format_significant(d.thickness),
        d.sides == lammps::SideBoundary::Periodic ? "periodic" : "fixed spheres",
        format_significant(d.block.mass), format_significant(2.0 * d.block.profile.max_radius()),
        format_significant(d.block.velocity)));
    l.push_back(fmt::format("k_n = {} N/m, time step {} s, {} rings of {} m",
                            format_significant(dv.normal_stiffness, 4),
                            format_significant(dv.time_step, 3), d.rings,
                            format_significant(dv.ring_width, 4)));
    l.insert(l.end(), c.choices.begin(), c.choices.end());
    return l;
}

} // namespace

report::Document dem3d_run_document(const input::Dem3dCase& c, const lammps::Scene3dRun& run,
                                    const lammps::Scene3dReadout& r, const std::string& version) {
    report::Document doc = frame("3D DEM free-fall impact run (LAMMPS)", version, results(c, r));
    if (r.load_spread_found) {
        doc.add(pressure_table(r));
        doc.add(pressure_fields(r));
    }
    doc.add(settled(run.settle, c.scene, "Settled cushion (settle_report.txt)"));
    if (run.guards_measured)
        doc.add(guards(c, run));
    std::vector<std::string> notes{
        "forces are whole forces in kN (3D), not per metre; peaks from the 1 ms moving average "
        "of the interval means (seed paper Sect. 2.3)",
        "F_t over static and its spread: the rings' moving average at the peak less the first "
        "sample's rings (before the contact); p(r) = ring force / the ring's share of the "
        "W x W base"};
    if (!r.load_spread_found)
        notes.push_back("no spread: the contact lies in the first sample, or F_t over static "
                        "is not positive at its peak");
    if (!run.guards_measured)
        notes.push_back("no guards.txt (a folder of an older rockshed): the overlap and energy "
                        "guards were not applied; the escape guard was");
    std::vector<std::string> warnings = c.warnings;
    for (std::string& w : lammps::settle_warnings(run.settle, c.scene))
        warnings.push_back(std::move(w));
    if (run.grains_lost > 0)
        warnings.push_back(fmt::format(
            "{} grains left the box in the impact and were dropped (ignore_lost_grains, "
            "impact_end.txt): the block pressed them through the base, so F_t is not the "
            "load of a slab under the cushion",
            run.grains_lost));
    else if (run.grains_lost == 0)
        notes.push_back("ignore_lost_grains: no grain left the box (impact_end.txt)");
    add_lists(doc, scene_lines(c), warnings, std::move(notes));
    return doc;
}

report::Document dem3d_pack_document(const input::Dem3dCase& c, const lammps::SettleReport& s,
                                     double runtime_s, double rest_speed,
                                     const std::string& version) {
    report::Record q = settled(s, c.scene, "Cushion (LAMMPS pour and settle, settle_report.txt)");
    q.add(quantity("LAMMPS wall time", "s", "runtime_s", 1), Cell::number(runtime_s));
    report::Document doc = frame("3D DEM cushion: pour and settle (LAMMPS)", version, q);
    std::vector<std::string> warnings = c.warnings;
    for (std::string& w : lammps::settle_warnings(s, c.scene))
        warnings.push_back(std::move(w));
    if (s.max_speed > rest_speed && lammps::settle_energy_ratio(s, c.scene) < 0.0)
        warnings.push_back(fmt::format(
            "the cushion is not at rest: its fastest grain moves at {} m/s after settle_time = "
            "{} s (rest: below {} m/s, the 2D packing's rest_speed; the 3D settling is a fixed "
            "time, docs/lammps-3d.md \"Left open\")",
            format_significant(s.max_speed, 3), format_significant(c.scene.settle_time),
            format_significant(rest_speed)));
    add_lists(doc, scene_lines(c), warnings,
              {c.scene.deposition == lammps::Deposition::Aimed
                   ? "the pour aims at the target void ratio through its friction and rolling "
                     "resistance (deposition = \"aimed\", docs/lammps-3d.md \"Void ratio\"); "
                     "the settled e is what the packing has"
                   : "deposition = \"free\": the pour's friction and rolling resistance as "
                     "given; the target void ratio sets only the grains poured",
               "the impact from this cushion: dem impact --engine lammps, or sh run.sh in a "
               "folder of dem export"});
    return doc;
}

std::string dem3d_run_report(const input::Dem3dCase& c, const lammps::Scene3dRun& run,
                             const lammps::Scene3dReadout& r, ReportFormat format,
                             const std::string& version) {
    return report::render(dem3d_run_document(c, run, r, version), format);
}

} // namespace rockshed::report
