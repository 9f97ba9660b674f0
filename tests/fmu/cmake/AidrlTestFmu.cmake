# aidrl_add_test_fmu(): builds one test FMU of tests/fmu/models into
# ${AIDRL_TEST_FMU_DIR}/<name>.fmu.
#
#   aidrl_add_test_fmu(<name> VERSION 2|3 XML <template> SOURCES <c files>...
#                      [MODEL_IDENTIFIER <id>] [PLATFORM_DIR linux64|x86_64-linux|win64]
#                      [DEFINITIONS <compile definitions>...] [XML_GUID <guid>]
#                      [NO_BINARY] [NO_XML])
#
# The sources become a MODULE library <id>.so (C99, only the fmi* functions
# exported), compiled with AIDRL_TEST_FMU_GUID="{aidrl-test-fmu-<name>}"; the
# XML template (configure_file @ONLY with FMU_NAME, FMU_MODEL_IDENTIFIER and
# FMU_GUID, the latter XML_GUID if given, to make the two disagree) becomes
# modelDescription.xml. pack_fmu.cmake stages both in
# ${CMAKE_CURRENT_BINARY_DIR}/fmu_staging/<name>/ as an unpacked FMU
# (binaries/<platform>/<id>.so, or .dll under win64) and zips that folder.
# The platform folder defaults to linux64 (FMI 2.0) or x86_64-linux (FMI 3.0).
# Targets: aidrl_test_fmu_<name> (the library), aidrl_test_fmu_<name>_fmu
# (the archive), both under aidrl_test_fmus.
set(AIDRL_TEST_FMU_DIR "${CMAKE_BINARY_DIR}/test_fmus" CACHE INTERNAL "Folder of the test FMUs (tests/fmu)")
set(_AIDRL_TEST_FMU_PACK "${CMAKE_CURRENT_LIST_DIR}/pack_fmu.cmake")
set(_AIDRL_TEST_FMU_FMI_DIR "${PROJECT_SOURCE_DIR}/plugins/fmu/fmi")
if(NOT TARGET aidrl_test_fmus)
  add_custom_target(aidrl_test_fmus ALL)
endif()

# The arguments, checked: a mistake in a fixture's declaration stops configure.
macro(_aidrl_test_fmu_arguments name)  # a macro: sets ARG_* in the caller
  cmake_parse_arguments(ARG "NO_BINARY;NO_XML" "VERSION;XML;MODEL_IDENTIFIER;PLATFORM_DIR;XML_GUID"
                        "SOURCES;DEFINITIONS" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "aidrl_add_test_fmu(${name}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_VERSION MATCHES "^[23]$")
    message(FATAL_ERROR "aidrl_add_test_fmu(${name}): VERSION must be 2 or 3, got '${ARG_VERSION}'")
  endif()
  if(NOT ARG_NO_XML AND NOT ARG_XML)
    message(FATAL_ERROR "aidrl_add_test_fmu(${name}): give XML <template> or NO_XML")
  endif()
  if(NOT ARG_NO_BINARY AND NOT ARG_SOURCES)
    message(FATAL_ERROR "aidrl_add_test_fmu(${name}): give SOURCES <c files> or NO_BINARY")
  endif()
  if(NOT ARG_MODEL_IDENTIFIER)
    set(ARG_MODEL_IDENTIFIER "${name}")
  endif()
  if(NOT ARG_PLATFORM_DIR)
    if(ARG_VERSION STREQUAL "2")
      set(ARG_PLATFORM_DIR linux64)
    else()
      set(ARG_PLATFORM_DIR x86_64-linux)
    endif()
  endif()
  if(NOT ARG_PLATFORM_DIR MATCHES "^(linux64|x86_64-linux|win64)$")
    message(FATAL_ERROR "aidrl_add_test_fmu(${name}): PLATFORM_DIR must be linux64, x86_64-linux or win64")
  endif()
endmacro()

# The MODULE library of an FMU; sets `lib_target`.
function(_aidrl_test_fmu_library name id guid sources definitions)
  set(lib_target aidrl_test_fmu_${name})
  add_library(${lib_target} MODULE ${sources})
  target_include_directories(${lib_target} PRIVATE "${_AIDRL_TEST_FMU_FMI_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/models")
  target_compile_definitions(${lib_target} PRIVATE "AIDRL_TEST_FMU_GUID=\"${guid}\"" ${definitions})
  # No contraction into FMAs: the FMUs must round as the C++ model does.
  target_compile_options(${lib_target} PRIVATE -ffp-contract=off ${AIDRL_WARNINGS})
  target_link_options(${lib_target} PRIVATE "LINKER:--no-undefined")
  target_link_libraries(${lib_target} PRIVATE m)
  set_target_properties(${lib_target} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
    C_VISIBILITY_PRESET hidden PREFIX "" OUTPUT_NAME "${id}" SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/fmu_libs/${name}")
  add_dependencies(aidrl_test_fmus ${lib_target})
  set(lib_target ${lib_target} PARENT_SCOPE)
endfunction()

function(aidrl_add_test_fmu name)
  _aidrl_test_fmu_arguments(${name} ${ARGN})
  set(guid "{aidrl-test-fmu-${name}}")
  set(out "${AIDRL_TEST_FMU_DIR}/${name}.fmu")
  set(pack_args "-DSTAGE=${CMAKE_CURRENT_BINARY_DIR}/fmu_staging/${name}" "-DOUT=${out}")
  set(depends "${_AIDRL_TEST_FMU_PACK}")
  if(NOT ARG_NO_XML)
    set(FMU_NAME "${name}")
    set(FMU_MODEL_IDENTIFIER "${ARG_MODEL_IDENTIFIER}")
    set(FMU_GUID "${guid}")
    if(ARG_XML_GUID)
      set(FMU_GUID "${ARG_XML_GUID}")
    endif()
    set(xml "${CMAKE_CURRENT_BINARY_DIR}/fmu_xml/${name}/modelDescription.xml")
    configure_file("${ARG_XML}" "${xml}" @ONLY)
    list(APPEND pack_args "-DXML=${xml}")
    list(APPEND depends "${xml}")
  endif()
  if(NOT ARG_NO_BINARY)
    _aidrl_test_fmu_library(${name} "${ARG_MODEL_IDENTIFIER}" "${guid}" "${ARG_SOURCES}" "${ARG_DEFINITIONS}")
    set(suffix ".so")
    if(ARG_PLATFORM_DIR STREQUAL "win64")
      set(suffix ".dll")  # an ELF file under a Windows name: present, never loadable here
    endif()
    list(APPEND pack_args "-DLIB=$<TARGET_FILE:${lib_target}>"
         "-DLIB_DEST=binaries/${ARG_PLATFORM_DIR}/${ARG_MODEL_IDENTIFIER}${suffix}")
    list(APPEND depends ${lib_target})
  endif()
  add_custom_command(OUTPUT "${out}"
    COMMAND "${CMAKE_COMMAND}" ${pack_args} -P "${_AIDRL_TEST_FMU_PACK}"
    DEPENDS ${depends}
    COMMENT "Packing test FMU ${name}.fmu"
    VERBATIM)
  add_custom_target(aidrl_test_fmu_${name}_fmu DEPENDS "${out}")
  add_dependencies(aidrl_test_fmus aidrl_test_fmu_${name}_fmu)
endfunction()
