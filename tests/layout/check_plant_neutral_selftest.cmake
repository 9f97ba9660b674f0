# Runs check_plant_neutral.cmake on neutral_bad_tree/, a miniature core/
# and capi/ with a hit of each kind beside text the rule must allow
# (comments in core/, a C API comment citing docs/, words that only
# contain "cm", "V" or "tank", a '"' character literal), and checks that
# exactly the hits are reported, by file and line.
#   cmake -DSCRIPT=<check_plant_neutral.cmake> -DTREE=<neutral_bad_tree> -P check_plant_neutral_selftest.cmake
execute_process(COMMAND "${CMAKE_COMMAND}" -DROOT=${TREE} -P "${SCRIPT}"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(text "${out}${err}")
if(code EQUAL 0)
  message(FATAL_ERROR "check_plant_neutral passed a tree with double-tank text in it:\n${text}")
endif()
set(expected
  "core/src/messages.cpp:7: a string literal names the double tank's unit cm"
  "core/src/messages.cpp:8: a string literal names the double tank's unit V: const char \\*kPump = \"pump at 5 V; full\""
  "core/src/messages.cpp:9: a string literal names a tank"
  "core/src/messages.cpp:10: a string literal names the double tank's tracking set points 2, 6, 9: const char \\*kTrack = \"\\[2, 6, 9, 4, 1\\]\""
  "core/src/messages.cpp:14: a string literal names the double tank's unit cm"
  "capi/include/aidrl/api.h:2: the C API's documentation names the double tank's unit cm"
  "capi/src/api.c:2: a string literal names the double tank's unit V"
  "plant-neutral host: 7 hit\\(s\\)")
foreach(line IN LISTS expected)
  if(NOT text MATCHES "${line}")
    message(FATAL_ERROR "check_plant_neutral did not report '${line}'; it said:\n${text}")
  endif()
endforeach()
message(STATUS "check_plant_neutral reports each of the 7 hits of neutral_bad_tree/ and nothing else")
