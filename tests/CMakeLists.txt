# doctest's package (found in the top-level CMakeLists.txt) ships doctest_discover_tests
# in the module beside its config file.
include(${doctest_DIR}/doctest.cmake)

# rockshed_add_test_suite(NAME sources... LIBS libs...) — one doctest executable per
# module, each test case registered with CTest.
function(rockshed_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${PROJECT_SOURCE_DIR}/tests/doctest_main.cpp ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} doctest::doctest fmt::fmt rockshed::warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    ROCKSHED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  doctest_discover_tests(${name} TEST_PREFIX "${name}: ")
endfunction()

add_subdirectory(core)
add_subdirectory(dem)
add_subdirectory(studies)
add_subdirectory(io)
add_subdirectory(plot)
add_subdirectory(cli)
