# The PPO learner plugin (aidrl_ppo.so). Its numerics live (over the network library libs/nn) in a static PIC
# library, aidrl_ppo_core, which the plugin and tests/ppo both link, so the
# tests reach the internals (gradients, GAE, state blob) directly.
set(AIDRL_PPO_CORE_SOURCES
  actor_critic.cpp
  gae.cpp
  ppo.cpp
  ppo_config.cpp
  ppo_loss.cpp
  ppo_state.cpp
  rollout_buffer.cpp)
list(TRANSFORM AIDRL_PPO_CORE_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
# For tests/ppo, which builds benchmark variants of the core (Eigen's GEMM,
# Eigen over OpenBLAS) from the same sources (with libs/nn's).
set(AIDRL_PPO_CORE_SOURCES "${AIDRL_PPO_CORE_SOURCES}" CACHE INTERNAL "Sources of aidrl_ppo_core")

add_library(aidrl_ppo_core STATIC ${AIDRL_PPO_CORE_SOURCES})
target_include_directories(aidrl_ppo_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(aidrl_ppo_core PUBLIC aidrl::nn aidrl::learner_state aidrl_sdk)
target_compile_options(aidrl_ppo_core PRIVATE ${AIDRL_EIGEN_WARNINGS})
set_target_properties(aidrl_ppo_core PROPERTIES ${AIDRL_LIB_PROPERTIES})

aidrl_add_plugin(ppo SOURCES ppo_plugin.cpp LINK aidrl_ppo_core)
target_compile_options(aidrl_ppo PRIVATE ${AIDRL_EIGEN_WARNINGS})
