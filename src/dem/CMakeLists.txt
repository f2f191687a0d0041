# rockshed::dem — the embedded 2D DEM. Depends on rockshed::core only: it never
# parses TOML, prints, writes files or exits; it returns result structs and throws.
add_library(rockshed_dem STATIC
  # the engine: bodies of discs, contact law, neighbour search, the world's step
  body.cpp
  cell_list.cpp
  contact_law.cpp
  disc_geometry.cpp
  time_step.cpp
  world.cpp
  guards.cpp
  # the cushion: deposition, and the packing as text
  packing.cpp
  packing_io.cpp
  packing_fields.cpp
  benchmark.cpp
  # block scenes: the block of discs, the runs and their read-outs, Vσ calibration
  scene.cpp
  scene_fields.cpp
  scene_run.cpp
  scene_samples.cpp
  scene_block.cpp
  polygon.cpp
  probes.cpp
  calibration.cpp
)
add_library(rockshed::dem ALIAS rockshed_dem)
target_include_directories(rockshed_dem
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rockshed_dem PUBLIC rockshed::core PRIVATE rockshed::warnings)
