# Tests of the PI prior: the law against hand computations and tuning on the
# double tank, both through the plugin's C table (loaded by the one plugin host).
set(AIDRL_EXAMPLE_DATA "${PROJECT_SOURCE_DIR}/examples/data")

# The plugin's dynamic symbol table holds the entry symbol and nothing else
# (the check script belongs to the double-tank tests).
add_test(NAME pi_controller_exports_only_entry
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DPLUGIN=$<TARGET_FILE:aidrl_pi_controller>
                 -P "${PROJECT_SOURCE_DIR}/tests/double_tank/check_exports.cmake")

# The prior is loaded by the one plugin host (aidrl::PluginHost, in the core).
if(NOT TARGET aidrl_core)
  message(STATUS "pi_controller: no core (AIDRL_BUILD_CORE=OFF), so the plugin's tests are skipped")
  return()
endif()

# The double-tank tuning plant and the evaluation protocol, on the model
# library the plant plugin runs (the plant plugin is not loaded), and the
# two-loop lag pair of the multi-loop tests.
add_library(aidrl_pi_test_support STATIC episodes.cpp tank_tuning_plant.cpp closed_loop_eval.cpp
  lag_pair_plant.cpp)
target_include_directories(aidrl_pi_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(aidrl_pi_test_support PUBLIC aidrl_core aidrl_sdk aidrl::double_tank_model)
target_compile_options(aidrl_pi_test_support PRIVATE ${AIDRL_WARNINGS})

add_executable(test_pi_controller test_pi_schema.cpp test_pi_law.cpp test_pi_tuning.cpp
  test_pi_failures.cpp test_pi_loops.cpp test_pi_describe.cpp)
target_link_libraries(test_pi_controller PRIVATE aidrl_pi_test_support aidrl_test_support Catch2::Catch2WithMain)
target_compile_definitions(test_pi_controller PRIVATE
  AIDRL_PI_CONTROLLER_PLUGIN="$<TARGET_FILE:aidrl_pi_controller>"
  AIDRL_EVAL_EPISODES_CSV="${AIDRL_EXAMPLE_DATA}/double_tank_eval_episodes.csv")
target_compile_options(test_pi_controller PRIVATE ${AIDRL_WARNINGS})
add_dependencies(test_pi_controller aidrl_pi_controller)
catch_discover_tests(test_pi_controller)
