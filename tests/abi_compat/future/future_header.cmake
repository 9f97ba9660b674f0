# aidrl_make_future_header(<input plugin.h> <output plugin.h>)
#
# Writes a stand-in for a future ABI 1.3 header: the current plugin.h with
# AIDRL_ABI_MINOR 3, a member `uint64_t future_member` appended to each
# struct the host fills (aidrl_host, aidrl_learner_config,
# aidrl_tuning_plant) and to the plant's info (aidrl_plant_info, which the
# plugin fills), and a function `future_function` appended to the plant's
# table (aidrl_plant_api), as a real minor would append them. Generated from
# plugin.h at configure time (re-run when plugin.h changes), so it follows
# every edit of the current header; each substitution must match exactly
# once, or configuring stops with a message saying which one no longer does.
function(_aidrl_future_replace text_var what old new)
  string(FIND "${${text_var}}" "${old}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "tests/abi_compat: cannot make the future 1.3 header: plugin.h no longer contains "
                        "the ${what} (\"${old}\"); update tests/abi_compat/future/future_header.cmake")
  endif()
  string(REPLACE "${old}" "${new}" result "${${text_var}}")
  set(${text_var} "${result}" PARENT_SCOPE)
endfunction()

function(aidrl_make_future_header input output)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${input}")
  file(READ "${input}" text)
  _aidrl_future_replace(text "minor version" "#define AIDRL_ABI_MINOR 2\n" "#define AIDRL_ABI_MINOR 3\n")
  set(doc "  /** Appended in the future 1.3 (a test's invention). */\n")
  set(member "${doc}  uint64_t future_member;\n")
  set(function "${doc}  aidrl_status (*future_function)(aidrl_plant *plant);\n")
  foreach(spec IN ITEMS "aidrl_host:stop_requested:member" "aidrl_learner_config:reserved0:member"
                        "aidrl_tuning_plant:seed:member" "aidrl_plant_info:state_start:member"
                        "aidrl_plant_api:set_param:function")
    string(REPLACE ":" ";" spec "${spec}")
    list(GET spec 0 type)
    list(GET spec 1 last)
    list(GET spec 2 what)
    if(what STREQUAL "member")
      set(appended "${member}")
      set(new_last future_member)
    else()
      set(appended "${function}")
      set(new_last future_function)
    endif()
    _aidrl_future_replace(text "end of ${type}" "} ${type};\n" "${appended}} ${type};\n")
    _aidrl_future_replace(text "tail check of ${type}" "AIDRL_ASSERT_NO_TAIL_PADDING_(${type}, ${last});"
                          "AIDRL_ASSERT_NO_TAIL_PADDING_(${type}, ${new_last});")
  endforeach()
  file(GENERATE OUTPUT "${output}" CONTENT "/* GENERATED from abi/include/aidrl/plugin.h by tests/abi_compat: a stand-in for ABI 1.3. */\n${text}")
endfunction()
