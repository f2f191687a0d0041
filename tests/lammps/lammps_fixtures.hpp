#pragma once
// The small scene of the DEM tests (tests/dem/scene_fixtures.hpp) as the LAMMPS tests
// export it, and the text helpers they parse the folder with.
#include "dem/scene_fixtures.hpp"
#include "rockshed/dem/world.hpp"
#include "rockshed/lammps/export.hpp"

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace rockshed::test {

inline dem::SceneParams lammps_scene() {
    return small_scene(dem::LoadingMode::FreeFall, 4.0);
}

inline const std::string& run_file(const lammps::ExportedRun& run, const std::string& name) {
    for (const lammps::RunFile& f : run.files)
        if (f.name == name)
            return f.text;
    throw std::invalid_argument("no file " + name + " in the export");
}

/// The whitespace-separated words of each line of `text` that starts with `first`.
inline std::vector<std::vector<std::string>> lines_starting(const std::string& text,
                                                            const std::string& first) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::istringstream words(line);
        std::vector<std::string> w;
        for (std::string x; words >> x;)
            w.push_back(x);
        if (!w.empty() && w.front() == first)
            out.push_back(w);
    }
    return out;
}

/// The lines of a section of a LAMMPS data file ("Atoms", "Molecules"), split in words.
inline std::vector<std::vector<std::string>> data_section(const std::string& text,
                                                          const std::string& name) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(text);
    bool inside = false;
    for (std::string line; std::getline(in, line);) {
        if (!inside) {
            inside = line.rfind(name, 0) == 0;
            if (inside)
                std::getline(in, line); // the blank line after the header
            continue;
        }
        if (line.empty())
            break;
        std::istringstream words(line);
        std::vector<std::string> w;
        for (std::string x; words >> x;)
            w.push_back(x);
        out.push_back(w);
    }
    return out;
}

} // namespace rockshed::test
