#pragma once
// DEM particle snapshots for ParaView (VTK file formats, "XML File Formats",
// UnstructuredGrid).

#include "rockshed/dem/scene.hpp"

#include <string>

namespace rockshed::report {

/// A particle snapshot as a VTK XML UnstructuredGrid (.vtu): one vertex cell per disc,
/// point data radius, velocity (vector), stress (σxx, σyy, σxy), mean_stress, body, kind.
std::string vtk_unstructured_grid(const dem::ParticleSnapshot& snap);

} // namespace rockshed::report
