# Tests of the fmu plugin (plugins/fmu) on the test FMUs built above:
# included by tests/fmu/CMakeLists.txt. All are registered with the prefix
# "fmu/" (ctest -R fmu/).
if(TARGET aidrl_core AND TARGET aidrl_fmu)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(AIDRL_FMU_TEST_LIBZIP REQUIRED IMPORTED_TARGET libzip)
  add_executable(test_fmu_plugin test_fmu_support.cpp test_fmu_archive.cpp test_fmu_description.cpp
                 test_fmu_plant.cpp test_fmu_faults.cpp test_fmu_session.cpp
                 test_fmu_events_plugin.cpp)
  # aidrl_fmu_parts: the plugin's internals (archive, model description,
  # selection, ranges) for the unit-level tests.
  target_link_libraries(test_fmu_plugin PRIVATE aidrl_core aidrl_fmu_parts aidrl_test_support aidrl_test_fmu_paths
                        aidrl::double_tank_model PkgConfig::AIDRL_FMU_TEST_LIBZIP Catch2::Catch2WithMain)
  target_compile_definitions(test_fmu_plugin PRIVATE
    AIDRL_FMU_PLUGIN="$<TARGET_FILE:aidrl_fmu>"
    AIDRL_FMU_PLUGIN_DIR="$<TARGET_FILE_DIR:aidrl_fmu>"
    AIDRL_DOUBLE_TANK_PLUGIN="$<TARGET_FILE:aidrl_double_tank>"
    AIDRL_TEST_CLI="$<TARGET_FILE:aidrl>"
    AIDRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(test_fmu_plugin PRIVATE ${AIDRL_WARNINGS})
  add_dependencies(test_fmu_plugin aidrl aidrl_fmu aidrl_test_fmus aidrl_double_tank aidrl_p_controller aidrl_ppo)
  set(fmu_test_properties "")
  if(AIDRL_SANITIZE)
    set(fmu_test_properties PROPERTIES ENVIRONMENT
                            "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_crashed_fmu.supp")
  endif()
  catch_discover_tests(test_fmu_plugin TEST_PREFIX "fmu/" ${fmu_test_properties})
endif()
