# Stages one test FMU and zips it (run by aidrl_add_test_fmu at build time):
#
#   cmake -DSTAGE=<folder> -DOUT=<x.fmu> [-DXML=<modelDescription.xml>]
#         [-DLIB=<library> -DLIB_DEST=binaries/<platform>/<file>] -P pack_fmu.cmake
#
# The staging folder is made afresh each time, so the archive holds exactly
# what the fixture declares (and tests can dlopen the library from it); the
# fixed mtime keeps the archive's bytes, hence the plugin's cache key, the
# same from build to build.
cmake_minimum_required(VERSION 3.16)
if(NOT STAGE OR NOT OUT)
  message(FATAL_ERROR "pack_fmu.cmake: set -DSTAGE=<folder> and -DOUT=<x.fmu>")
endif()
file(REMOVE_RECURSE "${STAGE}")
file(MAKE_DIRECTORY "${STAGE}")
set(entries "")
if(XML)
  configure_file("${XML}" "${STAGE}/modelDescription.xml" COPYONLY)
  list(APPEND entries modelDescription.xml)
endif()
if(LIB)
  configure_file("${LIB}" "${STAGE}/${LIB_DEST}" COPYONLY)
  list(APPEND entries binaries)
endif()
if(NOT entries)
  message(FATAL_ERROR "pack_fmu.cmake: ${OUT} would be empty (neither XML nor LIB given)")
endif()
get_filename_component(out_dir "${OUT}" DIRECTORY)
file(MAKE_DIRECTORY "${out_dir}")
file(REMOVE "${OUT}")
execute_process(COMMAND "${CMAKE_COMMAND}" -E tar cf "${OUT}" --format=zip "--mtime=2000-01-01 00:00:00 UTC" ${entries}
                WORKING_DIRECTORY "${STAGE}" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "pack_fmu.cmake: cmake -E tar failed (${status}) packing ${OUT}")
endif()
