#!/bin/bash
# Diagnostics go to stderr, a command's output to stdout (app/logging.hpp):
#   - `orowan plan bad.yaml > /dev/null` still shows the error, on stderr, in compiler form
#     "bad.yaml:LINE:COL: error: grid.alpha[0]: 0.6: must be in (0, 0.5) ...", exit 2; the same
#     from `orowan run` under mpirun (once, from rank 0);
#   - `orowan plan good.yaml`: the plan on stdout, nothing of it on stderr;
#   - info logged by `orowan run` goes to stderr.
# Usage: diagnostics_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/../engine/campaign_test_lib.sh"

sed 's/^  alpha: \[0.05\]/  alpha: [0.6]/' "$CAMPAIGNS/engine_small.yaml" >bad.yaml
line=$(grep -n '^  alpha: \[0.6\]' bad.yaml | cut -d: -f1)
[[ -n $line ]] || fail "could not make bad.yaml"

set +e
"$OROWAN" plan bad.yaml >plan.out 2>plan.err
code=$?
set -e
[[ $code == 2 ]] || { cat plan.out plan.err; fail "plan bad.yaml exited $code, expected 2"; }
[[ ! -s plan.out ]] || { cat plan.out; fail "plan bad.yaml wrote to stdout"; }
grep -qE "^bad\.yaml:$line:[0-9]+: error: grid\.alpha\[0\]: 0\.6: must be in \(0, 0\.5\)" plan.err ||
  { cat plan.err; fail "the error is not in the form bad.yaml:$line:COL: error: grid.alpha[0]: 0.6: ..."; }
[[ $(wc -l <plan.err) == 1 ]] || { cat plan.err; fail "more than the one error line on stderr"; }

set +e
run_ranks 2 bad.yaml --store bad.h5 >run.out 2>run.err
code=$?
set -e
[[ $code == 2 ]] || { cat run.out run.err; fail "run bad.yaml exited $code, expected 2"; }
[[ $(grep -cE "^bad\.yaml:$line:[0-9]+: error: grid\.alpha\[0\]" run.err) == 1 ]] ||
  { cat run.out run.err; fail "run under mpirun: not one compiler-form error on stderr"; }
! grep -q "error:" run.out || { cat run.out; fail "run wrote its error to stdout"; }
[[ ! -e bad.h5 ]] || fail "a refused campaign created its store"

"$OROWAN" plan "$CAMPAIGNS/engine_small.yaml" >good.out 2>good.err || { cat good.err; fail "plan"; }
grep -q "^runs: " good.out || { cat good.out; fail "the plan is not on stdout"; }
! grep -q "^runs: " good.err || fail "the plan went to stderr"

"$OROWAN" run "$CAMPAIGNS/engine_small.yaml" --store small.h5 >serial.out 2>serial.err ||
  { cat serial.err; fail "run"; }
grep -q "complete" serial.err || { cat serial.err; fail "the log of run is not on stderr"; }
[[ ! -s serial.out ]] || { cat serial.out; fail "run logged to stdout"; }
"$OROWAN" status --summary small.h5 >status.out 2>status.err || fail "status"
grep -q "^runs .* 10 done" status.out || { cat status.out; fail "the status table is not on stdout"; }
echo "PASS"
