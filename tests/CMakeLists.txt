find_package(Catch2 2 REQUIRED)
include(Catch)

# Tests of each plugin's internals live beside each other in tests/<plugin>/.
foreach(dir IN ITEMS double_tank pi_controller ppo serial_rig)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

if(AIDRL_BUILD_CORE)
  include(core_tests.cmake OPTIONAL)
  # Tests of the core, the CLI and the ABI; fixtures (plugins built only for
  # those tests) first, since the core tests use their targets.
  foreach(dir IN ITEMS fixtures core bench report capi abi_compat fuzz signals install)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
