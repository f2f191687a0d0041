#pragma once
// One file of a LAMMPS run folder (the 2D export and the 3D scene write the same kind).
#include <string>

namespace rockshed::lammps {

/// One file of the run folder.
struct RunFile {
    std::string name; ///< relative to the folder
    std::string text;
};

} // namespace rockshed::lammps
