# libaidrl: the host C API of aidrl.h, a thin extern "C" layer over the core
# that catches every exception. Target aidrl_capi (the CLI already owns the
# target name "aidrl"), file libaidrl.so, exported as aidrl::aidrl.
add_library(aidrl_capi SHARED
  api_callbacks.cpp
  api_control.cpp
  api_env.cpp
  api_errors.cpp
  api_session.cpp
  api_signals.cpp
  api_train.cpp
  guard.cpp
  handle.cpp
  log_queue.cpp
  registry.cpp
  status_check.cpp)
add_library(aidrl::aidrl ALIAS aidrl_capi)
target_include_directories(aidrl_capi PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(aidrl_capi PUBLIC aidrl_abi PRIVATE aidrl_core Threads::Threads)
target_compile_options(aidrl_capi PRIVATE ${AIDRL_WARNINGS})
target_compile_definitions(aidrl_capi PRIVATE
  AIDRL_PACKAGE_VERSION_MAJOR=${PROJECT_VERSION_MAJOR}
  AIDRL_PACKAGE_VERSION_MINOR=${PROJECT_VERSION_MINOR}
  AIDRL_PACKAGE_VERSION_PATCH=${PROJECT_VERSION_PATCH})
# Only the aidrl_* functions are exported: AIDRL_API (export.hpp) marks
# them, and the version script keeps any C++ symbol of the core's inline
# code from leaking into the library's interface.
set_target_properties(aidrl_capi PROPERTIES
  OUTPUT_NAME aidrl
  EXPORT_NAME aidrl
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  INSTALL_RPATH "$ORIGIN")
target_link_options(aidrl_capi PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libaidrl.map"
                                       "LINKER:--no-undefined")
set_property(TARGET aidrl_capi APPEND PROPERTY LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/libaidrl.map")
install(TARGETS aidrl_capi EXPORT aidrlTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
