#!/bin/bash
# Output paths are checked before any work (app/output_location.hpp): a store, or the time
# series of `simulate -o`, in a directory that does not exist is bad input (exit 2) named in
# one line with its YAML key (`store`) or option (`--store`, `-o`), with no "internal error",
# no MPI_ABORT and no HDF5 error stack; `plan` reports the same store problem.
# Usage: output_paths_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/../engine/campaign_test_lib.sh"

sed 's|^store: .*|store: /nonexistent/dir/tiny.h5|' "$CAMPAIGNS/engine_small.yaml" >nowhere.yaml

clean_refusal() {  # log, expected pattern
  grep -qE -e "$2" "$1" || { cat "$1"; fail "no line matching '$2'"; }
  ! grep -qE "internal error|MPI_ABORT|MPI_Abort|HDF5-DIAG|ORTE" "$1" || { cat "$1"; fail "more than a clean refusal"; }
}

expect_exit 2 plan.log "$OROWAN" plan nowhere.yaml
clean_refusal plan.log "nowhere\.yaml: error: store: /nonexistent/dir/tiny\.h5: .*'/nonexistent/dir' does not exist"

started=$SECONDS
expect_exit 2 run.log run_ranks 2 nowhere.yaml
clean_refusal run.log "nowhere\.yaml: error: store: /nonexistent/dir/tiny\.h5: .*does not exist"
expect_exit 2 run_option.log run_ranks 2 "$CAMPAIGNS/engine_small.yaml" --store /nonexistent/s.h5
clean_refusal run_option.log "--store: error: /nonexistent/s\.h5: .*'/nonexistent' does not exist"
expect_exit 2 run_serial.log run_ranks 1 nowhere.yaml
clean_refusal run_serial.log "store: /nonexistent/dir/tiny\.h5"
# A file where the checkpoint directory goes.
touch blocked.h5.checkpoints
expect_exit 2 run_blocked.log run_ranks 2 "$CAMPAIGNS/engine_small.yaml" --store blocked.h5
clean_refusal run_blocked.log "blocked\.h5\.checkpoints.*not a directory"
[[ ! -e blocked.h5 ]] || fail "a refused campaign created its store"

# simulate: refused before the (here deliberately long) simulation starts.
started=$SECONDS
expect_exit 2 simulate.log "$OROWAN" simulate --shear-steps 2000000 -o /nonexistent/s.h5
clean_refusal simulate.log "-o/--output: error: /nonexistent/s\.h5: .*'/nonexistent' does not exist"
((SECONDS - started < 20)) || fail "simulate ran before refusing its output path"
! grep -q "campaign .simulate.: 2 runs" simulate.log || fail "simulate started the simulation"
echo "PASS"
