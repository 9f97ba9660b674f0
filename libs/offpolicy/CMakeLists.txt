# What the off-policy learners (SAC, TD3) share beyond the network library:
# the replay buffer (saved with the learner's state) and the Polyak update
# of target networks. Headers as "offpolicy/<name>.hpp".
add_library(aidrl_offpolicy STATIC src/replay_buffer.cpp)
add_library(aidrl::offpolicy ALIAS aidrl_offpolicy)
target_include_directories(aidrl_offpolicy PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(aidrl_offpolicy PUBLIC aidrl::nn aidrl::learner_state aidrl_sdk)
set_target_properties(aidrl_offpolicy PROPERTIES ${AIDRL_LIB_PROPERTIES})
target_compile_options(aidrl_offpolicy PRIVATE ${AIDRL_EIGEN_WARNINGS})
