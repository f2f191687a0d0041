#pragma once
// Plausibility of a case file's values: a value far outside practice is most often a
// unit slip (a mass in t written as kg, a density in t/m³, λ in kN/m², an angle in
// radians). These are warnings, not errors: the value is used as given and every report
// shows the warning, with the likely slip ("did you mean \"5 t\"?").
#include "rockshed/input/case_schema.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace rockshed::input {

/// One rule: a key whose value (in its case unit) outside [low, high] is implausible.
struct PlausibilityRule {
    std::string_view table; ///< "block"
    std::string_view key;   ///< "mass"
    double low;             ///< below this (case unit): unusually small
    double high;            ///< above this (case unit): unusually large
    std::string_view what;  ///< "for a rockfall block"
};
/// Every rule (docs/case-keys.md lists them).
const std::vector<PlausibilityRule>& plausibility_rules();

/// The warning for `value` (case unit) of a rule's key, "" when it is plausible: e.g.
/// `[block] mass 5 kg is unusually small for a rockfall block (did you mean "5 t"?)`.
std::string plausibility_warning(const PlausibilityRule& rule, double value);

/// The warnings of the rules whose keys the file gives, in the rules' order, for the
/// tables of one part.
std::vector<std::string> plausibility_warnings(const toml::table& root, CasePart part);

/// The warning of a relation no one-key rule sees, "" if none: the impact velocity v0 at
/// or above the stress-wave velocity Vσ [m/s] (the model's front σ = ρ Vσ v runs ahead of
/// the block only while Vσ > v0; a Vσ in km/h or a height in cm lands here).
std::string velocity_above_wave_speed_warning(double impact_velocity, double wave_speed);

} // namespace rockshed::input
