# Each plugin depends on abi/ only, never on core/ (see docs/design.md).
foreach(plugin IN ITEMS double_tank p_controller pi_controller ppo serial_rig)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${plugin}/CMakeLists.txt")
    add_subdirectory(${plugin})
  endif()
endforeach()
