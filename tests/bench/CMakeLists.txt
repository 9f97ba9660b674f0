# Whole-toolkit benchmarks: a program that prints figures. The ctest entry
# only checks that it still runs (--quick); it asserts no timing.
if(AIDRL_BUILD_BENCHMARKS)
  add_executable(aidrl_bench aidrl_bench.cpp export_bench.cpp fmu_bench.cpp offpolicy_bench.cpp)
  target_link_libraries(aidrl_bench PRIVATE aidrl_core aidrl::nn aidrl_compiled_controller)
  target_compile_options(aidrl_bench PRIVATE ${AIDRL_WARNINGS})
  target_compile_definitions(aidrl_bench PRIVATE AIDRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                AIDRL_TEST_FMU_DIR="${CMAKE_BINARY_DIR}/test_fmus")
  set_target_properties(aidrl_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  # The test FMUs are built by tests/fmu (added after this folder).
  add_dependencies(aidrl_bench aidrl_double_tank aidrl_p_controller aidrl_ppo aidrl_sac aidrl_td3 aidrl_fmu
                   aidrl_test_fmus)
  add_test(NAME bench_smoke COMMAND aidrl_bench --quick)
endif()
