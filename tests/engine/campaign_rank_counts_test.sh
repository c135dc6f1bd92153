#!/bin/bash
# The same campaign (tests/engine/campaigns/engine_small.yaml) run with 1 rank (no mpirun: serial path), 2 ranks (1 worker) and 4 ranks
# (3 workers) gives bit-identical /results (compare_results.py compares bytes; h5diff too);
# every run is done, every shear series complete; h5py reads it (docs/read_store.py);
# `orowan status` reports all done. The master's CPU use while 3 workers compute is measured
# from /proc: it must stay below 2% of a core.
# Usage: campaign_rank_counts_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS" [H5DIFF]
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3 H5DIFF=${4:-}
source "$(dirname "$0")/campaign_test_lib.sh"
campaign="$CAMPAIGNS/engine_small.yaml"

run_ranks 1 "$campaign" --store one.h5 >one.log 2>&1 || { cat one.log; fail "1 rank"; }
run_ranks 2 "$campaign" --store two.h5 >two.log 2>&1 || { cat two.log; fail "2 ranks"; }

# 4 ranks, with the master's CPU time sampled from /proc/<pid>/stat (utime + stime, ticks).
start_ranks 4 "$campaign" --store four.h5 >four.log 2>&1
master=""
wait_for 20 bash -c "pgrep -f 'orowan run .*four.h5' >/dev/null"
wait_for 20 test -f four.h5
for pid in $(pgrep -f "orowan run .*four.h5"); do
  if grep -q "OMPI_COMM_WORLD_RANK=0" "/proc/$pid/environ" 2>/dev/null; then master=$pid; fi
done
[[ -n $master ]] || fail "cannot find rank 0 of the 4-rank job"
ticks() { awk '{print $14 + $15}' "/proc/$master/stat"; }
start_ticks=$(ticks) start_time=$(date +%s.%N)
sleep 3
end_ticks=$(ticks) end_time=$(date +%s.%N)
wait_job "$JOB_PID" || { cat four.log; fail "4 ranks"; }
hertz=$(getconf CLK_TCK)
cpu_percent=$(awk -v t0="$start_ticks" -v t1="$end_ticks" -v s0="$start_time" -v s1="$end_time" \
  -v hz="$hertz" 'BEGIN { printf "%.2f", 100 * (t1 - t0) / hz / (s1 - s0) }')
echo "master CPU while workers compute: ${cpu_percent}% of a core"
awk -v p="$cpu_percent" 'BEGIN { exit !(p < 2.0) }' || fail "master uses ${cpu_percent}% of a core (>= 2%)"

for store in one.h5 two.h5 four.h5; do
  store_check "$store" counts done=10 failed=0 pending=0 running=0
  store_check "$store" complete-series
done
compare_results one.h5 two.h5
compare_results one.h5 four.h5
if [[ -n $H5DIFF ]]; then
  "$H5DIFF" one.h5 four.h5 /results /results || fail "h5diff finds differences under /results"
fi
"$PYTHON" "$HERE/../../docs/read_store.py" four.h5 >read.log || fail "read_store.py"
shear_id=$(awk '$3 == "shear" {print $2; exit}' read.log)
"$PYTHON" "$HERE/../../docs/read_store.py" four.h5 "$shear_id" >run.log || fail "read_store.py RUN"
grep -q "status done" run.log && grep -q "80 records" run.log || { cat run.log; fail "read_store.py"; }
"$OROWAN" status four.h5 >status.log
grep -q "10 total: 10 done, 0 interrupted, 0 pending, 0 failed" status.log ||
  { cat status.log; fail "orowan status"; }
layer=$("$PYTHON" -c "import h5py; print(h5py.File('four.h5', 'r')['provenance'].attrs['mpi_io_layer'].decode())")
echo "MPI-IO layer recorded: $layer"
[[ $layer == OMPIO* || $layer == ROMIO* ]] || fail "MPI-IO layer not recorded: '$layer'"

# campaigns/tiny.yaml (two crystal sizes: the smaller runs' particle rows are NaN-padded), with
# 1 and 3 ranks.
tiny="$HERE/../../campaigns/tiny.yaml"
if [[ -f $tiny ]]; then
  run_ranks 1 "$tiny" --store tiny1.h5 >tiny1.log 2>&1 || { cat tiny1.log; fail "tiny, 1 rank"; }
  run_ranks 3 "$tiny" --store tiny3.h5 >tiny3.log 2>&1 || { cat tiny3.log; fail "tiny, 3 ranks"; }
  store_check tiny3.h5 counts pending=0 running=0 failed=0
  compare_results tiny1.h5 tiny3.h5
fi
echo "PASS"
