# The README's printed output of a command is what the binary prints: runs ARGS in
# SOURCE_DIR and compares stdout with the block after "$ rockshed ARGS" in README.md.
# Usage: cmake -DROCKSHED=bin -DSOURCE_DIR=dir -DARGS="impact;examples/x.toml" -P readme_example.cmake
file(READ ${SOURCE_DIR}/README.md readme)
string(REPLACE ";" " " shown "${ARGS}")
string(FIND "${readme}" "$ rockshed ${shown}\n" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md shows no '$ rockshed ${shown}'")
endif()
string(LENGTH "$ rockshed ${shown}\n" head)
math(EXPR at "${at} + ${head}")
string(SUBSTRING "${readme}" ${at} -1 rest)
string(FIND "${rest}" "```" end)
string(SUBSTRING "${rest}" 0 ${end} expected)
execute_process(COMMAND ${ROCKSHED} ${ARGS} WORKING_DIRECTORY ${SOURCE_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rockshed ${shown} failed: ${err}")
endif()
if(NOT out STREQUAL expected)
  message(FATAL_ERROR "README.md shows another output of 'rockshed ${shown}' than the binary prints:\n${out}")
endif()
message(STATUS "README.md shows the output of 'rockshed ${shown}'")
