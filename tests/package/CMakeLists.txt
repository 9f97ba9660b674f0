# The Debian package as a user gets it: cpack -G DEB builds the .deb (the
# docs included), dpkg-deb shows its dependencies and files, and the CLI
# and the MEX extracted from it evaluate the installed example manifest.
# It packs the whole build and reruns Doxygen, so it is labelled `package`
# (ctest -LE package leaves it out) and runs alone: the docs it rebuilds are
# what the docs test and an install read.
find_program(AIDRL_DPKG_DEB dpkg-deb)
find_program(AIDRL_DPKG_SHLIBDEPS dpkg-shlibdeps)
find_program(AIDRL_FILE_PROGRAM file)
set(name package/deb_builds_installs_and_evaluates)
set(missing "")
foreach(pair IN ITEMS "AIDRL_DPKG_DEB=dpkg-deb" "AIDRL_DPKG_SHLIBDEPS=dpkg-shlibdeps" "AIDRL_FILE_PROGRAM=file")
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 variable)
  list(GET pair 1 program)
  if(NOT ${variable})
    list(APPEND missing "${program}")
  endif()
endforeach()
if(NOT CMAKE_CPACK_COMMAND)
  list(APPEND missing cpack)
endif()
if(AIDRL_SANITIZE)
  # A sanitized build is not a package anyone installs (its binaries need
  # libasan and abort on a leak); the Release build of CI's first stage
  # packs and checks the real one.
  add_test(NAME ${name} COMMAND sh -c "echo 'skipped: AIDRL_SANITIZE=ON builds are not packaged'; exit 77")
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS package)
  return()
elseif(missing)
  list(JOIN missing ", " missing)
  add_test(NAME ${name} COMMAND sh -c
    "echo 'skipped: the Debian package test needs cpack, dpkg-deb, dpkg-shlibdeps and file; missing: ${missing} (apt-get install dpkg-dev file)'; exit 77")
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS package)
  return()
endif()

# The man page and the docs targets are made after tests/ (cmake/Packaging.cmake,
# docs/): generator expressions see them.
add_test(NAME ${name}
  COMMAND ${CMAKE_COMMAND} -DCPACK=${CMAKE_CPACK_COMMAND} -DDPKG_DEB=${AIDRL_DPKG_DEB}
          -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch
          -DVERSION=${PROJECT_VERSION} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
          -DEXPECT_MAN=$<TARGET_EXISTS:aidrl_man_page> -DEXPECT_DOCS=$<TARGET_EXISTS:docs>
          -DEXPECT_MEX=$<TARGET_EXISTS:aidrl_mex> -DOCTAVE=${AIDRL_OCTAVE_CLI}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/deb_builds_installs_and_evaluates.cmake)
math(EXPR package_timeout "300 * ${AIDRL_TEST_TIMEOUT_SCALE}")
set_tests_properties(${name} PROPERTIES TIMEOUT ${package_timeout} LABELS package RUN_SERIAL ON)

# The check itself refuses a package without Depends or without its files.
add_test(NAME package/the_package_check_refuses_a_broken_deb
  COMMAND ${CMAKE_COMMAND} -DDPKG_DEB=${AIDRL_DPKG_DEB} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/selftest
          -DCHECKER=${CMAKE_CURRENT_SOURCE_DIR}/deb_builds_installs_and_evaluates.cmake
          -P ${CMAKE_CURRENT_SOURCE_DIR}/checker_selftest.cmake)
set_tests_properties(package/the_package_check_refuses_a_broken_deb PROPERTIES TIMEOUT 60 LABELS package)
