# cmake -DDPKG_DEB=... -DCHECKER=deb_builds_installs_and_evaluates.cmake -DWORK_DIR=... -P checker_selftest.cmake
#
# The package check fails on a broken package with a message that says what
# is wrong: a .deb without Depends, and one with Depends but without the
# files. Both are made by hand with dpkg-deb --build (no cpack, no build).
cmake_minimum_required(VERSION 3.16)

function(make_deb name depends)
  set(tree "${WORK_DIR}/${name}")
  file(REMOVE_RECURSE "${tree}")
  file(MAKE_DIRECTORY "${tree}/DEBIAN" "${tree}/usr/bin")
  file(WRITE "${tree}/usr/bin/aidrl" "#!/bin/sh\necho broken\n")
  set(control "Package: aidrl\nVersion: 0.3.0\nArchitecture: amd64\nSection: science\n")
  string(APPEND control "Maintainer: nobody <nobody@example.invalid>\nDescription: broken on purpose\n")
  if(depends)
    string(APPEND control "Depends: ${depends}\n")
  endif()
  file(WRITE "${tree}/DEBIAN/control" "${control}")
  execute_process(COMMAND "${DPKG_DEB}" --build --root-owner-group "${tree}" "${tree}.deb"
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dpkg-deb --build ${tree} failed: ${err}")
  endif()
endfunction()

# The checker must fail, and say `expected` (compared with runs of white
# space made one blank: CMake wraps the lines of an error message).
function(expect_refusal name expected)
  execute_process(COMMAND ${CMAKE_COMMAND} -DDPKG_DEB=${DPKG_DEB} -DDEB=${WORK_DIR}/${name}.deb
                          -DWORK_DIR=${WORK_DIR}/${name}-check -DVERSION=0.3.0 -DLIBDIR=lib -P "${CHECKER}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX REPLACE "[ \t\n]+" " " said "${err}")
  string(FIND "${said}" "${expected}" at)
  if(rc EQUAL 0 OR at LESS 0)
    message(FATAL_ERROR "the package check of ${name}.deb should fail with '${expected}'; exit ${rc}:\n${out}${err}")
  endif()
  message(STATUS "${name}.deb refused: ${expected}")
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
make_deb(no_depends "")
expect_refusal(no_depends "has no Depends (CPACK_DEBIAN_PACKAGE_SHLIBDEPS)")
make_deb(no_files "libc6 (>= 2.34), libstdc++6 (>= 11)")
expect_refusal(no_files "lacks: /usr/lib/libaidrl_core.so.0.3.0 /usr/lib/libaidrl.so.0.3.0")
