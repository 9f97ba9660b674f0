# Each plugin depends on abi/ (plugin.h and the SDK) and on libs/ only:
# never on core/, capi/ or another plugin.
foreach(plugin IN ITEMS double_tank p_controller pi_controller ppo serial_rig)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${plugin}/CMakeLists.txt")
    add_subdirectory(${plugin})
  endif()
endforeach()
add_subdirectory(quadruple_tank)
add_subdirectory(heater)
add_subdirectory(td3)
add_subdirectory(sac)
add_subdirectory(exported_c)
add_subdirectory(fmu)
