# ABI compatibility: a plugin built against the frozen ABI 1.0 header
# (frozen/aidrl/plugin_v1_0.h, never edited) must load and run in the current
# host, and the current plugin.h must keep every 1.0 member and constant.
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
add_dependencies(test_abi_compat aidrl_frozen_lag aidrl_p_controller)
catch_discover_tests(test_abi_compat TEST_PREFIX "abi_compat/" PROPERTIES TIMEOUT 60)
