#pragma once
// Shared by the benchmark programs: the CPU model (the median of repeated timings is
// core's, rockshed/core/statistics.hpp), a file's text, and the generated sections of a
// Markdown document the study programs fill (--doc).
#include "rockshed/core/statistics.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rockshed::bench {

inline std::string cpu_model() {
    std::ifstream f("/proc/cpuinfo");
    for (std::string line; std::getline(f, line);)
        if (line.rfind("model name", 0) == 0)
            return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

/// The bytes of a file; std::runtime_error naming it if it cannot be read.
inline std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw std::runtime_error(path + ": cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// `doc` with the text between "<!-- generated: NAME -->" and "<!-- end generated: NAME
/// -->" replaced by `content`; std::runtime_error naming `path` without that section.
inline std::string replace_section(std::string doc, const std::string& path,
                                   const std::string& name, const std::string& content) {
    const std::string begin = "<!-- generated: " + name + " -->\n";
    const std::string end = "<!-- end generated: " + name + " -->";
    const std::size_t b = doc.find(begin);
    const std::size_t e = b == std::string::npos ? b : doc.find(end, b);
    if (e == std::string::npos)
        throw std::runtime_error(path + ": no section \"" + begin.substr(0, begin.size() - 1) +
                                 " … " + end + "\" to replace");
    doc.replace(b + begin.size(), e - b - begin.size(), content);
    return doc;
}

} // namespace rockshed::bench
