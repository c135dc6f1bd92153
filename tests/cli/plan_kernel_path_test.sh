#!/bin/bash
# `orowan plan --kernel-path P` estimates with the cost model's speeds of path P, whatever this
# machine runs: its output is the output of a process that runs P (OROWAN_KERNEL_PATH=P), on
# every line, the fixed-step comparison of the stable policy included; a name of no built path
# is refused with exit 2 and a line that names it and the built paths.
# Usage: plan_kernel_path_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/../engine/campaign_test_lib.sh"
campaign="$HERE/../../campaigns/paper-fast.yaml"

# The baseline path runs on every machine that runs the tests.
OROWAN_KERNEL_PATH=v3 "$OROWAN" plan "$campaign" >by_environment.out 2>/dev/null ||
  fail "plan with OROWAN_KERNEL_PATH=v3"
for other in auto v4; do
  # The planned path is v3 even when this process runs another (v4 only where the CPU has it).
  [[ $other == v4 ]] && ! "$OROWAN" --version 2>/dev/null | grep -q "CPU has AVX-512: yes" && continue
  OROWAN_KERNEL_PATH=$other "$OROWAN" plan "$campaign" --kernel-path v3 >by_option.out \
    2>/dev/null || fail "plan --kernel-path v3 on $other"
  diff by_environment.out by_option.out || fail "--kernel-path v3 on $other differs from a v3 process"
done
grep -q "kernel path x86-64-v3" by_option.out || fail "the estimate does not name its path"

status=0
"$OROWAN" plan "$campaign" --kernel-path v5 >bad.out 2>bad.err || status=$?
[[ $status -eq 2 ]] || fail "--kernel-path v5: exit $status (2 expected)"
grep -q "'v5' is not a kernel path of this build (built: x86-64-v3" bad.err ||
  { cat bad.err; fail "the refusal does not name the path and the built ones"; }
echo "PASS"
