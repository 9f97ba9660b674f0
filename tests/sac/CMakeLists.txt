# Tests of the SAC learner's internals and of its plugin table (dlopen),
# and its benchmark (sac_bench, not a test: run it by hand).
add_executable(sac_tests test_core.cpp test_learner.cpp)
target_link_libraries(sac_tests PRIVATE aidrl_sac_core Catch2::Catch2WithMain)
target_compile_options(sac_tests PRIVATE ${AIDRL_EIGEN_WARNINGS})
# The plugin's C table, through the one plugin host (aidrl::PluginHost, in the core).
if(TARGET aidrl_core)
  target_sources(sac_tests PRIVATE test_plugin.cpp test_plugin_describe.cpp)
  target_link_libraries(sac_tests PRIVATE aidrl_core aidrl_test_support)
  target_compile_definitions(sac_tests PRIVATE AIDRL_SAC_PLUGIN_PATH="$<TARGET_FILE:aidrl_sac>")
  add_dependencies(sac_tests aidrl_sac)
endif()
catch_discover_tests(sac_tests TEST_PREFIX "sac: ")

# Its own binary: it replaces malloc to count allocations.
add_executable(sac_alloc_tests test_no_alloc.cpp)
target_link_libraries(sac_alloc_tests PRIVATE aidrl_allocation_counter aidrl_sac_core Catch2::Catch2WithMain)
target_compile_options(sac_alloc_tests PRIVATE ${AIDRL_EIGEN_WARNINGS})
catch_discover_tests(sac_alloc_tests TEST_PREFIX "sac: ")

if(AIDRL_BUILD_BENCHMARKS)
  add_executable(sac_bench sac_bench.cpp)
  target_link_libraries(sac_bench PRIVATE aidrl_sac_core)
  target_compile_options(sac_bench PRIVATE ${AIDRL_EIGEN_WARNINGS})
endif()
