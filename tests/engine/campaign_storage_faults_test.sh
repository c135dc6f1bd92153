#!/bin/bash
# The store's file system full or read-only (a real ENOSPC and EROFS on a small tmpfs mounted by
# the test, so it needs root, as in CI; otherwise it says so and is skipped, exit 77):
#   - too small to start: `orowan plan` and `orowan run` refuse at once with exit code 5 and one
#     line saying what is needed and what is free, before anything is written;
#   - full while runs compute: the campaign stops within seconds with exit code 5 and one line
#     naming the file it could not write, its size and the free space (no HDF5 error stacks);
#     no run is left running; once space is freed the rerun resumes and ends with /results
#     bit-identical to a campaign that never met the fault;
#   - read-only: refused at once with exit code 5, naming the read-only place.
# Usage: campaign_storage_faults_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/campaign_test_lib.sh"
if [[ $(id -u) -ne 0 ]]; then
  echo "SKIPPED: mounting the test's small tmpfs needs root (CI runs as root)"
  exit 77
fi
campaign="$CAMPAIGNS/engine_faults.yaml"
disk="$WORK/disk"
mkdir "$disk"
mount -t tmpfs -o size=400k tmpfs "$disk" || { echo "SKIPPED: cannot mount a tmpfs here"; exit 77; }
unmount_disk() {
  umount "$disk" 2>/dev/null || umount -l "$disk" 2>/dev/null || true
  cleanup
}
trap unmount_disk EXIT

# Seconds since $1 (from `date +%s.%N`), and a check that it is at most $2.
elapsed() { /usr/bin/python3 -c "import sys, time; print(f'{time.time() - float(sys.argv[1]):.1f}')" "$1"; }
within() {
  local seconds=$1 limit=$2 what=$3
  /usr/bin/python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) <= float(sys.argv[2]) else 1)" \
    "$seconds" "$limit" || fail "$what took ${seconds} s, more than ${limit} s"
  echo "$what: stopped in ${seconds} s"
}
no_hdf5_stacks() { ! grep -q "HDF5-DIAG" "$1" || { cat "$1"; fail "HDF5 printed its error stack"; }; }

run_ranks 3 "$campaign" --store reference.h5 >reference.log 2>&1 || { cat reference.log; fail "reference"; }

# 1. Too small to start (400 kB: the store fits, its checkpoints do not).
sed "s|^store: .*|store: $disk/full.h5|" "$campaign" >"$WORK/on_disk.yaml"
expect_exit 5 plan.log "$OROWAN" plan "$WORK/on_disk.yaml" --cores 2 --color never
grep -E "not enough space for the store '$disk/full.h5' and its checkpoints: they need .* are free" \
  plan.log || { cat plan.log; fail "plan does not say what is needed and free"; }
start=$(date +%s.%N)
expect_exit 5 refused.log run_ranks 3 "$campaign" --store "$disk/full.h5" --color never
within "$(elapsed "$start")" 5 "refusal for lack of space"
grep -q "not enough space for the store" refused.log || { cat refused.log; fail "no space line"; }
[[ ! -e $disk/full.h5 ]] || fail "a refused campaign must not create its store"

# 2. Full while runs compute: enough space to start, then a file fills the disk.
mount -o remount,size=8m "$disk"
touch started.marker
start_ranks 3 "$campaign" --store "$disk/full.h5" --color never >full.log 2>&1
wait_for 120 some_done_and_checkpointed "$disk/full.h5" 1 started.marker
dd if=/dev/zero of="$disk/filler" bs=64k >/dev/null 2>&1 || true  # until ENOSPC
start=$(date +%s.%N)
code=0
wait_job "$JOB_PID" || code=$?
stopped=$(elapsed "$start")
[[ $code == 5 ]] || { cat full.log; fail "disk full: exit $code, expected 5"; }
within "$stopped" 10 "disk full"
no_hdf5_stacks full.log
grep -E "cannot write the (checkpoint|relaxed state) '$disk/full.h5.checkpoints/.*': No space left on device; it needs .*, .* free on its file system" \
  full.log || { cat full.log; fail "no one-line disk-full message"; }
grep -q "campaign 'engine_faults' stopped by a resource fault" full.log || { cat full.log; fail "no stop line"; }
[[ $(count_runs "$disk/full.h5" running) == 0 ]] || fail "runs left running after a clean stop"
[[ ! -f $disk/full.h5.lock ]] || fail "the lock must be released"
[[ -z $(find "$disk" -name '*.tmp') ]] || fail "temporary checkpoint files left on a full disk"
grep -E "^runs" <("$OROWAN" status "$disk/full.h5")
rm "$disk/filler"
run_ranks 3 "$campaign" --store "$disk/full.h5" >resume.log 2>&1 || { cat resume.log; fail "resume after freeing space"; }
store_check "$disk/full.h5" counts done=3 failed=0
compare_results reference.h5 "$disk/full.h5"

# 3. Read-only: the file system of a complete store remounted read-only.
mount -o remount,ro "$disk"
start=$(date +%s.%N)
expect_exit 5 readonly.log run_ranks 3 "$campaign" --store "$disk/full.h5" --color never
within "$(elapsed "$start")" 5 "read-only refusal"
grep -q "'$disk' is on a read-only file system" readonly.log || { cat readonly.log; fail "no read-only line"; }
expect_exit 5 readonly_plan.log "$OROWAN" plan "$WORK/on_disk.yaml" --color never
mount -o remount,rw "$disk"
echo "PASS"
