# Fails when docs/manifest-reference.md differs from what the plugins and
# the core declare now, and says how to update it.
cmake_minimum_required(VERSION 3.16)
execute_process(COMMAND sh "${SCRIPT}" "${CLI}" OUTPUT_FILE "${OUT}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${SCRIPT} failed (${rc})")
endif()
file(READ "${OUT}" fresh)
file(READ "${COMMITTED}" committed)
if(NOT fresh STREQUAL committed)
  message(FATAL_ERROR "docs/manifest-reference.md is out of date: a plugin's or the core's parameters changed.\n"
                      "Update it with:  docs/generate-manifest-reference.sh <build>/bin/aidrl > docs/manifest-reference.md\n"
                      "(the fresh copy is ${OUT}; diff -u the two to see what changed)")
endif()
message(STATUS "docs/manifest-reference.md matches the schemas")
