# Runs check_layering.cmake on bad_tree/, a miniature project that breaks
# each rule once, and checks that every break is reported by file and that
# nothing allowed (a plugin including a libs/ header) is.
#   cmake -DSCRIPT=<check_layering.cmake> -DTREE=<bad_tree> -P check_layering_selftest.cmake
execute_process(COMMAND "${CMAKE_COMMAND}" -DROOT=${TREE} -P "${SCRIPT}"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(text "${out}${err}")
if(code EQUAL 0)
  message(FATAL_ERROR "check_layering passed a tree that breaks every rule:\n${text}")
endif()
set(expected
  "abi/include/aidrl/plugin.h: includes <aidrl/core/session.hpp> \\(core/\\)"
  "libs/model/model.cpp: includes <aidrl/core/params.hpp> \\(core/\\)"
  "plugins/first/first.cpp: includes <aidrl/aidrl.h> \\(capi/\\)"
  "plugins/first/first.cpp: includes \"second_helper.hpp\", which is neither in plugins/first/ nor in libs/"
  "plugins/first/CMakeLists.txt: refers to plugin second"
  "core/src/host.cpp: includes <aidrl/aidrl_callbacks.h> \\(capi/\\)"
  "layering: 6 violation\\(s\\)")
foreach(line IN LISTS expected)
  if(NOT text MATCHES "${line}")
    message(FATAL_ERROR "check_layering did not report '${line}'; it said:\n${text}")
  endif()
endforeach()
if(text MATCHES "model.hpp")
  message(FATAL_ERROR "check_layering refused a plugin's include of a libs/ header:\n${text}")
endif()
message(STATUS "check_layering reports each of the 6 breaks of bad_tree/")
