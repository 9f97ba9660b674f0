#!/usr/bin/env bash
# Valgrind memcheck over the C API's test programs and the C example.
#
#   scripts/valgrind-capi.sh [BUILD_DIR]        (default: build)
#
# BUILD_DIR is a configured and built tree (CI: the Release build of
# scripts/test.sh). Runs under memcheck, each as its own process and up to
# AIDRL_VALGRIND_JOBS (default: nproc) at a time, since valgrind runs a
# program's threads one at a time:
#   - every Catch2 case of test_capi (tests/capi), in a few groups so the long
#     training cases run side by side; every case of the build is in exactly
#     one group, new ones land in "rest";
#   - every other program ctest runs as "capi/..." (the header programs);
#   - the C example (examples/c, built in-tree as BUILD_DIR/examples/
#     aidrl_example; tests/install builds the same source against the
#     install), training 2,000 steps in two slices, saving a checkpoint and
#     running the P prior beside it.
# Not run, and why:
#   - the Octave cases ([octave], octave_mex_*): Octave itself under valgrind
#     is too slow and reports its own errors; the MEX is thin over libaidrl;
#   - "the C example agrees with the CLI" ([examples]): it only spawns the
#     example and the CLI, which valgrind does not follow; the example runs
#     under memcheck directly here instead;
#   - the capi/ tests that are `cmake -P` scripts (header rules, exports):
#     they run CMake and nm, none of our code.
#
# A run fails on any memcheck error or definitely lost block (indirectly and
# possibly lost bytes are printed, not failed on) and on a failing test. No
# suppressions are needed: with glibc 2.36 the dlopen'ed plugins and the
# threads leave only "still reachable" blocks.
#
# AIDRL_KERNEL is forced to AIDRL_VALGRIND_KERNEL (default generic, plain
# Eigen on baseline x86-64; avx2 checks the AVX2 kernels; valgrind 3.19 cannot
# decode AVX-512). AIDRL_KEEP_PLUGINS=1 leaves the plugins mapped so that
# frames in them are named. Extra valgrind options go in VALGRIND_OPTS (e.g.
# --track-origins=yes to find where an uninitialised value came from).
# Each program gets AIDRL_VALGRIND_TIMEOUT seconds (default 900).
#
# Prints one line per program (errors, definitely/indirectly/possibly lost
# bytes); logs are in BUILD_DIR/valgrind/. Exits 0 when all are clean, 1 when
# one is not (naming it and its log), 2 when the build or valgrind is missing.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-build}" 2> /dev/null && pwd)" || {
  echo "valgrind-capi: build folder '${1:-build}' not found (from $PWD); configure and build it first (scripts/setup.sh)" >&2
  exit 2
}
cd "$root"
logs="$build/valgrind"
max_jobs="${AIDRL_VALGRIND_JOBS:-$(nproc 2> /dev/null || echo 2)}"
timeout_s="${AIDRL_VALGRIND_TIMEOUT:-900}"
test_capi="$build/tests/capi/test_capi"
example="$build/examples/aidrl_example"

# The training cases that dominate the run, in groups of about equal cost
# (their own cases are short, so nothing is left out to save time). Each is
# a Catch2 test spec: quoted names joined by commas (rest_spec turns the
# commas into exclusions, so a name must not hold one).
declare -A groups=(
  [capi_session_checkpoint]='"save and load carry the whole training state"'
  [capi_session_training]='"training runs in slices of whole updates up to total_steps","the same manifest trains to the same figures"'
  [capi_session_threads]='"a stop request from another thread ends the running train call","close waits for a train call running on another thread"'
  [capi_log]='[#test_capi_log]'
)
group_order=(capi_session_checkpoint capi_session_training capi_session_threads capi_log)

need() {
  if [[ ! -x "$1" ]]; then
    echo "valgrind-capi: $1 is missing; build it: cmake --build $build --target $2" >&2
    exit 2
  fi
}

check_tools() {
  if ! command -v valgrind > /dev/null 2>&1; then
    echo "valgrind-capi: valgrind not found; install it (Debian: apt-get install valgrind)" >&2
    exit 2
  fi
  if [[ ! "$max_jobs" =~ ^[1-9][0-9]*$ || ! "$timeout_s" =~ ^[1-9][0-9]*$ ]]; then
    echo "valgrind-capi: AIDRL_VALGRIND_JOBS=$max_jobs and AIDRL_VALGRIND_TIMEOUT=$timeout_s must be whole numbers > 0" >&2
    exit 2
  fi
  local kernel="${AIDRL_VALGRIND_KERNEL:-generic}"
  if [[ "$kernel" != generic && "$kernel" != avx2 ]]; then
    echo "valgrind-capi: AIDRL_VALGRIND_KERNEL=$kernel: use generic or avx2 (valgrind cannot run AVX-512)" >&2
    exit 2
  fi
  export AIDRL_KERNEL="$kernel" AIDRL_KEEP_PLUGINS=1
  need "$test_capi" test_capi
  need "$example" aidrl_c_example
}

# The "rest" group: every case of test_capi not in a group above and not
# left out on purpose (see the top of this file).
rest_spec() {
  local spec='~[octave]~[examples]~[#test_capi_log]' name
  for name in "${group_order[@]}"; do
    [[ "$name" == capi_log ]] && continue
    spec+="~${groups[$name]//,/\~}"
  done
  printf '%s' "$spec"
}

# A renamed case leaves its group for "rest" and is still run; a spec that
# matches nothing is broken (or its cases are gone): say so.
check_spec() {
  local name=$1 spec=$2 count
  count=$("$test_capi" -# --list-test-names-only "$spec" | grep -c . || true)
  if [[ "$count" -eq 0 ]]; then
    echo "valgrind-capi: group $name ($spec) matches no test case of $test_capi; update scripts/valgrind-capi.sh" >&2
    exit 1
  fi
}

# Standalone C API programs ctest runs: the ones in the build folder other
# than test_capi (the rest are `cmake -P`). ctest prints an empty command
# for a program that is not built: that one comes out as "missing: NAME".
ctest_programs() {
  ctest --test-dir "$build" -R '^capi/' -N -V | awk -v build="$build/" -v skip="$test_capi" '
    /^[0-9]+: Test command:/ { split($0, w, " "); cmd = w[4] }
    /^ +Test +#[0-9]+: / {
      name = $0; sub(/^ +Test +#[0-9]+: /, "", name)
      if (cmd == "") print "missing: " name
      else if (index(cmd, build) == 1 && cmd != skip) print cmd
      cmd = "" }' | sort -u
}

# One program under memcheck; writes "exit-status seconds" (99 is
# memcheck's findings, 124 the timeout).
run_one() {
  local name=$1
  shift
  local log="$logs/$name.log" rc=0 t0=$SECONDS
  timeout "$timeout_s" valgrind --tool=memcheck --error-exitcode=99 --leak-check=full \
    --show-leak-kinds=definite,possible --errors-for-leak-kinds=definite --num-callers=40 \
    --log-file="$log" "$@" > "$logs/$name.out" 2>&1 || rc=$?
  echo "$rc $((SECONDS - t0))" > "$logs/$name.rc"
}

# "errors definite indirect possible" bytes from a memcheck log (its first
# pid's lines: a child between fork and exec may add its own); "?" for the
# errors when there is no summary.
figures() {
  local log=$1 pid
  [[ -s "$log" ]] || { echo "? 0 0 0"; return; }
  pid=$(sed -n '1s/^==\([0-9]*\)==.*/\1/p' "$log")
  tr -d , < "$log" | awk -v p="==$pid==" '
    index($0, p) != 1 { next }
    /ERROR SUMMARY:/ { e = $4 }
    /definitely lost:/ { d = $4 } /indirectly lost:/ { i = $4 } /possibly lost:/ { s = $4 }
    END { printf "%s %s %s %s\n", (e == "" ? "?" : e), d + 0, i + 0, s + 0 }'
}

# Starts a program when fewer than $max_jobs are running.
launch() {
  while (($(jobs -rp | wc -l) >= max_jobs)); do wait -n || true; done
  run_one "$@" &
}

# Prints a program's line; returns 1 when it is not clean, saying why.
report() {
  local name=$1 rc secs e d i s why=""
  read -r rc secs < "$logs/$name.rc"
  read -r e d i s < <(figures "$logs/$name.log")
  printf '%-24s errors %-3s definitely lost %-5s indirectly lost %-5s possibly lost %-5s bytes, %4s s\n' \
    "$name" "$e" "$d" "$i" "$s" "$secs"
  if [[ "$rc" -eq 124 ]]; then
    why="ran over ${timeout_s} s (raise AIDRL_VALGRIND_TIMEOUT if the machine is slow)"
  elif [[ "$e" == "?" ]]; then
    why="exited $rc with no memcheck summary (killed or crashed?)"
  elif [[ "$e" != 0 || "$d" != 0 ]]; then
    why="memcheck found $e errors, $d bytes definitely lost"
  elif [[ "$rc" -ne 0 ]]; then
    why="exited $rc under valgrind: a test failed (output: $logs/$name.out)"
  fi
  [[ -z "$why" ]] && return 0
  echo "valgrind-capi: FAILED: $name $why; log: $logs/$name.log" >&2
  return 1
}

# The check must be able to fail: a program with a planted leak (4242
# bytes) and an invalid read must be reported as such.
self_test() {
  local cc="${CC:-cc}" dir="$logs/self_test" rc e d i s
  if ! command -v "$cc" > /dev/null 2>&1; then
    echo "valgrind-capi: no C compiler ($cc): the self-test of the check is skipped"
    return 0
  fi
  mkdir -p "$dir"
  printf '%s\n' '#include <stdlib.h>' 'int main(void) {' \
    '  char *volatile p = malloc(4242);' \
    '  volatile char c = p[4242]; /* one past the end */' \
    '  (void)c;' \
    '  p = 0; /* the only pointer is gone: definitely lost */' \
    '  return 0;' '}' > "$dir/planted.c"
  "$cc" -O0 -o "$dir/planted" "$dir/planted.c"
  run_one self_test "$dir/planted"
  read -r rc _ < "$logs/self_test.rc"
  read -r e d i s < <(figures "$logs/self_test.log")
  if [[ "$rc" != 99 || "$e" != 2 || "$d" != 4242 ]]; then
    echo "valgrind-capi: FAILED: the self-test's planted leak and invalid read gave exit $rc, $e errors," \
      "$d bytes definitely lost (want 99, 2, 4242): the check is broken; see $logs/self_test.log" >&2
    return 1
  fi
  echo "valgrind-capi: self-test: a planted 4242-byte leak and an invalid read are caught"
}

main() {
  check_tools
  rm -rf "$logs"
  mkdir -p "$logs"
  local names=() programs=() name rest started=$SECONDS failed=0 prog
  rest=$(rest_spec)
  for name in "${group_order[@]}"; do check_spec "$name" "${groups[$name]}"; done
  check_spec capi_rest "$rest"
  mapfile -t programs < <(ctest_programs)
  if ((${#programs[@]} == 0)); then
    echo "valgrind-capi: ctest lists no C API program in $build (capi/header_*); reconfigure it" >&2
    exit 2
  fi
  for prog in "${programs[@]}"; do
    if [[ "$prog" == missing:* ]]; then
      echo "valgrind-capi: the program of ctest's ${prog#missing: } is not built; build it: cmake --build $build" >&2
      exit 2
    fi
  done
  self_test || exit 1
  echo "valgrind-capi: memcheck, AIDRL_KERNEL=$AIDRL_KERNEL, $max_jobs at a time, logs in $logs"
  for name in "${group_order[@]}"; do
    launch "$name" "$test_capi" -# "${groups[$name]}"
    names+=("$name")
  done
  launch c_example "$example" "$root/examples/residual_ppo.toml" --steps 2000 --slice 1000 \
    --save "$logs/c_example.ckpt" --prior "$root/examples/p_prior.toml"
  launch capi_rest "$test_capi" -# "$rest"
  names+=(c_example capi_rest)
  for prog in "${programs[@]}"; do
    name=$(basename "$prog")
    launch "$name" "$prog"
    names+=("$name")
  done
  wait
  for name in "${names[@]}"; do report "$name" || failed=1; done
  echo "valgrind-capi: ${#names[@]} programs in $((SECONDS - started)) s"
  return "$failed"
}

main
