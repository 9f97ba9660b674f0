# The controller model and its reference runner against the toolkit's own
# control step, with the real plugins (export/controller_model...).
add_executable(test_controller_model
  "${CMAKE_CURRENT_SOURCE_DIR}/test_controller_model.cpp"
  "${PROJECT_SOURCE_DIR}/tests/core/test_support.cpp")
target_include_directories(test_controller_model PRIVATE "${PROJECT_SOURCE_DIR}/tests/core")
target_link_libraries(test_controller_model PRIVATE aidrl_core Catch2::Catch2WithMain)
target_compile_options(test_controller_model PRIVATE ${AIDRL_WARNINGS})
target_compile_definitions(test_controller_model PRIVATE
  AIDRL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AIDRL_TEST_FIXTURE_DIR="${AIDRL_TEST_PLUGIN_DIR}"
  AIDRL_TEST_BUILD_PLUGIN_DIR="${AIDRL_BUILD_PLUGIN_DIR}"
  AIDRL_TEST_CLI="$<TARGET_FILE:aidrl>")
add_dependencies(test_controller_model aidrl aidrl_test_fixtures aidrl_double_tank aidrl_p_controller
                 aidrl_pi_controller aidrl_ppo aidrl_sac aidrl_td3)
catch_discover_tests(test_controller_model TEST_PREFIX "export/" PROPERTIES TIMEOUT 120)
