#!/bin/bash
# `orowan status` and `orowan reduce` on files that are no orowan store (a campaign YAML, a CSV
# table, an HDF5 file without the format attribute): exit 2 naming the file "not an orowan
# store" with the reason, and never the advice to delete it; no lock file is made beside it.
# A damaged store (an HDF5 signature HDF5 cannot read, checkpoints beside it) keeps the advice.
# Usage: not_a_store_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/../engine/campaign_test_lib.sh"

cp "$CAMPAIGNS/engine_small.yaml" mine.yaml
printf 'row,id,mu_b\n0,a,0.3\n' >table.csv
"$PYTHON" -c 'import h5py; h5py.File("plain.h5", "w").create_dataset("x", data=[1.0])'

refuses() {  # log, reason pattern, command...
  local log=$1 reason=$2
  shift 2
  expect_exit 2 "$log" "$OROWAN" "$@"
  grep -q "not an orowan store ($reason" "$log" || { cat "$log"; fail "'$*': no 'not an orowan store ($reason'"; }
  ! grep -qi "delete" "$log" || { cat "$log"; fail "'$*' advises deleting a file that is no store"; }
}
refuses status_yaml.log "not HDF5" status mine.yaml
refuses status_csv.log "not HDF5" status --summary table.csv
refuses status_plain.log "HDF5, but no format attribute" status plain.h5
refuses reduce_yaml.log "not HDF5" reduce mine.yaml --no-figures
refuses reduce_csv.log "not HDF5" reduce table.csv --no-figures
refuses reduce_plain.log "HDF5, but no format attribute" reduce plain.h5 --no-figures
[[ ! -e mine.yaml.lock && ! -e table.csv.lock ]] || fail "a lock file was made beside a non-store"
cmp -s mine.yaml "$CAMPAIGNS/engine_small.yaml" || fail "the YAML file was changed"

# `run` pointed at a non-store refuses it the same way and leaves it alone.
expect_exit 2 run_yaml.log run_ranks 1 "$CAMPAIGNS/engine_small.yaml" --store table.csv
grep -q "table.csv: not an orowan store (not HDF5)" run_yaml.log || { cat run_yaml.log; fail "run on a CSV"; }
! grep -qi "delete" run_yaml.log || fail "run advises deleting a CSV file"
[[ $(head -1 table.csv) == "row,id,mu_b" ]] || fail "run changed the CSV file"

# A damaged store: its HDF5 signature survives, the rest does not; its checkpoints lie beside it.
run_ranks 1 "$CAMPAIGNS/engine_small.yaml" --store damaged.h5 >damaged_run.log 2>&1 ||
  { cat damaged_run.log; fail "campaign for the damaged store"; }
mkdir -p damaged.h5.checkpoints  # a complete campaign removes them; an unfinished one keeps them
"$PYTHON" -c '
import os
size = os.path.getsize("damaged.h5")
with open("damaged.h5", "r+b") as f:
    f.seek(8); f.write(b"\0" * (size - 8))'
expect_exit 2 damaged.log "$OROWAN" status damaged.h5
grep -q "damaged orowan store" damaged.log || { cat damaged.log; fail "no 'damaged' message"; }
grep -q "delete it" damaged.log || { cat damaged.log; fail "no advice for a damaged store"; }
echo "PASS"
