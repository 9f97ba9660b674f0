# The TD3 learner plugin (aidrl_td3.so). Its numerics live (over libs/nn and
# libs/offpolicy) in a static PIC library, aidrl_td3_core, which the plugin
# and tests/td3 both link, so the tests reach the internals directly.
add_library(aidrl_td3_core STATIC td3.cpp td3_config.cpp td3_nets.cpp td3_state.cpp)
target_include_directories(aidrl_td3_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(aidrl_td3_core PUBLIC aidrl::offpolicy aidrl::nn aidrl::learner_state aidrl_sdk)
target_compile_options(aidrl_td3_core PRIVATE ${AIDRL_EIGEN_WARNINGS})
set_target_properties(aidrl_td3_core PROPERTIES ${AIDRL_LIB_PROPERTIES})

aidrl_add_plugin(td3 SOURCES td3_plugin.cpp LINK aidrl_td3_core)
target_compile_options(aidrl_td3 PRIVATE ${AIDRL_EIGEN_WARNINGS})
