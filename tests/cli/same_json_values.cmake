# Runs two commands that write JSON and checks that each of KEYS has the same value in
# both, at every occurrence (the text after "KEY": up to the end of the line), and that the first output
# matches EXPECT (a regex, optional).
# Usage: cmake -DCMD1="a;b" -DCMD2="c;d" -DKEYS="k1;k2" [-DEXPECT=regex] -P same_json_values.cmake
execute_process(COMMAND ${CMD1} RESULT_VARIABLE rc1 OUTPUT_VARIABLE out1 ERROR_VARIABLE err1)
execute_process(COMMAND ${CMD2} RESULT_VARIABLE rc2 OUTPUT_VARIABLE out2 ERROR_VARIABLE err2)
if(NOT rc1 EQUAL 0 OR NOT rc2 EQUAL 0)
  message(FATAL_ERROR "a command failed: ${err1} ${err2}")
endif()
foreach(key IN LISTS KEYS)
  string(REGEX MATCHALL "\"${key}\": [^\n]*" v1 "${out1}")
  string(REGEX MATCHALL "\"${key}\": [^\n]*" v2 "${out2}")
  if(v1 STREQUAL "")
    message(FATAL_ERROR "no ${key} in the first output: ${out1}")
  endif()
  if(NOT v1 STREQUAL v2)
    message(FATAL_ERROR "${key} differs: '${v1}' against '${v2}'")
  endif()
  message(STATUS "same: ${v1}")
endforeach()
if(DEFINED EXPECT AND NOT out1 MATCHES "${EXPECT}")
  message(FATAL_ERROR "the first output does not match '${EXPECT}': ${out1}")
endif()
