# A plugin author's path through an installed aidrl, with the headers alone:
#   cmake -DBUILD_DIR=<build> -DWORK_DIR=<scratch> -DLIBDIR=<libdir> -DCXX=<c++>
#         [-DSANITIZER_COMPILE_FLAGS="..." -DSANITIZER_LINK_FLAGS="..."] -P plugin_sdk_only.cmake
#
# 1. cmake --install <build> --prefix <scratch>/prefix;
# 2. find_package(aidrl COMPONENTS plugin) defines the SDK targets and not
#    the host's; an unknown component, a host component of an install
#    without the host targets and each misuse of aidrl_add_plugin() fail
#    with their message;
# 3. with the host's CMake targets deleted from the prefix and Eigen3,
#    tomlplusplus and Threads made unfindable, examples/plant_plugin (as
#    installed) configures, builds and installs with its INSTALL rule into
#    <prefix>/<libdir>/aidrl/plugins, and the installed `aidrl` lists it from
#    there and checks it with no --plugin-path; its search path is that
#    folder alone;
# 4. INSTALL DESTINATION elsewhere installs there, and aidrl finds that copy
#    only once the folder is named (AIDRL_PLUGIN_PATH).
cmake_minimum_required(VERSION 3.19)  # string(JSON), file(REAL_PATH)

include("${CMAKE_CURRENT_LIST_DIR}/install_support.cmake")
require_install_args(plugin_sdk_only.cmake BUILD_DIR WORK_DIR CXX LIBDIR)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
file(REAL_PATH "${prefix}" real_prefix)  # the core finds its plugins from its own canonical path
set(plugin_dir "${real_prefix}/${LIBDIR}/aidrl/plugins")

# configure(name body [FAILS] OUTPUT var): configures a one-file project
# (no language: nothing is compiled) whose CMakeLists.txt is body. With no
# language CMake knows no library architecture, so find_package() would not
# search lib/x86_64-linux-gnu: aidrl_DIR names the package's folder (the
# plugin below, a CXX project, finds it through CMAKE_PREFIX_PATH alone).
function(configure name body)
  cmake_parse_arguments(C "FAILS" "OUTPUT" "" ${ARGN})
  set(dir "${WORK_DIR}/probe/${name}")
  file(WRITE "${dir}/CMakeLists.txt" "cmake_minimum_required(VERSION 3.16)\nproject(${name} LANGUAGES NONE)\n${body}\n")
  set(fails "")
  if(C_FAILS)
    set(fails FAILS)
  endif()
  run(COMMAND ${CMAKE_COMMAND} -S "${dir}" -B "${dir}/build" "-DCMAKE_PREFIX_PATH=${prefix}"
              "-Daidrl_DIR=${prefix}/${LIBDIR}/cmake/aidrl" ${fails} ALL_OUTPUT out)
  set(${C_OUTPUT} "${out}" PARENT_SCOPE)
endfunction()

# 2. Components.
set(report [[
foreach(t abi sdk core aidrl)
  if(TARGET aidrl::${t})
    message(STATUS "aidrl::${t}: yes")
  else()
    message(STATUS "aidrl::${t}: no")
  endif()
endforeach()
message(STATUS "AIDRL_PLUGIN_DIR=${AIDRL_PLUGIN_DIR}")]])
configure(plugin_only "find_package(aidrl REQUIRED COMPONENTS plugin)\n${report}" OUTPUT out)
expect("${out}" "aidrl::abi: yes -- aidrl::sdk: yes -- aidrl::core: no -- aidrl::aidrl: no " "COMPONENTS plugin")
expect("${out}" "AIDRL_PLUGIN_DIR=(${prefix}|${real_prefix})/${LIBDIR}/aidrl/plugins " "COMPONENTS plugin's AIDRL_PLUGIN_DIR")
configure(host "find_package(aidrl REQUIRED COMPONENTS core capi)\n${report}" OUTPUT out)
expect("${out}" "aidrl::abi: yes -- aidrl::sdk: yes -- aidrl::core: yes -- aidrl::aidrl: yes " "COMPONENTS core capi")
configure(unknown "find_package(aidrl REQUIRED COMPONENTS plugin sdk)" FAILS OUTPUT out)
expect("${out}" "unknown component 'sdk': aidrl's components are plugin \\(aidrl::abi, aidrl::sdk and aidrl_add_plugin\\(\\), headers only\\), core \\(aidrl::core, the C\\+\\+ host library\\) and capi \\(aidrl::aidrl, the C API\\)"
       "an unknown component")
configure(optional "find_package(aidrl REQUIRED COMPONENTS plugin OPTIONAL_COMPONENTS sdk)
message(STATUS \"optional sdk found: '\${aidrl_sdk_FOUND}', plugin found: '\${aidrl_plugin_FOUND}'\")" OUTPUT out)
expect("${out}" "optional sdk found: 'FALSE', plugin found: 'TRUE'" "an unknown optional component")
message(STATUS "find_package(aidrl COMPONENTS plugin) loads the SDK alone; an unknown component is refused")

# Each misuse of aidrl_add_plugin() says what is wrong.
set(find "find_package(aidrl REQUIRED COMPONENTS plugin)")
configure(no_keyword "${find}\naidrl_add_plugin(x x.cpp)" FAILS OUTPUT out)
expect("${out}" "aidrl_add_plugin\\(x\\): unknown argument\\(s\\) 'x.cpp'; the form is aidrl_add_plugin\\(<name> SOURCES"
       "a source without SOURCES")
configure(no_sources "${find}\naidrl_add_plugin(x INSTALL)" FAILS OUTPUT out)
expect("${out}" "aidrl_add_plugin\\(x\\): no SOURCES; the form is" "no SOURCES")
configure(dest_alone "${find}\naidrl_add_plugin(x SOURCES x.cpp DESTINATION lib/x)" FAILS OUTPUT out)
expect("${out}" "aidrl_add_plugin\\(x\\): DESTINATION needs INSTALL" "DESTINATION without INSTALL")
configure(dest_empty "${find}\naidrl_add_plugin(x SOURCES x.cpp INSTALL DESTINATION)" FAILS OUTPUT out)
expect("${out}" "aidrl_add_plugin\\(x\\): DESTINATION has no folder" "an empty DESTINATION")
configure(no_package "add_library(aidrl::sdk INTERFACE IMPORTED)
include(\"${prefix}/${LIBDIR}/cmake/aidrl/AidrlPlugin.cmake\")\naidrl_add_plugin(x SOURCES x.cpp INSTALL)" FAILS OUTPUT out)
expect("${out}" "aidrl_add_plugin\\(x\\): INSTALL without DESTINATION installs into AIDRL_PLUGIN_DIR" "INSTALL without the package")
message(STATUS "aidrl_add_plugin() refuses each misuse with its message")

# 3. The headers alone: without the host's CMake targets a host component is
# refused, and the plugin still builds.
file(GLOB host_targets "${prefix}/${LIBDIR}/cmake/aidrl/aidrlTargets*.cmake")
if(NOT host_targets)
  message(FATAL_ERROR "the install has no aidrlTargets*.cmake in ${prefix}/${LIBDIR}/cmake/aidrl")
endif()
file(REMOVE ${host_targets})
configure(host_missing "find_package(aidrl REQUIRED COMPONENTS core)" FAILS OUTPUT out)
expect("${out}" "component 'core' is not installed: .* has no aidrlTargets.cmake" "a host component without the host")

set(examples "${prefix}/share/aidrl/examples")
run(COMMAND ${CMAKE_COMMAND} -S "${examples}/plant_plugin" -B "${WORK_DIR}/tank" "-DCMAKE_PREFIX_PATH=${prefix}"
            "-DCMAKE_CXX_COMPILER=${CXX}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON
            -DCMAKE_DISABLE_FIND_PACKAGE_tomlplusplus=ON -DCMAKE_DISABLE_FIND_PACKAGE_Threads=ON ${user_flags}
    ALL_OUTPUT configured)
# CMake names the three CMAKE_DISABLE_FIND_PACKAGE_<P> as unused: nothing
# ever asked for those packages. Beyond those names, neither the log nor the
# cache may mention them.
expect("${configured}" "Manually-specified variables were not used by the project: .*CMAKE_DISABLE_FIND_PACKAGE_Eigen3"
       "the configure of examples/plant_plugin (Eigen3 was looked for)")
expect("${configured}" "not used by the project: .*CMAKE_DISABLE_FIND_PACKAGE_tomlplusplus"
       "the configure of examples/plant_plugin (tomlplusplus was looked for)")
expect("${configured}" "not used by the project: .*CMAKE_DISABLE_FIND_PACKAGE_Threads"
       "the configure of examples/plant_plugin (Threads was looked for)")
file(READ "${WORK_DIR}/tank/CMakeCache.txt" cache)
string(REGEX REPLACE "CMAKE_DISABLE_FIND_PACKAGE_[A-Za-z0-9]+" "" log_rest "${configured}")
string(REGEX REPLACE "[^\n]*CMAKE_DISABLE_FIND_PACKAGE_[^\n]*" "" cache_rest "${cache}")
foreach(dep Eigen toml Thread pthread)
  if(log_rest MATCHES "${dep}" OR cache_rest MATCHES "${dep}")
    message(FATAL_ERROR "the plugin's configure log or cache mentions ${dep}: it must need only aidrl's headers\n"
                        "${configured}")
  endif()
endforeach()
run(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/tank")
run(COMMAND ${CMAKE_COMMAND} --install "${WORK_DIR}/tank")
if(NOT EXISTS "${plugin_dir}/aidrl_single_tank.so")
  message(FATAL_ERROR "the plugin's INSTALL rule did not install ${plugin_dir}/aidrl_single_tank.so")
endif()
message(STATUS "examples/plant_plugin builds with the headers alone and installs into ${plugin_dir}")

# The installed aidrl finds it in its own folder, the only one it searches unasked.
run(COMMAND "${prefix}/bin/aidrl" plugins --json OUTPUT plugins_json)
string(JSON n_folders LENGTH "${plugins_json}" search_folders)
string(JSON folder GET "${plugins_json}" search_folders 0 folder)
string(JSON origin GET "${plugins_json}" search_folders 0 origin)
if(NOT n_folders EQUAL 1 OR NOT folder STREQUAL "${plugin_dir}" OR NOT origin STREQUAL "install_prefix")
  message(FATAL_ERROR "the installed aidrl's search path is not ${plugin_dir} alone:\n${plugins_json}")
endif()
function(find_listed json name out_path out_origin)
  string(JSON n LENGTH "${json}" plugins)
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    string(JSON listed ERROR_VARIABLE no_name GET "${json}" plugins ${i} name)
    if(listed STREQUAL name)
      string(JSON path GET "${json}" plugins ${i} path)
      string(JSON origin GET "${json}" plugins ${i} origin)
      set(${out_path} "${path}" PARENT_SCOPE)
      set(${out_origin} "${origin}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "aidrl plugins --json does not list ${name}:\n${json}")
endfunction()
find_listed("${plugins_json}" single_tank path origin)
if(NOT path STREQUAL "${plugin_dir}/aidrl_single_tank.so" OR NOT origin STREQUAL "install_prefix")
  message(FATAL_ERROR "single_tank is listed from ${path} (${origin}), not from ${plugin_dir} (install_prefix)")
endif()
run(COMMAND "${prefix}/bin/aidrl" check single_tank ALL_OUTPUT checked)
expect("${checked}" "0 failed, [0-9]+ skipped: the plugin conforms" "aidrl check single_tank")
message(STATUS "the installed aidrl lists and checks single_tank from ${plugin_dir} with no --plugin-path")

# 4. INSTALL DESTINATION: installed where asked, found once that folder is named.
set(src "${WORK_DIR}/elsewhere")
file(WRITE "${src}/CMakeLists.txt" "cmake_minimum_required(VERSION 3.16)
project(elsewhere LANGUAGES CXX)
find_package(aidrl REQUIRED COMPONENTS plugin)
aidrl_add_plugin(single_tank SOURCES \"${examples}/plant_plugin/single_tank.cpp\" INSTALL DESTINATION lib/my-plugins)\n")
run(COMMAND ${CMAKE_COMMAND} -S "${src}" -B "${src}/build" "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_CXX_COMPILER=${CXX}"
            -DCMAKE_BUILD_TYPE=Release "-DCMAKE_INSTALL_PREFIX=${WORK_DIR}/user" ${user_flags})
run(COMMAND ${CMAKE_COMMAND} --build "${src}/build")
run(COMMAND ${CMAKE_COMMAND} --install "${src}/build")
set(user_dir "${WORK_DIR}/user/lib/my-plugins")
if(NOT EXISTS "${user_dir}/aidrl_single_tank.so")
  message(FATAL_ERROR "INSTALL DESTINATION lib/my-plugins did not install ${user_dir}/aidrl_single_tank.so")
endif()
run(COMMAND "${prefix}/bin/aidrl" plugins --json ENV "AIDRL_PLUGIN_PATH=${user_dir}" OUTPUT plugins_json)
find_listed("${plugins_json}" single_tank path origin)
if(NOT path STREQUAL "${user_dir}/aidrl_single_tank.so" OR NOT origin STREQUAL "environment")
  message(FATAL_ERROR "with AIDRL_PLUGIN_PATH=${user_dir}, single_tank is listed from ${path} (${origin})")
endif()
message(STATUS "INSTALL DESTINATION installs into ${user_dir}, found through AIDRL_PLUGIN_PATH")
file(REMOVE_RECURSE "${WORK_DIR}")
