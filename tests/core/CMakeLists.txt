# Tests of the core, the CLI and the plugin ABI, using the real plugins and
# the fixture plugins of tests/fixtures. All are registered with the prefix
# "core/" (ctest -R core/).
if(NOT DEFINED AIDRL_TEST_PLUGIN_DIR)
  message(FATAL_ERROR "tests/core needs tests/fixtures: add fixtures before core in tests/CMakeLists.txt")
endif()

# The ABI header as plain C99 and as C++11, strict: a target each, so a
# header that stops being plain C fails the build, and a test each.
add_executable(test_abi_header_c99 abi_header_c99.c)
target_link_libraries(test_abi_header_c99 PRIVATE aidrl_abi)
set_target_properties(test_abi_header_c99 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(test_abi_header_c99 PRIVATE ${AIDRL_WARNINGS} -Wall -Wextra -Werror -pedantic)
add_test(NAME core/abi_header_c99 COMMAND test_abi_header_c99)

add_executable(test_abi_header_cxx11 abi_header_cxx11.cpp)
target_link_libraries(test_abi_header_cxx11 PRIVATE aidrl_abi)
set_target_properties(test_abi_header_cxx11 PROPERTIES CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(test_abi_header_cxx11 PRIVATE ${AIDRL_WARNINGS} -Wall -Wextra -Werror -pedantic)
add_test(NAME core/abi_header_cxx11 COMMAND test_abi_header_cxx11)

add_executable(test_core
  test_support.cpp
  trainer_support.cpp
  test_reference_evaluation.cpp
  test_cli.cpp
  test_cli_messages.cpp
  test_manifest_errors.cpp
  test_plugin_loading.cpp
  test_plugin_trust.cpp
  test_eval_set_errors.cpp
  test_eval_set_draw.cpp
  test_tune_loops.cpp
  test_input_hardening.cpp
  test_task_mapping.cpp
  test_task_ranges.cpp
  test_trainer.cpp
  test_checkpoints.cpp
  test_realtime_stop.cpp
  test_determinism.cpp
  test_params_io.cpp
  test_safety_and_options.cpp
  test_experiment.cpp
  test_experiment_processes.cpp
  test_offpolicy_resume.cpp
  test_run_locks.cpp
  test_learning.cpp
  test_tracking.cpp)
target_link_libraries(test_core PRIVATE aidrl_core Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_options(test_core PRIVATE ${AIDRL_WARNINGS})
target_compile_definitions(test_core PRIVATE
  AIDRL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AIDRL_TEST_FIXTURE_DIR="${AIDRL_TEST_PLUGIN_DIR}"
  AIDRL_TEST_BUILD_PLUGIN_DIR="${AIDRL_BUILD_PLUGIN_DIR}"
  AIDRL_TEST_CLI="$<TARGET_FILE:aidrl>")
add_dependencies(test_core aidrl aidrl_test_fixtures aidrl_double_tank aidrl_p_controller aidrl_pi_controller aidrl_ppo
                 aidrl_sac aidrl_td3)
catch_discover_tests(test_core TEST_PREFIX "core/")
