#!/bin/bash
# `orowan simulate` is a campaign of one grid point run by the engine: it writes a one-run store
# that `status` and `reduce` read, byte-identical in /results to the same campaign written as a
# file and run by `orowan run` (the reference: one run driver for both), with the same
# validation as a campaign file (a record interval longer than the run, a repeated option:
# exit 2), no overwriting of a store of other parameters, the printed mu_b equal to the
# reducer's over the same window, and the phase times in /provenance with --profile.
# Usage: simulate_store_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/../engine/campaign_test_lib.sh"

parameters=(--N_x 16 --N_y 8 --alpha 0.05 --shear_rate 3 --friction 0.1 --restitution 0.4
            --relaxation_steps 4000 --shear_steps 12000 --record_interval 200
            --checkpoint_interval 3000)
expect_exit 0 simulate.log "$OROWAN" simulate "${parameters[@]}" --profile -o one.h5
grep -q "stress ratio mu_b = " simulate.log || { cat simulate.log; fail "no mu_b printed"; }

# status reads it: two runs, both done.
expect_exit 0 status.log "$OROWAN" status one.h5 --json
"$PYTHON" - status.log <<'PY' || fail "status --json of the simulate store"
import json, sys
status = json.load(open(sys.argv[1]))
assert status["counts"]["done"] == 2 and status["counts"]["total"] == 2, status["counts"]
PY

# reduce reads it; its mu_b over the same window (0.2) is the one simulate printed (5 digits).
expect_exit 0 reduce.log "$OROWAN" reduce one.h5 --window 0.2 --no-figures --csv one.csv
"$PYTHON" - simulate.log one.csv <<'PY' || fail "simulate's mu_b against the reducer's"
import csv, re, sys
printed = float(re.search(r"stress ratio mu_b = (\S+)", open(sys.argv[1]).read()).group(1))
rows = list(csv.DictReader(open(sys.argv[2])))
assert len(rows) == 1, rows
reduced = float(rows[0]["mu_b"])
assert abs(printed - reduced) <= 5e-5 * abs(reduced), (printed, reduced)
PY

# The same grid point as a campaign file through `orowan run`: /results byte for byte.
cat >one.yaml <<'YAML'
name: by_hand
store: by_hand.h5
material: {density: 1000, diameter: 1.0e-3, youngs_modulus: 1.0e6, poisson_ratio: 0.45}
time_step: 8.9e-6
protocol: {relaxation_steps: 4000, shear_steps: 12000, record_interval: 200,
           checkpoint_interval: 3000}
grid: {sizes: [[16, 8]], alpha: [0.05], shear_rate: [3], friction: [0.1], restitution: [0.4]}
YAML
expect_exit 0 run.log "$OROWAN" run one.yaml
# (What the engine writes: the reducer has since added /results/reduced to one.h5.)
for group in runs series relaxed final; do
  h5diff one.h5 by_hand.h5 /results/$group /results/$group >diff.log 2>&1 || { head -40 diff.log; fail "/results/$group of simulate and run differ"; }
done

# --profile: every run's phase times are in /provenance; without it they are NaN.
expect_exit 0 plain.log "$OROWAN" simulate "${parameters[@]}" -o plain.h5
"$PYTHON" - one.h5 plain.h5 <<'PY' || fail "phase times in /provenance"
import math, sys, h5py
with h5py.File(sys.argv[1], "r") as timed, h5py.File(sys.argv[2], "r") as plain:
    forces = timed["provenance/runs/seconds_forces"][:]
    wall = timed["provenance/runs/wall_seconds"][:]
    assert (forces > 0).all() and (forces <= wall).all(), (forces, wall)
    total = sum(timed[f"provenance/runs/{name}"][:] for name in timed["provenance/runs"]
                if name.startswith("seconds_"))
    assert (total <= wall).all(), (total, wall)
    assert all(math.isnan(v) for v in plain["provenance/runs/seconds_forces"][:])
PY

# Running the same command again reads the finished store: same mu_b, nothing computed.
expect_exit 0 again.log "$OROWAN" simulate "${parameters[@]}" -o plain.h5
[[ "$(grep "stress ratio" again.log)" == "$(grep "stress ratio" plain.log)" ]] || fail "a rerun printed another mu_b"
! grep -q "done in" again.log || { cat again.log; fail "a rerun computed again"; }

# A store of other parameters is left as it is, and the refusal names -o.
before=$(md5sum <plain.h5)
frictionless=("${parameters[@]}")
frictionless[9]=0  # --friction 0
expect_exit 2 other.log "$OROWAN" simulate "${frictionless[@]}" -o plain.h5
grep -q "^-o/--output: error: plain.h5 holds a simulation of other parameters (grid.friction" other.log || { cat other.log; fail "refusal of another store"; }
! grep -qi "delete" other.log || fail "the refusal suggests deleting"
[[ "$(md5sum <plain.h5)" == "$before" ]] || fail "the refused command changed the store"

# The campaign's validation: a record interval longer than the run, a step count of 0.
expect_exit 2 record.log "$OROWAN" simulate --shear_steps 100 --record_interval 200 -o r.h5
grep -q "^orowan simulate: error: protocol.record_interval: 200: must be in \[1, protocol.shear_steps = 100\]" record.log || { cat record.log; fail "record interval"; }
expect_exit 2 zero.log "$OROWAN" simulate --relaxation_steps 0 -o z.h5
grep -q "protocol.relaxation_steps" zero.log || { cat zero.log; fail "zero relaxation steps"; }
[[ ! -e r.h5 && ! -e z.h5 ]] || fail "a refused simulation created its store"
# A repeated option is refused, not silently resolved.
expect_exit 2 twice.log "$OROWAN" simulate --alpha 0.05 --alpha 0.06 -o t.h5
grep -q "alpha" twice.log || { cat twice.log; fail "repeated option"; }
# protocol.snapshot_interval is an option too: 12000 / 4000 = 3 snapshots, the last exported
# as extended XYZ with every particle of the run; a bad interval is the campaign's error.
expect_exit 0 snap.log "$OROWAN" simulate "${parameters[@]}" --snapshot_interval 4000 -o snap.h5
shear_id=$("$PYTHON" -c 'import h5py,sys; f=h5py.File(sys.argv[1],"r"); print(f["results/runs/id"][1].decode())' snap.h5)
expect_exit 0 export.log "$OROWAN" export snap.h5 --run "$shear_id" --snapshot 2 -o last.xyz
"$PYTHON" - snap.h5 last.xyz <<'PY' || fail "snapshots of a simulate store"
import sys, h5py
with h5py.File(sys.argv[1], "r") as store:
    assert list(store["results/snapshots/step"][0]) == [4000, 8000, 12000]
    particles = int(store["results/runs/particle_count"][1])
assert int(open(sys.argv[2]).readline()) == particles
PY
expect_exit 2 badsnap.log "$OROWAN" simulate --record_interval 200 --snapshot_interval 300 -o b.h5
grep -q "protocol.snapshot_interval" badsnap.log || { cat badsnap.log; fail "snapshot interval"; }
echo "PASS"
