# The same binaries on every kernel path: `aidrl train` of ResidualPPO for
# 3,000 steps (3 updates) with AIDRL_KERNEL forced to each path. Each run
# logs (at -vv) the path it used; a path this CPU lacks is refused with a
# warning and not compared; every path the CPU has ends within 1e-4 cm of
# the generic path's evaluation (mean |e| over the 100 episodes), and the
# prior's figure is the same on all of them.
#   cmake -DAIDRL=<aidrl> -DMANIFEST=<residual_ppo.toml> -DWORK_DIR=<dir> -P kernel_paths_train.cmake
cmake_minimum_required(VERSION 3.19)  # string(JSON)

function(train path out_error out_prior out_ran)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env AIDRL_KERNEL=${path}
                          "${AIDRL}" train "${MANIFEST}" --steps 3000 --out "${WORK_DIR}/${path}" --json -vv --no-progress
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "AIDRL_KERNEL=${path}: aidrl train failed (${rc}):\n${err}")
  endif()
  if(err MATCHES "warning: [^\n]*GEMM kernel path [^\n]*AIDRL_KERNEL=${path} asks for a path this CPU lacks")
    message(STATUS "AIDRL_KERNEL=${path}: this CPU lacks it; refused with a warning, not compared")
    set(${out_ran} FALSE PARENT_SCOPE)
    return()
  endif()
  if(NOT err MATCHES "debug: [^\n]*GEMM kernel path ${path}: ")
    message(FATAL_ERROR "AIDRL_KERNEL=${path}: the log does not say the path was used:\n${err}")
  endif()
  string(JSON e GET "${out}" mean_abs_error)
  string(JSON p GET "${out}" prior mean_abs_error)
  message(STATUS "AIDRL_KERNEL=${path}: mean |e| ${e}, prior ${p}")
  set(${out_error} ${e} PARENT_SCOPE)
  set(${out_prior} ${p} PARENT_SCOPE)
  set(${out_ran} TRUE PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
train(generic want want_prior ran)
if(NOT ran)
  message(FATAL_ERROR "the generic path must run on every CPU")
endif()
foreach(path avx2 avx512)
  train(${path} got got_prior ran)
  if(ran)
    # CMake has no float arithmetic: compare in micro-cm.
    string(REGEX REPLACE "^([0-9]+)\\.([0-9][0-9][0-9][0-9][0-9][0-9]).*" "\\1\\2" got_u "${got}")
    string(REGEX REPLACE "^([0-9]+)\\.([0-9][0-9][0-9][0-9][0-9][0-9]).*" "\\1\\2" want_u "${want}")
    math(EXPR diff "${got_u} - ${want_u}")
    if(diff GREATER 100 OR diff LESS -100)
      message(FATAL_ERROR "AIDRL_KERNEL=${path}: mean |e| ${got} cm differs from the generic path's ${want} by more than 1e-4")
    endif()
    if(NOT got_prior STREQUAL want_prior)
      message(FATAL_ERROR "AIDRL_KERNEL=${path}: the prior's figure ${got_prior} differs from ${want_prior}")
    endif()
  endif()
endforeach()

# An unknown name is refused with a warning that lists the valid ones.
execute_process(COMMAND ${CMAKE_COMMAND} -E env AIDRL_KERNEL=sse9
                        "${AIDRL}" train "${MANIFEST}" --steps 200 --out "${WORK_DIR}/unknown" --no-progress
                ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT err MATCHES "warning: [^\n]*AIDRL_KERNEL=sse9 is not a kernel path \\(use avx512, avx2, generic or auto\\)")
  message(FATAL_ERROR "AIDRL_KERNEL=sse9: expected a warning naming the valid paths, got (${rc}):\n${err}")
endif()
