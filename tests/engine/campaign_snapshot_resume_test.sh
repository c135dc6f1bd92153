#!/bin/bash
# Snapshots survive an interruption: a campaign with protocol.snapshot_interval stopped by
# SIGTERM while shear runs are in flight (after a checkpoint of one of them) and resumed with
# another number of ranks ends with /results, /results/snapshots included, bit-identical to the
# uninterrupted campaign on 2 ranks; every shear run holds shear_steps / snapshot_interval = 10
# snapshots.
# Usage: campaign_snapshot_resume_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/campaign_test_lib.sh"
campaign="$CAMPAIGNS/engine_snapshots.yaml"

run_ranks 2 "$campaign" --store reference.h5 >reference.log 2>&1 || { cat reference.log; fail "reference"; }

touch started.marker
start_ranks 3 "$campaign" --store interrupted.h5 >signal.log 2>&1
wait_for 120 some_done_and_checkpointed interrupted.h5 1 started.marker
kill -TERM "$JOB_PID"
code=0
wait_job "$JOB_PID" || code=$?
grep -q "campaign 'engine_snapshots' interrupted" signal.log || { cat signal.log; fail "not interrupted (exit $code)"; }
compgen -G "interrupted.h5.checkpoints/*.h5" >/dev/null || fail "no checkpoint of the interrupted runs"

run_ranks 1 "$campaign" --store interrupted.h5 >resume.log 2>&1 || { cat resume.log; fail "resume"; }
grep -q "resuming the campaign" resume.log || fail "not resumed"
store_check interrupted.h5 counts done=5 failed=0 pending=0 running=0
"$PYTHON" - <<'PYTHON' || fail "snapshots"
import h5py, numpy as np
with h5py.File("interrupted.h5", "r") as store:
    restarts = int(store["provenance/runs/restarts"][()].sum())
    assert restarts >= 1, "no run was resumed from a checkpoint"
    steps = store["results/snapshots/step"][()]
    assert steps.shape == (4, 10), steps.shape
    assert (steps == 30000 * np.arange(1, 11)).all(), steps
print(f"runs resumed from a checkpoint: {restarts}; 10 snapshots in each of 4 shear runs")
PYTHON
compare_results reference.h5 interrupted.h5
echo "PASS"
