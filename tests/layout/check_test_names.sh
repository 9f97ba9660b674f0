#!/bin/sh
# Fails when a Catch2 test case name under DIR holds a ';'. CTest reads a
# ';' in a name that catch_discover_tests() registers as a list separator:
# the test is registered under the part before it, matches no test case,
# and is reported as passed without running (ten tests did that until this
# check). Usage: check_test_names.sh DIR, or check_test_names.sh --expect N
# DIR for its self-test (succeeds only when exactly N such names are found).
expect=""
if [ "$1" = "--expect" ]; then expect=$2; shift 2; fi
dir=${1:?usage: check_test_names.sh [--expect N] DIR}
# The name is the first string of TEST_CASE(, on its line or the next; the
# self-test's tree of bad names is not part of the suite.
hits=$({ grep -rnE --include='*.cpp' --exclude-dir=names_bad_tree 'TEST_CASE\(\s*"[^"]*;' "$dir"
         grep -rnE --include='*.cpp' --exclude-dir=names_bad_tree -A1 'TEST_CASE\($' "$dir" |
           grep -E '^[^:]+-[0-9]+-\s*"[^"]*;'; } 2>/dev/null)
[ "$dir" != "${dir%names_bad_tree}" ] && hits=$({ grep -rnE 'TEST_CASE\(\s*"[^"]*;' "$dir"
  grep -rnE -A1 'TEST_CASE\($' "$dir" | grep -E '^[^:]+-[0-9]+-\s*"[^"]*;'; })
count=$(printf '%s' "$hits" | grep -c .)
if [ -n "$expect" ]; then
  [ "$count" -eq "$expect" ] && exit 0
  echo "self-test: expected $expect names with ';', found $count:" >&2
  echo "$hits" >&2
  exit 1
fi
if [ "$count" -ne 0 ]; then
  echo "test case names with ';' (CTest splits them and runs nothing; use ',' instead):" >&2
  echo "$hits" >&2
  exit 1
fi
