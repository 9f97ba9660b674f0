# The network library of the learner plugins: Eigen tensors, dense layers
# and MLPs with hand-written backward passes, the GEMM kernels, Adam, the
# initialisers. Headers as "nn/<name>.hpp".
#
# Everything is compiled for the build's target (baseline x86-64 unless
# AIDRL_NATIVE=ON) except the instruction-set kernels: one object library
# per ISA, compiled with that ISA's flags and chosen at run time
# (src/kernel_path.cpp). They include no Eigen, so no inline function
# compiled for AVX-512 can be merged into the baseline code.
set(AIDRL_NN_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/adam.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/gemm.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/init.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/kernel_path.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/mlp.cpp)

foreach(isa IN ITEMS avx2 avx512)
  add_library(aidrl_nn_${isa} OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/src/kernels/gemm_${isa}.cpp)
  target_include_directories(aidrl_nn_${isa} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/include"
                                                     "${CMAKE_CURRENT_SOURCE_DIR}/src")
  set_target_properties(aidrl_nn_${isa} PROPERTIES ${AIDRL_LIB_PROPERTIES})
  target_compile_options(aidrl_nn_${isa} PRIVATE ${AIDRL_EIGEN_WARNINGS})  # GCC 12 PR 105593 in its AVX-512 headers
endforeach()
target_compile_options(aidrl_nn_avx2 PRIVATE -mavx2 -mfma)
target_compile_options(aidrl_nn_avx512 PRIVATE -mavx512f -mavx2 -mfma)
set(AIDRL_NN_KERNEL_OBJECTS $<TARGET_OBJECTS:aidrl_nn_avx2> $<TARGET_OBJECTS:aidrl_nn_avx512>)

# For tests/ppo, which builds benchmark variants (Eigen's GEMM, Eigen over
# OpenBLAS) from the same sources.
set(AIDRL_NN_SOURCES "${AIDRL_NN_SOURCES};${AIDRL_NN_KERNEL_OBJECTS}" CACHE INTERNAL "Sources of aidrl_nn")
set(AIDRL_NN_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/include" CACHE INTERNAL "Headers of aidrl_nn")

add_library(aidrl_nn STATIC ${AIDRL_NN_SOURCES})
add_library(aidrl::nn ALIAS aidrl_nn)
target_include_directories(aidrl_nn PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(aidrl_nn PUBLIC aidrl_sdk Eigen3::Eigen)
set_target_properties(aidrl_nn PROPERTIES ${AIDRL_LIB_PROPERTIES})
target_compile_options(aidrl_nn PRIVATE ${AIDRL_EIGEN_WARNINGS})
# AIDRL_NATIVE=ON: the numeric code (this library and everything that
# links it: the learners, their tests and benchmarks) is compiled for this
# machine's CPU; the core, the CLI and the C API stay portable.
if(AIDRL_NATIVE)
  target_compile_options(aidrl_nn PUBLIC -march=native)
endif()
