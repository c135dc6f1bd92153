#!/bin/bash
# SIGTERM, SIGINT and SIGUSR1: every worker checkpoints at its next step and the campaign exits
# cleanly with exit code 3 (commands.hpp), keeping everything stored; running it again resumes
# and ends with /results bit-identical to the uninterrupted campaign.
#   3 ranks: SIGUSR1 to mpirun (which forwards it to every rank; what Slurm sends), then
#            SIGTERM to every rank, then SIGTERM to mpirun itself: Open MPI 4.1's mpirun sends
#            the ranks SIGCONT, SIGTERM odls_base_sigkill_timeout seconds later (default 1, 2
#            here) and SIGKILL as long again after that, and exits 1 whatever the ranks return.
#            The caller tells that clean stop from a failure as README "Exit codes under
#            mpirun" says: rank 0's "campaign '...' interrupted" line in the log, the lock
#            released and no run left running in the store;
#   serial (no mpirun): SIGTERM, then SIGINT to the process.
# Usage: campaign_signal_resume_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/campaign_test_lib.sh"
campaign="$CAMPAIGNS/engine_long.yaml"

run_ranks 2 "$campaign" --store reference.h5 >reference.log 2>&1 || { cat reference.log; fail "reference"; }

done_before=0
store=signalled.h5  # the store the next interrupt() works on
interrupt() {  # ranks, signal, target (job | ranks), runs done before the signal[, exit code]
  local ranks=$1 signal=$2 target=$3 at_least=$4 expected=${5:-3} code=0
  touch started.marker
  start_ranks "$ranks" "$campaign" --store "$store" >signal.log 2>&1
  wait_for 120 some_done_and_checkpointed "$store" "$at_least" started.marker
  done_before=$(count_runs "$store" done)
  if [[ $target == job ]]; then
    kill -"$signal" "$JOB_PID"
  else
    # shellcheck disable=SC2046
    kill -"$signal" $(pgrep -P "$JOB_PID")
  fi
  wait_job "$JOB_PID" || code=$?
  [[ $code == "$expected" ]] ||
    { cat signal.log; fail "SIG$signal to $target of $ranks rank(s): exit $code, expected $expected"; }
  grep -q "campaign 'engine_long' interrupted: every running run is checkpointed" signal.log ||
    { cat signal.log; fail "no interruption message"; }
  [[ ! -f $store.lock ]] || fail "a cleanly stopped campaign must release its lock"
  local done_after
  done_after=$(count_runs "$store" done)
  [[ $done_after -ge $done_before ]] || fail "runs stored before the signal were lost"
  [[ $(count_runs "$store" running) == 0 ]] || fail "runs left 'running' after a clean stop"
  compgen -G "$store.checkpoints/*.h5" >/dev/null || [[ $done_after == 5 ]] ||
    fail "no checkpoint of the interrupted runs"
  # status names what the stop left: checkpointed runs (not "pending"), no interrupted one
  "$OROWAN" status "$store" --state interrupted >interrupted.txt 2>/dev/null ||
    fail "status --state interrupted"
  grep -q "(no interrupted run)" interrupted.txt || { cat interrupted.txt; fail "no 'no interrupted run'"; }
  if [[ $(count_runs "$store" pending) -gt 0 ]] && compgen -G "$store.checkpoints/*.h5" >/dev/null; then
    "$OROWAN" status "$store" --state checkpointed >checkpointed.txt 2>/dev/null || fail "--state checkpointed"
    grep -qE "^ +[0-9]+  [0-9a-f]{16} .* checkpointed +[1-9][0-9]*/" checkpointed.txt ||
      { cat checkpointed.txt; fail "no checkpointed run listed with its step"; }
    "$OROWAN" status "$store" --summary | grep -qE "pending \([1-9][0-9]* checkpointed by a stopped job" ||
      fail "the summary does not count the checkpointed runs"
  fi
  echo "SIG$signal to $target of $ranks rank(s): exit $code, $done_after runs done, checkpoints kept"
}

# Each job is interrupted once it has written a new checkpoint of a run in flight.
interrupt 3 USR1 job 1
interrupt 3 TERM ranks 1
export OMPI_MCA_odls_base_sigkill_timeout=2
interrupt 3 TERM job 1 1
unset OMPI_MCA_odls_base_sigkill_timeout
# The serial job on a store of its own: after four interruptions the first store has too little
# work left for a fifth signal to find a run in flight.
store=serial.h5
interrupt 1 TERM job 1
interrupt 1 INT job 1
for store in signalled.h5 serial.h5; do
  run_ranks 2 "$campaign" --store "$store" >resume.log 2>&1 || { cat resume.log; fail "resume"; }
  grep -qE "runs ended before, [0-9]+ resume from a checkpoint" resume.log ||
    { cat resume.log; fail "the resume does not say which runs resume"; }
  store_check "$store" counts done=5 failed=0 pending=0 running=0
  store_check "$store" complete-series
  compare_results reference.h5 "$store"
  [[ ! -e $store.checkpoints ]] || fail "checkpoints kept after the campaign completed"
done
echo "PASS"
