# The double-tank model of docs/canonical-task.md, one library for every
# part that simulates the process, so the plugin, the rig emulator and the
# tests run exactly the same physics.
add_library(aidrl_double_tank_model STATIC double_tank_model.cpp)
add_library(aidrl::double_tank_model ALIAS aidrl_double_tank_model)
target_include_directories(aidrl_double_tank_model PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(aidrl_double_tank_model PUBLIC aidrl_sdk)
set_target_properties(aidrl_double_tank_model PROPERTIES ${AIDRL_LIB_PROPERTIES})
target_compile_options(aidrl_double_tank_model PRIVATE ${AIDRL_WARNINGS})
