# The PPO learner plugin (aidrl_ppo.so). Its numerics live in a static PIC
# library, aidrl_ppo_core, which the plugin and tests/ppo both link, so the
# tests reach the internals (gradients, GAE, state blob) directly.
set(AIDRL_PPO_CORE_SOURCES
  nn/adam.cpp
  nn/gemm.cpp
  nn/init.cpp
  nn/mlp.cpp
  nn/random.cpp
  actor_critic.cpp
  gae.cpp
  ppo.cpp
  ppo_config.cpp
  ppo_loss.cpp
  ppo_state.cpp
  rollout_buffer.cpp
  state_blob.cpp)
list(TRANSFORM AIDRL_PPO_CORE_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
# For tests/ppo, which builds benchmark variants of the core (Eigen's GEMM,
# Eigen over OpenBLAS) from the same sources.
set(AIDRL_PPO_CORE_SOURCES "${AIDRL_PPO_CORE_SOURCES}" CACHE INTERNAL "Sources of aidrl_ppo_core")

# GCC 12 reports false -Wmaybe-uninitialized inside its own AVX-512
# intrinsics (the _mm512_undefined_* self-initialisation, GCC PR 105593,
# fixed in GCC 13) wherever Eigen's products and packet code are inlined.
# Only that warning is dropped, only for GCC < 13, only on these targets.
set(AIDRL_PPO_WARNINGS ${AIDRL_WARNINGS})
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND AIDRL_PPO_WARNINGS -Wno-maybe-uninitialized)
endif()
set(AIDRL_PPO_WARNINGS "${AIDRL_PPO_WARNINGS}" CACHE INTERNAL "Warning flags of the PPO targets")

add_library(aidrl_ppo_core STATIC ${AIDRL_PPO_CORE_SOURCES})
target_include_directories(aidrl_ppo_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(aidrl_ppo_core PUBLIC aidrl_abi Eigen3::Eigen)
target_compile_options(aidrl_ppo_core PRIVATE ${AIDRL_PPO_WARNINGS})
set_target_properties(aidrl_ppo_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

aidrl_add_plugin(ppo SOURCES ppo_plugin.cpp LINK aidrl_ppo_core)
target_compile_options(aidrl_ppo PRIVATE ${AIDRL_PPO_WARNINGS})
