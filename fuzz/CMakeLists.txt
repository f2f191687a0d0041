# libFuzzer targets (clang only; ROCKSHED_BUILD_FUZZERS=ON, preset fuzz-clang).
# Every rockshed library is instrumented for coverage (fuzzer-no-link) and built with
# ASan+UBSan; the targets link libFuzzer's main. Run, e.g.:
#   build/fuzz/fuzz/fuzz_case_reader -max_total_time=60 CORPUS_DIR fuzz/corpus/case
# (libFuzzer writes new inputs into the first directory: give it a scratch copy).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ROCKSHED_BUILD_FUZZERS needs clang (libFuzzer); use the fuzz-clang preset")
endif()
target_compile_options(rockshed_warnings INTERFACE
  -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
target_link_options(rockshed_warnings INTERFACE -fsanitize=address,undefined)

foreach(target fuzz_case_reader fuzz_data_table)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE rockshed::input rockshed::warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
