# Fails unless the plugin's dynamic symbol table defines exactly the entry
# symbol. Run as: cmake -DNM=<nm> -DPLUGIN=<file.so> -P check_exports.cmake
execute_process(COMMAND "${NM}" -D --defined-only "${PLUGIN}"
                OUTPUT_VARIABLE listing ERROR_VARIABLE errors RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${PLUGIN}: ${errors}")
endif()
string(REGEX REPLACE "\n$" "" listing "${listing}")
string(REPLACE "\n" ";" lines "${listing}")
set(symbols "")
foreach(line IN LISTS lines)
  # "<address> <type> <name>"; the name is the last field.
  if(line MATCHES "^[0-9a-fA-F]* *[A-Za-z] +([^ ]+)$")
    list(APPEND symbols "${CMAKE_MATCH_1}")
  elseif(NOT line STREQUAL "")
    list(APPEND symbols "unparsed line '${line}'")
  endif()
endforeach()
if(NOT symbols STREQUAL "aidrl_plugin_entry_v1")
  message(FATAL_ERROR "${PLUGIN} exports [${symbols}], expected only aidrl_plugin_entry_v1")
endif()
message(STATUS "${PLUGIN}: exports only aidrl_plugin_entry_v1")
