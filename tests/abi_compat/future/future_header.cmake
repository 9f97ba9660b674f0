# aidrl_make_future_header(<input plugin.h> <output plugin.h>)
#
# Writes a stand-in for a future ABI 1.1 header: the current plugin.h with
# AIDRL_ABI_MINOR 1 and a member `uint64_t future_member` appended to each
# struct the host fills (aidrl_host, aidrl_learner_config,
# aidrl_tuning_plant), as a real minor would append one. Generated from
# plugin.h at configure time (re-run when plugin.h changes), so it follows
# every edit of the current header; each substitution must match exactly
# once, or configuring stops with a message saying which one no longer does.
function(_aidrl_future_replace text_var what old new)
  string(FIND "${${text_var}}" "${old}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "tests/abi_compat: cannot make the future 1.1 header: plugin.h no longer contains "
                        "the ${what} (\"${old}\"); update tests/abi_compat/future/future_header.cmake")
  endif()
  string(REPLACE "${old}" "${new}" result "${${text_var}}")
  set(${text_var} "${result}" PARENT_SCOPE)
endfunction()

function(aidrl_make_future_header input output)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${input}")
  file(READ "${input}" text)
  _aidrl_future_replace(text "minor version" "#define AIDRL_ABI_MINOR 0\n" "#define AIDRL_ABI_MINOR 1\n")
  set(member "  /** Appended in the future 1.1 (a test's invention). */\n  uint64_t future_member;\n")
  foreach(spec IN ITEMS "aidrl_host:stop_requested" "aidrl_learner_config:reserved0" "aidrl_tuning_plant:seed")
    string(REPLACE ":" ";" spec "${spec}")
    list(GET spec 0 type)
    list(GET spec 1 last)
    _aidrl_future_replace(text "end of ${type}" "} ${type};\n" "${member}} ${type};\n")
    _aidrl_future_replace(text "tail check of ${type}" "AIDRL_ASSERT_NO_TAIL_PADDING_(${type}, ${last});"
                          "AIDRL_ASSERT_NO_TAIL_PADDING_(${type}, future_member);")
  endforeach()
  file(GENERATE OUTPUT "${output}" CONTENT "/* GENERATED from abi/include/aidrl/plugin.h by tests/abi_compat: a stand-in for ABI 1.1. */\n${text}")
endfunction()
