#!/bin/bash
# kill -9 of the whole job (mpirun and every rank, by pid) in the middle of a campaign, twice,
# then resume: the store stays readable by h5py and `orowan status` after each crash, the stale
# lock of the dead job is taken over, interrupted runs continue from their checkpoints
# (provenance restarts > 0), and the final /results equal those of the uninterrupted campaign
# bit for bit.
# Usage: campaign_kill_resume_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/campaign_test_lib.sh"
campaign="$CAMPAIGNS/engine_long.yaml"

run_ranks 2 "$campaign" --store reference.h5 >reference.log 2>&1 || { cat reference.log; fail "reference"; }

crash() {  # ranks, runs that must be done before the kill
  touch started.marker
  start_ranks "$1" "$campaign" --store crashed.h5 >>crashed.log 2>&1
  wait_for 120 some_done_and_checkpointed crashed.h5 "$2" started.marker
  kill_tree "$JOB_PID"
  [[ $(count_runs crashed.h5 running) -ge 1 ]] || fail "the kill did not hit a run in flight"
  [[ -f crashed.h5.lock ]] || fail "a killed job leaves its lock file behind"
  store_check crashed.h5 counts failed=0  # h5py opens the crashed store
  "$OROWAN" status crashed.h5 >status.log || { cat status.log; fail "orowan status after a crash"; }
  grep -q "stale" status.log || { cat status.log; fail "status does not see the stale lock"; }
  grep -E "^runs" status.log
}

crash 4 1   # the relaxation done, shear runs in flight
crash 3 1   # resumed by 3 ranks, killed again while resumed runs compute
# The last part serially (no mpirun): rank counts may change between resumes.
run_ranks 1 "$campaign" --store crashed.h5 >resume.log 2>&1 || { cat resume.log; fail "resume"; }
grep -q "taking over the stale lock" resume.log || { cat resume.log; fail "stale lock not taken over"; }
grep -q "resuming the campaign" resume.log || fail "not resumed"

store_check crashed.h5 counts done=5 failed=0 pending=0 running=0
store_check crashed.h5 complete-series
restarts=$("$PYTHON" -c "import h5py; print(int(h5py.File('crashed.h5', 'r')['provenance/runs/restarts'][()].sum()))")
echo "runs resumed from a checkpoint: $restarts"
[[ $restarts -ge 1 ]] || fail "no run was resumed from a checkpoint"
compare_results reference.h5 crashed.h5
[[ ! -f crashed.h5.lock ]] || fail "lock file left after a complete campaign"
echo "PASS"
