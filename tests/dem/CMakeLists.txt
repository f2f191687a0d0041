# The DEM test suite: one file per source unit. The scene tests use small cushions,
# coarse particles and short runs (scene_fixtures.hpp).
rockshed_add_test_suite(test_dem
  SOURCES
    # the engine
    test_contact_law.cpp test_disc_geometry.cpp test_body.cpp test_cell_list.cpp
    test_time_step.cpp test_world.cpp
    # the cushion
    test_packing.cpp test_packing_io.cpp test_packing_fields.cpp test_benchmark.cpp test_guards.cpp
    # block scenes
    test_scene.cpp test_scene_fields.cpp test_scene_run.cpp test_scene_samples.cpp test_polygon.cpp
    test_probes.cpp
    test_calibration.cpp
  LIBS rockshed::dem)

# The DEM examples and error paths through the real binary (progress off with -q).
set(EXAMPLES ${PROJECT_SOURCE_DIR}/examples)
add_test(NAME "example: dem pack dem_small_box"
         COMMAND rockshed dem pack ${EXAMPLES}/dem_small_box.toml --format json --no-cache -q)
set_tests_properties("example: dem pack dem_small_box" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"settled_at_rest\": true")
add_test(NAME "example: dem pack dem_paper_cushion (cached in the build tree)"
         COMMAND ${CMAKE_COMMAND} -E env ROCKSHED_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache
                 $<TARGET_FILE:rockshed> dem pack ${EXAMPLES}/dem_paper_cushion.toml -q)
set_tests_properties("example: dem pack dem_paper_cushion (cached in the build tree)" PROPERTIES
  PASS_REGULAR_EXPRESSION "void ratio +interior 0\\.[0-9]+, box 0\\.[0-9]+ \\(target 0\\.23\\)")
add_test(NAME "cli: dem bench json keys"
         COMMAND rockshed dem bench --case ${EXAMPLES}/dem_small_box.toml --steps 20 --format json -q)
set_tests_properties("cli: dem bench json keys" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"runtime_s\".*\"steps\": 20,.*\"discs\".*\"disc_steps_per_s\".*\"pack_runtime_s\".*\"contacts_per_step\"")
add_test(NAME "cli: dem pack refuses a time step above the limit, naming file, line and key"
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:rockshed>;dem;pack;${CMAKE_CURRENT_SOURCE_DIR}/cases/bad_dem_time_step.toml"
                 "-DEXPECT_STDERR=bad_dem_time_step\\.toml:2: \\[dem\\] time_step: 0\\.001 s exceeds the stability limit 7\\.875e-05 s"
                 "-DMUST_NOT_EXIST="
                 -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_failure.cmake)
