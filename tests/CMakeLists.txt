# doctest's package (found in the top-level CMakeLists.txt) ships doctest_discover_tests
# in the module beside its config file.
include(${doctest_DIR}/doctest.cmake)

# rockshed_add_test_suite(NAME sources... LIBS libs...) — one doctest executable per
# module, each test case registered with CTest. Tests write only into folders of their own
# (tests/temp_dir.hpp), never into fixed names in the system's temporary folder.
# doctest's main, compiled once for every suite.
add_library(rockshed_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(rockshed_doctest_main PRIVATE doctest::doctest rockshed::warnings)

function(rockshed_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} $<TARGET_OBJECTS:rockshed_doctest_main> ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} doctest::doctest fmt::fmt rockshed::warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    ROCKSHED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  doctest_discover_tests(${name} TEST_PREFIX "${name}: ")
endfunction()

add_subdirectory(core)
add_subdirectory(dem)
add_subdirectory(lammps)
add_subdirectory(studies)
add_subdirectory(files)
add_subdirectory(input)
add_subdirectory(report)
add_subdirectory(plot)
add_subdirectory(cli)

# CTest splits a test's name at ';': a doctest case named with one would be registered
# under broken names and never run. Every suite's case names are checked here.
add_test(NAME "test case names have no semicolon"
         COMMAND sh -c "for b in \"$@\"; do \"$b\" --list-test-cases --no-intro=true --no-version=true | grep -n ';' && exit 1; done; exit 0"
                 sh $<TARGET_FILE:test_core> $<TARGET_FILE:test_dem> $<TARGET_FILE:test_studies>
                    $<TARGET_FILE:test_input> $<TARGET_FILE:test_report> $<TARGET_FILE:test_files> $<TARGET_FILE:test_plot>
                    $<TARGET_FILE:test_lammps>)
