#!/usr/bin/env bash
# Lint: the two checks CI runs on the sources.
#
#   scripts/lint.sh [BUILD_DIR]        (or AIDRL_LINT_BUILD_DIR=BUILD_DIR)
#
# (a) format: `clang-format --dry-run -Werror` with the repository's
#     .clang-format over every C and C++ file of abi/ core/ capi/ libs/
#     plugins/ tools/ tests/ examples/, except tests/abi_compat/frozen/ (a
#     byte-for-byte copy of the released 1.0 header, never reformatted).
# (b) function length: clang-tidy with readability-function-size alone
#     (LineThreshold 60, the project's rule: no function body over 60 lines
#     unless `// NOLINT(readability-function-size): <why>` is on the line of
#     its name) over the .cpp files of core/ capi/ plugins/ libs/ tools/,
#     with BUILD_DIR/compile_commands.json (any configured build folder; the
#     project's CMakeLists exports it), two files at a time.
#
# Exits 0 when both pass, 1 on a finding (printed as the tools print it), 2
# when a tool or the build folder is missing. AIDRL_LINT_ONLY=format or
# AIDRL_LINT_ONLY=function-size runs one of the two.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build_dir="${1:-${AIDRL_LINT_BUILD_DIR:-build}}"
only="${AIDRL_LINT_ONLY:-}"
clang_format="${CLANG_FORMAT:-clang-format}"
clang_tidy="${CLANG_TIDY:-clang-tidy}"

need_tool() {
  if ! command -v "$1" > /dev/null 2>&1; then
    echo "lint: '$1' not found; install it (Debian: apt-get install $2) or set $3 to its path" >&2
    exit 2
  fi
}

# Tracked and new (not ignored) files under the given folders, NUL-separated.
sources() {
  git ls-files -z --cached --others --exclude-standard -- "$@" | while IFS= read -r -d '' f; do
    [[ -f "$f" ]] && printf '%s\0' "$f"
  done
}

check_format() {
  need_tool "$clang_format" clang-format CLANG_FORMAT
  echo "lint: clang-format --dry-run -Werror ($("$clang_format" --version | head -n 1))"
  if ! sources abi core capi libs plugins tools tests examples |
      grep -zE '\.(c|h|cc|cpp|hpp|inc)$' | grep -zv '^tests/abi_compat/frozen/' |
      xargs -0 -r "$clang_format" --dry-run -Werror --style=file; then
    echo "lint: FAILED: the files above are not formatted; run $clang_format -i --style=file on them" >&2
    return 1
  fi
  echo "lint: format OK"
}

check_function_size() {
  need_tool "$clang_tidy" clang-tidy CLANG_TIDY
  if [[ ! -f "$build_dir/compile_commands.json" ]]; then
    echo "lint: $build_dir/compile_commands.json not found; configure a build first" \
         "(cmake -S . -B $build_dir) and pass its folder: scripts/lint.sh BUILD_DIR" >&2
    exit 2
  fi
  echo "lint: clang-tidy readability-function-size (LineThreshold 60) with $build_dir/compile_commands.json"
  local config='{Checks: "-*,readability-function-size", WarningsAsErrors: "*",
                 CheckOptions: [{key: readability-function-size.LineThreshold, value: 60}]}'
  # One file per clang-tidy run, two at a time, each file's report printed
  # whole (without the "N warnings generated." counts of suppressed ones);
  # xargs exits non-zero if any run did.
  local one_file='out="$("$0" -p "$1" --quiet --config="$2" "$3" 2>&1)"; status=$?
    printf "%s\n" "$out" | grep -v "^[0-9]* warnings\{0,1\} generated\.$" || true; exit "$status"'
  if ! sources core capi plugins libs tools | grep -z '\.cpp$' |
      xargs -0 -r -n 1 -P 2 bash -c "$one_file" "$clang_tidy" "$build_dir" "$config"; then
    echo "lint: FAILED: a function above is over 60 lines; split it by what its parts do, or put" \
         "'// NOLINT(readability-function-size): <why>' on the line of its name" >&2
    return 1
  fi
  echo "lint: function size OK"
}

status=0
case "$only" in
  "") check_format || status=1; check_function_size || status=1 ;;
  format) check_format || status=1 ;;
  function-size) check_function_size || status=1 ;;
  *) echo "lint: AIDRL_LINT_ONLY='$only': expected 'format' or 'function-size'" >&2; exit 2 ;;
esac
exit "$status"
