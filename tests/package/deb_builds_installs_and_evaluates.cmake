# cmake -DCPACK=... -DDPKG_DEB=... -DBUILD_DIR=... -DWORK_DIR=... -DVERSION=x.y.z -DLIBDIR=lib
#       -DEXPECT_MAN=0|1 -DEXPECT_DOCS=0|1 -DEXPECT_MEX=0|1 [-DOCTAVE=octave-cli] -P deb_builds_installs_and_evaluates.cmake
# -DDEB=<file.deb> checks that package instead of building one (the self-test's broken packages).
#
# Builds the Debian package of BUILD_DIR into WORK_DIR, checks its control
# fields and its file list, extracts it into WORK_DIR/root and evaluates the
# packaged example manifest with the packaged CLI (and the packaged MEX when
# Octave is there): the reference figure -371.6515.
cmake_minimum_required(VERSION 3.16)
set(reference "-371.6515")

function(run_checked what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc}):\n  ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

# cpack in a scratch folder: the .deb and its staging tree stay out of the build.
function(build_package)
  file(REMOVE_RECURSE "${WORK_DIR}")
  file(MAKE_DIRECTORY "${WORK_DIR}")
  run_checked("cpack -G DEB of ${BUILD_DIR}" "${CPACK}" -G DEB --config "${BUILD_DIR}/CPackConfig.cmake" -B "${WORK_DIR}")
  run_checked("dpkg --print-architecture" dpkg --print-architecture)
  string(STRIP "${out}" arch)
  set(deb "${WORK_DIR}/aidrl_${VERSION}_${arch}.deb")
  if(NOT EXISTS "${deb}")
    file(GLOB made "${WORK_DIR}/*.deb")
    message(FATAL_ERROR "cpack wrote no ${deb} (CPACK_DEBIAN_FILE_NAME DEB-DEFAULT in cmake/Packaging.cmake); "
                        "it wrote: ${made}")
  endif()
  set(deb "${deb}" PARENT_SCOPE)
endfunction()

# Depends comes from dpkg-shlibdeps: empty means it did not run or saw no binary.
function(check_control)
  run_checked("dpkg-deb --info" "${DPKG_DEB}" --info "${deb}")
  foreach(field IN ITEMS "Package: aidrl" "Version: ${VERSION}" "Section: science" "Maintainer: ")
    string(FIND "${out}" "${field}" at)
    if(at LESS 0)
      message(FATAL_ERROR "the control file of ${deb} has no '${field}':\n${out}")
    endif()
  endforeach()
  if(NOT out MATCHES "\n Depends: ([^\n]*)")
    message(FATAL_ERROR "the control file of ${deb} has no Depends (CPACK_DEBIAN_PACKAGE_SHLIBDEPS):\n${out}")
  endif()
  set(depends "${CMAKE_MATCH_1}")
  foreach(lib IN ITEMS libc6 libstdc\\+\\+6)
    if(NOT depends MATCHES "(^|, )${lib}( |,|$)")
      message(FATAL_ERROR "Depends of ${deb} lacks ${lib}: '${depends}'")
    endif()
  endforeach()
  message(STATUS "Depends: ${depends}")
endfunction()

# The files a user relies on, by the path the package installs them to.
function(check_contents)
  run_checked("dpkg-deb --contents" "${DPKG_DEB}" --contents "${deb}")
  set(lib "usr/${LIBDIR}")
  set(wanted usr/bin/aidrl ${lib}/libaidrl_core.so.${VERSION} ${lib}/libaidrl.so.${VERSION}
      ${lib}/aidrl/plugins/aidrl_double_tank.so ${lib}/aidrl/plugins/aidrl_p_controller.so
      ${lib}/aidrl/plugins/aidrl_ppo.so ${lib}/cmake/aidrl/aidrlConfig.cmake ${lib}/cmake/aidrl/AidrlPlugin.cmake
      usr/include/aidrl/plugin.h usr/include/aidrl/aidrl.h usr/include/aidrl/plugin_support.hpp
      usr/include/aidrl/sdk/sdk.hpp usr/share/aidrl/examples/p_prior.toml
      usr/share/aidrl/examples/data/double_tank_eval_episodes.csv usr/share/doc/aidrl/copyright)
  if(EXPECT_DOCS)
    list(APPEND wanted usr/share/doc/aidrl/html/index.html usr/share/doc/aidrl/html/plugin__support_8hpp.html)
  endif()
  if(EXPECT_MAN)
    list(APPEND wanted usr/share/man/man1/aidrl.1.gz)
  endif()
  if(EXPECT_MEX)
    list(APPEND wanted ${lib}/aidrl/matlab/aidrl_mex.mex ${lib}/aidrl/matlab/aidrl_open.m
         ${lib}/aidrl/matlab/aidrl_evaluate.m)
  endif()
  set(absent "")
  foreach(path IN LISTS wanted)
    string(FIND "${out}" " ./${path}\n" at)
    if(at LESS 0)
      list(APPEND absent "/${path}")
    endif()
  endforeach()
  if(absent)
    list(JOIN absent "\n  " absent)
    message(FATAL_ERROR "${deb} lacks:\n  ${absent}\n(contents: dpkg-deb --contents ${deb})")
  endif()
  list(LENGTH wanted n)
  message(STATUS "${deb}: all ${n} expected files present")
endfunction()

# The packaged CLI, libraries and plugins alone: the build tree's are not on
# any path (the core looks for plugins beside its own library).
function(evaluate_extracted)
  set(root "${WORK_DIR}/root")
  run_checked("dpkg-deb -x" "${DPKG_DEB}" -x "${deb}" "${root}")
  set(env ${CMAKE_COMMAND} -E env --unset=AIDRL_PLUGIN_PATH "LD_LIBRARY_PATH=${root}/usr/${LIBDIR}")
  run_checked("the packaged aidrl evaluate" ${env} "${root}/usr/bin/aidrl" evaluate
              "${root}/usr/share/aidrl/examples/p_prior.toml" --csv "${WORK_DIR}/evaluation.csv")
  string(FIND "${out}" "${reference}" at)
  if(at LESS 0)
    message(FATAL_ERROR "the packaged aidrl evaluate did not print the reference mean return ${reference}:\n${out}")
  endif()
  run_checked("the packaged aidrl plugins" ${env} "${root}/usr/bin/aidrl" plugins)
  string(FIND "${out}" "${root}/usr/${LIBDIR}/aidrl/plugins" at)
  if(at LESS 0)
    message(FATAL_ERROR "the packaged aidrl does not list plugins from the package's own folder "
                        "${root}/usr/${LIBDIR}/aidrl/plugins:\n${out}")
  endif()
  message(STATUS "packaged aidrl evaluate: ${reference}")
  set(root "${root}" PARENT_SCOPE)
endfunction()

# help2man ran the CLI by name, not by its path in the build folder.
function(check_man_page)
  find_program(gzip_program gzip)
  if(NOT EXPECT_MAN OR NOT gzip_program)
    return()
  endif()
  run_checked("gzip -cd aidrl.1.gz" "${gzip_program}" -cd "${root}/usr/share/man/man1/aidrl.1.gz")
  foreach(text IN ITEMS ".TH AIDRL \"1\"" "evaluate" "SEE ALSO")
    string(FIND "${out}" "${text}" at)
    if(at LESS 0)
      message(FATAL_ERROR "the man page aidrl.1 lacks '${text}':\n${out}")
    endif()
  endforeach()
  string(FIND "${out}" "${BUILD_DIR}" at)
  if(at GREATER_EQUAL 0)
    message(FATAL_ERROR "the man page aidrl.1 names the build folder ${BUILD_DIR}: help2man must run `aidrl` from PATH")
  endif()
endfunction()

# The packaged MEX and wrappers, by one addpath, in Octave.
function(evaluate_with_mex)
  if(NOT EXPECT_MEX OR NOT OCTAVE)
    return()
  endif()
  # Statements end in newlines: a ';' would split the CMake argument list.
  string(JOIN "\n" code "addpath('${root}/usr/${LIBDIR}/aidrl/matlab')"
         "h = aidrl_open('${root}/usr/share/aidrl/examples/p_prior.toml')" "e = aidrl_evaluate(h)"
         "printf('mex mean_return %.4f\\n', e.mean_return)" "aidrl_close(h)")
  run_checked("the packaged MEX in Octave" ${CMAKE_COMMAND} -E env --unset=AIDRL_PLUGIN_PATH "${OCTAVE}" -qfWH --eval "${code}")
  string(FIND "${out}" "mex mean_return ${reference}" at)
  if(at LESS 0)
    message(FATAL_ERROR "the packaged MEX did not give the reference mean return ${reference}:\n${out}")
  endif()
  message(STATUS "packaged MEX evaluate: ${reference}")
endfunction()

if(DEB)
  set(deb "${DEB}")
else()
  build_package()
endif()
check_control()
check_contents()
evaluate_extracted()
check_man_page()
evaluate_with_mex()
