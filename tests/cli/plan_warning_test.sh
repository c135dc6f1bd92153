#!/bin/bash
# `orowan plan`'s warning about frictional runs beyond the spin stability bound, as a block a
# person reads: on stderr only, a header line that states the number of runs, one bullet per
# affected (alpha, e) group whose counts add up to it, no line longer than 90 columns with the
# log prefix; no warning for a campaign without such runs.
# Usage: plan_warning_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/../engine/campaign_test_lib.sh"

"$OROWAN" plan "$HERE/../../campaigns/paper.yaml" >paper.out 2>paper.err ||
  { cat paper.err; fail "plan paper.yaml"; }
cat paper.err
grep -q "dt_spin" paper.out && fail "the warning is on stdout"
"$PYTHON" - paper.err <<'PY' || fail "the warning block"
import re, sys
lines = open(sys.argv[1]).read().splitlines()
headers = [k for k, line in enumerate(lines) if "[warning]" in line and "dt_spin" in line]
assert len(headers) == 1, lines
header = lines[headers[0]]
runs = int(re.search(r"\] (\d+) frictional shear runs", header).group(1))
bullets = [line for line in lines if line.startswith("  - alpha ")]
# campaigns/paper.yaml: e = 0.2 at alpha 0.05, 0.07, 0.09 (alpha 0.03 is stable).
assert len(bullets) == 3, bullets
assert sum(int(re.search(r": (\d+) runs,", b).group(1)) for b in bullets) == runs, bullets
too_long = [line for line in lines if len(line) > 90]
assert not too_long, too_long
assert any("policy: stable" in line for line in lines), lines
PY
"$OROWAN" plan "$HERE/../../campaigns/tiny.yaml" >tiny.out 2>tiny.err || fail "plan tiny.yaml"
grep -q "dt_spin" tiny.err && { cat tiny.err; fail "a warning for tiny.yaml"; }
echo "PASS"
