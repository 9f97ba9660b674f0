# Tests of the TD3 learner's internals and of its plugin table (dlopen), and
# its benchmark (td3_bench, not a test: run it by hand).
add_executable(td3_tests test_nets.cpp test_learner.cpp test_state.cpp)
target_link_libraries(td3_tests PRIVATE aidrl_td3_core Catch2::Catch2WithMain)
target_compile_options(td3_tests PRIVATE ${AIDRL_EIGEN_WARNINGS})
# The plugin's C table, through the one plugin host (aidrl::PluginHost, in the core).
if(TARGET aidrl_core)
  target_sources(td3_tests PRIVATE test_plugin_abi.cpp test_plugin_describe.cpp)
  target_link_libraries(td3_tests PRIVATE aidrl_core aidrl_test_support)
  target_compile_definitions(td3_tests PRIVATE AIDRL_TD3_PLUGIN_PATH="$<TARGET_FILE:aidrl_td3>")
  add_dependencies(td3_tests aidrl_td3)
endif()
catch_discover_tests(td3_tests TEST_PREFIX "td3: ")

# Its own binary: it replaces malloc to count allocations.
add_executable(td3_alloc_tests test_no_alloc.cpp)
target_link_libraries(td3_alloc_tests PRIVATE aidrl_allocation_counter aidrl_td3_core Catch2::Catch2WithMain)
target_compile_options(td3_alloc_tests PRIVATE ${AIDRL_EIGEN_WARNINGS})
catch_discover_tests(td3_alloc_tests TEST_PREFIX "td3: ")

if(AIDRL_BUILD_BENCHMARKS)
  add_executable(td3_bench td3_bench.cpp)
  target_link_libraries(td3_bench PRIVATE aidrl_td3_core)
  target_compile_options(td3_bench PRIVATE ${AIDRL_EIGEN_WARNINGS})
endif()
