# The install as users get it: `cmake --install` into a scratch prefix, the
# out-of-tree plant plugin (examples/plant_plugin) and the C example built
# against the installed package, ResidualPPO trained on the plant with the
# installed CLI. Needs the whole build (it installs it), so it runs last.
# In a sanitized build the user's code gets the sanitizer flags too: the C
# example links the instrumented libaidrl, whose runtime must come first.
string(JOIN " " sanitizer_compile_flags ${AIDRL_SANITIZER_COMPILE_FLAGS})
string(JOIN " " sanitizer_link_flags ${AIDRL_SANITIZER_LINK_FLAGS})
add_test(NAME install/package_builds_and_trains_an_out_of_tree_plant
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch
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
          -DCXX=${CMAKE_CXX_COMPILER}
          "-DSANITIZER_COMPILE_FLAGS=${sanitizer_compile_flags}" "-DSANITIZER_LINK_FLAGS=${sanitizer_link_flags}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/plugin_sdk_only.cmake)
set_tests_properties(install/plugin_builds_with_headers_only_and_installs_where_aidrl_finds_it
  PROPERTIES TIMEOUT ${install_timeout})
