#!/bin/bash
# What `orowan run` refuses or treats specially, each with its exit code (app/commands.hpp):
#   - a campaign with a time step beyond the stability bound: exit 2 before any MPI work; with
#     --allow-unstable-time-step it runs, the run that blows up is marked failed with its step
#     and reason, its shear runs fail with it, and every other run finishes (exit 0);
#   - a different campaign pointed at an existing store: exit 2, naming what differs;
#   - a second `orowan run` on a store in use: exit 4, naming the holder's pid;
#   - new grid values: the store is extended and only the new runs run (and the relaxations
#     whose relaxed-state files were deleted); its /results equal those of the extended
#     campaign run from scratch;
#   - a store written by another build (its /provenance git_commit): exit 2 unless
#     --allow-other-build, which resumes it and records the continuation.
# Usage: campaign_refusals_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/campaign_test_lib.sh"
small="$CAMPAIGNS/engine_small.yaml"

# Unstable time step.
expect_exit 2 unstable.log run_ranks 2 "$CAMPAIGNS/engine_blowup.yaml" --store blowup.h5
grep -q "time_step.*stability bound" unstable.log || { cat unstable.log; fail "no time-step message"; }
[[ ! -e blowup.h5 ]] || fail "a refused campaign created its store"
expect_exit 0 blowup.log run_ranks 2 "$CAMPAIGNS/engine_blowup.yaml" --store blowup.h5 \
  --allow-unstable-time-step
store_check blowup.h5 counts done=3 failed=3 pending=0 running=0
store_check blowup.h5 failed-with "escaped the walls"
store_check blowup.h5 complete-series
grep -q "FAILED at step" blowup.log || fail "the failure is not logged"
# A store whose campaign ran past the time-step bound (forced) is reduced like any other.
expect_exit 0 blowup_reduce.log "$OROWAN" reduce blowup.h5 --no-figures
grep -q "2 shear runs done" blowup_reduce.log || { cat blowup_reduce.log; fail "reduce of a forced store"; }

# A store in use.
touch started.marker
start_ranks 3 "$small" --store busy.h5 >busy.log 2>&1
wait_for 60 some_done_and_checkpointed busy.h5 0 started.marker
expect_exit 4 second.log run_ranks 1 "$small" --store busy.h5
grep -q "in use.*pid" second.log || { cat second.log; fail "no 'in use' message"; }
wait_job "$JOB_PID" || { cat busy.log; fail "the first campaign did not finish"; }
store_check busy.h5 counts done=10 failed=0

# A foreign campaign on a complete store.
expect_exit 2 foreign.log run_ranks 2 "$CAMPAIGNS/engine_foreign.yaml" --store busy.h5
grep -q "holds another campaign.*density" foreign.log || { cat foreign.log; fail "no foreign message"; }
store_check busy.h5 counts done=10 failed=0  # untouched

# Extension: 4 new shear runs (a new shear rate) added to the complete store, whose relaxed
# state files the completed campaign removed: both relaxations run again (same results), then
# the 4 new runs.
[[ ! -e busy.h5.checkpoints ]] || fail "checkpoints (relaxed states) kept after the campaign completed"
expect_exit 0 extend.log run_ranks 3 "$CAMPAIGNS/engine_small_extended.yaml" --store busy.h5
grep -q "extending the campaign" extend.log || { cat extend.log; fail "not extended"; }
grep -q "relaxed state .* is missing: running it again" extend.log || fail "relaxed states"
ran=$(grep -c "): done in" extend.log)
[[ $ran == 6 ]] || { cat extend.log; fail "the extension ran $ran runs, expected 2 + 4 new ones"; }
[[ -f busy.h5.previous ]] || fail "the store before the extension is not kept"
store_check busy.h5 counts done=14 failed=0
run_ranks 2 "$CAMPAIGNS/engine_small_extended.yaml" --store scratch.h5 >scratch.log 2>&1 ||
  { cat scratch.log; fail "extended campaign from scratch"; }
compare_results scratch.h5 busy.h5

# Another build: a store whose /provenance git_commit is not this build's is not resumed (its
# runs would not continue bit for bit) unless --allow-other-build, which is then recorded.
cp scratch.h5 other_build.h5
"$PYTHON" -c "
import h5py, numpy, sys
with h5py.File(sys.argv[1], 'r+') as f:  # fixed-length, as orowan writes its strings
    f['/provenance'].attrs['git_commit'] = numpy.bytes_('f00dfeed0000')
" other_build.h5
expect_exit 2 other_build.log run_ranks 2 "$CAMPAIGNS/engine_small_extended.yaml" --store other_build.h5
grep -q "written by commit f00dfeed0000.*--allow-other-build" other_build.log ||
  { cat other_build.log; fail "no other-build refusal"; }
"$PYTHON" -c "
import h5py, sys
with h5py.File(sys.argv[1], 'r') as f:
    assert 'continued_by' not in f['/provenance'].attrs, 'a refused store was marked continued'
" other_build.h5 || fail "the refused store was changed"
expect_exit 0 other_build_forced.log run_ranks 2 "$CAMPAIGNS/engine_small_extended.yaml" \
  --store other_build.h5 --allow-other-build
"$PYTHON" -c "
import h5py, sys
with h5py.File(sys.argv[1], 'r') as f:
    line = f['/provenance'].attrs['continued_by']
    line = line.decode() if isinstance(line, bytes) else line
    assert line.startswith('f00dfeed0000 continued by '), line
" other_build.h5 || fail "the forced continuation is not recorded"
compare_results scratch.h5 other_build.h5
echo "PASS"
