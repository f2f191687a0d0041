#pragma once
// The 3D DEM scene of a case, run by LAMMPS (docs/lammps-3d.md): the block of revolution
// ([block] with dimension = "3d"), its mass and v0 ([block], [impact]), the cushion
// thickness T ([cushion] thickness) and the optional [dem.scene3d] table (box, grains,
// contact law, run, probes). docs/case-keys.md lists its keys. Errors: "FILE:LINE: [table]
// key: what"; the ranges are Scene3dDefinition::validate()'s.
#include "rockshed/input/case.hpp"
#include "rockshed/lammps/scene3d.hpp"

#include <string>
#include <vector>

namespace rockshed::input {

struct Dem3dCase {
    Case model;                       ///< the analytical case (same block, impact, cushion)
    lammps::Scene3dDefinition scene;  ///< validated
    std::vector<std::string> choices; ///< what was derived and why (printed, reported)
    std::vector<std::string> warnings;
};

class CaseDocument; // input/case_file.hpp

/// Whether the case's block is 3D ([block] dimension = "3d").
bool is_3d_case(const Case& c);

/// The 3D scene of a parsed case on its model part; throws InputError naming file, line
/// and key (a 2D case is refused at [block] dimension). A command reads it as the dem3d
/// part of read_case_file (input/case_file.hpp).
Dem3dCase read_dem3d_case(const CaseDocument& doc, Case model);

} // namespace rockshed::input
