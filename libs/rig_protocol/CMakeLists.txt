# The rig's serial protocol: framing, CRC-8, dialect templates and line
# reassembly, with no I/O. The driver plugin and the emulator both speak it.
add_library(aidrl_rig_protocol STATIC rig_protocol.cpp rig_dialect.cpp line_assembler.cpp)
add_library(aidrl::rig_protocol ALIAS aidrl_rig_protocol)
target_include_directories(aidrl_rig_protocol PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(aidrl_rig_protocol PROPERTIES ${AIDRL_LIB_PROPERTIES})
target_compile_options(aidrl_rig_protocol PRIVATE ${AIDRL_WARNINGS})
