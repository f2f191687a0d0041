cmake_minimum_required(VERSION 3.25)
project(rockshed VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Impact force of falling rocks on the granular cushion of a rock shed")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROCKSHED_BUILD_TESTS "Build the doctest suites and example checks" ON)
option(ROCKSHED_BUILD_BENCHMARKS "Build the benchmark programs in bench/" OFF)
option(ROCKSHED_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI turns it on)" OFF)
option(ROCKSHED_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROCKSHED_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)

# The libraries, all from Debian packages (no vendored copies, no downloads).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED)
find_package(tomlplusplus 3.3 REQUIRED)
find_package(fmt 9 REQUIRED)
if(ROCKSHED_BUILD_TESTS)
  find_package(doctest 2.4 REQUIRED)
endif()

# Warnings (and sanitizers) as an interface target every rockshed target links.
add_library(rockshed_warnings INTERFACE)
add_library(rockshed::warnings ALIAS rockshed_warnings)
target_compile_options(rockshed_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
  # GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(ROCKSHED_WARNINGS_AS_ERRORS)
  target_compile_options(rockshed_warnings INTERFACE -Werror)
endif()
if(ROCKSHED_SANITIZE)
  target_compile_options(rockshed_warnings INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(rockshed_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(src/core)
add_subdirectory(src/dem)
add_subdirectory(src/lammps)
add_subdirectory(src/studies)
add_subdirectory(src/files)
add_subdirectory(src/input)
add_subdirectory(src/report)
add_subdirectory(src/plot)
add_subdirectory(src/cli)

if(ROCKSHED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROCKSHED_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(ROCKSHED_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
