# rockshed::studies — the workflows over the model and the DEM (the model-against-DEM
# check, the Vσ calibration, the batch and its sweeps, speed against error, the
# thickness study of the slab load) as
# functions over structs that return result structs. Depends on core and dem only: it
# never parses, prints, writes files or exits.
add_library(rockshed_studies STATIC
  scene_case.cpp
  model_vs_dem.cpp
  check.cpp
  calibration.cpp
  batch.cpp
  speed_error.cpp
  ensemble.cpp
  slab_study.cpp
  sample_distribution.cpp
  comparison.cpp
  posture_warnings.cpp
)
add_library(rockshed::studies ALIAS rockshed_studies)
target_include_directories(rockshed_studies
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rockshed_studies PUBLIC rockshed::core rockshed::dem PRIVATE rockshed::warnings)
