#!/bin/bash
# Damaged files beside the store, each detected when it is read, named in a warning, moved aside
# (never deleted) and replaced by a recomputation from the last good state, so that the campaign
# completes (exit 0) with /results bit-identical to one that never met the damage:
#   - the whole job killed while both shear runs hold checkpoints, then one checkpoint cut to
#     half its size, the other with 8 bytes flipped, and the relaxed state with bytes flipped:
#     both runs start again from the relaxed state, which is recomputed;
#   - the checkpoint directory removed while the runs compute: they write their checkpoints
#     into a new one and the campaign completes.
# Usage: campaign_damage_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/campaign_test_lib.sh"
campaign="$CAMPAIGNS/engine_faults.yaml"

flip_middle() {  # FILE: 8 bytes at the middle inverted
  "$PYTHON" - "$1" <<'PY'
import os, sys
path = sys.argv[1]
with open(path, "r+b") as f:
    at = os.path.getsize(path) // 2
    f.seek(at)
    data = f.read(8)
    f.seek(at)
    f.write(bytes(b ^ 0xFF for b in data))
PY
}

run_ranks 3 "$campaign" --store reference.h5 >reference.log 2>&1 || { cat reference.log; fail "reference"; }

# Both shear runs in flight with a checkpoint (2 workers), then the whole job killed.
touch started.marker
start_ranks 3 "$campaign" --store damaged.h5 >damaged.log 2>&1
both_checkpointed() {
  some_done_and_checkpointed damaged.h5 1 started.marker &&
    [[ $(find damaged.h5.checkpoints -maxdepth 1 -name '*.h5' | wc -l) -ge 2 ]]
}
wait_for 120 both_checkpointed
kill_tree "$JOB_PID"
mapfile -t checkpoints < <(find damaged.h5.checkpoints -maxdepth 1 -name '*.h5' | sort)
relaxed=$(find damaged.h5.checkpoints/relaxed -name '*.h5')
truncate -s $(($(stat -c %s "${checkpoints[0]}") / 2)) "${checkpoints[0]}"
flip_middle "${checkpoints[1]}"
flip_middle "$relaxed"

start=$SECONDS
run_ranks 3 "$campaign" --store damaged.h5 >resume.log 2>&1 || { cat resume.log; fail "resume"; }
echo "resumed and completed in $((SECONDS - start)) s"
! grep -q "HDF5-DIAG" resume.log || { cat resume.log; fail "HDF5 printed its error stack"; }
for file in "${checkpoints[@]}"; do
  grep -q "damaged checkpoint of run .*'$file'.*moved to '$file.damaged', the run starts again from its relaxed state" \
    resume.log || { cat resume.log; fail "no warning naming $file"; }
  [[ -f $file.damaged ]] || fail "$file was not kept aside"
done
grep -q "damaged relaxed state of relaxation .*'$relaxed'.*seal says.*moved to '$relaxed.damaged', recomputing it" \
  resume.log || { cat resume.log; fail "no warning naming the relaxed state"; }
# The recomputed relaxed state is removed with the other checkpoints once the campaign is done;
# the damaged one stays aside (identical results below show the recomputation).
[[ -f $relaxed.damaged ]] || fail "the damaged relaxed state was not kept aside"
[[ ! -f $relaxed ]] || fail "the finished campaign left its relaxed state behind"
store_check damaged.h5 counts done=3 failed=0
compare_results reference.h5 damaged.h5

# The checkpoint directory removed while the runs compute.
touch started.marker
start_ranks 3 "$campaign" --store removed.h5 >removed.log 2>&1
wait_for 120 some_done_and_checkpointed removed.h5 1 started.marker
# A worker may write a checkpoint into it while rm walks it ("Directory not empty"): retry
# until one removal went through.
removed=no
for _ in $(seq 50); do
  if rm -rf removed.h5.checkpoints 2>/dev/null; then removed=yes; break; fi
  sleep 0.05
done
[[ $removed == yes ]] || fail "could not remove removed.h5.checkpoints while the runs compute"
wait_job "$JOB_PID" || { cat removed.log; fail "the campaign did not survive its checkpoint directory's removal"; }
store_check removed.h5 counts done=3 failed=0
compare_results reference.h5 removed.h5
echo "PASS"
