# Tests of the MATLAB export (write_matlab_export) and of OctaveController,
# which runs it in octave-cli. Without octave-cli only the tests that do not
# start it run, and one test says what is skipped.
add_executable(test_matlab_export
  "${CMAKE_CURRENT_SOURCE_DIR}/test_matlab_support.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/test_matlab_export.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/test_matlab_faults.cpp")
target_link_libraries(test_matlab_export PRIVATE aidrl_core Catch2::Catch2WithMain)
target_compile_options(test_matlab_export PRIVATE ${AIDRL_WARNINGS})
find_program(AIDRL_OCTAVE_CLI octave-cli)
math(EXPR matlab_timeout "120 * ${AIDRL_TEST_TIMEOUT_SCALE}")
if(AIDRL_OCTAVE_CLI)
  catch_discover_tests(test_matlab_export TEST_PREFIX "export/" PROPERTIES TIMEOUT ${matlab_timeout})
else()
  message(STATUS "octave-cli not found: the MATLAB export's tests in Octave are skipped (apt-get install octave)")
  catch_discover_tests(test_matlab_export TEST_PREFIX "export/" TEST_SPEC "~[octave]" PROPERTIES TIMEOUT ${matlab_timeout})
  add_test(NAME export/matlab_in_octave
    COMMAND sh -c "echo 'skipped: octave-cli not found; install octave (scripts/packages.txt) to run the MATLAB export in Octave'; exit 77")
  set_tests_properties(export/matlab_in_octave PROPERTIES SKIP_RETURN_CODE 77)
endif()
