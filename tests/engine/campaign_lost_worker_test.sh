#!/bin/bash
# One worker rank stopped while it computes a run:
#   - SIGKILL: mpirun sees a rank die and aborts the job at once (its exit code is not 0); the
#     store shows the runs in flight interrupted, and the next run resumes them;
#   - SIGSTOP: the stopped rank sends no heartbeat; after --worker-timeout the master stops the
#     other workers (they checkpoint), names the silent rank and its run, and aborts the job
#     with exit code 6 (mpirun kills the stopped rank); the next run resumes.
# Each asserts the time to stop, and the resumed campaign ends with /results bit-identical to
# one that was never interrupted.
# Usage: campaign_lost_worker_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/campaign_test_lib.sh"
campaign="$CAMPAIGNS/engine_faults.yaml"

run_ranks 3 "$campaign" --store reference.h5 >reference.log 2>&1 || { cat reference.log; fail "reference"; }

# The pid of rank 1 of job JOB_PID (a worker: rank 0 is the master).
worker_pid() {
  local pid
  for pid in $(pgrep -P "$JOB_PID"); do
    if tr '\0' '\n' <"/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=1"; then
      echo "$pid"
      return
    fi
  done
  fail "no rank 1 under mpirun $JOB_PID"
}

lose_worker() {  # signal, store, expected exit code (or "nonzero"), seconds allowed to stop
  local signal=$1 store=$2 expected=$3 limit=$4 code=0
  touch started.marker
  start_ranks 3 "$campaign" --store "$store" --worker-timeout 3 --color never >"$store.log" 2>&1
  wait_for 120 some_done_and_checkpointed "$store" 1 started.marker
  local worker start=$SECONDS
  worker=$(worker_pid)
  kill -"$signal" "$worker"
  wait_job "$JOB_PID" || code=$?
  local took=$((SECONDS - start))
  if [[ $expected == nonzero ]]; then
    [[ $code != 0 ]] || fail "SIG$signal of a worker: the job exited 0"
  else
    [[ $code == "$expected" ]] || { cat "$store.log"; fail "SIG$signal of a worker: exit $code, expected $expected"; }
  fi
  [[ $took -le $limit ]] || { cat "$store.log"; fail "SIG$signal of a worker: the job took $took s to stop"; }
  echo "SIG$signal of a worker: exit $code after $took s"
  [[ $(count_runs "$store" done) -lt 3 ]] || fail "the fault came too late to meet a run in flight"
  run_ranks 3 "$campaign" --store "$store" >"$store.resume.log" 2>&1 ||
    { cat "$store.resume.log"; fail "resume after SIG$signal"; }
  store_check "$store" counts done=3 failed=0
  compare_results reference.h5 "$store"
}

lose_worker KILL killed.h5 nonzero 10
lose_worker STOP stopped.h5 6 15
grep -q "rank 1 has sent nothing for [0-9]* s while computing run [0-9a-f]* (stopped, hung or its node lost)" \
  stopped.h5.log || { cat stopped.h5.log; fail "no line naming the silent worker"; }
grep -q "campaign 'engine_faults' aborted: a worker stopped answering" stopped.h5.log ||
  { cat stopped.h5.log; fail "no abort line"; }
echo "PASS"
