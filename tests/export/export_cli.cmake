# `aidrl export` end to end through the CLI, with the real plugins
# (export/export: ...).
add_executable(test_export_cli
  "${CMAKE_CURRENT_SOURCE_DIR}/test_export_cli.cpp"
  "${PROJECT_SOURCE_DIR}/tests/core/test_support.cpp")
target_include_directories(test_export_cli PRIVATE "${PROJECT_SOURCE_DIR}/tests/core")
target_link_libraries(test_export_cli PRIVATE aidrl_core Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_options(test_export_cli PRIVATE ${AIDRL_WARNINGS})
target_compile_definitions(test_export_cli PRIVATE
  AIDRL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AIDRL_TEST_FIXTURE_DIR="${AIDRL_TEST_PLUGIN_DIR}"
  AIDRL_TEST_BUILD_PLUGIN_DIR="${AIDRL_BUILD_PLUGIN_DIR}"
  AIDRL_TEST_CLI="$<TARGET_FILE:aidrl>")
add_dependencies(test_export_cli aidrl aidrl_test_fixtures aidrl_double_tank aidrl_p_controller
                 aidrl_pi_controller aidrl_ppo aidrl_sac aidrl_td3 aidrl_exported_c)
catch_discover_tests(test_export_cli TEST_PREFIX "export/" PROPERTIES TIMEOUT 300)
