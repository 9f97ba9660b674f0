# Tests of `aidrl check` and of the one plugin host (aidrl::PluginHost).
# The fixtures are a correct plant and a correct learner written against
# plugin.h alone, and variants of them broken in exactly one way each, so
# that each broken one must fail exactly its row. All are registered with
# the prefix "check/" (ctest -R check/).
set(AIDRL_CHECK_FIXTURE_DIR "${CMAKE_BINARY_DIR}/check_fixtures")
# aidrl_add_plugin() installs what it builds when this is set; fixtures must not be.
unset(AIDRL_INSTALL_PLUGIN_DIR)

# aidrl_check_<name>.so from source, built as real plugins are, with define
# (or none) set.
function(aidrl_check_fixture name source define)
  aidrl_add_plugin(check_${name} SOURCES ${source})
  if(define)
    target_compile_definitions(aidrl_check_${name} PRIVATE ${define})
  endif()
  target_link_libraries(aidrl_check_${name} PRIVATE m)
  set_target_properties(aidrl_check_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${AIDRL_CHECK_FIXTURE_DIR}")
  add_dependencies(aidrl_check_fixtures aidrl_check_${name})
endfunction()

add_custom_target(aidrl_check_fixtures)
aidrl_check_fixture(lag fixture_plant.c "")
aidrl_check_fixture(linear fixture_learner.c "")
aidrl_check_fixture(crash_in_create fixture_plant.c CHECK_FIXTURE_CRASH_IN_CREATE)
aidrl_check_fixture(short_table fixture_plant.c CHECK_FIXTURE_SHORT_TABLE)
aidrl_check_fixture(default_out_of_range fixture_plant.c CHECK_FIXTURE_DEFAULT_OUT_OF_RANGE)
aidrl_check_fixture(path_on_real fixture_plant.c CHECK_FIXTURE_PATH_ON_REAL)
aidrl_check_fixture(nondeterministic fixture_plant.c CHECK_FIXTURE_NONDETERMINISTIC)
aidrl_check_fixture(hang_in_step fixture_plant.c CHECK_FIXTURE_HANG_IN_STEP)
aidrl_check_fixture(exit_in_safe_stop fixture_plant.c CHECK_FIXTURE_EXIT_IN_SAFE_STOP)
aidrl_check_fixture(lossy_state fixture_learner.c CHECK_FIXTURE_LOSSY_STATE)

# The extra export: built by hand without the version script and with
# default visibility, so its helper function is exported next to the entry.
add_library(aidrl_check_extra_export MODULE fixture_plant.c)
target_link_libraries(aidrl_check_extra_export PRIVATE aidrl_abi m)
target_compile_definitions(aidrl_check_extra_export PRIVATE CHECK_FIXTURE_EXTRA_EXPORT)
target_compile_options(aidrl_check_extra_export PRIVATE ${AIDRL_WARNINGS})
set_target_properties(aidrl_check_extra_export PROPERTIES PREFIX "" OUTPUT_NAME aidrl_check_extra_export
  LIBRARY_OUTPUT_DIRECTORY "${AIDRL_CHECK_FIXTURE_DIR}")
add_dependencies(aidrl_check_fixtures aidrl_check_extra_export)

add_executable(test_check test_check_cli.cpp test_check_fixtures.cpp test_check_plugins.cpp test_plugin_host.cpp
               check_cli.cpp)
target_link_libraries(test_check PRIVATE aidrl_core aidrl_test_support Catch2::Catch2WithMain
                      nlohmann_json::nlohmann_json)
target_compile_options(test_check PRIVATE ${AIDRL_WARNINGS})
target_compile_definitions(test_check PRIVATE
  AIDRL_TEST_CLI="$<TARGET_FILE:aidrl>"
  AIDRL_CHECK_FIXTURE_DIR="${AIDRL_CHECK_FIXTURE_DIR}"
  AIDRL_TEST_BUILD_PLUGIN_DIR="${AIDRL_BUILD_PLUGIN_DIR}"
  AIDRL_TEST_FIXTURE_DIR="${AIDRL_TEST_PLUGIN_DIR}")
add_dependencies(test_check aidrl aidrl_check_fixtures aidrl_test_fixtures aidrl_double_tank aidrl_p_controller
                 aidrl_pi_controller aidrl_ppo)
if(TARGET aidrl_serial_rig AND TARGET aidrl-rig-emulator)
  target_compile_definitions(test_check PRIVATE AIDRL_RIG_EMULATOR="$<TARGET_FILE:aidrl-rig-emulator>")
  add_dependencies(test_check aidrl_serial_rig aidrl-rig-emulator)
endif()
add_dependencies(test_check aidrl_heater)
add_dependencies(test_check aidrl_quadruple_tank)
catch_discover_tests(test_check TEST_PREFIX "check/")
