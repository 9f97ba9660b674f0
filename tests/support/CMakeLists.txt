# Helpers for every test folder that are not project code: child processes
# (spawn with argv and environment, pipes, waiting with a timeout, signals)
# and scratch folders. Headers are included as "support/<name>.hpp".
add_library(aidrl_test_support STATIC child_process.cpp files.cpp)
target_include_directories(aidrl_test_support PUBLIC "${PROJECT_SOURCE_DIR}/tests")
target_compile_options(aidrl_test_support PRIVATE ${AIDRL_WARNINGS})

# The counting malloc of the no-allocation tests: an object library, so its
# malloc is in every binary that links it (from an archive it would only be
# pulled by a reference), and only in those, each its own test binary.
add_library(aidrl_allocation_counter OBJECT allocation_counter.cpp)
target_include_directories(aidrl_allocation_counter PUBLIC "${PROJECT_SOURCE_DIR}/tests")
target_compile_options(aidrl_allocation_counter PRIVATE ${AIDRL_WARNINGS})

add_executable(test_support test_child_process.cpp)
target_link_libraries(test_support PRIVATE aidrl_test_support Catch2::Catch2WithMain)
target_compile_options(test_support PRIVATE ${AIDRL_WARNINGS})
catch_discover_tests(test_support TEST_PREFIX "support/")
