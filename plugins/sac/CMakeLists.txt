# The SAC learner plugin (aidrl_sac.so). Its numerics live (over libs/nn and
# libs/offpolicy) in a static PIC library, aidrl_sac_core, which the plugin
# and tests/sac both link, so the tests reach the losses and the state blob.
add_library(aidrl_sac_core STATIC
  sac.cpp
  sac_config.cpp
  sac_core.cpp
  sac_state.cpp
  squashed_gaussian.cpp)
target_include_directories(aidrl_sac_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(aidrl_sac_core PUBLIC aidrl::offpolicy aidrl::nn aidrl::learner_state aidrl_sdk)
target_compile_options(aidrl_sac_core PRIVATE ${AIDRL_EIGEN_WARNINGS})
set_target_properties(aidrl_sac_core PROPERTIES ${AIDRL_LIB_PROPERTIES})

aidrl_add_plugin(sac SOURCES sac_plugin.cpp LINK aidrl_sac_core)
target_compile_options(aidrl_sac PRIVATE ${AIDRL_EIGEN_WARNINGS})
