cmake_minimum_required(VERSION 3.16)
project(aidrl VERSION 0.5.0 DESCRIPTION "Reinforcement learning aided by a prior controller, for set-point control"
        LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(AIDRL_BUILD_TESTS "Build the Catch2 tests" ON)
option(AIDRL_BUILD_BENCHMARKS "Build the benchmark programs" ON)
find_package(Doxygen 1.9 QUIET COMPONENTS dot)
option(AIDRL_BUILD_DOCS "Add the Doxygen 'docs' target and its tests" ${DOXYGEN_FOUND})
option(AIDRL_NATIVE "Compile the numeric code (libs/nn and the learners) for this machine's CPU (-march=native); the default build runs on any x86-64 and picks its GEMM kernels at run time" OFF)
option(AIDRL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(AIDRL_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; implies AIDRL_SANITIZE)" OFF)
option(AIDRL_BUILD_CORE "Build the core, the CLI and the C API (OFF builds plugins and their tests only)" ON)

include(GNUInstallDirs)
# Where plugins live in the build tree and in an install prefix; the core
# searches both by default.
set(AIDRL_BUILD_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins")
set(AIDRL_INSTALL_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/aidrl/plugins")
set(AIDRL_INSTALL_DATA_DIR "${CMAKE_INSTALL_DATADIR}/aidrl")

set(AIDRL_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 reports false -Wmaybe-uninitialized inside its own AVX-512
# intrinsics (the _mm512_undefined_* self-initialisation, GCC PR 105593,
# fixed in GCC 13) wherever Eigen's products and packet code are inlined.
# Only that warning is dropped, only for GCC < 13, only on the targets that inline Eigen.
set(AIDRL_EIGEN_WARNINGS ${AIDRL_WARNINGS})
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND AIDRL_EIGEN_WARNINGS -Wno-maybe-uninitialized)
endif()

# Static libraries linked into MODULE plugins: position independent, and
# their symbols stay hidden there like the plugin's own.
set(AIDRL_LIB_PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
if(AIDRL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "AIDRL_FUZZ=ON needs clang for libFuzzer (this is ${CMAKE_CXX_COMPILER_ID}); configure a "
                        "fresh build folder with -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(AIDRL_SANITIZE ON)
  # Coverage feedback from every library the fuzz targets reach, plugins too.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# The sanitizer flags, kept in variables so that code built outside this
# project against a sanitized build (tests/install) gets the same ones.
set(AIDRL_SANITIZER_COMPILE_FLAGS "")
set(AIDRL_SANITIZER_LINK_FLAGS "")
if(AIDRL_SANITIZE)
  set(AIDRL_SANITIZER_COMPILE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  set(AIDRL_SANITIZER_LINK_FLAGS -fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # clang links its sanitizer runtime statically into executables only, so
    # plugins (linked with --no-undefined) would not link; the shared runtime
    # serves the programs, the libraries and the plugins they dlopen alike.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-runtime-dir OUTPUT_VARIABLE _aidrl_sanitizer_runtime_dir
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND AIDRL_SANITIZER_LINK_FLAGS -shared-libsan "-Wl,-rpath,${_aidrl_sanitizer_runtime_dir}")
  endif()
  add_compile_options(${AIDRL_SANITIZER_COMPILE_FLAGS})
  add_link_options(${AIDRL_SANITIZER_LINK_FLAGS})
endif()
# Sanitized code runs several times slower: tests scale their timeouts by
# this factor (override with -DAIDRL_TEST_TIMEOUT_SCALE=<n>).
if(NOT DEFINED AIDRL_TEST_TIMEOUT_SCALE)
  if(AIDRL_SANITIZE)
    set(AIDRL_TEST_TIMEOUT_SCALE 4)
  else()
    set(AIDRL_TEST_TIMEOUT_SCALE 1)
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(AidrlPlugin)

# The layers, lowest first; each folder depends only on those above it:
#   abi/      the plugin contract (plugin.h) and the header-only C++ SDK
#   libs/     small libraries two parts share (models, protocol, networks)
#   core/     the host library and the aidrl CLI
#   capi/     the host C API (aidrl.h, libaidrl) over the core
#   plugins/  the shipped plugins: abi/, the SDK and libs/ only
#   tools/    programs other than the CLI (the rig emulator)
add_subdirectory(abi)
add_subdirectory(libs)
if(AIDRL_BUILD_CORE)
  add_subdirectory(core)
  add_subdirectory(capi)
endif()
add_subdirectory(plugins)
add_subdirectory(tools)

if(AIDRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AIDRL_BUILD_DOCS)
  add_subdirectory(docs)
endif()

# Package config so that find_package(aidrl) works from an install prefix.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/aidrlConfig.cmake.in "${CMAKE_BINARY_DIR}/aidrlConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/aidrl"
  PATH_VARS AIDRL_INSTALL_PLUGIN_DIR)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/aidrlConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_BINARY_DIR}/aidrlConfig.cmake" "${CMAKE_BINARY_DIR}/aidrlConfigVersion.cmake"
              cmake/AidrlPlugin.cmake cmake/aidrl_plugin.map
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/aidrl")
# Two export sets, so that a plugin author's find_package(aidrl COMPONENTS
# plugin) loads the header-only targets alone: aidrlPluginTargets (abi, sdk)
# and aidrlTargets (core, aidrl: the host, absent from a plugins-only build).
install(EXPORT aidrlPluginTargets NAMESPACE aidrl:: DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/aidrl")
if(AIDRL_BUILD_CORE)
  install(EXPORT aidrlTargets NAMESPACE aidrl:: DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/aidrl")
endif()
install(DIRECTORY examples/ DESTINATION "${AIDRL_INSTALL_DATA_DIR}/examples")
include(Packaging)
