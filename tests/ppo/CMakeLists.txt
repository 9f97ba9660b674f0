# Tests of the PPO learner's internals and of its plugin table (dlopen),
# and its benchmark (ppo_bench, not a test: run it by hand).
add_executable(ppo_tests
  test_gemm.cpp
  test_kernel_paths.cpp
  test_gradcheck.cpp
  test_nn_parts.cpp
  test_gae.cpp
  test_loss.cpp
  test_learner.cpp)
target_link_libraries(ppo_tests PRIVATE aidrl_ppo_core Catch2::Catch2WithMain)
target_compile_options(ppo_tests PRIVATE ${AIDRL_EIGEN_WARNINGS})
# The plugin's C table, through the one plugin host (aidrl::PluginHost, in the core).
if(TARGET aidrl_core)
  target_sources(ppo_tests PRIVATE test_plugin_abi.cpp test_plugin_messages.cpp test_plugin_describe.cpp)
  target_link_libraries(ppo_tests PRIVATE aidrl_core aidrl_test_support)
  target_compile_definitions(ppo_tests PRIVATE AIDRL_PPO_PLUGIN_PATH="$<TARGET_FILE:aidrl_ppo>")
  add_dependencies(ppo_tests aidrl_ppo)
endif()
catch_discover_tests(ppo_tests TEST_PREFIX "ppo: ")

# Its own binary: it replaces malloc to count allocations.
add_executable(ppo_alloc_tests test_no_alloc.cpp)
target_link_libraries(ppo_alloc_tests PRIVATE aidrl_allocation_counter aidrl_ppo_core Catch2::Catch2WithMain)
target_compile_options(ppo_alloc_tests PRIVATE ${AIDRL_EIGEN_WARNINGS})
catch_discover_tests(ppo_alloc_tests TEST_PREFIX "ppo: ")

if(AIDRL_BUILD_BENCHMARKS)
  add_executable(ppo_bench ppo_bench.cpp)
  target_link_libraries(ppo_bench PRIVATE aidrl_ppo_core)
  target_compile_options(ppo_bench PRIVATE ${AIDRL_EIGEN_WARNINGS})

  # The same benchmark over the alternatives the kernel was chosen against:
  # Eigen's own GEMM, and Eigen over OpenBLAS. Not built by default.
  add_library(aidrl_ppo_core_eigen STATIC EXCLUDE_FROM_ALL ${AIDRL_PPO_CORE_SOURCES} ${AIDRL_NN_SOURCES})
  target_compile_definitions(aidrl_ppo_core_eigen PUBLIC AIDRL_NN_EIGEN_GEMM)
  target_include_directories(aidrl_ppo_core_eigen PUBLIC "${PROJECT_SOURCE_DIR}/plugins/ppo" "${AIDRL_NN_INCLUDE_DIR}")
  target_link_libraries(aidrl_ppo_core_eigen PUBLIC aidrl::learner_state aidrl_sdk Eigen3::Eigen)
  add_executable(ppo_bench_eigen EXCLUDE_FROM_ALL ppo_bench.cpp)
  target_link_libraries(ppo_bench_eigen PRIVATE aidrl_ppo_core_eigen)

  set(BLA_VENDOR OpenBLAS)
  find_package(BLAS QUIET)
  if(BLAS_FOUND)
    add_library(aidrl_ppo_core_openblas STATIC EXCLUDE_FROM_ALL ${AIDRL_PPO_CORE_SOURCES} ${AIDRL_NN_SOURCES})
    target_compile_definitions(aidrl_ppo_core_openblas PUBLIC AIDRL_NN_EIGEN_GEMM EIGEN_USE_BLAS)
    target_include_directories(aidrl_ppo_core_openblas PUBLIC "${PROJECT_SOURCE_DIR}/plugins/ppo" "${AIDRL_NN_INCLUDE_DIR}")
    target_link_libraries(aidrl_ppo_core_openblas PUBLIC aidrl::learner_state aidrl_sdk Eigen3::Eigen BLAS::BLAS)
    add_executable(ppo_bench_openblas EXCLUDE_FROM_ALL ppo_bench.cpp)
    target_link_libraries(ppo_bench_openblas PRIVATE aidrl_ppo_core_openblas)
  endif()
endif()

# The same CLI binary and plugins on every kernel path (AIDRL_KERNEL).
if(TARGET aidrl)
  add_test(NAME ppo/kernel_paths_train
    COMMAND ${CMAKE_COMMAND} -DAIDRL=$<TARGET_FILE:aidrl> -DMANIFEST=${PROJECT_SOURCE_DIR}/examples/residual_ppo.toml
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/kernel_paths -P ${CMAKE_CURRENT_SOURCE_DIR}/kernel_paths_train.cmake)
  math(EXPR kernel_paths_timeout "120 * ${AIDRL_TEST_TIMEOUT_SCALE}")
  set_tests_properties(ppo/kernel_paths_train PROPERTIES TIMEOUT ${kernel_paths_timeout})
endif()

# The kernel objects export their table and nothing the linker could merge.
add_test(NAME ppo/kernel_objects_export_only_their_table
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:aidrl_nn_avx2>;$<TARGET_OBJECTS:aidrl_nn_avx512>,$<SEMICOLON>>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/kernel_objects_export.cmake)
