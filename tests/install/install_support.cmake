# What the install scripts (install_and_use.cmake, plugin_sdk_only.cmake)
# share: their argument checks, running a command as a user's shell would,
# matching CMake's wrapped messages, and the sanitizer flags a user's
# program needs against a sanitized aidrl. include() it after
# cmake_minimum_required().

# require_install_args(script var...): each var is defined (-Dvar=...), and
# LIBDIR, the build's CMAKE_INSTALL_LIBDIR, is relative: an absolute one
# would install outside the scratch prefix whatever --prefix says.
function(require_install_args script)
  foreach(v ${ARGN})
    if(NOT DEFINED ${v})
      message(FATAL_ERROR "${script}: -D${v}=... is required")
    endif()
  endforeach()
  if(IS_ABSOLUTE "${LIBDIR}")
    message(FATAL_ERROR "${script}: LIBDIR=${LIBDIR} is absolute; configure with a relative CMAKE_INSTALL_LIBDIR "
                        "(lib, lib/x86_64-linux-gnu): `cmake --install --prefix` ignores an absolute one")
  endif()
endfunction()

# run(COMMAND ... [OUTPUT var] [ALL_OUTPUT var] [FAILS] [ENV NAME=value...]
#     [WORKING_DIRECTORY dir]): runs a command in WORK_DIR (or dir) with no
# AIDRL_PLUGIN_PATH (a user's shell has none into our build) unless ENV sets
# one; FAILS expects a non-zero exit, else a non-zero exit fails the script
# with both streams. OUTPUT gets stdout (for JSON), ALL_OUTPUT stdout and
# stderr (for CMake's messages).
function(run)
  cmake_parse_arguments(R "FAILS" "OUTPUT;ALL_OUTPUT;WORKING_DIRECTORY" "COMMAND;ENV" ${ARGN})
  if(NOT R_WORKING_DIRECTORY)
    set(R_WORKING_DIRECTORY "${WORK_DIR}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=AIDRL_PLUGIN_PATH ${R_ENV} ${R_COMMAND}
                  WORKING_DIRECTORY "${R_WORKING_DIRECTORY}"
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  list(JOIN R_COMMAND " " cmd)
  if(R_FAILS AND rc EQUAL 0)
    message(FATAL_ERROR "succeeded, but should have failed: ${cmd}\n--- stdout\n${out}\n--- stderr\n${err}")
  elseif(NOT R_FAILS AND NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n--- stdout\n${out}\n--- stderr\n${err}")
  endif()
  if(R_OUTPUT)
    set(${R_OUTPUT} "${out}" PARENT_SCOPE)
  endif()
  if(R_ALL_OUTPUT)
    set(${R_ALL_OUTPUT} "${out}${err}" PARENT_SCOPE)
  endif()
endfunction()

# expect(text regex what): fails unless text matches regex, with each run of
# blanks and newlines in text as one blank (CMake wraps its error messages).
function(expect text regex what)
  string(REGEX REPLACE "[ \n]+" " " flat "${text}")
  if(NOT flat MATCHES "${regex}")
    message(FATAL_ERROR "${what}: expected to match '${regex}', got:\n${text}")
  endif()
endfunction()

# user_flags: the -D options that build a user's C and C++ program with the
# sanitizer flags of a sanitized aidrl (its runtime must be loaded first);
# empty in a normal build.
set(user_flags "")
if(SANITIZER_COMPILE_FLAGS OR SANITIZER_LINK_FLAGS)
  set(user_flags "-DCMAKE_C_FLAGS=${SANITIZER_COMPILE_FLAGS}" "-DCMAKE_CXX_FLAGS=${SANITIZER_COMPILE_FLAGS}"
                 "-DCMAKE_EXE_LINKER_FLAGS=${SANITIZER_LINK_FLAGS}" "-DCMAKE_SHARED_LINKER_FLAGS=${SANITIZER_LINK_FLAGS}"
                 "-DCMAKE_MODULE_LINKER_FLAGS=${SANITIZER_LINK_FLAGS}")
endif()
