#!/usr/bin/env bash
# The fixture of the snapshot tests: tests/python/snapshots.yaml run from scratch with 2 ranks
# into DIRECTORY/tiny_snapshots.h5 (seconds).
#   make_snapshot_store.sh OROWAN MPIEXEC "MPIEXEC_FLAGS" CAMPAIGN DIRECTORY
set -euo pipefail
orowan=$1 mpiexec=$2 flags=$3 campaign=$4 directory=$5
rm -rf "$directory"
mkdir -p "$directory"
cd "$directory"
# shellcheck disable=SC2086  # the flags are words
"$mpiexec" $flags -np 2 "$orowan" run "$campaign"
