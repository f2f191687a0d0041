#include "rockshed/io/output_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace rockshed::io {

void write_file_atomically(const std::string& path, const std::string& content) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    std::error_code status_ec;
    const fs::file_status status = fs::status(target, status_ec);
    if (fs::is_directory(status))
        throw std::runtime_error(fmt::format("cannot write {}: it is a directory", path));
    if (fs::exists(status) && !fs::is_regular_file(status)) {
        // A device or a pipe (/dev/null, /dev/stdout, a FIFO): written in place, never
        // replaced by a rename (which would turn /dev/null into a regular file).
        std::ofstream out(target, std::ios::binary);
        out << content;
        out.flush();
        if (!out) throw std::runtime_error(fmt::format("cannot write {}: write failed", path));
        return;
    }
    const fs::path tmp = target.parent_path() /
                         fmt::format(".{}.tmp.{}", target.filename().string(), ::getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error(fmt::format("cannot write {}: {}", path, std::strerror(errno)));
        out << content;
        out.flush();
        if (!out) {
            std::error_code ignore;
            fs::remove(tmp, ignore);
            throw std::runtime_error(fmt::format("cannot write {}: write failed", path));
        }
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        std::error_code ignore;
        fs::remove(tmp, ignore);
        throw std::runtime_error(fmt::format("cannot write {}: {}", path, ec.message()));
    }
}

double finite_or_throw(double value, const char* what) {
    if (!std::isfinite(value))
        throw std::runtime_error(fmt::format("internal error: {} is not finite; no report written", what));
    return value;
}

} // namespace rockshed::io
