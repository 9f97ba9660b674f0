# The rules MATLAB's loadlibrary imposes on aidrl.h, checked by text:
#
#   cmake -DHEADER=capi/include/aidrl/aidrl.h -P check_header_rules.cmake
#   cmake -DHEADER=... -DSELFTEST=ON -P check_header_rules.cmake
#
# The first form fails, listing every violation, when the header breaks a
# rule. SELFTEST breaks the real header in each way the rules forbid and
# fails unless every broken copy is caught (so a rule cannot rot into one
# that never fires). MATLAB itself is not available here: these rules are
# what MathWorks documents and users reported (docs/abi-policy.md).
cmake_minimum_required(VERSION 3.16)

# Writes the list of violations of header text `raw` into out_var.
function(aidrl_header_violations raw out_var)
  set(bad "")
  set(w "[^A-Za-z0-9_]")  # CMake regexes have no \b

  # Comments may say anything; the rules are about code. Strip /* */ first.
  string(REGEX REPLACE "/\\*([^*]|\\*+[^*/])*\\*+/" " " code "${raw}")
  # The one string literal allowed is the linkage name.
  string(REPLACE "extern \"C\"" "extern_C" code "${code}")

  if(code MATCHES "//")
    list(APPEND bad "a // comment (C89 and loadlibrary want /* */ only)")
  endif()
  if(code MATCHES "#[ \t]*pragma")
    list(APPEND bad "#pragma (use an include guard: loadlibrary chokes on #pragma once)")
  endif()
  if(NOT code MATCHES "^[ \t\r\n]*#ifndef[ \t]+([A-Z0-9_]+)[ \t\r\n]+#define[ \t]+([A-Z0-9_]+)[ \t]*\n")
    list(APPEND bad "no include guard at the top (#ifndef X / #define X)")
  elseif(NOT CMAKE_MATCH_1 STREQUAL CMAKE_MATCH_2)
    list(APPEND bad "the include guard defines ${CMAKE_MATCH_2}, not ${CMAKE_MATCH_1}")
  endif()
  if(NOT code MATCHES "#endif[ \t\r\n]*$")
    list(APPEND bad "the file does not end with the include guard's #endif")
  endif()

  string(REGEX MATCHALL "#[ \t]*include[^\n]*" includes "${code}")
  foreach(inc IN LISTS includes)
    if(NOT inc MATCHES "^#[ \t]*include[ \t]*<stdint\\.h>[ \t]*$")
      list(APPEND bad "'${inc}': only <stdint.h> may be included")
    endif()
  endforeach()

  if(code MATCHES "\\([ \t]*\\*")
    list(APPEND bad "a function-pointer type '(*' (unsupported by loadlibrary, use aidrl_callbacks.h)")
  endif()
  if(code MATCHES "(^|${w})union(${w}|$)")
    list(APPEND bad "a union")
  endif()
  if(code MATCHES "\\.\\.\\.")
    list(APPEND bad "a variadic function '...' (not callable through calllib)")
  endif()
  if(code MATCHES ":[ \t]*[0-9]+[ \t]*[;,]")
    list(APPEND bad "a bit field (loadlibrary cannot map them)")
  endif()
  if(code MATCHES "(^|${w})struct(${w}|$)")
    list(APPEND bad "a struct type (arrays of structs cannot be passed from MATLAB, aidrl.h keeps none)")
  endif()
  if(code MATCHES "__attribute__|__declspec|__stdcall|__cdecl")
    list(APPEND bad "a compiler attribute outside the export macro (it must stay empty for users)")
  endif()
  foreach(type int long short unsigned signed size_t float bool _Bool enum)
    if(code MATCHES "(^|${w})${type}(${w}|$)")
      list(APPEND bad "the type '${type}' (fixed-width types only: int32_t, uint32_t, int64_t, uint64_t, double, char)")
    endif()
  endforeach()

  # extern "C" only inside #ifdef __cplusplus, opening and closing.
  string(REGEX MATCHALL "[^\n]*\n[^\n]*extern_C[^\n]*" linkage "${code}")
  list(LENGTH linkage n_linkage)
  if(NOT n_linkage EQUAL 1)
    list(APPEND bad "expected one extern \"C\" block, found ${n_linkage}")
  endif()
  foreach(l IN LISTS linkage)
    if(NOT l MATCHES "#ifdef[ \t]+__cplusplus[ \t]*\nextern_C[ \t]*{")
      list(APPEND bad "extern \"C\" { not directly inside #ifdef __cplusplus")
    endif()
  endforeach()
  string(REGEX MATCHALL "#ifdef[ \t]+__cplusplus[ \t]*\n[^\n]*\n[ \t]*#endif" guarded "${code}")
  list(LENGTH guarded n_guarded)
  if(NOT n_guarded EQUAL 2)
    list(APPEND bad "extern \"C\" { and its } must each be alone inside #ifdef __cplusplus ... #endif")
  endif()

  # The export macro: empty unless the library build defines it.
  if(NOT code MATCHES "#ifndef[ \t]+AIDRL_API[ \t]*\n#define[ \t]+AIDRL_API[ \t]*\n#endif")
    list(APPEND bad "the export macro must be '#ifndef AIDRL_API / #define AIDRL_API / #endif' (empty)")
  endif()

  # No complex macros: every #define is AIDRL_NAME with no value, a number
  # or a parenthesised negative number; the only conditionals are the guard,
  # __cplusplus and AIDRL_API.
  string(REGEX MATCHALL "#[ \t]*define[^\n]*" defines "${code}")
  foreach(d IN LISTS defines)
    if(NOT d MATCHES "^#define[ \t]+AIDRL_[A-Z0-9_]+([ \t]+(-?[0-9]+|\\(-[0-9]+\\)))?[ \t]*$")
      list(APPEND bad "'${d}': only AIDRL_ names with an integer value (or none) may be defined")
    endif()
  endforeach()
  string(REGEX MATCHALL "#[ \t]*(if|ifdef|ifndef|elif)[^\n]*" conds "${code}")
  foreach(c IN LISTS conds)
    if(NOT c MATCHES "^#(ifdef[ \t]+__cplusplus|ifndef[ \t]+AIDRL_[A-Z0-9_]+)[ \t]*$")
      list(APPEND bad "'${c}': a conditional other than the guard, __cplusplus and AIDRL_API")
    endif()
  endforeach()

  # Every function: AIDRL_API int32_t aidrl_...(...); the one exception
  # returns static text.
  string(REGEX MATCHALL "\nAIDRL_API[ \t][^;(\n]*\\(" decls "${code}")
  set(n_functions 0)
  foreach(d IN LISTS decls)
    math(EXPR n_functions "${n_functions} + 1")
    string(STRIP "${d}" d)
    if(NOT d MATCHES "^AIDRL_API[ \t]+int32_t[ \t]+aidrl_[a-z0-9_]+\\($" AND
       NOT d MATCHES "^AIDRL_API[ \t]+const[ \t]+char[ \t]*\\*[ \t]*aidrl_status_text\\($")
      list(APPEND bad "'${d}': a function must return int32_t (only aidrl_status_text returns const char *) and be named aidrl_*")
    endif()
  endforeach()
  if(n_functions EQUAL 0)
    list(APPEND bad "no AIDRL_API function declarations found")
  endif()
  # Declarations not marked AIDRL_API would not be exported.
  string(REGEX MATCHALL "(^|\n)[ \t]*[A-Za-z_][A-Za-z0-9_ \t*]*aidrl_[a-z0-9_]+[ \t]*\\(" unmarked "${code}")
  foreach(d IN LISTS unmarked)
    if(NOT d MATCHES "AIDRL_API")
      string(STRIP "${d}" d)
      list(APPEND bad "'${d}': a function declared without AIDRL_API")
    endif()
  endforeach()

  set(${out_var} "${bad}" PARENT_SCOPE)
endfunction()

if(NOT DEFINED HEADER)
  message(FATAL_ERROR "usage: cmake -DHEADER=path/to/aidrl.h [-DSELFTEST=ON] -P check_header_rules.cmake")
endif()
file(READ "${HEADER}" header_text)

if(NOT SELFTEST)
  aidrl_header_violations("${header_text}" violations)
  if(violations)
    list(JOIN violations "\n  " lines)
    message(FATAL_ERROR "${HEADER} breaks the loadlibrary rules:\n  ${lines}")
  endif()
  message(STATUS "${HEADER}: follows the loadlibrary rules")
  return()
endif()

# SELFTEST: the header itself passes, and each mutation is caught.
aidrl_header_violations("${header_text}" violations)
if(violations)
  message(FATAL_ERROR "selftest: the unmodified header already fails: ${violations}")
endif()
# Mutations are "name|replacement": the replacement takes the place of one
# declaration. CMake lists split at ';', so '@' stands for it here.
set(decl "AIDRL_API int32_t aidrl_close(uint64_t handle);")
string(FIND "${header_text}" "${decl}" at)
if(at LESS 0)
  message(FATAL_ERROR "selftest: cannot find '${decl}' to mutate")
endif()
set(d "AIDRL_API int32_t aidrl_close(uint64_t handle)@")
set(mutations
  "pragma once|#pragma once\n${d}"
  "function pointer|typedef void (*aidrl_cb)(void *user)@\n${d}"
  "union|typedef union aidrl_u { double d@ int32_t i@ } aidrl_u@\n${d}"
  "varargs|AIDRL_API int32_t aidrl_logf(uint64_t handle, const char *fmt, ...)@\n${d}"
  "bit field|typedef struct aidrl_bits { uint32_t flag : 1@ } aidrl_bits@\n${d}"
  "struct array|typedef struct aidrl_pt { double x@ } aidrl_pt@\nAIDRL_API int32_t aidrl_pts(uint64_t h, const aidrl_pt *p, uint32_t n)@\n${d}"
  "other include|#include <stddef.h>\n${d}"
  "attribute|AIDRL_API int32_t aidrl_close(uint64_t handle) __attribute__((nonnull))@"
  "plain int|AIDRL_API int32_t aidrl_close(int handle)@"
  "size_t|AIDRL_API int32_t aidrl_close(size_t handle)@"
  "c++ comment|// a C++ comment\n${d}"
  "function-like macro|#define AIDRL_MAX(a, b) ((a) > (b) ? (a) : (b))\n${d}"
  "other return type|AIDRL_API uint64_t aidrl_close(uint64_t handle)@"
  "missing export macro|int32_t aidrl_close(uint64_t handle)@"
  "conditional|#if defined(_WIN32)\n#endif\n${d}"
  "no include guard|@GUARD@"
  "unguarded extern C|@EXTERN@"
  "attribute in export macro|@EXPORT@")
set(missed "")
foreach(m IN LISTS mutations)
  string(FIND "${m}" "|" bar)
  string(SUBSTRING "${m}" 0 ${bar} name)
  math(EXPR rest "${bar} + 1")
  string(SUBSTRING "${m}" ${rest} -1 replacement)
  string(REPLACE "@" ";" replacement "${replacement}")
  if(replacement STREQUAL ";GUARD;")
    string(REPLACE "#ifndef AIDRL_H\n#define AIDRL_H\n" "/* no guard */\n" mutated "${header_text}")
  elseif(replacement STREQUAL ";EXTERN;")
    string(REPLACE "#ifdef __cplusplus\nextern \"C\" {\n#endif" "extern \"C\" {" mutated "${header_text}")
  elseif(replacement STREQUAL ";EXPORT;")
    string(REPLACE "#define AIDRL_API\n" "#define AIDRL_API __attribute__((visibility(\"default\")))\n" mutated
           "${header_text}")
  else()
    string(REPLACE "${decl}" "${replacement}" mutated "${header_text}")
  endif()
  if(mutated STREQUAL header_text)
    message(FATAL_ERROR "selftest: the mutation '${name}' changed nothing (has the header changed?)")
  endif()
  aidrl_header_violations("${mutated}" violations)
  if(violations)
    list(GET violations 0 first)
    message(STATUS "caught ${name}: ${first}")
  else()
    list(APPEND missed "${name}")
  endif()
endforeach()
if(missed)
  message(FATAL_ERROR "selftest: the rules missed: ${missed}")
endif()
message(STATUS "selftest: every forbidden construct was caught")
