# The quadruple-tank plant (docs/quadruple-tank.md): the model as a static
# library, so the tests drive exactly the plugin's physics, and the ABI glue.
add_library(aidrl_quadruple_tank_model STATIC quadruple_tank_model.cpp)
add_library(aidrl::quadruple_tank_model ALIAS aidrl_quadruple_tank_model)
target_include_directories(aidrl_quadruple_tank_model PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(aidrl_quadruple_tank_model PUBLIC aidrl_sdk)
set_target_properties(aidrl_quadruple_tank_model PROPERTIES ${AIDRL_LIB_PROPERTIES})
target_compile_options(aidrl_quadruple_tank_model PRIVATE ${AIDRL_WARNINGS})

aidrl_add_plugin(quadruple_tank SOURCES quadruple_tank_plugin.cpp LINK aidrl::quadruple_tank_model)
