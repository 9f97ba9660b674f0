# tools/: programs other than the aidrl CLI (which is core/cli).
add_subdirectory(rig_emulator)
