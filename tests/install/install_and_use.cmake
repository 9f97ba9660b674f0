# Installs aidrl into a fresh prefix and uses it as a user would:
#   cmake -DBUILD_DIR=<build> -DWORK_DIR=<scratch> -DLIBDIR=<libdir> -DCXX=<c++> -DCC=<cc>
#         [-DSANITIZER_COMPILE_FLAGS="..." -DSANITIZER_LINK_FLAGS="..."] -P install_and_use.cmake
#
# 1. cmake --install <build> --prefix <scratch>/prefix, and the files a user
#    needs are there;
# 2. the installed `aidrl` finds its plugins in the prefix, not the build;
# 3. examples/plant_plugin (as installed) builds against the package with
#    find_package(aidrl COMPONENTS plugin) and aidrl_add_plugin(), `aidrl
#    check` passes it from its build folder (plugin_sdk_only.cmake installs it),
#    and the installed `aidrl` trains ResidualPPO on it: the learner must
#    match or beat the P prior;
# 4. examples/c builds against aidrl::aidrl (find_package(aidrl), no
#    COMPONENTS: everything) and runs with libaidrl.
cmake_minimum_required(VERSION 3.19)  # string(JSON)

include("${CMAKE_CURRENT_LIST_DIR}/install_support.cmake")
require_install_args(install_and_use.cmake BUILD_DIR WORK_DIR CXX CC LIBDIR)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

# 1. Install.
run(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(f bin/aidrl ${LIBDIR}/libaidrl.so ${LIBDIR}/libaidrl_core.so include/aidrl/aidrl.h include/aidrl/aidrl_callbacks.h
          include/aidrl/plugin.h include/aidrl/plugin_support.hpp ${LIBDIR}/cmake/aidrl/aidrlConfig.cmake
          ${LIBDIR}/cmake/aidrl/AidrlPlugin.cmake ${LIBDIR}/cmake/aidrl/aidrlPluginTargets.cmake ${LIBDIR}/cmake/aidrl/aidrlTargets.cmake
          ${LIBDIR}/aidrl/plugins/aidrl_double_tank.so ${LIBDIR}/aidrl/plugins/aidrl_ppo.so
          ${LIBDIR}/aidrl/plugins/aidrl_p_controller.so share/aidrl/examples/plant_plugin/CMakeLists.txt
          share/aidrl/examples/c/aidrl_example.c share/aidrl/examples/residual_ppo.toml)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "the install lacks ${f}")
  endif()
endforeach()
message(STATUS "installed into ${prefix}")

# 2. The installed CLI's plugins come from the prefix.
run(COMMAND "${prefix}/bin/aidrl" plugins --json OUTPUT plugins_json)
string(JSON n LENGTH "${plugins_json}" plugins)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON path GET "${plugins_json}" plugins ${i} path)
  string(FIND "${path}" "${BUILD_DIR}/" in_build)
  string(FIND "${path}" "${prefix}/" in_prefix)
  if(in_build EQUAL 0 AND NOT in_prefix EQUAL 0)  # the scratch prefix itself lives in the build
    message(FATAL_ERROR "the installed aidrl loads ${path} from the build tree")
  endif()
endforeach()
message(STATUS "the installed aidrl finds ${n} plugins outside the build tree")

# 3. The out-of-tree plant, from the installed examples, against the package.
set(examples "${prefix}/share/aidrl/examples")
run(COMMAND ${CMAKE_COMMAND} -S "${examples}/plant_plugin" -B "${WORK_DIR}/tank" "-DCMAKE_PREFIX_PATH=${prefix}"
            "-DCMAKE_CXX_COMPILER=${CXX}" -DCMAKE_BUILD_TYPE=Release ${user_flags})
run(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/tank")
run(COMMAND "${prefix}/bin/aidrl" describe single_tank --plugin-path "${WORK_DIR}/tank" OUTPUT described)
if(NOT described MATCHES "pump_gain")
  message(FATAL_ERROR "aidrl describe single_tank does not list pump_gain:\n${described}")
endif()
# The installed conformance checker passes the out-of-tree plant (it exits
# non-zero, failing run(), when any row FAILs).
run(COMMAND "${prefix}/bin/aidrl" check single_tank --plugin-path "${WORK_DIR}/tank" OUTPUT checked)
if(NOT checked MATCHES "0 failed, [0-9]+ skipped: the plugin conforms")
  message(FATAL_ERROR "aidrl check single_tank did not conform:\n${checked}")
endif()
message(STATUS "aidrl check passes the out-of-tree plant")
run(COMMAND "${prefix}/bin/aidrl" train "${examples}/plant_plugin/single_tank.toml" --plugin-path "${WORK_DIR}/tank"
            --steps 5000 --out "${WORK_DIR}/run" --json --no-progress
    OUTPUT train_json)
string(JSON completed GET "${train_json}" completed)
string(JSON steps GET "${train_json}" steps)
string(JSON learner GET "${train_json}" mean_abs_error)
string(JSON prior GET "${train_json}" prior mean_abs_error)
string(JSON unit GET "${train_json}" output_unit)
message(STATUS "single_tank, 5000 steps: ResidualPPO mean |e| ${learner} ${unit}, P prior alone ${prior} ${unit}")
if(NOT completed OR NOT steps EQUAL 5000)
  message(FATAL_ERROR "training did not complete 5000 steps:\n${train_json}")
endif()
# ResidualPPO starts at the prior; after 5000 steps it must be no worse
# (measured: 0.198 vs 0.363 cm with seed 1, 0.15-0.16 with seeds 2 and 3).
if(learner GREATER prior)
  message(FATAL_ERROR "the learner (${learner} cm) is worse than the prior alone (${prior} cm)")
endif()

# 4. The C example against aidrl::aidrl.
run(COMMAND ${CMAKE_COMMAND} -S "${examples}/c" -B "${WORK_DIR}/c" "-DCMAKE_PREFIX_PATH=${prefix}"
            "-DCMAKE_C_COMPILER=${CC}" -DCMAKE_BUILD_TYPE=Release ${user_flags})
run(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/c")
run(COMMAND "${WORK_DIR}/c/aidrl_example" "${examples}/residual_ppo.toml" --steps 1000 OUTPUT c_out)
if(NOT c_out MATCHES "tracking_mean_abs_error = [0-9.]+")
  message(FATAL_ERROR "the installed C example printed no tracking figure:\n${c_out}")
endif()
message(STATUS "the C example runs against the installed libaidrl")
file(REMOVE_RECURSE "${WORK_DIR}")
