# The install as users get it: `cmake --install` into a scratch prefix, the
# out-of-tree plant plugin (examples/plant_plugin) and the C example built
# against the installed package, ResidualPPO trained on the plant with the
# installed CLI. Needs the whole build (it installs it), so it runs last.
# In a sanitized build the user's code gets the sanitizer flags too: the C
# example links the instrumented libaidrl, whose runtime must come first.
# LIBDIR is where this configure installs the libraries, plugins and CMake
# package under the prefix: lib for /usr/local, lib/x86_64-linux-gnu for
# /usr (GNUInstallDirs), so the scripts must not assume lib.
string(JOIN " " sanitizer_compile_flags ${AIDRL_SANITIZER_COMPILE_FLAGS})
string(JOIN " " sanitizer_link_flags ${AIDRL_SANITIZER_LINK_FLAGS})
add_test(NAME install/package_builds_and_trains_an_out_of_tree_plant
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch
          -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
          -DCXX=${CMAKE_CXX_COMPILER} -DCC=${CMAKE_C_COMPILER}
          "-DSANITIZER_COMPILE_FLAGS=${sanitizer_compile_flags}" "-DSANITIZER_LINK_FLAGS=${sanitizer_link_flags}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_use.cmake)
math(EXPR install_timeout "300 * ${AIDRL_TEST_TIMEOUT_SCALE}")
set_tests_properties(install/package_builds_and_trains_an_out_of_tree_plant PROPERTIES TIMEOUT ${install_timeout})

# A plugin author's path with the headers alone: find_package(aidrl
# COMPONENTS plugin) with Eigen, toml++ and Threads unfindable and the host's
# CMake targets gone, aidrl_add_plugin(... INSTALL) into the prefix, found by
# the installed aidrl with no option; the messages of each misuse.
add_test(NAME install/plugin_builds_with_headers_only_and_installs_where_aidrl_finds_it
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch-sdk
          -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
          -DCXX=${CMAKE_CXX_COMPILER}
          "-DSANITIZER_COMPILE_FLAGS=${sanitizer_compile_flags}" "-DSANITIZER_LINK_FLAGS=${sanitizer_link_flags}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/plugin_sdk_only.cmake)
set_tests_properties(install/plugin_builds_with_headers_only_and_installs_where_aidrl_finds_it
  PROPERTIES TIMEOUT ${install_timeout})

# Without LIBDIR, or with an absolute one (it ignores `cmake --install
# --prefix`), the scripts stop with a message rather than fail later on a
# missing file.
foreach(script install_and_use plugin_sdk_only)
  set(args -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch-args
           -DCXX=${CMAKE_CXX_COMPILER} -DCC=${CMAKE_C_COMPILER})
  # CMake wraps a message at any blank: match each blank as a run of blanks
  # and newlines (and no ';', which would split the regex into a list).
  set(needs "${script}.cmake: -DLIBDIR=\\.\\.\\. is required")
  set(absolute "${script}.cmake: LIBDIR=/usr/lib is absolute. configure with a relative CMAKE_INSTALL_LIBDIR")
  string(REPLACE " " "[ \n]+" needs "${needs}")
  string(REPLACE " " "[ \n]+" absolute "${absolute}")
  add_test(NAME install/${script}_needs_the_libdir
    COMMAND ${CMAKE_COMMAND} ${args} -P ${CMAKE_CURRENT_SOURCE_DIR}/${script}.cmake)
  set_tests_properties(install/${script}_needs_the_libdir PROPERTIES PASS_REGULAR_EXPRESSION "${needs}")
  add_test(NAME install/${script}_refuses_an_absolute_libdir
    COMMAND ${CMAKE_COMMAND} ${args} -DLIBDIR=/usr/lib -P ${CMAKE_CURRENT_SOURCE_DIR}/${script}.cmake)
  set_tests_properties(install/${script}_refuses_an_absolute_libdir PROPERTIES PASS_REGULAR_EXPRESSION "${absolute}")
endforeach()
