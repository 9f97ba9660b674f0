#!/bin/bash
# docs/slurm-array.sh under a real Slurm: a single-node cluster (munged,
# slurmctld, slurmd) started on this machine in a private folder, the array
# and report job submitted by the unmodified script, one array task stopped
# with SIGTERM in the middle of its run (what Slurm sends at the time limit),
# the array submitted again, and the merged report compared figure for
# figure with a single-machine run of the same experiment.
#
#   run_slurm_test.sh AIDRL EXPERIMENT SLURM_ARRAY_SCRIPT
#
# Exit 0 on success, 77 (skipped) without root or without the Slurm and
# MUNGE programs (Debian: apt-get install slurm-wlm munge), 1 on a failure.
# Every daemon it starts is stopped on every exit path; it checks that none
# is left. AIDRL_SLURM_TEST_KEEP=1 keeps the private folder for a post-mortem.
set -euo pipefail
export PATH="$PATH:/usr/sbin:/sbin"

AIDRL=$(realpath "${1:?usage: run_slurm_test.sh AIDRL EXPERIMENT SLURM_ARRAY_SCRIPT}")
EXPERIMENT=$(realpath "${2:?usage: run_slurm_test.sh AIDRL EXPERIMENT SLURM_ARRAY_SCRIPT}")
ARRAY_SCRIPT=$(realpath "${3:?usage: run_slurm_test.sh AIDRL EXPERIMENT SLURM_ARRAY_SCRIPT}")
# The experiment's units in file order (methods, then seeds): unit k is
# array task k, since the script's --array=0-3 makes 4 shards of 4 units.
RUNS=(PPO/seed_1 PPO/seed_2 ResidualPPO/seed_1 ResidualPPO/seed_2)
REPORT_FILES=(summary.csv summary_methods.csv tracking_segments.csv)

say() { echo "slurm test: $*"; }
fail() {
  echo "slurm test: FAILED: $*" >&2
  exit 1
}

skip_unless_possible() {
  if ((EUID != 0)); then
    say "skipped: needs root (it starts munged, slurmctld and slurmd as root)"
    exit 77
  fi
  local missing=() program
  # pgrep (procps) finds what the cleanup left behind.
  for program in munged mungekey slurmctld slurmd sbatch squeue scancel sinfo scontrol pgrep; do
    command -v "$program" >/dev/null || missing+=("$program")
  done
  if ((${#missing[@]})); then
    say "skipped: missing ${missing[*]} (Debian: apt-get install slurm-wlm munge procps)"
    exit 77
  fi
}

# ---- the private cluster ----------------------------------------------------

WORK=""
PIDS=()          # munged, slurmctld, slurmd, in start order
STEPDS_BEFORE="" # slurmstepd processes that are not ours

port_in_use() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

# Two free ports next to each other, away from Slurm's 6817/6818 so that a
# real Slurm on this machine is not disturbed.
pick_ports() {
  local port
  for ((port = 16817; port < 16917; port += 2)); do
    if ! port_in_use "$port" && ! port_in_use $((port + 1)); then
      CTLD_PORT=$port
      SLURMD_PORT=$((port + 1))
      return
    fi
  done
  fail "no two free TCP ports between 16817 and 16917 for slurmctld and slurmd; free some and rerun"
}

munge_answers() { munge -S "$WORK/run/munge.socket" -n -o /dev/null 2>/dev/null; }

start_munge() {
  # munged refuses a socket whose folders others cannot traverse, and a key
  # or log folder others can write.
  chmod 711 "$WORK"
  mkdir -m 755 "$WORK/run"
  mkdir -m 700 "$WORK/munge"
  mungekey -c -k "$WORK/munge/munge.key"
  munged -F --socket="$WORK/run/munge.socket" --key-file="$WORK/munge/munge.key" \
    --pid-file="$WORK/run/munged.pid" --log-file="$WORK/munge/munged.log" \
    --seed-file="$WORK/munge/munged.seed" >"$WORK/log/munged.out" 2>&1 &
  PIDS+=($!)
  await "munged to answer" 20 munge_answers
}

# slurm.conf for one node, this machine. docs/slurm-array.sh asks
# --cpus-per-task=4 in an #SBATCH line that sbatch 22.05 lets no environment
# variable override, so the node is declared with that many CPUs per real
# core (config_overrides): each array task then stands for one core, and as
# many tasks run at once as the machine has cores.
write_slurm_conf() {
  local host hw cpus memory per_task
  host=$(hostname -s)
  hw=$(slurmd -C | head -1)
  cpus=$(sed -n 's/.* CPUs=\([0-9]*\).*/\1/p' <<<"$hw")
  memory=$(sed -n 's/.* RealMemory=\([0-9]*\).*/\1/p' <<<"$hw")
  per_task=$(sed -n 's/^#SBATCH --cpus-per-task=\([0-9]*\).*/\1/p' "$ARRAY_SCRIPT")
  [[ -n $cpus && -n $memory ]] || fail "could not read CPUs and RealMemory from 'slurmd -C': $hw"
  per_task=${per_task:-1}
  mkdir -p "$WORK/state" "$WORK/spool"
  cat >"$WORK/slurm.conf" <<CONF
ClusterName=aidrltest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$WORK/run/munge.socket
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/run/slurmctld.pid
SlurmdPidFile=$WORK/run/slurmd.pid
SlurmctldLogFile=$WORK/log/slurmctld.log
SlurmdLogFile=$WORK/log/slurmd.log
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SwitchType=switch/none
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
MinJobAge=3600
KillWait=10
NodeName=$host NodeAddr=127.0.0.1 CPUs=$((cpus * per_task)) Boards=1 SocketsPerBoard=1 CoresPerSocket=$((cpus * per_task)) ThreadsPerCore=1 RealMemory=$memory State=UNKNOWN
PartitionName=test Default=YES Nodes=ALL MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$WORK/slurm.conf"
  say "node $host: $cpus cores, declared as $((cpus * per_task)) CPUs ($per_task per array task); ports $CTLD_PORT, $SLURMD_PORT"
}

node_idle() { [[ $(sinfo -h -n "$(hostname -s)" -o %t 2>/dev/null) == idle ]]; }

start_slurm() {
  STEPDS_BEFORE=$(pgrep -x slurmstepd | sort || true)
  slurmctld -D -f "$SLURM_CONF" >"$WORK/log/slurmctld.out" 2>&1 &
  PIDS+=($!)
  slurmd -D -f "$SLURM_CONF" >"$WORK/log/slurmd.out" 2>&1 &
  PIDS+=($!)
  await "the node to be idle in sinfo" 60 node_idle
}

# Jobs first (their slurmstepd and aidrl outlive a stopped slurmd), then the
# daemons in reverse start order; SIGKILL after 15 s.
stop_everything() {
  if ((${#PIDS[@]} >= 2)) && kill -0 "${PIDS[1]}" 2>/dev/null; then
    scancel --partition=test --full 2>/dev/null || true
    wait_for 30 queue_empty || echo "slurm test: jobs still queued after scancel" >&2
  fi
  local i pid
  for ((i = ${#PIDS[@]} - 1; i >= 0; i--)); do
    pid=${PIDS[i]}
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 150); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
}

queue_empty() { [[ -z $(squeue -h -o %i 2>/dev/null) ]]; }

# Nothing may outlive the test: no daemon it started, no process naming its
# folder (aidrl tasks), no new slurmstepd.
left_behind() {
  local pid stepds
  for pid in "${PIDS[@]}"; do
    kill -0 "$pid" 2>/dev/null && echo "pid $pid ($(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null))"
  done
  pgrep -a -f -- "$WORK/" | grep -v "^$$ " || true
  stepds=$(pgrep -x slurmstepd | sort || true)
  comm -13 <(echo "$STEPDS_BEFORE") <(echo "$stepds") | sed 's/^/slurmstepd pid /'
}

nothing_left() { [[ -z $(left_behind) ]]; }

show_logs() {
  local f
  for f in "$WORK"/log/*.log "$WORK"/log/*.out "$WORK"/submit/*.out; do
    [[ -f $f ]] || continue
    echo "---- ${f#"$WORK"/} (last 20 lines)"
    tail -n 20 "$f"
  done
}

cleanup() {
  local status=$? left
  trap - EXIT INT TERM
  set +e
  ((status == 0 || status == 77)) || show_logs
  stop_everything
  wait_for 15 nothing_left
  left=$(left_behind)
  if [[ -n $left ]]; then
    echo "slurm test: FAILED: still running after the cleanup:" >&2
    echo "$left" >&2
    status=1
  fi
  if [[ ${AIDRL_SLURM_TEST_KEEP:-0} == 1 ]]; then
    say "kept $WORK"
  else
    rm -rf "$WORK"
  fi
  exit "$status"
}

wait_for() {
  local seconds=$1 started=$SECONDS
  shift
  until "$@"; do
    ((SECONDS - started < seconds)) || return 1
    sleep 0.2
  done
}

await() {
  local what=$1 seconds=$2
  shift 2
  wait_for "$seconds" "$@" || fail "timed out after $seconds s waiting for $what"
}

# ---- jobs -------------------------------------------------------------------

job_field() { scontrol show job "$1" 2>/dev/null | grep -o "\b$2=[^ ]*" | head -1 | cut -d= -f2 || true; }

job_ended() {
  local state
  state=$(job_field "$1" JobState)
  [[ -n $state && ! $state =~ ^(PENDING|RUNNING|COMPLETING|CONFIGURING|SUSPENDED|REQUEUED)$ ]]
}

array_ended() {
  local t
  for t in "${!RUNS[@]}"; do job_ended "$1_$t" || return 1; done
}

expect_job() {
  local job=$1 state=$2 exit_code=$3 got_state got_exit
  got_state=$(job_field "$job" JobState)
  got_exit=$(job_field "$job" ExitCode)
  [[ $got_state == "$state" && $got_exit == "$exit_code" ]] ||
    fail "job $job: expected JobState=$state ExitCode=$exit_code, got JobState=$got_state ExitCode=$got_exit"
}

# Runs docs/slurm-array.sh as a user would on the login node; sets ARRAY and
# REPORT to the two job ids it printed.
submit() {
  local printed
  printed=$(cd "$WORK/submit" && SHARED="$WORK/shared" AIDRL="$AIDRL" EXPERIMENT="$EXPERIMENT" \
    bash "$ARRAY_SCRIPT" 2>&1) || fail "$ARRAY_SCRIPT failed to submit: $printed"
  say "$printed"
  [[ $printed =~ array\ job\ ([0-9]+)[^\ ]*\ and\ report\ job\ ([0-9]+) ]] ||
    fail "no 'array job N and report job M' in the output of $ARRAY_SCRIPT"
  ARRAY=${BASH_REMATCH[1]}
  REPORT=${BASH_REMATCH[2]}
}

task_log() { echo "$WORK/submit/aidrl-paper-${ARRAY}_$1.out"; }

# Waits until task T's run has a checkpoint but no final.ckpt; returns 1 if
# the run finished (or the task ended) first.
catch_mid_run() {
  local run="$OUT/${RUNS[$1]}" started=$SECONDS i=0
  until [[ -f $run/checkpoints/latest.ckpt && ! -f $run/final.ckpt ]]; do
    [[ -f $run/final.ckpt ]] && return 1
    if ((++i % 50 == 0)); then
      job_ended "${ARRAY}_$1" && return 1
      ((SECONDS - started < 300)) || fail "task ${ARRAY}_$1 wrote no checkpoint in 300 s; see $(task_log "$1")"
    fi
    sleep 0.01
  done
}

# The interrupted run must have updates left, or its resumption would
# train nothing to compare.
updates_before_resume() {
  local trained total
  trained=$(($(wc -l <"$OUT/${RUNS[$1]}/training.csv") - 1))
  total=$(($(wc -l <"$WORK/reference/${RUNS[$1]}/training.csv") - 1))
  ((trained < total)) || fail "SIGTERM reached task ${ARRAY}_$1 only after its last update; rerun the test"
  say "task ${ARRAY}_$1 stopped by SIGTERM after $trained of $total updates"
}

# SIGTERM to one array task in the middle of its run, as Slurm sends at the
# time limit (--full: the task is the batch step itself, since the script
# execs aidrl). A run that finishes before the signal arrives spoils the
# try, so the next task is tried; sets INTERRUPTED to the task stopped.
interrupt_one_task() {
  local t
  for t in "${!RUNS[@]}"; do
    catch_mid_run "$t" || continue
    # Slurm 22.05 delivers the signal but, while other tasks of the array
    # are pending, retries for 5 s and exits 229 ("Job can not be altered
    # now"): the task's end and its run folder tell whether it worked.
    scancel --full --signal=TERM "${ARRAY}_$t" 2>/dev/null || true
    await "task ${ARRAY}_$t to end after SIGTERM" 60 job_ended "${ARRAY}_$t"
    if grep -q '"status": "interrupted"' "$OUT/${RUNS[t]}/run.json"; then
      INTERRUPTED=$t
      updates_before_resume "$t"
      return
    fi
    say "task ${ARRAY}_$t finished before SIGTERM reached it; trying the next task"
  done
  fail "every run finished before SIGTERM reached it; the runs are too short for this machine"
}

# ---- checks -----------------------------------------------------------------

snapshot() { find "$1" -type f ! -name .aidrl.lock -printf '%P %T@ %s\n' | sort; }

reference_run() {
  say "single-machine reference: aidrl experiment --jobs 2, then aidrl report"
  "$AIDRL" experiment "$EXPERIMENT" --out "$WORK/reference" --jobs 2 >"$WORK/log/reference.out" 2>&1 ||
    fail "the reference run failed; see its output above"
  "$AIDRL" report "$WORK/reference" >>"$WORK/log/reference.out" 2>&1 ||
    fail "the reference report failed; see its output above"
  local run
  for run in "${RUNS[@]}"; do
    [[ -f $WORK/reference/$run/final.ckpt ]] || fail "$EXPERIMENT made no finished run $run"
  done
}

# What the first submission left: one task stopped by SIGTERM (aidrl exits
# 143), the others finished, and the report job, whose afterok can no longer
# be met, taken out of the queue by Slurm.
check_first_submission() {
  local t
  for t in "${!RUNS[@]}"; do
    if ((t == INTERRUPTED)); then
      expect_job "${ARRAY}_$t" FAILED 143:0
    else
      expect_job "${ARRAY}_$t" COMPLETED 0:0
    fi
  done
  wait_for 60 job_ended "$REPORT" ||
    fail "report job $REPORT is still $(job_field "$REPORT" JobState) ($(job_field "$REPORT" Reason)) 60 s after" \
      "task ${ARRAY}_$INTERRUPTED failed; its afterok can never be met: submit it with --kill-on-invalid-dep=yes"
  expect_job "$REPORT" CANCELLED 0:0
}

save_before_resubmit() {
  local t run="$OUT/${RUNS[INTERRUPTED]}"
  mkdir -p "$WORK/before"
  for t in "${!RUNS[@]}"; do snapshot "$OUT/${RUNS[t]}" >"$WORK/before/$t"; done
  cp "$run/training.csv" "$WORK/before/training.csv"
  cp "$run/evaluations.csv" "$WORK/before/evaluations.csv"
}

# Finished runs skipped (every file untouched), the interrupted one resumed
# from its checkpoint: its step files untouched and its logs continued,
# byte for byte, from where SIGTERM stopped them.
check_resume() {
  local t run
  for t in "${!RUNS[@]}"; do
    run="$OUT/${RUNS[t]}"
    grep -q '"status": "finished"' "$run/run.json" || fail "${RUNS[t]} is not finished after the resubmission"
    if ((t != INTERRUPTED)); then
      snapshot "$run" | cmp -s - "$WORK/before/$t" || fail "${RUNS[t]} was finished, yet the resubmission changed its files"
      grep -q '(0 trained, 1 already finished, 0 failed)' "$(task_log "$t")" ||
        fail "$(task_log "$t") does not say its finished run was skipped"
      continue
    fi
    grep -q '(1 trained, 0 already finished, 0 failed)' "$(task_log "$t")" ||
      fail "$(task_log "$t") does not say it trained the interrupted run"
    comm -23 <(grep ' step_' "$WORK/before/$t") <(snapshot "$run") | grep -q . &&
      fail "${RUNS[t]}: the resumed run rewrote checkpoints written before SIGTERM (it started over)"
    is_prefix "$WORK/before/training.csv" "$run/training.csv"
    is_prefix "$WORK/before/evaluations.csv" "$run/evaluations.csv"
  done
  say "finished runs skipped, ${RUNS[INTERRUPTED]} resumed from its checkpoint"
}

is_prefix() {
  local size
  size=$(stat -c %s "$1")
  (($(stat -c %s "$2") > size)) || fail "$2 did not grow after the resubmission"
  head -c "$size" "$2" | cmp -s - "$1" || fail "$2 does not continue the rows it had before SIGTERM"
}

# training.csv without its last column, update_ms: a wall-clock time.
without_timing() {
  [[ $(head -1 "$1") == *,update_ms ]] || fail "$1: expected update_ms as the last column"
  sed 's/,[^,]*$//' "$1"
}

compare_with_reference() {
  local run file
  for run in "${RUNS[@]}"; do
    cmp -s "$OUT/$run/evaluations.csv" "$WORK/reference/$run/evaluations.csv" ||
      fail "$run/evaluations.csv differs from the single-machine run's"
    cmp -s <(without_timing "$OUT/$run/training.csv") <(without_timing "$WORK/reference/$run/training.csv") ||
      fail "$run/training.csv differs from the single-machine run's (update_ms aside)"
  done
  for file in "${REPORT_FILES[@]}"; do
    [[ -f $OUT/report/$file ]] || fail "the report job wrote no $OUT/report/$file"
    diff "$WORK/reference/report/$file" "$OUT/report/$file" >&2 ||
      fail "report/$file differs from the single-machine report's (diff above: < single machine, > Slurm)"
  done
  say "report equals the single-machine one: ${REPORT_FILES[*]} byte for byte; final rows:"
  awk -F, '$3 == 5000 { print "  " $1 ": mean_return " $5 ", mean_abs_error " $7 }' "$OUT/report/summary.csv"
}

# ---- main -------------------------------------------------------------------

main() {
  skip_unless_possible
  # /tmp, not TMPDIR: munged's socket path must stay under 108 bytes.
  WORK=$(mktemp -d /tmp/aidrl-slurm-test.XXXXXX)
  trap cleanup EXIT
  trap 'exit 130' INT
  trap 'exit 143' TERM
  mkdir -p "$WORK/log" "$WORK/submit"
  OUT="$WORK/shared/paper"
  reference_run
  pick_ports
  start_munge
  write_slurm_conf
  start_slurm
  submit
  interrupt_one_task
  await "array job $ARRAY to end" 600 array_ended "$ARRAY"
  check_first_submission
  save_before_resubmit
  say "submitting again"
  submit
  await "report job $REPORT to end" 600 job_ended "$REPORT"
  for t in "${!RUNS[@]}"; do expect_job "${ARRAY}_$t" COMPLETED 0:0; done
  expect_job "$REPORT" COMPLETED 0:0
  check_resume
  compare_with_reference
  stop_everything
  local left
  wait_for 15 nothing_left || true
  left=$(left_behind)
  [[ -z $left ]] || fail "still running after stopping the cluster: $left"
  PIDS=()
  say "passed in $SECONDS s; no daemon left running"
}

main
