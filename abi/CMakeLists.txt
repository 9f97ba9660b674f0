# abi/: the contract between the host and the plugins, header-only, and
# nothing else of the project. Two targets:
#   aidrl::abi  plugin.h alone (C99): what a plugin in any language needs;
#   aidrl::sdk  the C++17 plugin SDK over it (error mapping, parameter
#               schema constructors, the function-table helper, the seeded
#               generator), header-only, so a plugin links no host code.
# The host C API (aidrl.h) lives in capi/ and is not reachable from here.
add_library(aidrl_abi INTERFACE)
add_library(aidrl::abi ALIAS aidrl_abi)
target_include_directories(aidrl_abi INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(aidrl_abi PROPERTIES EXPORT_NAME abi)

add_library(aidrl_sdk INTERFACE)
add_library(aidrl::sdk ALIAS aidrl_sdk)
target_include_directories(aidrl_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sdk/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(aidrl_sdk INTERFACE aidrl_abi)
target_compile_features(aidrl_sdk INTERFACE cxx_std_17)
set_target_properties(aidrl_sdk PROPERTIES EXPORT_NAME sdk)

# Their own export set (aidrlPluginTargets.cmake): find_package(aidrl
# COMPONENTS plugin) loads only these, so a plugin author needs the headers
# and nothing the host links (Eigen, toml++, Threads).
install(TARGETS aidrl_abi aidrl_sdk EXPORT aidrlPluginTargets)
install(DIRECTORY include/aidrl sdk/include/aidrl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
