#!/bin/bash
# The validity verdict and the stable time-step policy through whole campaigns:
#  - at the fixed dt = 8.9e-6 s, (50,20), alpha 0.09, mu_p 0.3, rate 1: the e 0.2 run (dt =
#    1.18 dt_spin, kernel/stability.hpp) is reduced with numerically_valid 0 and a reason, the
#    e 0.6 run (dt below its bound) with 1;
#  - the same grid with `policy: stable`: both valid, the e 0.2 run's time_step <= 0.9 dt_spin,
#    its records at the same strains as the fixed run's (to 1e-12 relative), the e 0.6 run
#    identical to the fixed campaign's (same dt, same id);
#  - the stable campaign with 1 and 3 ranks, and interrupted by SIGTERM then resumed: the
#    same /results bit for bit.
# Usage: campaign_time_step_verdict_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS" [H5DIFF]
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3 H5DIFF=${4:-}
source "$(dirname "$0")/campaign_test_lib.sh"

run_ranks 2 "$CAMPAIGNS/engine_verdict_fixed.yaml" --allow-unstable-time-step >fixed.log 2>&1 ||
  { cat fixed.log; fail "fixed campaign"; }
run_ranks 1 "$CAMPAIGNS/engine_verdict_stable.yaml" --store stable_one.h5 >one.log 2>&1 ||
  { cat one.log; fail "stable campaign, 1 rank"; }
start_ranks 3 "$CAMPAIGNS/engine_verdict_stable.yaml" --store stable_three.h5 >three.log 2>&1
# Interrupt once a run has written a checkpoint (or let it finish if it is faster).
wait_for 60 bash -c "ls stable_three.h5.checkpoints/*.h5 >/dev/null 2>&1" || true
kill -TERM "$JOB_PID" 2>/dev/null || true
wait_job "$JOB_PID" || true  # 0 if it finished first, 3 if interrupted
run_ranks 3 "$CAMPAIGNS/engine_verdict_stable.yaml" --store stable_three.h5 >resume.log 2>&1 ||
  { cat three.log resume.log; fail "stable campaign, 3 ranks, resumed"; }
compare_results stable_one.h5 stable_three.h5

for store in engine_verdict_fixed stable_one; do
  "$OROWAN" reduce "$store.h5" --window 0.5 --no-figures >"$store.report" 2>&1 ||
    { cat "$store.report"; fail "reduce $store"; }
done
"$PYTHON" - <<'PY' || fail "verdicts, time steps or strains"
import csv, h5py, math, numpy
def table(name):
    return {float(r["restitution"]): r for r in csv.DictReader(open(name + ".reduced.csv"))}
fixed, stable = table("engine_verdict_fixed"), table("stable_one")
assert fixed[0.2]["numerically_valid"] == "0" and fixed[0.2]["validity_reason"], fixed[0.2]
assert "spin bound" in fixed[0.2]["validity_reason"], fixed[0.2]["validity_reason"]
assert fixed[0.6]["numerically_valid"] == "1", fixed[0.6]["validity_reason"]
for e in (0.2, 0.6):
    assert stable[e]["numerically_valid"] == "1", (e, stable[e]["validity_reason"])
assert float(stable[0.2]["time_step_over_spin_bound"]) <= 0.9 + 1e-12, stable[0.2]
assert float(stable[0.2]["time_step"]) < 8.9e-6 and float(stable[0.6]["time_step"]) == 8.9e-6
assert stable[0.6]["id"] == fixed[0.6]["id"] and stable[0.2]["id"] != fixed[0.2]["id"]
def strains(name, e):
    with h5py.File(name + ".h5", "r") as f:
        runs = f["results/runs"]
        relaxations = int(numpy.sum(runs["kind"][()] == 0))
        row = [i for i in range(len(runs["kind"])) if runs["kind"][i] == 1 and runs["restitution"][i] == e][0]
        n = int(runs["series_length"][row])
        return f["results/series/strain"][row - relaxations, :n]
a, b = strains("engine_verdict_fixed", 0.2), strains("stable_one", 0.2)
assert len(a) == len(b) == 300, (len(a), len(b))
assert numpy.max(numpy.abs(a - b) / a) < 1e-12, numpy.max(numpy.abs(a - b) / a)
print("e 0.2 fixed:", fixed[0.2]["validity_reason"])
print("e 0.2 stable: dt", stable[0.2]["time_step"], "mu_b", stable[0.2]["mu_b"], "fixed mu_b", fixed[0.2]["mu_b"])
PY
"$OROWAN" status engine_verdict_fixed.h5 >status.log
grep -q "verdict   2 reduced shear runs: 1 numerically valid, 1 flagged" status.log ||
  { cat status.log; fail "orowan status shows no verdict"; }
echo "PASS"
