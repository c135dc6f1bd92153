# Helpers for the campaign tests (bash). Source it after setting:
#   OROWAN    the orowan binary
#   MPIEXEC   mpiexec/mpirun; MPIEXEC_FLAGS its extra flags (e.g. "--allow-run-as-root --oversubscribe")
# Every test works in its own temporary directory and stops what it started, by pid.

set -euo pipefail
PYTHON=/usr/bin/python3  # the interpreter with h5py and numpy (docs/lammps.md)
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
CAMPAIGNS="$HERE/campaigns"
WORK="$(mktemp -d "${TMPDIR:-/tmp}/orowan_campaign_test.XXXXXX")"
STARTED_PIDS=()

cleanup() {
  local pid
  for pid in "${STARTED_PIDS[@]}"; do kill_tree "$pid" >/dev/null 2>&1 || true; done
  rm -rf "$WORK"
}
trap cleanup EXIT
cd "$WORK"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# orowan run with N ranks: without mpirun for N = 1 (the serial path), else under mpirun.
run_ranks() {
  local ranks=$1
  shift
  if [[ $ranks == 1 ]]; then
    "$OROWAN" run "$@"
  else
    # shellcheck disable=SC2086
    "$MPIEXEC" $MPIEXEC_FLAGS -np "$ranks" "$OROWAN" run "$@"
  fi
}

# Like run_ranks, in the background (no subshell between: signals reach the job); sets JOB_PID.
start_ranks() {
  local ranks=$1
  shift
  if [[ $ranks == 1 ]]; then
    "$OROWAN" run "$@" &
  else
    # shellcheck disable=SC2086
    "$MPIEXEC" $MPIEXEC_FLAGS -np "$ranks" "$OROWAN" run "$@" &
  fi
  JOB_PID=$!  # orowan itself, or mpirun
  STARTED_PIDS+=("$JOB_PID")
}

# Waits for a job started by start_ranks; returns its exit code (and forgets its pid, so the
# cleanup never signals a pid that may since belong to another process).
wait_job() {
  local pid=$1 code=0
  wait "$pid" || code=$?
  forget_pid "$pid"
  return $code
}

forget_pid() {
  local kept=() p
  for p in "${STARTED_PIDS[@]}"; do [[ $p == "$1" ]] || kept+=("$p"); done
  STARTED_PIDS=("${kept[@]}")
}

# A process and all its descendants.
descendants() {
  local pid=$1 child
  echo "$pid"
  for child in $(pgrep -P "$pid" 2>/dev/null || true); do descendants "$child"; done
}

# Start time of a process (clock ticks since boot), to tell it from a later one of the same pid.
start_time() { awk '{print $22}' "/proc/$1/stat" 2>/dev/null || true; }

# Whether the process `pid` that started at `start` still runs (not a zombie).
still_running() {
  local pid=$1 start=$2
  [[ -n $start && $(start_time "$pid") == "$start" ]] || return 1
  # A killed mpirun is re-parented to pid 1, which may leave it a zombie for a while.
  local state
  state=$(awk '{print $3}' "/proc/$pid/stat" 2>/dev/null || echo X)
  [[ $state != Z && $state != X ]]
}

# kill -9 of a whole job: mpirun and every rank, by pid (killing mpirun alone leaves the ranks
# running: each rank has its own process group). Fails if any of them survives.
kill_tree() {
  local pids pid
  pids=$(descendants "$1")
  local -A started
  for pid in $pids; do started[$pid]=$(start_time "$pid"); done
  # shellcheck disable=SC2086
  kill -9 $pids 2>/dev/null || true
  for _ in $(seq 100); do
    local alive=0
    for pid in $pids; do still_running "$pid" "${started[$pid]}" && alive=1; done
    [[ $alive == 0 ]] && break
    sleep 0.1
  done
  wait "$1" 2>/dev/null || true
  forget_pid "$1"
  for pid in $pids; do
    if still_running "$pid" "${started[$pid]}"; then
      cat "/proc/$pid/stat" >&2 || true
      fail "process $pid survived kill -9"
    fi
  done
  echo "killed -9: $(echo $pids | wc -w) processes (pids $(echo $pids))"
}

# Waits until `condition` (a command) succeeds, at most `seconds`.
wait_for() {
  local seconds=$1
  shift
  local deadline=$((SECONDS + seconds))
  until "$@"; do
    [[ $SECONDS -lt $deadline ]] || fail "timed out after ${seconds}s waiting for: $*"
    sleep 0.1
  done
}

# Number of runs of STORE in state STATE (pending, running, done, failed), read with
# `orowan status --summary` (fast, and safe while a campaign writes the store).
count_runs() {
  local line
  line=$("$OROWAN" status --summary "$1" 2>/dev/null | grep '^runs') || { echo 0; return; }
  # "runs      10 total: 5 done, 3 running, 2 pending, 0 failed" (running: "interrupted" if dead)
  local state=$2
  [[ $state == running ]] && state='(running|interrupted)'
  echo "$line" | grep -oE "[0-9]+ $state" | grep -oE '^[0-9]+' || echo 0
}

# True once STORE shows at least N runs done, one running, and a checkpoint file written since
# MARKER (a file touched when the job started), i.e. a run in flight has been checkpointed.
# Fails the test if job JOB_PID ended before that.
some_done_and_checkpointed() {
  local store=$1 done_at_least=$2 marker=$3
  kill -0 "$JOB_PID" 2>/dev/null || fail "the job ended before the point to interrupt it"
  [[ -f $store ]] || return 1
  [[ -n $(find "$store.checkpoints" -maxdepth 1 -name '*.h5' -newer "$marker" 2>/dev/null) ]] ||
    return 1
  local line
  line=$("$OROWAN" status --summary "$store" 2>/dev/null | grep '^runs') || return 1
  local done_now running_now
  done_now=$(echo "$line" | grep -oE '[0-9]+ done' | grep -oE '^[0-9]+')
  running_now=$(echo "$line" | grep -oE '[0-9]+ running' | grep -oE '^[0-9]+' || echo 0)
  [[ $done_now -ge $done_at_least && $running_now -ge 1 ]]
}

compare_results() { "$PYTHON" "$HERE/compare_results.py" "$1" "$2"; }
store_check() { "$PYTHON" "$HERE/store_check.py" "$@"; }

# Runs a command, expects exit code CODE; its output goes to FILE.
expect_exit() {
  local code=$1 file=$2
  shift 2
  set +e
  "$@" >"$file" 2>&1
  local got=$?
  set -e
  [[ $got == "$code" ]] || { cat "$file"; fail "'$*' exited $got, expected $code"; }
}
