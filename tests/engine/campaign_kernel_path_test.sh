#!/bin/bash
# The determinism rule of kernel paths (engine/store/kernel_path_provenance.hpp): a store records
# the path its runs ran on and is continued on that path only.
#   - a store written on x86-64-v4 records it in /provenance kernel_path;
#   - resuming it forced to x86-64-v3 is refused (exit 2) naming the store, the recorded and the
#     requested path, and leaves the store untouched;
#   - extending it with the path left to auto continues on x86-64-v4;
#   - a store written on x86-64-v3 and extended with auto on this AVX-512 CPU is pinned to
#     x86-64-v3: its /results equal bit for bit those of the extended campaign run from scratch
#     on x86-64-v3, and it still records x86-64-v3;
#   - a job whose worker rank is forced to another path than rank 0 is refused before any store
#     is made, naming the rank.
# Needs the AVX-512 path and a CPU with AVX-512 (else skipped, exit 77).
# Usage: campaign_kernel_path_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/campaign_test_lib.sh"
unset OROWAN_KERNEL_PATH
paths="$CAMPAIGNS/engine_paths.yaml"
extended="$CAMPAIGNS/engine_paths_extended.yaml"
if ! "$OROWAN" --version | grep -q "built: .*x86-64-v4; CPU has AVX-512: yes"; then
  echo "SKIP: needs the x86-64-v4 path and a CPU with AVX-512"
  exit 77
fi
recorded_path() {
  "$PYTHON" -c "
import h5py, sys
with h5py.File(sys.argv[1], 'r') as f:
    path = f['/provenance'].attrs['kernel_path']
    print(path.decode() if isinstance(path, bytes) else path)
" "$1"
}

# Written on x86-64-v4, resumed forced to x86-64-v3: refused, store untouched.
OROWAN_KERNEL_PATH=v4 run_ranks 2 "$paths" --store v4.h5 >v4.log 2>&1 || { cat v4.log; fail "v4 run"; }
[[ $(recorded_path v4.h5) == x86-64-v4 ]] || fail "v4.h5 records $(recorded_path v4.h5)"
before=$(md5sum <v4.h5)
OROWAN_KERNEL_PATH=v3 expect_exit 2 refused.log run_ranks 1 "$paths" --store v4.h5
grep -q "the campaign in v4.h5 runs on the kernel path x86-64-v4, and this process is asked to run x86-64-v3" \
  refused.log || { cat refused.log; fail "no kernel-path refusal"; }
[[ $(md5sum <v4.h5) == "$before" ]] || fail "the refused resume changed v4.h5"

# Extended with auto: continues on x86-64-v4.
expect_exit 0 v4_extend.log run_ranks 2 "$extended" --store v4.h5
grep -q "extending the campaign" v4_extend.log || { cat v4_extend.log; fail "not extended"; }
grep -q "kernel path x86-64-v4 (OROWAN_KERNEL_PATH=auto" v4_extend.log || fail "not on x86-64-v4"
[[ $(recorded_path v4.h5) == x86-64-v4 ]] || fail "the extended v4.h5 records $(recorded_path v4.h5)"

# Written on x86-64-v3, extended with auto on this AVX-512 CPU: pinned to x86-64-v3.
OROWAN_KERNEL_PATH=v3 run_ranks 2 "$paths" --store v3.h5 >v3.log 2>&1 || { cat v3.log; fail "v3 run"; }
expect_exit 0 v3_extend.log run_ranks 2 "$extended" --store v3.h5
grep -q "continuing v3.h5 on its recorded kernel path x86-64-v3" v3_extend.log ||
  { cat v3_extend.log; fail "the extension was not pinned to x86-64-v3"; }
[[ $(recorded_path v3.h5) == x86-64-v3 ]] || fail "the extended v3.h5 records $(recorded_path v3.h5)"
OROWAN_KERNEL_PATH=v3 run_ranks 2 "$extended" --store v3_scratch.h5 >scratch.log 2>&1 ||
  { cat scratch.log; fail "v3 scratch run"; }
compare_results v3_scratch.h5 v3.h5

# A worker forced to another path than rank 0: refused before the store is made.
# shellcheck disable=SC2086
expect_exit 2 mixed.log "$MPIEXEC" $MPIEXEC_FLAGS -np 1 -x OROWAN_KERNEL_PATH=v4 "$OROWAN" run \
  "$paths" --store mixed.h5 : -np 1 -x OROWAN_KERNEL_PATH=v3 "$OROWAN" run "$paths" --store mixed.h5
grep -q "rank 1 (.*): the campaign in mixed.h5 runs on the kernel path x86-64-v4, and this process is asked to run x86-64-v3" \
  mixed.log || { cat mixed.log; fail "no refusal naming the worker"; }
[[ ! -e mixed.h5 ]] || fail "a refused job made its store"
echo "PASS"
