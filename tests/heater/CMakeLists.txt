# Tests of the heater plant (docs/heater.md): through its C table, loaded by
# the one plugin host as the core loads it, and its shipped manifest through
# the CLI. All are registered with the prefix "heater/" (ctest -R heater/).
if(TARGET aidrl_core)
  add_executable(test_heater test_heater_plant.cpp test_heater_examples.cpp)
  target_link_libraries(test_heater PRIVATE aidrl_core aidrl_test_support Catch2::Catch2WithMain
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(test_heater PRIVATE
    AIDRL_HEATER_PLUGIN="$<TARGET_FILE:aidrl_heater>"
    AIDRL_TEST_CLI="$<TARGET_FILE:aidrl>"
    AIDRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(test_heater PRIVATE ${AIDRL_WARNINGS})
  add_dependencies(test_heater aidrl aidrl_heater aidrl_p_controller)
  catch_discover_tests(test_heater TEST_PREFIX "heater/")
endif()
