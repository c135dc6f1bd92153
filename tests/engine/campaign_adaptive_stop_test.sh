#!/bin/bash
# Adaptive stopping (protocol.adaptive_stop) in whole campaigns:
#   - runs stop early, at a check step past min_strain, below the target error, and the run
#     table says so (stop_reason "converged", steps_done, series_length, stop_strain, stop_mu_b,
#     stop_relative_error);
#   - kill -9 of the job while runs are in flight, then resume with another rank count: the
#     /results equal those of an uninterrupted 3-rank campaign bit for bit (same stopping steps);
#   - the stopping estimate is the reducer's: `orowan reduce --window 0.5` of the store gives
#     the stored stop_mu_b; the reducer reads the shorter series;
#   - stopping changes nothing computed before the stop: each early series is the first part
#     of its fixed-length twin's (the same campaign without adaptive_stop) bit for bit;
#   - another target on the same store is refused (exit 2) naming protocol.adaptive_stop.
# Usage: campaign_adaptive_stop_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/campaign_test_lib.sh"
campaign="$CAMPAIGNS/engine_adaptive.yaml"

run_ranks 3 "$campaign" --store reference.h5 >reference.log 2>&1 || { cat reference.log; fail "reference"; }

touch started.marker
start_ranks 2 "$campaign" --store crashed.h5 >crashed.log 2>&1
wait_for 120 some_done_and_checkpointed crashed.h5 1 started.marker
kill_tree "$JOB_PID"
[[ $(count_runs crashed.h5 running) -ge 1 ]] || fail "the kill did not hit a run in flight"
run_ranks 1 "$campaign" --store crashed.h5 >resume.log 2>&1 || { cat resume.log; fail "resume"; }
grep -q "resuming the campaign" resume.log || fail "not resumed"
store_check crashed.h5 counts done=5 failed=0 pending=0 running=0
compare_results reference.h5 crashed.h5

# The fixed-length twin: the same campaign without its adaptive_stop block.
sed -e '/^  adaptive_stop:/,/^    window_fraction:/d' -e 's/^name: .*/name: engine_fixed/' \
  "$campaign" >fixed.yaml
grep -q "adaptive_stop:" fixed.yaml && fail "fixed.yaml still stops adaptively"
run_ranks 3 fixed.yaml --store fixed.h5 >fixed.log 2>&1 || { cat fixed.log; fail "fixed"; }
store_check fixed.h5 complete-series

cp crashed.h5 reduced.h5  # the reducer writes /results/reduced into the store it reads
"$OROWAN" reduce reduced.h5 --window 0.5 --no-figures --csv reduced.csv >reduce.log 2>&1 ||
  { cat reduce.log; fail "orowan reduce of an adaptive store"; }

"$PYTHON" - crashed.h5 fixed.h5 reduced.csv <<'PY' || fail "adaptive store checks"
import csv, os, sys
os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
import h5py, numpy as np
adaptive_path, fixed_path, reduced_path = sys.argv[1:]
target, min_strain, check_interval = 0.05, 1.5, 10000   # engine_adaptive.yaml
problems = []
with h5py.File(adaptive_path, "r") as a, h5py.File(fixed_path, "r") as f:
    ra = {k: v[()] for k, v in a["results/runs"].items()}
    rf = {k: v[()] for k, v in f["results/runs"].items()}
    reduced = {row["id"]: row for row in csv.DictReader(open(reduced_path))}
    relaxations = int(np.sum(ra["kind"] == 0))
    restarts = a["provenance/runs/restarts"][()]
    for row in np.flatnonzero(ra["kind"] == 1):
        rid = ra["id"][row].decode()
        steps, length = int(ra["steps_done"][row]), int(ra["series_length"][row])
        reason = ra["stop_reason"][row].decode()
        print(f"run {rid}: {reason} at step {steps} of {ra['steps'][row]}, strain "
              f"{ra['stop_strain'][row]:.4g}, mu_b {ra['stop_mu_b'][row]:.6g} "
              f"(relative error {ra['stop_relative_error'][row]:.3g}), restarts {restarts[row]}")
        if reason != "converged" or steps >= ra["steps"][row]:
            problems.append(f"{rid}: did not stop early ({reason}, {steps} steps)")
        if steps % check_interval or length != steps // ra["record_interval"][row]:
            problems.append(f"{rid}: stopped at step {steps} with {length} records")
        if not (ra["stop_strain"][row] >= min_strain and ra["stop_relative_error"][row] <= target):
            problems.append(f"{rid}: stopped before min_strain or above the target")
        # strain of the last record = shear_rate * steps * dt (closed form)
        closed = ra["shear_rate"][row] * steps * ra["time_step"][row]
        if not np.isclose(ra["stop_strain"][row], closed, rtol=1e-12, atol=0):
            problems.append(f"{rid}: stop_strain {ra['stop_strain'][row]} != {closed}")
        mu = float(reduced[rid]["mu_b"])
        if not np.isclose(mu, ra["stop_mu_b"][row], rtol=1e-12, atol=0):
            problems.append(f"{rid}: the reducer's mu_b {mu} != stop_mu_b {ra['stop_mu_b'][row]}")
        if int(reduced[rid]["records"]) != length:
            problems.append(f"{rid}: the reducer read {reduced[rid]['records']} of {length} records")
        twin = [r for r in np.flatnonzero(rf["kind"] == 1)
                if all(rf[k][r] == ra[k][row] for k in ("N_x", "N_y", "alpha", "shear_rate",
                                                         "friction", "restitution"))]
        assert len(twin) == 1
        twin = twin[0]
        if rf["stop_reason"][twin] != b"completed" or not np.isnan(rf["stop_mu_b"][twin]):
            problems.append(f"{rid}: its fixed-length twin reports {rf['stop_reason'][twin]}")
        for name in ("step", "sigma_xy", "sigma_yy", "coordination", "kinetic_energy"):
            early = a["results/series"][name][row - relaxations, :length]
            full = f["results/series"][name][twin - relaxations, :length]
            if early.tobytes() != full.tobytes():
                problems.append(f"{rid}: {name} differs from its fixed-length twin's")
        if not np.isnan(a["results/series/step"][row - relaxations, length:]).all():
            problems.append(f"{rid}: records beyond the stop")
    if restarts[ra["kind"] == 1].sum() < 1:
        problems.append("no shear run was resumed from a checkpoint")
for problem in problems:
    print("PROBLEM:", problem)
sys.exit(1 if problems else 0)
PY

# `orowan status` tells converged runs from the others (4 shear runs, all stopped early).
"$OROWAN" status crashed.h5 >status.log || { cat status.log; fail "orowan status"; }
# (Counted in the run list: the group table above it has a `converged` column.)
[[ $(grep -cE "^ +[0-9]+  [0-9a-f]{16} .* converged " status.log) == 4 ]] ||
  { cat status.log; fail "status: converged runs"; }

# Another target on the same store: a foreign campaign.
sed 's/target_relative_error: 0.05/target_relative_error: 0.02/' "$campaign" >tighter.yaml
expect_exit 2 tighter.log run_ranks 1 tighter.yaml --store crashed.h5
grep -q "protocol.adaptive_stop" tighter.log || { cat tighter.log; fail "no adaptive_stop message"; }
compare_results reference.h5 crashed.h5  # untouched
echo "PASS"
