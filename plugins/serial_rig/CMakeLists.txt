# The real double-tank rig: the serial_rig plant plugin, a real-time device
# driver over termios. The emulator that stands in for the rig in tests is a
# program, in tools/rig_emulator.
#
# Layers, each its own library so that tests link exactly what ships:
#   aidrl::rig_protocol      (libs/) framing, CRC-8, dialects, line reassembly
#   aidrl_serial_rig_driver  transport (termios, poll, reopen), request/reply
#                            engine, the plant (pacing, calibration, physical
#                            ranges, safe stop), the parameter schema
#   aidrl_serial_rig         the plugin: the SDK's function table over the
#                            plant, with the double tank's signal names
#                            (aidrl::double_tank_model's double_tank_signals.hpp)
add_library(aidrl_serial_rig_driver STATIC
  serial_port.cpp host_hooks.cpp rig_client.cpp rig_plant.cpp rig_config.cpp physical_range.cpp)
target_include_directories(aidrl_serial_rig_driver PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(aidrl_serial_rig_driver PUBLIC aidrl::rig_protocol aidrl_sdk)
set_target_properties(aidrl_serial_rig_driver PROPERTIES ${AIDRL_LIB_PROPERTIES})
target_compile_options(aidrl_serial_rig_driver PRIVATE ${AIDRL_WARNINGS})

aidrl_add_plugin(serial_rig SOURCES serial_rig_plugin.cpp LINK aidrl_serial_rig_driver aidrl::double_tank_model)
