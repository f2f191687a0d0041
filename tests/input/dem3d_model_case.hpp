#pragma once
// The model part of a 3D case, shared by the tests of the 3D case reader
// (tests/input/test_dem3d_case_reader.cpp) and of the 3D scene's field table
// (tests/lammps/test_scene3d_fields.cpp): a capped cylinder D = 1 m of 2000 kg at 6.26 m/s
// (H = 2 m) on T = 0.9 m, in lines 1-13; [dem.scene3d] keys follow from line 14.
#include <string>

namespace rockshed::test {

inline const std::string dem3d_model_case = R"([block]
mass = 2000.0
dimension = "3d"
shape = "cap"
diameter = 1.0
cap_radius = 0.8
cap_height = 0.175
[impact]
velocity = 6.26
[cushion]
density = 1600.0
wave_speed = 154.0
thickness = 0.9
)";

} // namespace rockshed::test
