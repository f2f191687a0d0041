#pragma once
// Shared by the benchmark programs: the CPU model (the median of repeated timings is
// core's, rockshed/core/statistics.hpp).
#include "rockshed/core/statistics.hpp"

#include <fstream>
#include <string>

namespace rockshed::bench {

inline std::string cpu_model() {
    std::ifstream f("/proc/cpuinfo");
    for (std::string line; std::getline(f, line);)
        if (line.rfind("model name", 0) == 0)
            return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

} // namespace rockshed::bench
