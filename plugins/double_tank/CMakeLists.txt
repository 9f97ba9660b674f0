# The double-tank plant (docs/canonical-task.md). The model is a static library of
# its own so that the unit tests exercise exactly the code the plugin runs.
add_library(aidrl_double_tank_model STATIC double_tank_model.cpp)
target_include_directories(aidrl_double_tank_model PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# Linked into a MODULE library, so it must be position independent; its
# symbols stay hidden there like the plugin's own.
set_target_properties(aidrl_double_tank_model PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(aidrl_double_tank_model PRIVATE ${AIDRL_WARNINGS})

aidrl_add_plugin(double_tank SOURCES double_tank_plugin.cpp LINK aidrl_double_tank_model)
