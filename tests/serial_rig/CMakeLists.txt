# Tests of the serial_rig driver and its emulator: the protocol's pure
# functions, the transport on a bare pty, and the driver and the plugin
# against aidrl-rig-emulator (lock-step, so nothing waits for a real 2 s
# sample). All test names contain "rig": ctest -R rig runs them.

add_executable(test_rig_protocol test_rig_protocol.cpp test_serial_port.cpp)
target_link_libraries(test_rig_protocol PRIVATE aidrl_serial_rig_driver Catch2::Catch2WithMain)
target_compile_options(test_rig_protocol PRIVATE ${AIDRL_WARNINGS})
catch_discover_tests(test_rig_protocol)

if(NOT TARGET aidrl-rig-emulator)
  message(WARNING "serial_rig: no emulator, so the driver tests are skipped")
  return()
endif()

add_library(aidrl_rig_test_support STATIC emulator_process.cpp)
target_include_directories(aidrl_rig_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(aidrl_rig_test_support PUBLIC aidrl::rig_protocol aidrl_sdk aidrl_test_support)
target_compile_definitions(aidrl_rig_test_support PUBLIC AIDRL_RIG_EMULATOR="$<TARGET_FILE:aidrl-rig-emulator>")
target_compile_options(aidrl_rig_test_support PRIVATE ${AIDRL_WARNINGS})
add_dependencies(aidrl_rig_test_support aidrl-rig-emulator)

# The driver linked directly, so that its counters can be checked; its
# parameters come from the one plugin host with the plugin loaded (its schema).
if(TARGET aidrl_core)
  add_executable(test_rig_driver test_rig_driver.cpp test_rig_faults.cpp test_rig_client.cpp)
  target_link_libraries(test_rig_driver PRIVATE aidrl_serial_rig_driver aidrl_rig_test_support aidrl_core
                        aidrl::double_tank_model Catch2::Catch2WithMain)
  target_compile_definitions(test_rig_driver PRIVATE AIDRL_SERIAL_RIG_PLUGIN="$<TARGET_FILE:aidrl_serial_rig>")
  target_compile_options(test_rig_driver PRIVATE ${AIDRL_WARNINGS})
  add_dependencies(test_rig_driver aidrl_serial_rig)
  catch_discover_tests(test_rig_driver)
endif()

# The plugin loaded by the one plugin host (aidrl::PluginHost, in the core)
# as the core loads it.
if(TARGET aidrl_core)
  add_executable(test_serial_rig_abi test_serial_rig_abi.cpp)
  target_link_libraries(test_serial_rig_abi PRIVATE aidrl_rig_test_support aidrl_core aidrl_test_support
                        Catch2::Catch2WithMain)
  target_compile_definitions(test_serial_rig_abi PRIVATE AIDRL_SERIAL_RIG_PLUGIN="$<TARGET_FILE:aidrl_serial_rig>")
  target_compile_options(test_serial_rig_abi PRIVATE ${AIDRL_WARNINGS})
  add_dependencies(test_serial_rig_abi aidrl_serial_rig)
  catch_discover_tests(test_serial_rig_abi)

  add_test(NAME serial_rig_exports_only_entry
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DPLUGIN=$<TARGET_FILE:aidrl_serial_rig>
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/../double_tank/check_exports.cmake")
endif()
