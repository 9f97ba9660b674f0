# Checks that the host is plant-neutral: what core/ and capi/ print, write
# or document for users names no particular plant. Every name, unit and
# range the host shows comes from the plant's info (docs/writing-a-plugin.md),
# so the double tank's specifics must not appear as text of the host:
#   - the double tank's units, "cm" and "V", as words;
#   - "tank" as a word, in any case and in names such as double_tank;
#   - its tracking set points "2, 6, 9".
# Where the rule looks:
#   - every C/C++ string literal in core/ and capi/ (messages, JSON keys,
#     CSV headers, schema docs: all that reaches a user);
#   - the comments of capi/include/ (the C API's reference documentation),
#     except a comment line that cites a page of docs/ (docs/<page>.md),
#     where a double-tank figure is a quoted example of that page.
# Comments elsewhere in core/ may use the double tank as an example for the
# reader of the code: they never reach a user.
#
#   cmake -DROOT=<source tree> -P check_plant_neutral.cmake
# Prints every hit (file:line, the rule and the text) and fails if there is one.
cmake_minimum_required(VERSION 3.16)
if(NOT ROOT)
  message(FATAL_ERROR "check_plant_neutral: set -DROOT=<source tree>")
endif()

# Stand-ins for the characters a CMake list would split or group at, so that
# a source line is one list element whatever it holds.
set(semi "<semicolon>")
set(lbr "<lbracket>")
set(rbr "<rbracket>")

# The rules a text breaks, as "<what>" entries of out (empty when none).
function(double_tank_specifics text out)
  set(found "")
  # Escapes such as \n would hide a word boundary: read them as spaces.
  string(REGEX REPLACE "\\\\[abfnrtv]" " " plain "${text}")
  if(plain MATCHES "(^|[^A-Za-z0-9_])cm([^A-Za-z0-9_]|$)")
    list(APPEND found "the double tank's unit cm")
  endif()
  if(plain MATCHES "(^|[^A-Za-z0-9_%])V([^A-Za-z0-9_]|$)")
    list(APPEND found "the double tank's unit V")
  endif()
  string(TOLOWER "${plain}" lower)
  if(lower MATCHES "(^|[^a-z0-9])tanks?([^a-z0-9]|$)")
    list(APPEND found "a tank (a particular plant)")
  endif()
  if(plain MATCHES "2, 6, 9")
    list(APPEND found "the double tank's tracking set points 2, 6, 9")
  endif()
  set(${out} "${found}" PARENT_SCOPE)
endfunction()

# The stand-ins put back: only in the final report, once no list needs them.
function(restore text out)
  string(REPLACE "${semi}" ";" text "${text}")
  string(REPLACE "${lbr}" "[" text "${text}")
  string(REPLACE "${rbr}" "]" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# The tokens of one code line that matter here, in order: string literals,
# character literals (skipped, so that '"' opens nothing), // comments, block
# comments closed on the line, and a block comment left open at its end.
set(token_regex "\"([^\"\\\\]|\\\\.)*\"|'([^'\\\\]|\\\\.)*'|//.*|/\\*([^*]|\\*+[^*/])*\\*+/|/\\*.*")

# Checks one file; comments count when check_comments is TRUE.
function(check_file file check_comments)
  file(RELATIVE_PATH rel "${ROOT}" "${file}")
  file(READ "${file}" content)
  string(REPLACE ";" "${semi}" content "${content}")
  string(REPLACE "[" "${lbr}" content "${content}")
  string(REPLACE "]" "${rbr}" content "${content}")
  string(REPLACE "\n" ";" lines "${content}")
  set(line_no 0)
  set(in_block FALSE)
  foreach(line IN LISTS lines)
    math(EXPR line_no "${line_no} + 1")
    set(comment_text "")
    if(in_block)  # inside a block comment opened on an earlier line
      string(FIND "${line}" "*/" close)
      if(close EQUAL -1)
        set(comment_text "${line}")
        set(line "")
      else()
        string(SUBSTRING "${line}" 0 ${close} comment_text)
        math(EXPR after "${close} + 2")
        string(SUBSTRING "${line}" ${after} -1 line)
        set(in_block FALSE)
      endif()
    endif()
    string(REGEX MATCHALL "${token_regex}" tokens "${line}")
    set(literal_text "")
    foreach(token IN LISTS tokens)
      if(token MATCHES "^\"")
        string(APPEND literal_text " ${token}")
      elseif(token MATCHES "^/[/*]")
        string(APPEND comment_text " ${token}")
        if(token MATCHES "^/\\*" AND NOT token MATCHES "\\*/$")
          set(in_block TRUE)
        endif()
      endif()
    endforeach()
    double_tank_specifics("${literal_text}" hits)
    foreach(hit IN LISTS hits)
      string(STRIP "${line}" shown)
      list(APPEND violations "${rel}:${line_no}: a string literal names ${hit}: ${shown}")
    endforeach()
    if(check_comments AND NOT comment_text MATCHES "docs/[A-Za-z0-9_.-]+\\.md")
      double_tank_specifics("${comment_text}" hits)
      foreach(hit IN LISTS hits)
        string(STRIP "${comment_text}" shown)
        list(APPEND violations "${rel}:${line_no}: the C API's documentation names ${hit}: ${shown}")
      endforeach()
    endif()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)
endfunction()

set(violations "")
foreach(folder IN ITEMS core capi)
  file(GLOB_RECURSE sources "${ROOT}/${folder}/*.h" "${ROOT}/${folder}/*.hpp" "${ROOT}/${folder}/*.c"
       "${ROOT}/${folder}/*.cpp")
  list(SORT sources)
  foreach(file IN LISTS sources)
    string(FIND "${file}" "${ROOT}/capi/include/" at)
    set(with_comments FALSE)
    if(at EQUAL 0)
      set(with_comments TRUE)
    endif()
    check_file("${file}" ${with_comments})
  endforeach()
endforeach()

list(FILTER violations EXCLUDE REGEX "^$")
if(violations)
  list(LENGTH violations n)
  string(REPLACE ";" "\n  " shown "${violations}")
  restore("${shown}" shown)
  message(FATAL_ERROR "plant-neutral host: ${n} hit(s):\n  ${shown}\n"
                      "Take the name or unit from the plant's info (core::PlantInfo), or cite the docs page "
                      "that a C API example comes from.")
endif()
message(STATUS "plant-neutral host: no double-tank name, unit or set point in core/ and capi/")
