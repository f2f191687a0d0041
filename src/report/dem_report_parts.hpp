#pragma once
// The parts the DEM reports share (dem_run_report.cpp, calibration_report.cpp): the
// quantities of a run with their units, the frame of a report, its lists, the derived
// values of the scene.
#include "rockshed/core/units.hpp"
#include "rockshed/dem/scene.hpp"
#include "rockshed/report/report_table.hpp"

#include <fmt/format.h>

#include "rockshed/input/dem_run.hpp"

#include <string>
#include <vector>

namespace rockshed::report::dem_report {

namespace u = units;
namespace show = report::show;
using report::Cell;
using report::quantity;
using report::text_column;

// The quantities of one DEM run, as label, SI key and display unit (2D: per metre).
class Quantities {
  public:
    explicit Quantities(std::string caption) : record_{std::move(caption), {}, show::all} {}
    Quantities& force(const char* key, const std::string& label, double n) {
        return add(quantity(label, "kN/m", key, 1, u::to_kN), n);
    }
    Quantities& time(const char* key, const std::string& label, double s) {
        return add(quantity(label, "ms", key, 2, u::to_ms), s);
    }
    Quantities& stress(const char* key, const std::string& label, double pa) {
        return add(quantity(label, "kPa", key, 1, u::to_kPa), pa);
    }
    Quantities& plain(const char* key, const std::string& label, double v, const char* unit,
                      int decimals) {
        return add(quantity(label, unit, key, decimals), v);
    }
    Quantities& add(report::Column c, double si) {
        record_.add(std::move(c), Cell::number(si));
        return *this;
    }
    /// A value that a run may not have: "–" in text, null in JSON, never a 0.
    Quantities& add_if(bool present, report::Column c, double si) {
        c.null_if_absent = true;
        record_.add(std::move(c), present ? Cell::number(si) : Cell());
        return *this;
    }
    report::Record record() const { return record_; }

  private:
    report::Record record_;
};

inline std::string ms_text(double seconds) {
    return format_significant(u::to_ms(seconds));
}

// "static + 1 kN/m": the transmitted force that marks the wave's arrival.
inline std::string arrival_level(const dem::SceneParams& s) {
    return fmt::format("static + {} kN/m", format_significant(u::to_kN(s.arrival_threshold)));
}

inline report::Record version_and_title(const std::string& version, const std::string& title) {
    report::Record r{"", {}, show::json};
    r.add(text_column("", "rockshed_version"), Cell::text(version))
        .add(text_column("", "title"), Cell::text(title));
    return r;
}

// The common frame of the DEM reports: title, version, the run's results first.
inline report::Document frame(const std::string& title, const std::string& version,
                              report::Record results) {
    report::Document doc;
    doc.title = title;
    doc.meta = {"rockshed " + version};
    doc.csv_fields = report::CsvFields::KeyValueRows;
    doc.add(version_and_title(version, title));
    doc.add(std::move(results));
    return doc;
}

inline void add_lists(report::Document& doc, std::vector<std::string> choices,
                      std::vector<std::string> warnings, std::vector<std::string> notes) {
    doc.add(report::List{"choices", "Scene and choices", std::move(choices), show::all});
    doc.add(report::warnings_list(std::move(warnings)));
    doc.add(report::notes_list(std::move(notes)));
}

// What the run derived rather than took from the case (docs/dem.md "Time step"): the
// stability limit and the dashpots of the lightest pair of bodies, where a
// constant-velocity run stops, and the cushion's size. `s` is the run's scene (the
// free-fall run of a check or a calibration).
report::Record derived_values(const input::DemRunCase& c, const dem::SceneInfo& s);

/// "case FILE" and the choices the reader made.
std::vector<std::string> case_and_choices(const input::DemRunCase& c);

} // namespace rockshed::report::dem_report
