# rockshed::input — the case file (one parse, the schema that knows every table and key,
# units, plausibility, a reader per part), the data tables and the case tables. toml++ is
# used here only.
add_library(rockshed_input STATIC
  toml_reader.cpp
  toml_syntax.cpp
  case_schema.cpp
  case_schema_check.cpp
  case_file.cpp
  case_reader.cpp
  settings_fields.cpp
  cushion_sources.cpp
  design_scenario.cpp
  plausibility.cpp
  dem_case_reader.cpp
  dem_run_case_reader.cpp
  dem3d_case_reader.cpp
  study_reader.cpp
  data_table.cpp
  # the inputs of the workflows (rockshed::studies): batch cases and case tables
  study_batch.cpp
  case_table.cpp
  speed_error_scenes.cpp
)
add_library(rockshed::input ALIAS rockshed_input)
target_include_directories(rockshed_input
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rockshed_input
  PUBLIC rockshed::core rockshed::dem rockshed::lammps rockshed::studies rockshed::files tomlplusplus::tomlplusplus
  PRIVATE fmt::fmt rockshed::warnings)
target_compile_definitions(rockshed_input PRIVATE ROCKSHED_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
