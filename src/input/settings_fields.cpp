#include "rockshed/input/settings_fields.hpp"

#include "rockshed/input/toml_reader.hpp"

#include <string>

namespace rockshed::input {

namespace {

// A field reached through a member of the settings struct (a count kept as an integer).
#define ROCKSHED_FIELD(S, member)                                                                  \
    [](const S& s) { return static_cast<double>(s.member); },                                      \
        [](S& s, double v) { s.member = static_cast<decltype(s.member)>(v); }

std::vector<SolverField> make_solver_table() {
    using core::Range;
    using S = core::SolverSettings;
    return {
        {"dt", Quantity::Time, Range::positive(), "step of integrator = \"paper\"",
         ROCKSHED_FIELD(S, dt)},
        {"duration", Quantity::Time, Range::non_negative(),
         "upper bound of the simulated time (0: the paper scheme's 2000 dt, the adaptive "
         "integrator's until the first wave ends)",
         ROCKSHED_FIELD(S, duration)},
        {"rtol", Quantity::Dimensionless, Range::closed(1e-14, 1e-2),
         "relative tolerance of integrator = \"adaptive\"", ROCKSHED_FIELD(S, rtol)},
        {"end_fraction", Quantity::Dimensionless, Range::open(0.0, 1.0),
         "the first wave ends when F falls below this fraction of the peak",
         ROCKSHED_FIELD(S, end_fraction)},
        {"output_interval", Quantity::Time, Range::non_negative(),
         "waveform spacing (0: the integrator's steps)", ROCKSHED_FIELD(S, output_interval)},
    };
}

std::vector<CalibrationField> make_calibration_table() {
    using core::Range;
    using S = studies::CalibrationSettings;
    return {
        {"seeds", Quantity::Count, Range::closed(1, 100),
         "packing seeds of the calibration and the check, from [dem] seed",
         ROCKSHED_FIELD(S, seeds)},
        {"tolerance", Quantity::Dimensionless, Range::open(0.0, 1.0),
         "relative tolerance of the search", ROCKSHED_FIELD(S, search.tolerance)},
        {"max_iterations", Quantity::Count, Range::closed(1, 50), "runs the search may make",
         ROCKSHED_FIELD(S, search.max_iterations)},
        {"resettle_time", Quantity::Time, Range::positive(), "settling after a stiffness change",
         ROCKSHED_FIELD(S, search.resettle_time)},
    };
}

#undef ROCKSHED_FIELD

template <class S>
void read_table(TableReader& t, const std::vector<SettingsField<S>>& table, S& s) {
    for (const SettingsField<S>& f : table) {
        const std::string key(f.key);
        if (f.quantity == Quantity::Count) // the schema checked its range
            f.set(s, static_cast<double>(t.integer_or(key, static_cast<long long>(f.get(s)))));
        else
            f.set(s, t.number_or(key, f.get(s)));
    }
}

} // namespace

const std::vector<SolverField>& solver_field_table() {
    static const std::vector<SolverField> table = make_solver_table();
    return table;
}

const std::vector<CalibrationField>& calibration_field_table() {
    static const std::vector<CalibrationField> table = make_calibration_table();
    return table;
}

void read_fields(TableReader& t, core::SolverSettings& s) {
    read_table(t, solver_field_table(), s);
}

void read_fields(TableReader& t, studies::CalibrationSettings& s) {
    read_table(t, calibration_field_table(), s);
}

} // namespace rockshed::input
