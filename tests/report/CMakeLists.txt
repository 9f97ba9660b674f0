# Tests of `aidrl report` (ctest -R report/): the control metrics against
# hand computations, the merging of run folders, and a tiny experiment
# trained and reported end to end.
add_executable(test_report
  report_test_support.cpp
  test_metrics.cpp
  test_metrics_multi.cpp
  test_merge.cpp
  test_old_and_multi_logs.cpp
  test_end_to_end.cpp
  test_units_and_outputs.cpp)
target_link_libraries(test_report PRIVATE aidrl_core Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_options(test_report PRIVATE ${AIDRL_WARNINGS})
target_compile_definitions(test_report PRIVATE
  AIDRL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AIDRL_TEST_CLI="$<TARGET_FILE:aidrl>")
# The end-to-end test trains with the real plugins, found in the build tree.
add_dependencies(test_report aidrl)
foreach(plugin IN ITEMS aidrl_double_tank aidrl_p_controller aidrl_ppo)
  if(TARGET ${plugin})
    add_dependencies(test_report ${plugin})
  endif()
endforeach()
# The plant in °C and % of the unit tests (celsius_plant.c), built as real
# plugins are, into a folder of its own (aidrl_add_plugin() installs what it
# builds when AIDRL_INSTALL_PLUGIN_DIR is set; a fixture must not be).
set(AIDRL_REPORT_FIXTURE_DIR "${CMAKE_BINARY_DIR}/report_fixtures")
unset(AIDRL_INSTALL_PLUGIN_DIR)
aidrl_add_plugin(report_celsius SOURCES celsius_plant.c)
target_link_libraries(aidrl_report_celsius PRIVATE m)
set_target_properties(aidrl_report_celsius PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${AIDRL_REPORT_FIXTURE_DIR}")
add_dependencies(test_report aidrl_report_celsius)
target_compile_definitions(test_report PRIVATE AIDRL_REPORT_FIXTURE_DIR="${AIDRL_REPORT_FIXTURE_DIR}")
catch_discover_tests(test_report TEST_PREFIX "report/")
