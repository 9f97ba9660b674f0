# Tests of the C export (write_c_export, build_c_export), the loader of a
# compiled export (libs/compiled_controller) and the exported_c prior. They
# run the system's C compiler (cc, or $CC), as `aidrl export --verify` does.
add_executable(test_c_export
  "${CMAKE_CURRENT_SOURCE_DIR}/test_c_support.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/test_c_export.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/test_c_build.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/test_c_loader.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/test_c_exported_prior.cpp")
target_link_libraries(test_c_export PRIVATE aidrl_core aidrl::compiled_controller aidrl_test_support
                      Catch2::Catch2WithMain)
target_compile_options(test_c_export PRIVATE ${AIDRL_WARNINGS})
target_compile_definitions(test_c_export PRIVATE
  AIDRL_TEST_BUILD_PLUGIN_DIR="${AIDRL_BUILD_PLUGIN_DIR}"
  AIDRL_TEST_CLI="$<TARGET_FILE:aidrl>")
add_dependencies(test_c_export aidrl aidrl_exported_c aidrl_double_tank aidrl_quadruple_tank)
math(EXPR c_export_timeout "180 * ${AIDRL_TEST_TIMEOUT_SCALE}")
catch_discover_tests(test_c_export TEST_PREFIX "export/" PROPERTIES TIMEOUT ${c_export_timeout})
