# The loop layout of the decentralised priors (p_controller, pi_controller):
# one value per loop from a list parameter (a single value broadcasts), the
# input-output pairing, and the "kp[1]" names get_param reads, so both
# priors read and name their loops the same way.
add_library(aidrl_prior_loops STATIC prior_loops.cpp)
add_library(aidrl::prior_loops ALIAS aidrl_prior_loops)
target_include_directories(aidrl_prior_loops PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(aidrl_prior_loops PUBLIC aidrl_sdk)
set_target_properties(aidrl_prior_loops PROPERTIES ${AIDRL_LIB_PROPERTIES})
target_compile_options(aidrl_prior_loops PRIVATE ${AIDRL_WARNINGS})
