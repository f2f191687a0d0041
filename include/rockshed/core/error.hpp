#pragma once
#include <cstdio>
#include <stdexcept>
#include <string>

namespace rockshed {

/// A number as an error message prints it, to `significant` significant digits ("%g").
inline std::string message_number(double x, int significant) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", significant, x);
    return buf;
}

/// A physically impossible or inconsistent parameter. `key` is the name of the
/// offending field as the case file spells it (e.g. "cap_height"), so that the I/O
/// layer can point at the file and line; the message gives the valid range.
class ParameterError : public std::invalid_argument {
  public:
    ParameterError(std::string key, const std::string& message)
        : std::invalid_argument(message), key_(std::move(key)) {}
    const std::string& key() const { return key_; }

  private:
    std::string key_;
};

/// A computation that cannot give a trustworthy result (an unstable scheme, a
/// non-finite state). Never printed as a result: the CLI reports it and exits non-zero.
class ComputationError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

} // namespace rockshed
