#pragma once
// The key a ParameterError names: dem's messages say what is wrong, the key travels in
// the error (the reader places it at its file line).
#include "rockshed/core/error.hpp"

#include <string>

namespace rockshed::test {

/// The key of the ParameterError `f` throws, "" if it throws none.
template <class F> std::string error_key(F&& f) {
    try {
        f();
    } catch (const ParameterError& e) {
        return e.key();
    }
    return "";
}

} // namespace rockshed::test
