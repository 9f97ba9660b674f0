# Tests of the header-only plugin SDK (abi/sdk): the number formatter, the
# schema constructors, Params, the function-table wrapper and the seeded
# generator. They link the SDK alone: no core, no plugin.
add_executable(test_sdk test_format.cpp test_param_info.cpp test_params.cpp test_plant_table.cpp test_plant_info_store.cpp
               test_prior_learner_table.cpp test_seeded_random.cpp test_describe_table.cpp)
target_link_libraries(test_sdk PRIVATE aidrl::sdk Catch2::Catch2WithMain)
target_compile_options(test_sdk PRIVATE ${AIDRL_WARNINGS})
catch_discover_tests(test_sdk TEST_PREFIX "sdk/")
