# The test FMUs (FMI 2.0 CS and ME, FMI 3.0 CS, and broken fixtures) that the
# fmu plugin's tests load, built from the C models in models/ into
# ${AIDRL_TEST_FMU_DIR}/<name>.fmu (cmake/AidrlTestFmu.cmake), and a
# self-test of the models that drives their FMI functions by hand, without
# the plugin.
include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/AidrlTestFmu.cmake")

set(models "${CMAKE_CURRENT_SOURCE_DIR}/models")
set(fmi2_double_tank "${models}/fmi2_framework.c" "${models}/double_tank_fmi2.c" "${models}/double_tank_physics.c")

# The working models.
aidrl_add_test_fmu(double_tank_cs2 VERSION 2 XML "${models}/double_tank_cs2.xml" SOURCES ${fmi2_double_tank}
                   DEFINITIONS AIDRL_TEST_FMU_CS)
aidrl_add_test_fmu(double_tank_me2 VERSION 2 XML "${models}/double_tank_me2.xml" SOURCES ${fmi2_double_tank}
                   DEFINITIONS AIDRL_TEST_FMU_ME)
aidrl_add_test_fmu(double_tank_cs3 VERSION 3 XML "${models}/double_tank_cs3.xml"
                   SOURCES "${models}/double_tank_fmi3.c" "${models}/double_tank_physics.c")
aidrl_add_test_fmu(overflow_tank_me2 VERSION 2 XML "${models}/overflow_tank_me2.xml"
                   SOURCES "${models}/fmi2_framework.c" "${models}/overflow_tank_fmi2.c" DEFINITIONS AIDRL_TEST_FMU_ME)
# The models of time events, step events and terminateSimulation (ME2), and
# the double tank CS2 without input bounds in its description.
set(fmi2_time_event "${models}/fmi2_framework.c" "${models}/time_event_fmi2.c")
aidrl_add_test_fmu(time_event_me2 VERSION 2 XML "${models}/time_event_me2.xml" SOURCES ${fmi2_time_event}
                   DEFINITIONS AIDRL_TEST_FMU_ME)
aidrl_add_test_fmu(step_event_me2 VERSION 2 XML "${models}/step_event_me2.xml"
                   SOURCES "${models}/fmi2_framework.c" "${models}/step_event_fmi2.c" DEFINITIONS AIDRL_TEST_FMU_ME)
aidrl_add_test_fmu(terminate_me2 VERSION 2 XML "${models}/terminate_me2.xml"
                   SOURCES "${models}/fmi2_framework.c" "${models}/terminate_fmi2.c" DEFINITIONS AIDRL_TEST_FMU_ME)
aidrl_add_test_fmu(no_input_bounds_cs2 VERSION 2 XML "${models}/no_input_bounds_cs2.xml"
                   SOURCES ${fmi2_double_tank} DEFINITIONS AIDRL_TEST_FMU_CS)

# The broken fixtures: the double tank CS2 with one fault each (test_fmus.hpp lists them).
set(cs2_xml "${models}/double_tank_cs2.xml")
aidrl_add_test_fmu(no_model_description VERSION 2 NO_XML SOURCES ${fmi2_double_tank} DEFINITIONS AIDRL_TEST_FMU_CS)
aidrl_add_test_fmu(bad_xml VERSION 2 XML "${models}/bad_xml.xml" SOURCES ${fmi2_double_tank}
                   DEFINITIONS AIDRL_TEST_FMU_CS)
aidrl_add_test_fmu(no_linux_binary VERSION 2 XML "${cs2_xml}" SOURCES ${fmi2_double_tank} PLATFORM_DIR win64
                   DEFINITIONS AIDRL_TEST_FMU_CS)
aidrl_add_test_fmu(no_binaries VERSION 2 XML "${cs2_xml}" NO_BINARY)
aidrl_add_test_fmu(instantiate_fails VERSION 2 XML "${cs2_xml}" SOURCES ${fmi2_double_tank}
                   DEFINITIONS AIDRL_TEST_FMU_CS AIDRL_TEST_FMU_FAULT_INSTANTIATE)
aidrl_add_test_fmu(guid_mismatch VERSION 2 XML "${cs2_xml}" SOURCES ${fmi2_double_tank}
                   XML_GUID "{not-the-guid-of-this-binary}" DEFINITIONS AIDRL_TEST_FMU_CS)
aidrl_add_test_fmu(dostep_error VERSION 2 XML "${cs2_xml}" SOURCES ${fmi2_double_tank}
                   DEFINITIONS AIDRL_TEST_FMU_CS AIDRL_TEST_FMU_FAULT_DOSTEP_ERROR)
aidrl_add_test_fmu(dostep_crash VERSION 2 XML "${cs2_xml}" SOURCES ${fmi2_double_tank}
                   DEFINITIONS AIDRL_TEST_FMU_CS AIDRL_TEST_FMU_FAULT_DOSTEP_CRASH)
aidrl_add_test_fmu(missing_symbol VERSION 2 XML "${cs2_xml}" SOURCES ${fmi2_double_tank}
                   DEFINITIONS AIDRL_TEST_FMU_CS AIDRL_TEST_FMU_FAULT_NO_DOSTEP)
# The time event model with an event iteration that never settles: asking for
# another iteration forever, or announcing the current time as the next event.
aidrl_add_test_fmu(endless_events_me2 VERSION 2 XML "${models}/time_event_me2.xml" SOURCES ${fmi2_time_event}
                   DEFINITIONS AIDRL_TEST_FMU_ME AIDRL_TEST_FMU_FAULT_ENDLESS_EVENTS)
aidrl_add_test_fmu(stale_time_event_me2 VERSION 2 XML "${models}/time_event_me2.xml" SOURCES ${fmi2_time_event}
                   DEFINITIONS AIDRL_TEST_FMU_ME AIDRL_TEST_FMU_FAULT_STALE_TIME_EVENT)
# An FMI 3.0 description (and FMI 3.0's platform folder) over an FMI 2.0 binary.
aidrl_add_test_fmu(version_mismatch VERSION 3 XML "${models}/double_tank_cs3.xml" SOURCES ${fmi2_double_tank}
                   PLATFORM_DIR x86_64-linux DEFINITIONS AIDRL_TEST_FMU_CS)

# What a test needs to find the FMUs: link it and add_dependencies(<test> aidrl_test_fmus).
add_library(aidrl_test_fmu_paths INTERFACE)
target_include_directories(aidrl_test_fmu_paths INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(aidrl_test_fmu_paths INTERFACE "AIDRL_TEST_FMU_DIR=\"${AIDRL_TEST_FMU_DIR}\"")

# The self-test: dlopen each model from its staging folder and drive it by hand.
# pkg-config, not libzip's CMake package: Debian's libzip-dev ships one that
# fails unless libzip-tools (zipcmp, ...) is installed too.
find_package(PkgConfig REQUIRED)
pkg_check_modules(AIDRL_TEST_LIBZIP REQUIRED IMPORTED_TARGET libzip)
add_executable(test_fmu_models test_fmu_models.cpp test_fmu_events.cpp test_fmu_fixtures.cpp fmi_driver.cpp)
target_include_directories(test_fmu_models PRIVATE "${PROJECT_SOURCE_DIR}/plugins/fmu/fmi")
target_link_libraries(test_fmu_models PRIVATE aidrl_test_fmu_paths aidrl::double_tank_model
                      PkgConfig::AIDRL_TEST_LIBZIP ${CMAKE_DL_LIBS} Catch2::Catch2WithMain)
target_compile_definitions(test_fmu_models PRIVATE
  "AIDRL_TEST_FMU_STAGING_DIR=\"${CMAKE_CURRENT_BINARY_DIR}/fmu_staging\"")
target_compile_options(test_fmu_models PRIVATE ${AIDRL_WARNINGS})
add_dependencies(test_fmu_models aidrl_test_fmus)
catch_discover_tests(test_fmu_models TEST_PREFIX "fmu/models/")

include("${CMAKE_CURRENT_SOURCE_DIR}/plugin_tests.cmake" OPTIONAL)
