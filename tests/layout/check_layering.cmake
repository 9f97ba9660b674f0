# Checks the project's layering as drawn from the #include lines and the
# CMake files, so that a change that crosses a layer fails a test:
#   abi/      includes nothing of the project but abi/ itself;
#   libs/     includes abi/ (plugin.h, the SDK) and libs/ only;
#   plugins/  include abi/, the SDK and libs/ only: never core/, the C API
#             or another plugin's folder, and no plugin's CMakeLists.txt
#             names another plugin's folder or target;
#   core/     never includes the C API's headers (aidrl.h, aidrl_callbacks.h).
#
#   cmake -DROOT=<source tree> -P check_layering.cmake
# Prints every violation (file:line and the rule) and fails if there is one.
cmake_minimum_required(VERSION 3.16)  # IN_LIST and continue()
if(NOT ROOT)
  message(FATAL_ERROR "check_layering: set -DROOT=<source tree>")
endif()

set(violations "")

# The project's own include roots: anything under these is "of the project".
function(project_header_kind include_text out)
  set(kind "system")
  if(include_text MATCHES "^aidrl/plugin\\.h$" OR include_text MATCHES "^aidrl/sdk/" OR
     include_text MATCHES "^aidrl/plugin_support\\.hpp$")
    set(kind "abi")
  elseif(include_text MATCHES "^aidrl/(aidrl|aidrl_callbacks)\\.h$")
    set(kind "capi")
  elseif(include_text MATCHES "^aidrl/core/")
    set(kind "core")
  elseif(include_text MATCHES "^nn/")
    set(kind "libs")
  endif()
  set(${out} "${kind}" PARENT_SCOPE)
endfunction()

# Every #include of a file: "<line>|<text>|<quoted or angled>".
function(includes_of file out)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  set(result "")
  foreach(line IN LISTS lines)
    if(line MATCHES "#[ \t]*include[ \t]*\"([^\"]+)\"")
      list(APPEND result "quoted|${CMAKE_MATCH_1}")
    elseif(line MATCHES "#[ \t]*include[ \t]*<([^>]+)>")
      list(APPEND result "angled|${CMAKE_MATCH_1}")
    endif()
  endforeach()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

# The folders that quoted includes of a libs/ library may resolve to.
file(GLOB lib_dirs LIST_DIRECTORIES true "${ROOT}/libs/*")
set(lib_header_names "")
foreach(dir IN LISTS lib_dirs)
  if(IS_DIRECTORY "${dir}")
    file(GLOB_RECURSE hs RELATIVE "${dir}" "${dir}/*.hpp" "${dir}/*.h")
    foreach(h IN LISTS hs)
      get_filename_component(name "${h}" NAME)
      list(APPEND lib_header_names "${name}")
    endforeach()
  endif()
endforeach()

function(check_folder folder allowed_kinds)
  file(GLOB_RECURSE sources "${ROOT}/${folder}/*.h" "${ROOT}/${folder}/*.hpp" "${ROOT}/${folder}/*.c"
       "${ROOT}/${folder}/*.cpp")
  foreach(file IN LISTS sources)
    file(RELATIVE_PATH rel "${ROOT}" "${file}")
    includes_of("${file}" incs)
    foreach(inc IN LISTS incs)
      string(REPLACE "|" ";" parts "${inc}")
      list(GET parts 0 style)
      list(GET parts 1 text)
      project_header_kind("${text}" kind)
      if(NOT kind STREQUAL "system" AND NOT kind IN_LIST allowed_kinds)
        list(APPEND violations "${rel}: includes <${text}> (${kind}/), which ${folder}/ must not use")
      endif()
    endforeach()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)  # once: each PARENT_SCOPE set replaces the last
endfunction()

# Quoted includes of a plugin resolve in its own folder or in libs/: never
# in a sibling plugin's folder.
function(check_plugin_quoted_includes)
  file(GLOB plugin_dirs LIST_DIRECTORIES true "${ROOT}/plugins/*")
  foreach(dir IN LISTS plugin_dirs)
    if(NOT IS_DIRECTORY "${dir}")
      continue()
    endif()
    get_filename_component(plugin "${dir}" NAME)
    file(GLOB_RECURSE sources "${dir}/*.h" "${dir}/*.hpp" "${dir}/*.c" "${dir}/*.cpp")
    foreach(file IN LISTS sources)
      file(RELATIVE_PATH rel "${ROOT}" "${file}")
      includes_of("${file}" incs)
      foreach(inc IN LISTS incs)
        string(REPLACE "|" ";" parts "${inc}")
        list(GET parts 0 style)
        list(GET parts 1 text)
        if(NOT style STREQUAL "quoted")
          continue()
        endif()
        get_filename_component(name "${text}" NAME)
        if(text MATCHES "\\.\\./" OR
           (NOT EXISTS "${dir}/${text}" AND NOT name IN_LIST lib_header_names))
          list(APPEND violations "${rel}: includes \"${text}\", which is neither in plugins/${plugin}/ nor in libs/")
        endif()
      endforeach()
    endforeach()
    if(EXISTS "${dir}/CMakeLists.txt")
      file(STRINGS "${dir}/CMakeLists.txt" cmake_lines)
      foreach(other_dir IN LISTS plugin_dirs)
        get_filename_component(other "${other_dir}" NAME)
        if(other STREQUAL plugin OR NOT IS_DIRECTORY "${other_dir}")
          continue()
        endif()
        foreach(line IN LISTS cmake_lines)
          string(REGEX REPLACE "#.*" "" code "${line}")
          if(code MATCHES "plugins/${other}([/ \"]|$)" OR code MATCHES "aidrl_${other}([ )\"]|_|$)")
            list(APPEND violations "plugins/${plugin}/CMakeLists.txt: refers to plugin ${other}: ${line}")
          endif()
        endforeach()
      endforeach()
    endif()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)
endfunction()

check_folder(abi "abi")
check_folder(libs "abi;libs")
check_folder(plugins "abi;libs")
check_folder(core "abi;core")
check_plugin_quoted_includes()

list(FILTER violations EXCLUDE REGEX "^$")
if(violations)
  list(LENGTH violations n)
  string(REPLACE ";" "\n  " shown "${violations}")
  message(FATAL_ERROR "layering: ${n} violation(s):\n  ${shown}\n"
                      "Move the shared code into abi/sdk (header-only) or libs/ and link it by name.")
endif()
message(STATUS "layering: abi/, libs/, plugins/ and core/ keep to their layers")
