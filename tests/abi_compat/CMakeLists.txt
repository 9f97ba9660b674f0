# ABI compatibility: a plugin built against the frozen ABI 1.0 header
# (frozen/aidrl/plugin_v1_0.h, never edited) must load and run in the current
# host, and the current plugin.h must keep every 1.0 member and constant.
# Below: plugins built against a future 1.3 header in today's (1.2) host, and
# today's plugins in a host built against the frozen 1.0 header.
# Registered as "abi_compat/...".

# The frozen plugin sees the frozen header only: it is built by hand like
# aidrl_add_plugin() builds plugins, but without aidrl::abi (the current
# headers), and kept out of the build's plugin folder and the install.
set(AIDRL_FROZEN_PLUGIN_DIR "${CMAKE_BINARY_DIR}/abi_compat_plugins")
add_library(aidrl_frozen_lag MODULE frozen_lag_plant.c)
target_include_directories(aidrl_frozen_lag PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/frozen")
target_link_libraries(aidrl_frozen_lag PRIVATE m)
target_compile_options(aidrl_frozen_lag PRIVATE ${AIDRL_WARNINGS} -Werror)
set_target_properties(aidrl_frozen_lag PROPERTIES PREFIX "" OUTPUT_NAME aidrl_frozen_lag
  C_STANDARD 99 C_EXTENSIONS OFF C_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY "${AIDRL_FROZEN_PLUGIN_DIR}")
target_link_options(aidrl_frozen_lag PRIVATE "LINKER:--version-script=${PROJECT_SOURCE_DIR}/cmake/aidrl_plugin.map"
                                             "LINKER:--no-undefined")

# A prior built the same way: its 1.0 table has no describe_law (ABI 1.2).
add_library(aidrl_frozen_gain MODULE frozen_gain_prior.c)
target_include_directories(aidrl_frozen_gain PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/frozen")
target_compile_options(aidrl_frozen_gain PRIVATE ${AIDRL_WARNINGS} -Werror)
set_target_properties(aidrl_frozen_gain PROPERTIES PREFIX "" OUTPUT_NAME aidrl_frozen_gain
  C_STANDARD 99 C_EXTENSIONS OFF C_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY "${AIDRL_FROZEN_PLUGIN_DIR}")
target_link_options(aidrl_frozen_gain PRIVATE "LINKER:--version-script=${PROJECT_SOURCE_DIR}/cmake/aidrl_plugin.map"
                                              "LINKER:--no-undefined")

# The two layouts, each compiled against one header.
add_library(aidrl_abi_compat_layouts STATIC frozen_layout.c current_layout.c)
set_source_files_properties(frozen_layout.c PROPERTIES
  INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR}/frozen;${CMAKE_CURRENT_SOURCE_DIR}")
set_source_files_properties(current_layout.c PROPERTIES
  INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}/abi/include;${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(aidrl_abi_compat_layouts PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(aidrl_abi_compat_layouts PRIVATE -Wall -Wextra -Werror -pedantic)

add_executable(test_abi_compat test_abi_compat.cpp)
target_include_directories(test_abi_compat PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(test_abi_compat PRIVATE aidrl_abi_compat_layouts aidrl_core Catch2::Catch2WithMain)
target_compile_options(test_abi_compat PRIVATE ${AIDRL_WARNINGS})
target_compile_definitions(test_abi_compat PRIVATE
  AIDRL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AIDRL_TEST_FROZEN_PLUGIN_DIR="${AIDRL_FROZEN_PLUGIN_DIR}")
add_dependencies(test_abi_compat aidrl_frozen_lag aidrl_frozen_gain aidrl_p_controller)
catch_discover_tests(test_abi_compat TEST_PREFIX "abi_compat/" PROPERTIES TIMEOUT 60)

# ---------------------------------------------------------------------------
# Both directions of the minor-version promise, with the real plugins.

# (a) Plugins built against a future 1.3 header (plugin.h with a member
# appended to aidrl_host, aidrl_learner_config, aidrl_tuning_plant and
# aidrl_plant_info, a function appended to aidrl_plant_api, and minor 3) in
# today's host: the shipped ppo and pi_controller rebuilt against it from
# their own targets' sources, and a probe plant that reads the host's
# appended member only under AIDRL_STRUCT_HAS() and hands the host a larger
# info struct and table. Kept in their own folder, out of the install.
include("${CMAKE_CURRENT_SOURCE_DIR}/future/future_header.cmake")
set(AIDRL_FUTURE_INCLUDE_DIR "${CMAKE_CURRENT_BINARY_DIR}/future_include")
aidrl_make_future_header("${PROJECT_SOURCE_DIR}/abi/include/aidrl/plugin.h"
                         "${AIDRL_FUTURE_INCLUDE_DIR}/aidrl/plugin.h")
set(AIDRL_FUTURE_PLUGIN_DIR "${CMAKE_BINARY_DIR}/abi_future_plugins")

# The sources of target as absolute paths.
function(_aidrl_absolute_sources target out_var)
  get_target_property(sources ${target} SOURCES)
  get_target_property(dir ${target} SOURCE_DIR)
  set(result "")
  foreach(source IN LISTS sources)
    if(NOT IS_ABSOLUTE "${source}")
      set(source "${dir}/${source}")
    endif()
    list(APPEND result "${source}")
  endforeach()
  set(${out_var} "${result}" PARENT_SCOPE)
endfunction()

# aidrl_add_future_plugin(<target> <output name> SOURCES <files>... |
#                         FROM <shipped plugin target> [REBUILD <static libs it links>...])
# FROM takes the shipped plugin's sources and link libraries, so the future
# build follows every change of the plugin's CMakeLists; REBUILD compiles
# those static libraries' sources into the plugin too (against the future
# header) instead of linking the 1.0 builds.
function(aidrl_add_future_plugin target output_name)
  cmake_parse_arguments(ARG "" "FROM" "SOURCES;REBUILD" ${ARGN})
  set(sources ${ARG_SOURCES})
  set(links "")
  set(includes "")
  if(ARG_FROM)
    _aidrl_absolute_sources(${ARG_FROM} sources)
    get_target_property(links ${ARG_FROM} LINK_LIBRARIES)
    list(REMOVE_ITEM links ${ARG_REBUILD})
    foreach(lib IN LISTS ARG_REBUILD)
      _aidrl_absolute_sources(${lib} lib_sources)
      list(APPEND sources ${lib_sources})
      get_target_property(lib_links ${lib} LINK_LIBRARIES)
      get_target_property(lib_includes ${lib} INCLUDE_DIRECTORIES)
      list(APPEND links ${lib_links})
      list(APPEND includes ${lib_includes})
    endforeach()
  endif()
  add_library(${target} MODULE ${sources})
  # BEFORE: <aidrl/plugin.h> is the future header, also where
  # the SDK headers (abi/sdk/include) include it.
  target_include_directories(${target} BEFORE PRIVATE "${AIDRL_FUTURE_INCLUDE_DIR}")
  target_include_directories(${target} PRIVATE ${includes} "${PROJECT_SOURCE_DIR}/abi/include"
                                               "${PROJECT_SOURCE_DIR}/abi/sdk/include")
  target_link_libraries(${target} PRIVATE ${links})
  target_compile_options(${target} PRIVATE ${AIDRL_WARNINGS})
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME ${output_name}
    C_STANDARD 99 C_EXTENSIONS OFF C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY "${AIDRL_FUTURE_PLUGIN_DIR}")
  target_link_options(${target} PRIVATE "LINKER:--version-script=${PROJECT_SOURCE_DIR}/cmake/aidrl_plugin.map"
                                        "LINKER:--no-undefined")
endfunction()

aidrl_add_future_plugin(aidrl_future_probe aidrl_future_probe SOURCES future/future_probe_plant.c)
target_compile_options(aidrl_future_probe PRIVATE -Werror)
aidrl_add_future_plugin(aidrl_future_ppo aidrl_ppo FROM aidrl_ppo REBUILD aidrl_ppo_core)
target_compile_options(aidrl_future_ppo PRIVATE ${AIDRL_EIGEN_WARNINGS})
# Imported targets are scoped to the folder that found them: find NLopt
# again here, at the NLopt_DIR plugins/pi_controller left in the cache.
if(NOT TARGET NLopt::nlopt_cxx)
  find_package(NLopt REQUIRED CONFIG PATHS "${NLopt_DIR}" NO_DEFAULT_PATH)
endif()
aidrl_add_future_plugin(aidrl_future_pi_controller aidrl_pi_controller FROM aidrl_pi_controller)
target_compile_definitions(test_abi_compat PRIVATE AIDRL_TEST_FUTURE_PLUGIN_DIR="${AIDRL_FUTURE_PLUGIN_DIR}")
add_dependencies(test_abi_compat aidrl_future_probe aidrl_future_ppo aidrl_future_pi_controller
                 aidrl_double_tank aidrl_ppo aidrl_pi_controller)

# (b) Today's plugins in a host built from the frozen 1.0 header only.
add_executable(aidrl_frozen_host frozen_host.c)
target_include_directories(aidrl_frozen_host PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/frozen")
target_link_libraries(aidrl_frozen_host PRIVATE ${CMAKE_DL_LIBS} m)
target_compile_options(aidrl_frozen_host PRIVATE ${AIDRL_WARNINGS} -Werror)
set_target_properties(aidrl_frozen_host PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
add_test(NAME abi_compat/frozen_1_0_host_drives_todays_plugins
  COMMAND aidrl_frozen_host $<TARGET_FILE:aidrl_double_tank> $<TARGET_FILE:aidrl_p_controller>
          $<TARGET_FILE:aidrl_pi_controller> $<TARGET_FILE:aidrl_ppo>)
set_tests_properties(abi_compat/frozen_1_0_host_drives_todays_plugins PROPERTIES TIMEOUT 120)
