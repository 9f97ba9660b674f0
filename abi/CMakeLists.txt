# The ABI headers: the only contract between the host and the plugins.
add_library(aidrl_abi INTERFACE)
add_library(aidrl::abi ALIAS aidrl_abi)
target_include_directories(aidrl_abi INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(aidrl_abi PROPERTIES EXPORT_NAME abi)
install(TARGETS aidrl_abi EXPORT aidrlTargets)
install(DIRECTORY include/aidrl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# libaidrl, the host C API (aidrl.h): a layer over the core, so only when
# the core is built.
if(AIDRL_BUILD_CORE)
  add_subdirectory(src)
endif()
