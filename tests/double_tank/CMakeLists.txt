# Tests of the double-tank plant and the P prior: the model against theory
# and reference data, and both plugins through the C ABI.
set(AIDRL_EXAMPLE_DATA "${PROJECT_SOURCE_DIR}/examples/data")

add_library(aidrl_plant_test_support STATIC reference_data.cpp)
target_include_directories(aidrl_plant_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(aidrl_plant_test_support PUBLIC aidrl_sdk)
target_compile_options(aidrl_plant_test_support PRIVATE ${AIDRL_WARNINGS})

# The model, linked directly: theory, hand computations, reference data.
add_executable(test_double_tank_model test_double_tank_model.cpp test_double_tank_reference.cpp)
target_link_libraries(test_double_tank_model PRIVATE aidrl::double_tank_model
                      aidrl_plant_test_support Catch2::Catch2WithMain)
target_compile_definitions(test_double_tank_model PRIVATE
  AIDRL_REFERENCE_TRAJECTORIES_CSV="${AIDRL_EXAMPLE_DATA}/double_tank_reference_trajectories.csv"
  AIDRL_EVAL_EPISODES_CSV="${AIDRL_EXAMPLE_DATA}/double_tank_eval_episodes.csv")
target_compile_options(test_double_tank_model PRIVATE ${AIDRL_WARNINGS})
catch_discover_tests(test_double_tank_model)

# The plugins, loaded by the one plugin host (aidrl::PluginHost, in the core)
# as the core loads them; they are not linked, only loaded.
if(TARGET aidrl_core)
  add_executable(test_plant_plugins_abi test_double_tank_abi.cpp test_p_controller_abi.cpp
                 test_p_controller_describe.cpp)
  target_link_libraries(test_plant_plugins_abi PRIVATE aidrl_core aidrl_plant_test_support aidrl_test_support
                        Catch2::Catch2WithMain)
  target_compile_definitions(test_plant_plugins_abi PRIVATE
    AIDRL_DOUBLE_TANK_PLUGIN="$<TARGET_FILE:aidrl_double_tank>"
    AIDRL_P_CONTROLLER_PLUGIN="$<TARGET_FILE:aidrl_p_controller>"
    AIDRL_REFERENCE_TRAJECTORIES_CSV="${AIDRL_EXAMPLE_DATA}/double_tank_reference_trajectories.csv")
  target_compile_options(test_plant_plugins_abi PRIVATE ${AIDRL_WARNINGS})
  add_dependencies(test_plant_plugins_abi aidrl_double_tank aidrl_p_controller)
  catch_discover_tests(test_plant_plugins_abi)
endif()

# Each plugin's dynamic symbol table holds the entry symbol and nothing else.
foreach(plugin IN ITEMS double_tank p_controller)
  add_test(NAME ${plugin}_exports_only_entry
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DPLUGIN=$<TARGET_FILE:aidrl_${plugin}>
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake")
endforeach()
