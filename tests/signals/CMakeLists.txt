# Stopping on signals and leaving the plant safe: the CLI's commands against
# aidrl-rig-emulator in real time (SIGINT, SIGTERM, SIGHUP at seeded random
# moments), and the host's closing of plant instances with a fixture plant
# that logs every safe_stop and destroy. All test names start "signals/".
if(NOT TARGET aidrl-rig-emulator OR NOT TARGET aidrl_rig_test_support)
  message(WARNING "signals: no rig emulator, so the signal tests are skipped")
  return()
endif()

# The fixture plant, three ways: real-time, simulator, and one whose info()
# the host refuses after create() succeeded.
set(AIDRL_TEST_CLOSING_PLANT_DIR "${CMAKE_BINARY_DIR}/test_plugins_closing")
unset(AIDRL_INSTALL_PLUGIN_DIR)
foreach(variant IN ITEMS realtime simulator bad_info)
  aidrl_add_plugin(closing_${variant} SOURCES closing_plant_plugin.cpp)
  set_target_properties(aidrl_closing_${variant} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${AIDRL_TEST_CLOSING_PLANT_DIR}")
endforeach()
target_compile_definitions(aidrl_closing_realtime PRIVATE CLOSING_PLANT_NAME="closing_realtime"
  CLOSING_PLANT_FLAGS=AIDRL_PLANT_FLAG_REALTIME CLOSING_PLANT_BAD_INFO=0)
target_compile_definitions(aidrl_closing_simulator PRIVATE CLOSING_PLANT_NAME="closing_simulator"
  CLOSING_PLANT_FLAGS=AIDRL_PLANT_FLAG_SIMULATOR CLOSING_PLANT_BAD_INFO=0)
target_compile_definitions(aidrl_closing_bad_info PRIVATE CLOSING_PLANT_NAME="closing_bad_info"
  CLOSING_PLANT_FLAGS=AIDRL_PLANT_FLAG_REALTIME CLOSING_PLANT_BAD_INFO=1)

add_executable(test_signals test_signals.cpp test_plant_closing.cpp test_output_files.cpp)
target_link_libraries(test_signals PRIVATE aidrl_core aidrl_rig_test_support aidrl_test_support
                      Catch2::Catch2WithMain)
target_compile_options(test_signals PRIVATE ${AIDRL_WARNINGS})
target_compile_definitions(test_signals PRIVATE
  AIDRL_TEST_CLI="$<TARGET_FILE:aidrl>"
  AIDRL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AIDRL_TEST_CLOSING_PLANT_DIR="${AIDRL_TEST_CLOSING_PLANT_DIR}")
add_dependencies(test_signals aidrl aidrl-rig-emulator aidrl_serial_rig aidrl_p_controller aidrl_pi_controller
  aidrl_double_tank aidrl_ppo aidrl_closing_realtime aidrl_closing_simulator aidrl_closing_bad_info)
catch_discover_tests(test_signals TEST_PREFIX "signals/" PROPERTIES TIMEOUT 120)
