# Tests of `aidrl report` (ctest -R report/): the control metrics against
# hand computations, the merging of run folders, and a tiny experiment
# trained and reported end to end.
add_executable(test_report
  report_test_support.cpp
  test_metrics.cpp
  test_merge.cpp
  test_end_to_end.cpp)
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
catch_discover_tests(test_report TEST_PREFIX "report/")
