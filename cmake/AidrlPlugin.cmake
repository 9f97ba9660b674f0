# aidrl_add_plugin(NAME SOURCES src... [LINK targets...])
#
# Builds an aidrl plugin as a MODULE library named aidrl_<NAME>.so, which is
# the file name the core looks for on its search path. Only the entry symbol
# is exported (hidden visibility plus a linker version script), so plugins
# cannot clash with each other or with the host. Used in-tree and, through
# the installed package config, by out-of-tree plugins.
set(_AIDRL_PLUGIN_MAP "${CMAKE_CURRENT_LIST_DIR}/aidrl_plugin.map" CACHE INTERNAL "")

function(aidrl_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  set(target aidrl_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  # plugin.h and the header-only C++ SDK (C plugins simply ignore the SDK).
  target_link_libraries(${target} PRIVATE aidrl::sdk)
  if(ARG_LINK)
    target_link_libraries(${target} PRIVATE ${ARG_LINK})
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME aidrl_${name}
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(DEFINED AIDRL_BUILD_PLUGIN_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${AIDRL_BUILD_PLUGIN_DIR}")
  endif()
  target_link_options(${target} PRIVATE "LINKER:--version-script=${_AIDRL_PLUGIN_MAP}" "LINKER:--no-undefined")
  if(DEFINED AIDRL_WARNINGS)
    target_compile_options(${target} PRIVATE ${AIDRL_WARNINGS})
  endif()
  if(DEFINED AIDRL_INSTALL_PLUGIN_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION "${AIDRL_INSTALL_PLUGIN_DIR}")
  endif()
endfunction()
