# Browser test of `rockshed report`: the page renders in headless Chromium, its
# self-check passes with no console errors (finite numbers, unique element ids, every
# text of every figure drawn inside its own clip path and inside its figure's box, every
# table within the page's width at A4 print width, no heading over nothing), every figure has labels (not
# only numbers) and all its texts drawn, the page holds EXPECT (a regex, optional), it
# prints to PDF, and every number on the page (data-key / data-si) equals the same key
# of `rockshed impact --format json`.
# Usage: cmake -DROCKSHED=… -DCHROMIUM=… -DCASE=… -DWORK=… [-DFIGURES=n] [-DEXPECT=regex]
#        -P html_report_check.cmake
file(MAKE_DIRECTORY "${WORK}")
set(html "${WORK}/report.html")
file(REMOVE "${html}")
execute_process(COMMAND "${ROCKSHED}" report "${CASE}" -o "${html}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rockshed report failed: ${err}")
endif()
execute_process(COMMAND "${ROCKSHED}" impact "${CASE}" --format json OUTPUT_VARIABLE json RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rockshed impact --format json failed")
endif()
set(flags --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
          --disable-component-update --disable-sync --enable-logging=stderr --v=0)
# The page is laid out 680 px wide: the width of an A4 page between its 15 mm margins
# (180 mm at 96 px per inch), the narrowest the report is read at (printed); less the
# scroll bar, the check's page is 665 px wide.
execute_process(COMMAND "${CHROMIUM}" ${flags} --window-size=680,1100 --user-data-dir=${WORK}/profile-dom --dump-dom "file://${html}"
                OUTPUT_VARIABLE dom ERROR_VARIABLE log RESULT_VARIABLE rc TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "chromium failed (${rc}): ${log}")
endif()
if(NOT dom MATCHES "data-checked=\"ok\"")
  message(FATAL_ERROR "the page's self-check did not pass")
endif()
# The layout: no text of a figure outside its drawing (a clipped bar label, an axis
# multiplier), no table wider than the page, no heading over nothing.
foreach(check IN ITEMS texts-outside tables-wider empty-headings)
  if(NOT dom MATCHES "data-${check}=\"0\"")
    string(REGEX MATCH "data-${check}=\"[0-9]+\"" found "${dom}")
    message(FATAL_ERROR "layout check ${check} failed: ${found} (${log})")
  endif()
endforeach()
if(log MATCHES "CONSOLE|Uncaught")
  message(FATAL_ERROR "console messages: ${log}")
endif()
# Every figure: labels and numbers, all drawn.
string(REGEX MATCHALL "<figure data-texts=\"[0-9]+\" data-texts-shown=\"[0-9]+\" data-labels=\"[0-9]+\" data-labels-shown=\"[0-9]+\"" figures "${dom}")
list(LENGTH figures nfig)
if(NOT DEFINED FIGURES)
  set(FIGURES 1)
endif()
if(nfig LESS FIGURES)
  message(FATAL_ERROR "expected at least ${FIGURES} checked figures, found ${nfig}")
endif()
foreach(f IN LISTS figures)
  string(REGEX REPLACE ".*data-texts=\"([0-9]+)\" data-texts-shown=\"([0-9]+)\" data-labels=\"([0-9]+)\" data-labels-shown=\"([0-9]+)\"" "\\1;\\2;\\3;\\4" counts "${f}")
  list(GET counts 0 texts)
  list(GET counts 1 shown)
  list(GET counts 2 labels)
  list(GET counts 3 labels_shown)
  if(NOT texts EQUAL shown OR NOT labels EQUAL labels_shown OR labels LESS 3 OR texts LESS 6)
    message(FATAL_ERROR "a figure's texts are not all drawn: ${f}")
  endif()
endforeach()
if(DEFINED EXPECT AND NOT dom MATCHES "${EXPECT}")
  message(FATAL_ERROR "the page does not match '${EXPECT}'")
endif()
# Every number on the page against the JSON.
string(REGEX MATCHALL "data-key=\"[a-z_0-9]+\" data-si=\"[^\"]+\"" pairs "${dom}")
list(LENGTH pairs n)
if(n LESS 10)
  message(FATAL_ERROR "expected the result rows on the page, found ${n}")
endif()
set(checked 0)
foreach(pair IN LISTS pairs)
  string(REGEX REPLACE "data-key=\"([a-z_0-9]+)\" data-si=\"([^\"]+)\"" "\\1" key "${pair}")
  string(REGEX REPLACE "data-key=\"([a-z_0-9]+)\" data-si=\"([^\"]+)\"" "\\2" value "${pair}")
  string(REGEX MATCH "\"${key}\": ([-+0-9.eE]+)" m "${json}")
  if(m)
    if(NOT CMAKE_MATCH_1 STREQUAL value)
      message(FATAL_ERROR "${key}: page ${value}, JSON ${CMAKE_MATCH_1}")
    endif()
    math(EXPR checked "${checked} + 1")
  endif()
endforeach()
if(checked LESS 10)
  message(FATAL_ERROR "only ${checked} page values could be matched to the JSON")
endif()
file(REMOVE "${WORK}/report.pdf")
execute_process(COMMAND "${CHROMIUM}" ${flags} --user-data-dir=${WORK}/profile-pdf --no-pdf-header-footer
                        --print-to-pdf=${WORK}/report.pdf "file://${html}"
                ERROR_VARIABLE log RESULT_VARIABLE rc TIMEOUT 120)
if(EXISTS "${WORK}/report.pdf")
  file(READ "${WORK}/report.pdf" head LIMIT 4 HEX)
endif()
if(NOT head STREQUAL "25504446") # "%PDF"
  message(FATAL_ERROR "printing to PDF failed: ${log}")
endif()
message(STATUS "page renders, self-check ok, ${nfig} figures with every text drawn, ${checked} numbers equal the JSON, prints to PDF")
