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

/// Throws ParameterError(key, what) unless `ok`: the error carries the field's key, the
/// message says what is wrong with it (the caller places the key: a file line, a label).
inline void require_field(bool ok, const char* key, const std::string& what) {
    if (!ok)
        throw ParameterError(key, what);
}

/// The same, the message "what<value>" made only when the check fails (checks on hot
/// paths, e.g. the material for every body of a stability limit).
inline void require_field(bool ok, const char* key, const char* what, double value) {
    if (!ok)
        throw ParameterError(key, what + num(value));
}

} // namespace rockshed::dem::detail
