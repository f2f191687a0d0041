#pragma once
// The numbers of [solver] (core::SolverSettings) and of [dem.calibration]
// (studies::CalibrationSettings) in one field table each, as [dem.scene]'s are in
// dem/scene_fields.hpp: the schema's keys (their quantity, range and text, with the
// default taken from the struct's in-class default; input/case_schema.cpp,
// docs/case-keys.md) and the readers (input/case_reader.cpp,
// input/dem_run_case_reader.cpp) both iterate them. A new number of either is one row
// here and one member of its struct; the choices, flags and lists of the two tables
// (integrator, end_criterion, gravity; velocities, target_wave_speed, definition) are
// read beside the tables.
#include "rockshed/core/impact_model.hpp"
#include "rockshed/core/range.hpp"
#include "rockshed/input/case_schema.hpp"
#include "rockshed/studies/scene_case.hpp"

#include <string_view>
#include <vector>

namespace rockshed::input {

class TableReader; // input/toml_reader.hpp

/// One number of a settings struct `S`: its key, what it measures (its unit in the case
/// file), the values accepted, and how it is read from and written to the struct.
template <class S> struct SettingsField {
    std::string_view key;                        ///< the case file's key
    Quantity quantity = Quantity::Dimensionless; ///< Count: an integer
    core::Range range;                           ///< the values the schema accepts (finite)
    std::string_view meaning;                    ///< one line for the schema (the default is added)
    double (*get)(const S&) = nullptr;
    void (*set)(S&, double) = nullptr;
};

using SolverField = SettingsField<core::SolverSettings>;
using CalibrationField = SettingsField<studies::CalibrationSettings>;

/// The numbers of [solver], in the schema's order (docs/case-keys.md keeps it).
const std::vector<SolverField>& solver_field_table();
/// The numbers of [dem.calibration], in the schema's order.
const std::vector<CalibrationField>& calibration_field_table();

/// Each field of the table that `t` gives, into `s` (the others keep their value).
void read_fields(TableReader& t, core::SolverSettings& s);
void read_fields(TableReader& t, studies::CalibrationSettings& s);

} // namespace rockshed::input
