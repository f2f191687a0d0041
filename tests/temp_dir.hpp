#pragma once
// A fresh folder of the test process's own in the system's temporary folder: a unique
// name (mkdtemp), so that two build trees or two suites testing at once never share one,
// removed with everything in it when the process ends.

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

namespace rockshed::test {

namespace detail {
inline std::vector<std::filesystem::path>& temp_dirs() {
    static std::vector<std::filesystem::path> dirs;
    return dirs;
}
inline void remove_temp_dirs() {
    for (const auto& d : temp_dirs()) {
        std::error_code ec;
        std::filesystem::remove_all(d, ec);
    }
}
} // namespace detail

/// A new, empty folder `rockshed-test-<label>-XXXXXX` (removed at exit).
inline std::filesystem::path unique_temp_dir(const std::string& label) {
    static std::mutex m;
    const std::lock_guard lock(m);
    std::string pattern =
        (std::filesystem::temp_directory_path() / ("rockshed-test-" + label + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr)
        throw std::runtime_error("cannot create a temporary folder " + pattern);
    if (detail::temp_dirs().empty())
        std::atexit(detail::remove_temp_dirs);
    detail::temp_dirs().emplace_back(pattern);
    return pattern;
}

} // namespace rockshed::test
