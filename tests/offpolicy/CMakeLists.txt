# Tests of what the off-policy learners share (libs/offpolicy).
add_executable(offpolicy_tests test_replay_buffer.cpp)
target_link_libraries(offpolicy_tests PRIVATE aidrl::offpolicy Catch2::Catch2WithMain)
target_compile_options(offpolicy_tests PRIVATE ${AIDRL_EIGEN_WARNINGS})
catch_discover_tests(offpolicy_tests TEST_PREFIX "offpolicy: ")
