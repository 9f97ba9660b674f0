# aidrl_add_plugin(NAME SOURCES src... [LINK targets...] [INSTALL [DESTINATION dir]])
#
# Builds an aidrl plugin as a MODULE library named aidrl_<NAME>.so, which is
# the file name the core looks for on its search path. Only the entry symbol
# is exported (hidden visibility plus a linker version script), so plugins
# cannot clash with each other or with the host. Used in-tree and, through
# the installed package config, by out-of-tree plugins.
#
# INSTALL adds an install rule: into DESTINATION when given (relative to
# CMAKE_INSTALL_PREFIX, like install()'s), else into AIDRL_PLUGIN_DIR, the
# folder the installed aidrl the package came from loads its own plugins
# from, where `aidrl` finds it with no option. aidrl loads nothing from a
# folder the user did not name: a DESTINATION elsewhere must be named with
# --plugin-path, AIDRL_PLUGIN_PATH or a manifest's [plugins] path. In-tree
# plugins (AIDRL_INSTALL_PLUGIN_DIR set) are installed with the project.
set(_AIDRL_PLUGIN_MAP "${CMAKE_CURRENT_LIST_DIR}/aidrl_plugin.map" CACHE INTERNAL "")

# The folder aidrl_add_plugin() installs target into, in out_var ("" for no
# install rule). dest_given: DESTINATION was written (dest may be empty).
function(_aidrl_plugin_install_dir out_var name install dest_given dest)
  set(dir "")
  if(dest_given AND NOT install)
    message(FATAL_ERROR "aidrl_add_plugin(${name}): DESTINATION needs INSTALL: write "
                        "INSTALL DESTINATION <dir>, or drop DESTINATION")
  elseif(dest_given)
    if(dest STREQUAL "")
      message(FATAL_ERROR "aidrl_add_plugin(${name}): DESTINATION has no folder; name one, or drop "
                          "DESTINATION to install into aidrl's own plugin folder (AIDRL_PLUGIN_DIR)")
    endif()
    set(dir "${dest}")
  elseif(install AND DEFINED AIDRL_PLUGIN_DIR)
    set(dir "${AIDRL_PLUGIN_DIR}")
  elseif(install AND DEFINED AIDRL_INSTALL_PLUGIN_DIR)
    set(dir "${AIDRL_INSTALL_PLUGIN_DIR}")
  elseif(install)
    message(FATAL_ERROR "aidrl_add_plugin(${name}): INSTALL without DESTINATION installs into AIDRL_PLUGIN_DIR, "
                        "which find_package(aidrl) sets, but it is not set: call find_package(aidrl "
                        "COMPONENTS plugin) before aidrl_add_plugin(), or write INSTALL DESTINATION <dir>")
  elseif(DEFINED AIDRL_INSTALL_PLUGIN_DIR)
    set(dir "${AIDRL_INSTALL_PLUGIN_DIR}")  # in-tree: installed with the project
  endif()
  set(${out_var} "${dir}" PARENT_SCOPE)
endfunction()

function(aidrl_add_plugin name)
  cmake_parse_arguments(ARG "INSTALL" "DESTINATION" "SOURCES;LINK" ${ARGN})
  set(target aidrl_${name})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "aidrl_add_plugin(${name}): unknown argument(s) '${ARG_UNPARSED_ARGUMENTS}'; the form is "
                        "aidrl_add_plugin(<name> SOURCES <src>... [LINK <target>...] [INSTALL [DESTINATION <dir>]])")
  endif()
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "aidrl_add_plugin(${name}): no SOURCES; the form is "
                        "aidrl_add_plugin(<name> SOURCES <src>... [LINK <target>...] [INSTALL [DESTINATION <dir>]])")
  endif()
  set(dest_given FALSE)
  list(FIND ARG_KEYWORDS_MISSING_VALUES DESTINATION dest_missing)
  if(DEFINED ARG_DESTINATION OR NOT dest_missing EQUAL -1)
    set(dest_given TRUE)
  endif()
  _aidrl_plugin_install_dir(install_dir ${name} "${ARG_INSTALL}" ${dest_given} "${ARG_DESTINATION}")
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
  if(NOT install_dir STREQUAL "")
    install(TARGETS ${target} LIBRARY DESTINATION "${install_dir}")
  endif()
endfunction()
