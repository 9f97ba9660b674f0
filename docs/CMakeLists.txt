# The Doxygen target `docs`: the public C headers (plugin.h, aidrl.h,
# aidrl_callbacks.h), the SDK's umbrella plugin_support.hpp (the plugin
# guide links to it) and the guides in docs/, with warnings treated as errors
# so that an undocumented symbol or a broken reference fails the build.
#
#   cmake -B build -DAIDRL_BUILD_DOCS=ON && cmake --build build --target docs
#   -> build/docs/html/index.html
#
# The manifest reference is generated from the plugins' schemas by
# generate-manifest-reference.sh on every docs build; the committed
# docs/manifest-reference.md is checked against it by a test.
#
# `cmake --install` copies build/docs/html to share/doc/aidrl/html when it has
# been built; the Debian package (cmake/Packaging.cmake) builds it first.
find_package(Doxygen 1.9 COMPONENTS dot)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Doxygen not found: no 'docs' target (apt-get install doxygen graphviz)")
  return()
endif()

set(pages_dir "${CMAKE_CURRENT_BINARY_DIR}/pages")
file(GLOB guides CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.md")
if(TARGET aidrl)
  # The committed manifest reference is replaced by a freshly generated one,
  # regenerated on every docs build: cheap, and it reads plugins that can
  # change without any file this directory knows about.
  set(generated "${pages_dir}/manifest-reference.md")
  list(REMOVE_ITEM guides "${CMAKE_CURRENT_SOURCE_DIR}/manifest-reference.md")
  set(plugin_targets "")
  foreach(name IN ITEMS double_tank heater quadruple_tank p_controller pi_controller ppo serial_rig)
    if(TARGET aidrl_${name})
      list(APPEND plugin_targets aidrl_${name})
    endif()
  endforeach()
  add_custom_target(aidrl_manifest_reference
    COMMAND ${CMAKE_COMMAND} -E make_directory "${pages_dir}"
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/generate-manifest-reference.sh" "$<TARGET_FILE:aidrl>" "${generated}"
    COMMENT "Generating the manifest reference from the plugins' schemas"
    VERBATIM)
  add_dependencies(aidrl_manifest_reference aidrl ${plugin_targets})
  list(APPEND guides "${generated}")
endif()  # else: without the CLI (AIDRL_BUILD_CORE=OFF) the committed copy is used

set(DOXYGEN_PROJECT_NAME "aidrl")
set(DOXYGEN_PROJECT_NUMBER "${PROJECT_VERSION}")
set(DOXYGEN_PROJECT_BRIEF "Reinforcement learning aided by a prior controller, for set-point control")
set(DOXYGEN_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set(DOXYGEN_GENERATE_HTML YES)
set(DOXYGEN_GENERATE_LATEX NO)
set(DOXYGEN_USE_MDFILE_AS_MAINPAGE "${CMAKE_CURRENT_SOURCE_DIR}/index.md")
set(DOXYGEN_OPTIMIZE_OUTPUT_FOR_C YES)
set(DOXYGEN_EXTRACT_ALL NO)            # so undocumented symbols are reported
set(DOXYGEN_WARN_IF_UNDOCUMENTED YES)
set(DOXYGEN_WARN_IF_DOC_ERROR YES)
set(DOXYGEN_WARN_AS_ERROR FAIL_ON_WARNINGS)  # list every warning, then fail
set(DOXYGEN_QUIET YES)
set(DOXYGEN_HAVE_DOT YES)
set(DOXYGEN_MARKDOWN_SUPPORT YES)
set(DOXYGEN_AUTOLINK_SUPPORT YES)
set(DOXYGEN_STRIP_FROM_PATH "${PROJECT_SOURCE_DIR}/abi/include" "${PROJECT_SOURCE_DIR}/abi/sdk/include" "${PROJECT_SOURCE_DIR}/capi/include" "${CMAKE_CURRENT_SOURCE_DIR}" "${pages_dir}")
set(DOXYGEN_FULL_PATH_NAMES YES)
# The headers use neither: keep the preprocessor from hiding a declaration.
set(DOXYGEN_ENABLE_PREPROCESSING YES)
set(DOXYGEN_MACRO_EXPANSION NO)
set(DOXYGEN_PREDEFINED "__cplusplus")

doxygen_add_docs(docs
  "${PROJECT_SOURCE_DIR}/abi/include/aidrl/plugin.h"
  "${PROJECT_SOURCE_DIR}/abi/sdk/include/aidrl/plugin_support.hpp"
  "${PROJECT_SOURCE_DIR}/capi/include/aidrl/aidrl.h"
  "${PROJECT_SOURCE_DIR}/capi/include/aidrl/aidrl_callbacks.h"
  ${guides}
  COMMENT "Doxygen: C headers and guides (warnings are errors)")
if(TARGET aidrl_manifest_reference)
  add_dependencies(docs aidrl_manifest_reference)
endif()

# The HTML pages go with an install only once built: the `docs` target runs
# Doxygen on every build, too slow for `all`, so an install of a build
# without them says how to add them instead of failing.
set(html_dir "${CMAKE_CURRENT_BINARY_DIR}/html")
install(CODE "if(NOT EXISTS \"${html_dir}/index.html\")
  message(STATUS \"aidrl: no HTML documentation installed: ${html_dir} is not built (cmake --build ${CMAKE_BINARY_DIR} --target docs, then install again)\")
endif()")
install(DIRECTORY "${html_dir}/" DESTINATION "${CMAKE_INSTALL_DOCDIR}/html" OPTIONAL)

if(AIDRL_BUILD_TESTS)
  # The docs build as a test, so CI fails on an undocumented symbol.
  add_test(NAME docs/doxygen_builds_without_warnings
    COMMAND ${CMAKE_COMMAND} --build "${CMAKE_BINARY_DIR}" --target docs)
  set_tests_properties(docs/doxygen_builds_without_warnings PROPERTIES TIMEOUT 300 RUN_SERIAL ON)
endif()
if(AIDRL_BUILD_TESTS AND TARGET aidrl)
  # The committed manifest reference is what the code declares.
  add_test(NAME docs/manifest_reference_up_to_date
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:aidrl> -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/generate-manifest-reference.sh
            -DCOMMITTED=${CMAKE_CURRENT_SOURCE_DIR}/manifest-reference.md -DOUT=${CMAKE_CURRENT_BINARY_DIR}/manifest-reference.check.md
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check-manifest-reference.cmake)
endif()
