# The real double-tank rig: the serial_rig plant plugin (a real-time device
# driver over termios) and aidrl-rig-emulator, a rig on a pseudo-terminal.
#
# Layers, each its own library so that tests link exactly what ships:
#   aidrl_rig_protocol       framing, CRC-8, dialect templates, line reassembly
#                            (no I/O; shared by driver, emulator and tests)
#   aidrl_serial_rig_driver  transport (termios, poll, reopen), request/reply
#                            engine, the plant (pacing, calibration, physical
#                            ranges, safe stop), the parameter schema
#   aidrl_serial_rig         the plugin: ABI glue only
#   aidrl_rig_emulator_core  the emulated process, firmware, faults, pty loop

set(_rig_hidden POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_library(aidrl_rig_protocol STATIC rig_protocol.cpp rig_dialect.cpp line_assembler.cpp)
target_include_directories(aidrl_rig_protocol PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(aidrl_rig_protocol PROPERTIES ${_rig_hidden})
target_compile_options(aidrl_rig_protocol PRIVATE ${AIDRL_WARNINGS})

add_library(aidrl_serial_rig_driver STATIC
  serial_port.cpp host_hooks.cpp rig_client.cpp rig_plant.cpp rig_config.cpp physical_range.cpp)
target_link_libraries(aidrl_serial_rig_driver PUBLIC aidrl_rig_protocol aidrl_abi)
set_target_properties(aidrl_serial_rig_driver PROPERTIES ${_rig_hidden})
target_compile_options(aidrl_serial_rig_driver PRIVATE ${AIDRL_WARNINGS})

aidrl_add_plugin(serial_rig SOURCES serial_rig_plugin.cpp LINK aidrl_serial_rig_driver)

# The emulator reuses the double-tank model (RK4, overflow) of the
# simulator plugin, so emulated and simulated physics are the same code.
if(TARGET aidrl_double_tank_model)
  add_library(aidrl_rig_emulator_core STATIC
    emulator/rig_physics.cpp emulator/rig_firmware.cpp emulator/fault_plan.cpp
    emulator/pty_line.cpp emulator/emulator_loop.cpp)
  target_include_directories(aidrl_rig_emulator_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/emulator")
  target_link_libraries(aidrl_rig_emulator_core PUBLIC aidrl_rig_protocol aidrl_double_tank_model)
  target_compile_options(aidrl_rig_emulator_core PRIVATE ${AIDRL_WARNINGS})

  add_executable(aidrl-rig-emulator emulator/emulator_main.cpp)
  target_link_libraries(aidrl-rig-emulator PRIVATE aidrl_rig_emulator_core CLI11::CLI11)
  target_compile_options(aidrl-rig-emulator PRIVATE ${AIDRL_WARNINGS})
  set_target_properties(aidrl-rig-emulator PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  install(TARGETS aidrl-rig-emulator RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
else()
  message(WARNING "serial_rig: plugins/double_tank is not built, so aidrl-rig-emulator and its tests are skipped")
endif()
