# The network library of the learner plugins: Eigen tensors, dense layers
# and MLPs with hand-written backward passes, the GEMM kernel, Adam, the
# initialisers. Headers as "nn/<name>.hpp".
set(AIDRL_NN_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/adam.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/gemm.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/init.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/mlp.cpp)
# For tests/ppo, which builds benchmark variants (Eigen's GEMM, Eigen over
# OpenBLAS) from the same sources.
set(AIDRL_NN_SOURCES "${AIDRL_NN_SOURCES}" CACHE INTERNAL "Sources of aidrl_nn")
set(AIDRL_NN_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/include" CACHE INTERNAL "Headers of aidrl_nn")

add_library(aidrl_nn STATIC ${AIDRL_NN_SOURCES})
add_library(aidrl::nn ALIAS aidrl_nn)
target_include_directories(aidrl_nn PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(aidrl_nn PUBLIC aidrl_sdk Eigen3::Eigen)
set_target_properties(aidrl_nn PROPERTIES ${AIDRL_LIB_PROPERTIES})
target_compile_options(aidrl_nn PRIVATE ${AIDRL_EIGEN_WARNINGS})
