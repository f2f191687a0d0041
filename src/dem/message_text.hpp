#pragma once
// Numbers and field checks in dem's messages (errors, warnings, notes), written once.
#include "rockshed/core/error.hpp"

#include <sstream>
#include <string>

namespace rockshed::dem::detail {

/// x with `significant` digits in the stream's default notation (like printf's %g).
inline std::string num(double x, int significant = 6) {
    std::ostringstream o;
    o.precision(significant);
    o << x;
    return o.str();
}

/// Throws ParameterError(key, "key: what") unless `ok`: the message names the field.
inline void require_field(bool ok, const char* key, const std::string& what) {
    if (!ok)
        throw ParameterError(key, std::string(key) + ": " + what);
}

/// The same, the message "key: what<value>" made only when the check fails (checks on
/// hot paths, e.g. the material for every body of a stability limit).
inline void require_field(bool ok, const char* key, const char* what, double value) {
    if (!ok)
        throw ParameterError(key, std::string(key) + ": " + what + num(value));
}

} // namespace rockshed::dem::detail
