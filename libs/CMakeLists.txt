# libs/: small static libraries that two or more parts of the project share,
# each linked by name (never found through a sibling plugin):
#   double_tank_model  the double-tank ODE (plant plugin, rig emulator, tests)
#   rig_protocol       the rig's serial framing (rig driver, emulator, tests)
#   nn                 dense networks, GEMM kernels, Adam (learner plugins)
#   learner_state      the learner plugins' state blob framing and reader
#   offpolicy          replay buffer and target networks (SAC and TD3)
#   prior_loops        per-loop gains and pairing of the P and PI priors
#   compiled_controller  a compiled C export loaded and stepped (exported_c, tests)
# They are linked into MODULE plugins, so they take AIDRL_LIB_PROPERTIES
# (top-level CMakeLists.txt).

add_subdirectory(double_tank_model)
add_subdirectory(rig_protocol)
add_subdirectory(nn)
add_subdirectory(learner_state)
add_subdirectory(offpolicy)
add_subdirectory(prior_loops)
add_subdirectory(compiled_controller)
