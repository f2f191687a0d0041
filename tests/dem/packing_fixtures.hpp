#pragma once
// A small packed box shared by the packing tests (packed once per test executable).
#include "rockshed/dem/packing.hpp"

#include <cstdint>
#include <sstream>
#include <string>

namespace rockshed::test {

// A small box (W = 0.6 m, T = 0.2 m, ~50 clumps) so the suite stays fast.
inline dem::PackingParams small_box(std::uint64_t seed = 1) {
    dem::PackingParams p;
    p.width = 0.6;
    p.thickness = 0.2;
    p.interior_margin = 0.04;
    p.seed = seed;
    return p;
}

inline const dem::Packing& small_packing() {
    static const dem::Packing pk = dem::generate_packing(small_box());
    return pk;
}

// The packing's text without its wall-clock line (runtime_s differs from run to run).
inline std::string text_without_runtime(const dem::Packing& pk) {
    std::istringstream in(dem::packing_to_text(pk));
    std::string out;
    for (std::string line; std::getline(in, line);)
        if (line.rfind("report runtime_s", 0) != 0)
            out += line + "\n";
    return out;
}

// The packing's text with line `n` (1-based) replaced.
inline std::string with_line(const dem::Packing& pk, int n, const std::string& line) {
    std::istringstream in(dem::packing_to_text(pk));
    std::string out;
    int k = 0;
    for (std::string l; std::getline(in, l);)
        out += (++k == n ? line : l) + "\n";
    return out;
}

} // namespace rockshed::test
