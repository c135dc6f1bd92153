#!/bin/bash
# `orowan status` for a campaign too large to list run by run (52 runs of ~200 particles):
#   - by default a table of counts per scene (N_x, N_y, alpha, e) and no run list; the table's
#     counts sum to the run count and equal h5py's count of the status column, per group too;
#   - `--runs` lists every run; a `--where` selection of at most 40 runs lists them unasked;
#   - `--where` selects exactly the runs h5py selects (AND across filters, OR across values);
#     a bad filter or `--by` axis exits 2 naming the option and what it expects;
#   - the timing: on a partly done store (made from the finished one with h5py) the ETA is
#     finite, positive and from the measured throughput; on the finished store there is none;
#     before any run has ended it is the cost model's over the runs in flight, or unknown.
# Usage: status_groups_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/../engine/campaign_test_lib.sh"

cat >grid.yaml <<'YAML'
name: grid
store: grid.h5
material: {density: 1000, diameter: 1.0e-3, youngs_modulus: 1.0e6, poisson_ratio: 0.45}
time_step: 8.9e-6
protocol: {relaxation_steps: 600, shear_steps: 800, record_interval: 200, checkpoint_interval: 400}
grid:
  sizes: [[20, 8]]
  alpha: [0.05]
  shear_rate: [1, 2, 5, 10]
  friction: [0, 1.0e-4, 0.1]
  restitution: [0.4, 0.6, 0.8, 0.9]
YAML
expect_exit 0 run.log run_ranks 1 grid.yaml

# A partly done copy: the shear runs at mu_p = 0.1 pending again, one of them interrupted.
cp grid.h5 part.h5
"$PYTHON" - part.h5 <<'PY' || fail "making the partly done store"
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r+", locking=False) as f:
    runs, prov = f["results/runs"], f["provenance/runs"]
    rows = np.flatnonzero((runs["kind"][:] == 1) & (runs["friction"][:] == 0.1))
    assert len(rows) == 16, rows
    for r in rows:
        runs["status"][r] = 0
        runs["steps_done"][r] = 0
        runs["stop_reason"][r] = b""
        prov["finished_utc"][r] = b""
        prov["wall_seconds"][r] = 0.0
    runs["status"][rows[0]] = 1
    runs["steps_done"][rows[0]] = 400
PY

# Default text: the group table, no run list (52 > 40 runs).
"$OROWAN" status grid.h5 >default.txt 2>err.txt || { cat err.txt; fail "status"; }
cat default.txt
grep -q "^runs by size,alpha,restitution (4 groups):" default.txt || fail "no group table"
[[ $(grep -cE "^ +[0-9]+  [0-9a-f]{16}" default.txt) == 0 ]] || fail "runs listed by default"
"$OROWAN" status grid.h5 --runs >runs.txt 2>>err.txt || fail "status --runs"
[[ $(grep -cE "^ +[0-9]+  [0-9a-f]{16}" runs.txt) == 52 ]] || fail "--runs did not list 52 runs"
"$OROWAN" status grid.h5 --where restitution=0.4 >few.txt 2>>err.txt || fail "--where (text)"
[[ $(grep -cE "^ +[0-9]+  [0-9a-f]{16}" few.txt) == 13 ]] || { cat few.txt; fail "13 runs unlisted"; }
grep -q "^runs      13 of 52 selected by restitution=0.4: 13 done" few.txt || fail "selection line"
grep -q "^eta       none: every run has ended" default.txt || fail "finished store shows an ETA"

# The table's counts against h5py, in text (the total row) and JSON (every group).
"$OROWAN" status part.h5 >part.txt 2>>err.txt || fail "status (partly done)"
cat part.txt
# No job runs on it: no ETA (the time to the next job is nobody's guess), the core-hours left.
grep -qE "^eta       none: no campaign runs; the 16 runs left need [0-9.e+-]+ core-hours at the speed the ended runs measured" \
  part.txt || fail "no core-hours left at the measured speed"
for store in grid part; do
  "$OROWAN" status $store.h5 --json >$store.json 2>>err.txt || fail "status --json $store"
done
"$PYTHON" - grid.h5 grid.json part.h5 part.json <<'PY' || fail "group counts or timing"
import json, math, sys, h5py, numpy as np
for store, report in ((sys.argv[1], sys.argv[2]), (sys.argv[3], sys.argv[4])):
    status = json.load(open(report))
    with h5py.File(store, "r", locking=False) as f:
        runs = f["results/runs"]
        state = runs["status"][:]
        scene = list(zip(runs["N_x"][:], runs["N_y"][:], runs["alpha"][:], runs["restitution"][:]))
    groups = status["groups"]
    assert sum(g["runs"] for g in groups) == len(state) == status["counts"]["total"] == 52
    for name, code in (("pending", 0), ("interrupted", 1), ("failed", 3)):
        assert sum(g[name] for g in groups) == np.count_nonzero(state == code), (name, groups)
    assert sum(g["done"] + g["converged"] for g in groups) == np.count_nonzero(state == 2)
    for g in groups:
        key = (g["N_x"], g["N_y"], g["alpha"], g["restitution"])
        assert g["runs"] == sum(s == key for s in scene), (key, g)
    timing = status["timing"]
    finished = np.count_nonzero(state >= 2)
    assert timing["ended_runs"] == finished, (timing, finished)
    assert timing["runs_per_hour"] > 0 and timing["particle_steps_per_second"] > 0, timing
    if finished == len(state):
        assert timing["eta_seconds"] is None and timing["eta_basis"] == "every run has ended"
    else:
        assert timing["eta_seconds"] is None and timing["eta_basis"] == "unknown", timing
        assert timing["job_start_utc"] is None, timing
        assert timing["remaining_runs"] == len(state) - finished, timing
print("group counts and timing agree with h5py")
PY

# Before any run has ended there is no measured throughput: the ETA is the cost model's, over
# the runs in flight while a campaign runs (a lock naming this live shell stands for one),
# else unknown with the core-hours left.
cp grid.h5 fresh.h5
"$PYTHON" - fresh.h5 <<'PY' || fail "making the store where nothing has ended"
import sys, h5py
with h5py.File(sys.argv[1], "r+", locking=False) as f:
    runs, prov = f["results/runs"], f["provenance/runs"]
    n = len(runs["status"])
    runs["status"][:] = [1, 1] + [0] * (n - 2)
    runs["steps_done"][:] = [200, 200] + [0] * (n - 2)
    runs["stop_reason"][:] = [b""] * n
    prov["finished_utc"][:] = [b""] * n
PY
"$OROWAN" status fresh.h5 >fresh.txt 2>>err.txt || fail "status (nothing ended)"
grep -q "^eta       unknown: no run has ended and no campaign runs; the cost model puts the 52 runs" \
  fresh.txt || { cat fresh.txt; fail "no unknown ETA"; }
"$OROWAN" status fresh.h5 --json >fresh.json 2>>err.txt || fail "status --json (nothing ended)"
printf 'host %s\npid %s\n' "$(hostname)" "$$" >fresh.h5.lock
"$OROWAN" status fresh.h5 >live.txt 2>>err.txt || fail "status (running)"
grep -qE "^eta       .* by the cost model \(.* left in 52 runs over the runs in flight" live.txt ||
  { cat live.txt; fail "no cost-model ETA"; }
"$OROWAN" status fresh.h5 --json >live.json 2>>err.txt || fail "status --json (running)"
rm fresh.h5.lock
"$PYTHON" - fresh.json live.json <<'PY' || fail "ETA before any run has ended"
import json, math, sys
idle, live = (json.load(open(name)) for name in sys.argv[1:3])
for status in idle, live:
    timing = status["timing"]
    assert timing["ended_runs"] == 0 and timing["first_start_utc"] is None, timing
    assert timing["runs_per_hour"] is None and timing["remaining_core_seconds"] > 0, timing
assert idle["timing"]["eta_seconds"] is None and idle["timing"]["eta_basis"] == "unknown"
assert live["campaign_running"] and live["counts"]["running"] == 2, live["counts"]
eta = live["timing"]["eta_seconds"]
assert live["timing"]["eta_basis"] == "cost model" and math.isfinite(eta) and eta > 0, live["timing"]
assert math.isclose(eta, live["timing"]["remaining_core_seconds"] / 2), live["timing"]
PY

# Filters: exactly the rows h5py selects.
check_filter() {
  local expected=$1
  shift
  "$OROWAN" status grid.h5 --json "$@" >filter.json 2>>err.txt || fail "status $*"
  "$PYTHON" - grid.h5 filter.json "$expected" <<'PY' || fail "status $* selects other runs"
import json, sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r", locking=False) as f:
    r = {name: f["results/runs"][name][:] for name in ("kind", "N_x", "alpha", "friction", "restitution", "shear_rate")}
expected = np.flatnonzero(eval(sys.argv[3]))
status = json.load(open(sys.argv[2]))
rows = [run["row"] for run in status["runs"]]
assert rows == list(expected), (rows, list(expected))
assert sum(g["runs"] for g in status["groups"]) == status["counts"]["total"] == len(expected)
PY
}
check_filter "(r['alpha'] == 0.05) & (r['kind'] == 1) & (r['friction'] == 0.1)" \
  --where alpha=0.05 --where friction=0.1
check_filter "(r['kind'] == 1) & np.isin(r['friction'], [0, 1e-4])" --where friction=0,0.0001
check_filter "r['kind'] == 0" --where kind=relaxation
check_filter "(r['N_x'] == 20) & (r['restitution'] == 0.6) & (r['kind'] == 1) & (r['shear_rate'] == 5)" \
  --where N_x=20 --where restitution=0.6 --where shear_rate=5
# The short names of the papers are aliases of the campaign file's keys.
check_filter "(r['kind'] == 1) & (r['friction'] == 0.1) & (r['shear_rate'] == 5) & (r['restitution'] == 0.6)" \
  --where mu_p=0.1 --where rate=5 --where e=0.6
check_filter "np.zeros(len(r['kind']), bool)" --where alpha=0.07
grep -q "alpha=0.07 selects no run; the store's alpha: 0.05" err.txt || fail "no empty-filter warning"

# Bad filters and axes: exit 2 naming the option and what is expected.
bad() {
  local expected=$1
  shift
  expect_exit 2 bad.log "$OROWAN" status grid.h5 "$@"
  grep -q -- "$expected" bad.log || { cat bad.log; fail "status $*: message lacks '$expected'"; }
}
bad "--where: alpha: expected KEY=VALUE" --where alpha
bad "unknown key 'colour': expected one of N_x, N_y, alpha" --where colour=red
bad "'abc' is not a number" --where alpha=abc
bad "kind 'bulk': expected relaxation or shear" --where kind=bulk
bad "expected a whole number of columns" --where N_x=20.5
bad "--by: size,colour: unknown axis 'colour'" --by size,colour
"$OROWAN" status grid.h5 --by friction --summary >summary.txt 2>>err.txt || fail "--summary"
! grep -q "^runs by" summary.txt || fail "--summary printed the group table"
"$OROWAN" status grid.h5 --by friction >friction.txt 2>>err.txt || fail "--by friction"
grep -q "^runs by friction (4 groups):" friction.txt || { cat friction.txt; fail "--by friction"; }
# Tables head their columns with the campaign file's keys, whatever name --by was given.
"$OROWAN" status grid.h5 --by rate,mu_p --runs >alias.txt 2>>err.txt || fail "--by rate,mu_p"
grep -q "^runs by shear_rate,friction (" alias.txt || { cat alias.txt; fail "--by aliases"; }
grep -qE "^shear_rate +friction +runs" alias.txt || { cat alias.txt; fail "group table titles"; }
grep -qE "^ +row +id +kind +N_x +N_y +alpha +restitution +shear_rate +friction +status" alias.txt ||
  { cat alias.txt; fail "run list titles"; }
echo "PASS"
