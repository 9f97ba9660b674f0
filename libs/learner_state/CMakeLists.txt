# The state blob of the learner plugins: framing (magic, format version,
# length, CRC-32) and bounds-checked reading, so every learner refuses a
# truncated, corrupt or foreign state with the same status and words.
# Headers as "learner_state/<name>.hpp".
add_library(aidrl_learner_state STATIC src/state_blob.cpp)
add_library(aidrl::learner_state ALIAS aidrl_learner_state)
target_include_directories(aidrl_learner_state PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(aidrl_learner_state PUBLIC aidrl_sdk)
set_target_properties(aidrl_learner_state PROPERTIES ${AIDRL_LIB_PROPERTIES})
