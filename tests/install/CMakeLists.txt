# The install as users get it: `cmake --install` into a scratch prefix, the
# out-of-tree plant plugin (examples/plant_plugin) and the C example built
# against the installed package, ResidualPPO trained on the plant with the
# installed CLI. Needs the whole build (it installs it), so it runs last.
add_test(NAME install/package_builds_and_trains_an_out_of_tree_plant
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch
          -DCXX=${CMAKE_CXX_COMPILER} -DCC=${CMAKE_C_COMPILER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_use.cmake)
set_tests_properties(install/package_builds_and_trains_an_out_of_tree_plant PROPERTIES TIMEOUT 300)
