# aidrl-rig-emulator: the double-tank rig on a pseudo-terminal, speaking the
# rig protocol with the same physics as the simulator plugin (both link the
# shared model library). Its engine is a library so the tests drive it too.
add_library(aidrl_rig_emulator_core STATIC
  rig_physics.cpp rig_firmware.cpp fault_plan.cpp pty_line.cpp emulator_loop.cpp)
target_include_directories(aidrl_rig_emulator_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(aidrl_rig_emulator_core PUBLIC aidrl::rig_protocol aidrl::double_tank_model)
target_compile_options(aidrl_rig_emulator_core PRIVATE ${AIDRL_WARNINGS})

add_executable(aidrl-rig-emulator emulator_main.cpp)
target_link_libraries(aidrl-rig-emulator PRIVATE aidrl_rig_emulator_core CLI11::CLI11)
target_compile_options(aidrl-rig-emulator PRIVATE ${AIDRL_WARNINGS})
set_target_properties(aidrl-rig-emulator PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
install(TARGETS aidrl-rig-emulator RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
