# The C example built against the installed package (in the aidrl tree,
# tests/capi builds the same file):
#
#   cmake -S examples/c -B build-c -DCMAKE_PREFIX_PATH=<aidrl prefix>
#   cmake --build build-c
#   build-c/aidrl_example <prefix>/share/aidrl/examples/residual_ppo.toml
cmake_minimum_required(VERSION 3.16)
project(aidrl_c_example VERSION 1.0.0 LANGUAGES C)

find_package(aidrl 0.1 REQUIRED)

add_executable(aidrl_example aidrl_example.c)
# aidrl::aidrl is libaidrl with aidrl.h; libm for the plant model.
target_link_libraries(aidrl_example PRIVATE aidrl::aidrl m)
set_target_properties(aidrl_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
