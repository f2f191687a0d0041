#pragma once
// Output files are written whole or not at all: the content goes to a temporary file
// beside the target, which is renamed over it only once it is complete. A failed run
// therefore never leaves a partial file.
#include <string>

namespace rockshed::io {

/// Writes `content` to `path` atomically. Throws std::runtime_error naming the path.
void write_file_atomically(const std::string& path, const std::string& content);

/// Throws std::runtime_error if a number meant for a report is NaN or infinite:
/// non-finite values never reach a report. `what` names the quantity.
double finite_or_throw(double value, const char* what);

} // namespace rockshed::io
