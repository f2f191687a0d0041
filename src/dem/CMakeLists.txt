# rockshed::dem — the embedded 2D DEM (issue 4). Depends on rockshed::core only:
# it never parses TOML, prints or exits; it returns result structs and throws.
add_library(rockshed_dem STATIC
  benchmark.cpp
  body.cpp
  cell_list.cpp
  disc_geometry.cpp
  packing.cpp
  packing_io.cpp
  world.cpp
)
add_library(rockshed::dem ALIAS rockshed_dem)
target_include_directories(rockshed_dem
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rockshed_dem PUBLIC rockshed::core PRIVATE rockshed::warnings)
include(${CMAKE_CURRENT_SOURCE_DIR}/scenes.cmake OPTIONAL) # issue 5: scenes, probes, calibration
