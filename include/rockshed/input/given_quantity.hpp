#pragma once
// A number a case file gave as a string with its unit, as the reports echo it (the case
// schema finds them, input/case_schema.hpp; a Case holds them).
#include <string>

namespace rockshed::input {

/// A number the case file gave as a string with its unit ("5 t"), echoed by the reports.
struct GivenQuantity {
    std::string key;    ///< "[block] mass"
    std::string text;   ///< as written: "5 t"
    double value = 0.0; ///< in the key's case unit (SI; angles in degrees): 5000
    std::string unit;   ///< that unit: "kg"
};

} // namespace rockshed::input
