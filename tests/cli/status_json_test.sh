#!/bin/bash
# `orowan status` for scripts and large campaigns:
#   - `--json` prints valid JSON on stdout whose counts and runs are those of the store (a
#     campaign forced past its time-step bound: 3 runs done, 3 failed with their reasons: the relaxation
#     that blew up and its two shear runs);
#   - `--state failed` (JSON or table) lists exactly the failed runs; `--summary` lists none.
# Usage: status_json_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/../engine/campaign_test_lib.sh"

expect_exit 0 blowup.log run_ranks 2 "$CAMPAIGNS/engine_blowup.yaml" --store blowup.h5 \
  --allow-unstable-time-step

"$OROWAN" status blowup.h5 --json >all.json 2>all.err || { cat all.err; fail "status --json"; }
"$OROWAN" status blowup.h5 --json --state failed >failed.json 2>>all.err || fail "--state failed"
"$OROWAN" status blowup.h5 --json --summary >summary.json 2>>all.err || fail "--summary"
"$PYTHON" - all.json failed.json summary.json <<'PY' || fail "status --json content"
import json, sys
every, failed, summary = (json.load(open(name)) for name in sys.argv[1:4])
counts = every["counts"]
assert counts["total"] == 6 and counts["done"] == 3 and counts["failed"] == 3, counts
assert len(every["runs"]) == 6, len(every["runs"])
assert [run["row"] for run in every["runs"]] == list(range(6))
states = sorted(run["state"] for run in every["runs"])
assert states.count("failed") == 3, states
assert len(failed["runs"]) == 3 and all(run["state"] == "failed" for run in failed["runs"])
# The relaxation that blew up says why; its shear runs fail with it and say so.
reasons = [run["failure_reason"] for run in failed["runs"]]
assert sum("escaped the walls" in reason for reason in reasons) == 1, reasons
assert sum("its relaxation" in reason for reason in reasons) == 2, reasons
assert summary["runs"] == [] and summary["counts"] == counts
PY
"$OROWAN" status blowup.h5 --state failed >failed.txt 2>>all.err || fail "--state failed (table)"
listed=$(grep -cE "^ +[0-9]+  [0-9a-f]{16}" failed.txt)
[[ $listed == 3 ]] || { cat failed.txt; fail "--state failed listed $listed runs, expected 3"; }
echo "PASS"
