find_package(Catch2 2 REQUIRED)
include(Catch)

# Tests of each plugin's internals live beside each other in tests/<plugin>/;
# support/ holds the helpers they share (child processes, scratch folders);
# layout/ checks the layering of the source tree itself.
foreach(dir IN ITEMS layout support sdk double_tank pi_controller ppo offpolicy serial_rig)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(heater)
add_subdirectory(quadruple_tank)
add_subdirectory(td3)
add_subdirectory(sac)

if(AIDRL_BUILD_CORE)
  # Tests of the core, the CLI and the ABI; fixtures (plugins built only for
  # those tests) first, since the core tests use their targets.
  foreach(dir IN ITEMS fixtures core bench report capi python abi_compat export fmu fuzz signals check install package slurm)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
