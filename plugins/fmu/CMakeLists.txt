# The fmu plant (docs/fmu-plants.md): a Functional Mock-up Unit (FMI 2.0
# co-simulation and model exchange, FMI 3.0 co-simulation) as an aidrl
# plant. Everything but the ABI glue lives in a static library, so the
# tests of tests/fmu reach the archive, the model description and the
# variable selection without going through the plugin table.
find_package(PkgConfig REQUIRED)
pkg_check_modules(AIDRL_LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(pugixml CONFIG REQUIRED)

add_library(aidrl_fmu_parts STATIC
  crash_guard.cpp
  fmu_archive.cpp
  model_description.cpp
  model_description_fmi2.cpp
  model_description_fmi3.cpp
  variable_selection.cpp
  fmu_log.cpp
  fmu_binary.cpp
  fmi2_library.cpp
  fmi2_co_simulation.cpp
  fmi2_model_exchange.cpp
  fmi3_library.cpp
  fmi3_co_simulation.cpp
  fmu_simulation.cpp
  fmu_config.cpp
  fmu_ranges.cpp)
target_include_directories(aidrl_fmu_parts PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(aidrl_fmu_parts PUBLIC aidrl::sdk PRIVATE PkgConfig::AIDRL_LIBZIP pugixml::pugixml ${CMAKE_DL_LIBS})
set_target_properties(aidrl_fmu_parts PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
if(DEFINED AIDRL_WARNINGS)
  target_compile_options(aidrl_fmu_parts PRIVATE ${AIDRL_WARNINGS})
endif()

aidrl_add_plugin(fmu SOURCES fmu_plugin.cpp LINK aidrl_fmu_parts)
