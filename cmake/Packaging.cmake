# The Debian package: `cpack -G DEB` in the build folder (or
# `cmake --build DIR --target package`) writes aidrl_<version>_amd64.deb.
# It holds what `cmake --install` installs (CLI, libraries, plugins, headers,
# CMake package, examples, the MEX gateway), plus the HTML documentation, the
# man page aidrl(1) and the copyright file. Included last by the top-level
# CMakeLists.txt, so that every install() rule exists already.
#
# The package installs under /usr. GNUInstallDirs picks the libdir from
# CMAKE_INSTALL_PREFIX at configure time: lib/x86_64-linux-gnu for /usr
# (Debian's multiarch layout), lib for anything else. Configure the build
# that makes the package with -DCMAKE_INSTALL_PREFIX=/usr to get the Debian
# layout; a build for /usr/local still packages a working /usr/lib layout,
# since the core finds its plugins next to libaidrl_core.so.

set(AIDRL_PACKAGE_MAINTAINER "aidrl developers <aidrl@example.invalid>"
    CACHE STRING "Maintainer field of the Debian package (name <email>)")

# --- The man page, aidrl(1), from `aidrl --help` --------------------------
find_program(AIDRL_HELP2MAN help2man)
find_program(AIDRL_GZIP gzip)
if(TARGET aidrl AND AIDRL_HELP2MAN AND AIDRL_GZIP)
  set(_aidrl_man_dir "${CMAKE_BINARY_DIR}/man")
  set(_aidrl_man_include "${_aidrl_man_dir}/aidrl.h2m")
  # The sections --help does not print; paths relative to the prefix since
  # the same build serves `cmake --install` anywhere and the /usr package.
  # Written through a copy that keeps its time stamp unless the text changes,
  # so a re-configure does not remake the man page.
  file(WRITE "${_aidrl_man_include}.new" "[SEE ALSO]
The HTML documentation in share/doc/aidrl/html and the example manifests in
share/aidrl/examples under the install prefix (/usr for the Debian package);
`aidrl SUBCOMMAND --help' for each subcommand.
")
  configure_file("${_aidrl_man_include}.new" "${_aidrl_man_include}" COPYONLY)
  # Run as `aidrl` from PATH, so that the usage line names the program, not
  # the build folder it was made in.
  add_custom_command(OUTPUT "${_aidrl_man_dir}/aidrl.1.gz"
    COMMAND ${CMAKE_COMMAND} -E env "PATH=$<TARGET_FILE_DIR:aidrl>:/usr/bin:/bin"
            ${AIDRL_HELP2MAN} --no-info --no-discard-stderr --section=1
            "--name=reinforcement learning aided by a prior controller" "--version-string=${PROJECT_VERSION}"
            "--include=${_aidrl_man_include}" --output=${_aidrl_man_dir}/aidrl.1 aidrl
    COMMAND ${AIDRL_GZIP} -9nf "${_aidrl_man_dir}/aidrl.1"
    DEPENDS aidrl "${_aidrl_man_include}"
    COMMENT "help2man: the aidrl(1) man page from aidrl --help"
    VERBATIM)
  add_custom_target(aidrl_man_page ALL DEPENDS "${_aidrl_man_dir}/aidrl.1.gz")
  install(FILES "${_aidrl_man_dir}/aidrl.1.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
elseif(TARGET aidrl)
  message(STATUS "help2man or gzip not found: no aidrl(1) man page in the install and the package "
                 "(apt-get install help2man)")
endif()

# --- The copyright file Debian requires (share/doc/<package>/copyright) ---
# The source tree states no licence: the file says so rather than guessing.
file(WRITE "${CMAKE_BINARY_DIR}/debian/copyright"
"Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/
Upstream-Name: aidrl
Comment: ${PROJECT_DESCRIPTION}.
 Built from the aidrl source tree, version ${PROJECT_VERSION}.

Files: *
Copyright: the aidrl authors
License: none-stated
 The aidrl source tree carries no licence file or licence statement. Until
 its authors state one, no permission to redistribute or modify is granted
 beyond what applicable law allows; ask the authors.
")
install(FILES "${CMAKE_BINARY_DIR}/debian/copyright" DESTINATION "${CMAKE_INSTALL_DOCDIR}")

# --- CPack --------------------------------------------------------------
set(CPACK_PACKAGE_NAME "aidrl")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_CONTACT "${AIDRL_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION
    "aidrl trains a residual reinforcement learner (PPO, SAC, TD3) on top of a prior controller (P, PI) for \
set-point control of any plant given as a plugin, evaluates it on a fixed set and simulates tracking runs. \
The package holds the aidrl command-line program, the host library and its C API (libaidrl), the shipped plugins, \
the plugin SDK headers and CMake package (find_package(aidrl)), the example manifests, the MEX gateway for \
Octave, the HTML documentation and the man page.")
# `cmake --build DIR --target package` makes the .deb alone, as `cpack -G DEB` does.
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# dpkg-shlibdeps runs in the staging root: this relative folder is where the
# CLI, libaidrl and the MEX find libaidrl_core.so, which no Debian package provides.
string(REGEX REPLACE "^/" "" _aidrl_staged_libdir "${CPACK_PACKAGING_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${_aidrl_staged_libdir}")
# What dpkg-shlibdeps cannot see: building against the CMake package needs
# CMake and a compiler (no other library: Eigen and toml++ are private to
# the shared libraries), `aidrl report` plots with gnuplot, the MEX runs in
# Octave. None of it is needed to run the CLI, so they are only suggested.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "cmake, g++, gnuplot-nox, octave")

# cpack builds the HTML documentation first (the Doxygen `docs` target runs
# on every build, so no build of `all` makes it); see docs/CMakeLists.txt.
set(AIDRL_CPACK_PROJECT_CONFIG "${CMAKE_BINARY_DIR}/CPackProjectConfig.cmake")
if(TARGET docs)
  file(WRITE "${AIDRL_CPACK_PROJECT_CONFIG}"
"# Written by cmake/Packaging.cmake: the package carries the HTML documentation.
# AIDRL_DOCS_BUILD_DIR may be preset (the test of this failure does).
if(NOT DEFINED AIDRL_DOCS_BUILD_DIR)
  set(AIDRL_DOCS_BUILD_DIR \"${CMAKE_BINARY_DIR}\")
endif()
if(CPACK_INSTALL_CMAKE_PROJECTS)  # a binary package, not `package_source`
  execute_process(COMMAND \"${CMAKE_COMMAND}\" --build \"\${AIDRL_DOCS_BUILD_DIR}\" --target docs RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR \"aidrl: building the documentation for the package failed (exit \${rc}): \"
                        \"fix the Doxygen warnings above (cmake --build \${AIDRL_DOCS_BUILD_DIR} --target docs), \"
                        \"or configure with -DAIDRL_BUILD_DOCS=OFF for a package without it\")
  endif()
endif()
")
  if(AIDRL_BUILD_TESTS)
    # A failed docs build stops cpack with a message saying how to fix it.
    add_test(NAME package/cpack_stops_when_the_docs_fail
      COMMAND ${CMAKE_COMMAND} -DCPACK_INSTALL_CMAKE_PROJECTS=probe
              -DAIDRL_DOCS_BUILD_DIR=${CMAKE_BINARY_DIR}/no-such-build-folder -P "${AIDRL_CPACK_PROJECT_CONFIG}")
    set_tests_properties(package/cpack_stops_when_the_docs_fail PROPERTIES LABELS package TIMEOUT 60
      PASS_REGULAR_EXPRESSION "building the documentation for the[ \n]+package failed")
  endif()
else()
  file(WRITE "${AIDRL_CPACK_PROJECT_CONFIG}" "# No docs target (AIDRL_BUILD_DOCS=OFF or no Doxygen): no HTML documentation.\n")
  message(STATUS "No 'docs' target: the Debian package will have no HTML documentation")
endif()
set(CPACK_PROJECT_CONFIG_FILE "${AIDRL_CPACK_PROJECT_CONFIG}")

if(NOT CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  message(STATUS "The Debian package installs under /usr with libdir '${CMAKE_INSTALL_LIBDIR}'; configure with "
                 "-DCMAKE_INSTALL_PREFIX=/usr for Debian's multiarch libdir")
endif()

include(CPack)
