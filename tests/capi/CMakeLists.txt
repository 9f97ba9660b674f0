# Tests of the host C API (libaidrl, aidrl.h) and its examples: the header
# rules MATLAB's loadlibrary needs, the boundary's behaviour, the C example
# and the Octave MEX demo against the CLI. Registered as "capi/...".

# --- The header: strict C89, C99 (with the callbacks and plugin.h) and C++11.
# (CMake calls C89 "90": ISO C90 is the same language.)
foreach(std 89 99)
  set(cmake_std ${std})
  if(std EQUAL 89)
    set(cmake_std 90)
  endif()
  add_executable(test_capi_header_c${std} header_c${std}.c)
  target_link_libraries(test_capi_header_c${std} PRIVATE aidrl::aidrl)
  set_target_properties(test_capi_header_c${std} PROPERTIES C_STANDARD ${cmake_std} C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF)
  target_compile_options(test_capi_header_c${std} PRIVATE -Wall -Wextra -Werror -pedantic)
  add_test(NAME capi/header_c${std} COMMAND test_capi_header_c${std})
endforeach()
add_executable(test_capi_header_cxx11 header_cxx11.cpp)
target_link_libraries(test_capi_header_cxx11 PRIVATE aidrl::aidrl)
set_target_properties(test_capi_header_cxx11 PROPERTIES CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(test_capi_header_cxx11 PRIVATE -Wall -Wextra -Werror -pedantic)
add_test(NAME capi/header_cxx11 COMMAND test_capi_header_cxx11)

# The loadlibrary rules by text, and a self-test that each rule fires.
add_test(NAME capi/header_loadlibrary_rules
  COMMAND ${CMAKE_COMMAND} -DHEADER=${PROJECT_SOURCE_DIR}/capi/include/aidrl/aidrl.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_header_rules.cmake)
add_test(NAME capi/header_loadlibrary_rules_selftest
  COMMAND ${CMAKE_COMMAND} -DHEADER=${PROJECT_SOURCE_DIR}/capi/include/aidrl/aidrl.h -DSELFTEST=ON
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_header_rules.cmake)

# Exactly the aidrl_* functions are exported from libaidrl.
add_test(NAME capi/exports_only_the_api
  COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:aidrl_capi>
          -DHEADERS=${PROJECT_SOURCE_DIR}/capi/include/aidrl/aidrl.h$<SEMICOLON>${PROJECT_SOURCE_DIR}/capi/include/aidrl/aidrl_callbacks.h
          -DNM=${CMAKE_NM} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)

# --- The C example (examples/c), built as users build it: C99, no extensions.
add_executable(aidrl_c_example ${PROJECT_SOURCE_DIR}/examples/c/aidrl_example.c)
target_link_libraries(aidrl_c_example PRIVATE aidrl::aidrl m)
set_target_properties(aidrl_c_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  OUTPUT_NAME aidrl_example RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/examples")
target_compile_options(aidrl_c_example PRIVATE ${AIDRL_WARNINGS} -Werror)

# --- The MEX gateway (examples/matlab), built for Octave without mkoctfile
# at build time: a MODULE with Octave's include flags and the .mex suffix;
# the mx* symbols resolve when Octave loads it.
find_program(AIDRL_OCTAVE_CLI octave-cli)
find_program(AIDRL_MKOCTFILE mkoctfile)
set(octave_defs "")
if(AIDRL_OCTAVE_CLI AND AIDRL_MKOCTFILE)
  execute_process(COMMAND ${AIDRL_MKOCTFILE} -p INCFLAGS OUTPUT_VARIABLE incflags
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  separate_arguments(incflags UNIX_COMMAND "${incflags}")
  set(octave_includes "")
  foreach(flag IN LISTS incflags)
    if(flag MATCHES "^-I(.+)$")
      list(APPEND octave_includes "${CMAKE_MATCH_1}")
    endif()
  endforeach()
endif()
if(AIDRL_SANITIZE)
  # Octave itself is not built with ASan: loading an instrumented libaidrl
  # into it would need libasan preloaded. The other tests cover the library.
  foreach(name octave_mex_demo octave_mex_arguments)
    add_test(NAME capi/${name}
      COMMAND sh -c "echo 'skipped: AIDRL_SANITIZE builds do not load into an uninstrumented Octave'; exit 77")
    set_tests_properties(capi/${name} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
elseif(AIDRL_OCTAVE_CLI AND AIDRL_MKOCTFILE AND rc EQUAL 0 AND octave_includes)
  set(AIDRL_MEX_DIR "${CMAKE_BINARY_DIR}/matlab")
  add_library(aidrl_mex MODULE ${PROJECT_SOURCE_DIR}/examples/matlab/aidrl_mex.c)
  target_include_directories(aidrl_mex SYSTEM PRIVATE ${octave_includes})
  target_link_libraries(aidrl_mex PRIVATE aidrl::aidrl)
  target_compile_options(aidrl_mex PRIVATE ${AIDRL_WARNINGS} -Werror)
  set_target_properties(aidrl_mex PROPERTIES PREFIX "" SUFFIX ".mex" OUTPUT_NAME aidrl_mex
    C_STANDARD 99 C_EXTENSIONS OFF LIBRARY_OUTPUT_DIRECTORY "${AIDRL_MEX_DIR}")
  set(octave_defs AIDRL_TEST_OCTAVE="${AIDRL_OCTAVE_CLI}" AIDRL_TEST_MEX_DIR="${AIDRL_MEX_DIR}")
  # Installed to LIBDIR/aidrl/matlab (a binary, so under lib) with the
  # wrappers, so one addpath gives the API; the demos stay in
  # share/aidrl/examples/matlab, beside the manifests they open. RUNPATH
  # $ORIGIN/../.. is LIBDIR, where libaidrl.so is, for any prefix.
  set_target_properties(aidrl_mex PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
  install(TARGETS aidrl_mex LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/aidrl/matlab")
  file(GLOB mex_wrappers "${PROJECT_SOURCE_DIR}/examples/matlab/aidrl_*.m")
  list(FILTER mex_wrappers EXCLUDE REGEX "_demo\\.m$")
  install(FILES ${mex_wrappers} DESTINATION "${CMAKE_INSTALL_LIBDIR}/aidrl/matlab")
else()
  message(STATUS "octave-cli/mkoctfile not found: the Octave MEX demo test is skipped (apt-get install octave-dev)")
  add_test(NAME capi/octave_mex_demo
    COMMAND sh -c "echo 'skipped: octave-cli and mkoctfile not found; install octave-dev (scripts/packages.txt) to run the MEX demo against the CLI'; exit 77")
  # The MEX argument checks (test_mex_arguments.cpp, one test per case) need Octave too.
  add_test(NAME capi/octave_mex_arguments
    COMMAND sh -c "echo 'skipped: octave-cli and mkoctfile not found; install octave-dev (scripts/packages.txt) to run the MEX argument checks'; exit 77")
  set_tests_properties(capi/octave_mex_demo capi/octave_mex_arguments PROPERTIES SKIP_RETURN_CODE 77)
endif()

# --- A fixture plant with two outputs and two inputs in units other than the
# double tank's, in a folder of its own that the tests' manifests name.
set(AIDRL_TEST_TWO_OUTPUT_DIR "${CMAKE_BINARY_DIR}/test_plugins_capi")
unset(AIDRL_INSTALL_PLUGIN_DIR)
aidrl_add_plugin(capi_two_outputs SOURCES two_output_plant_plugin.cpp)
set_target_properties(aidrl_capi_two_outputs PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${AIDRL_TEST_TWO_OUTPUT_DIR}")

# --- The boundary's behaviour and the examples against the CLI (Catch2).
add_executable(test_capi
  support.cpp
  test_capi_handles.cpp
  test_capi_session.cpp
  test_capi_env.cpp
  test_capi_signals.cpp
  test_capi_log.cpp
  test_examples.cpp
  test_mex_arguments.cpp
  test_capi_trust.cpp
  # The queue is internal to libaidrl (hidden); its bound is tested directly.
  ${PROJECT_SOURCE_DIR}/capi/src/log_queue.cpp)
target_include_directories(test_capi PRIVATE ${PROJECT_SOURCE_DIR}/capi/src)
target_link_libraries(test_capi PRIVATE aidrl::aidrl aidrl_core Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_options(test_capi PRIVATE ${AIDRL_WARNINGS})
target_compile_definitions(test_capi PRIVATE
  AIDRL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AIDRL_TEST_CLI="$<TARGET_FILE:aidrl>"
  AIDRL_TEST_C_EXAMPLE="$<TARGET_FILE:aidrl_c_example>"
  AIDRL_TEST_PLANTED_PLUGIN="$<TARGET_FILE:aidrl_planted_double_tank>"
  AIDRL_TEST_TWO_OUTPUT_DIR="${AIDRL_TEST_TWO_OUTPUT_DIR}"
  AIDRL_TEST_VERSION_MAJOR=${PROJECT_VERSION_MAJOR}
  AIDRL_TEST_VERSION_MINOR=${PROJECT_VERSION_MINOR}
  AIDRL_TEST_VERSION_PATCH=${PROJECT_VERSION_PATCH}
  ${octave_defs})
add_dependencies(test_capi aidrl aidrl_c_example aidrl_double_tank aidrl_p_controller aidrl_ppo
  aidrl_planted_double_tank aidrl_capi_two_outputs)
if(TARGET aidrl_mex)
  add_dependencies(test_capi aidrl_mex)
endif()
# Training tests run for minutes under ASan: the timeout scales with the build.
math(EXPR capi_timeout "120 * ${AIDRL_TEST_TIMEOUT_SCALE}")
catch_discover_tests(test_capi TEST_PREFIX "capi/" PROPERTIES TIMEOUT ${capi_timeout})
