#!/usr/bin/env bash
# The fixture of the python tests: campaigns/tiny.yaml run from scratch with 2 ranks into
# DIRECTORY/tiny.h5 (seconds), then reduced, so the store holds /results/reduced too.
#   make_tiny_store.sh OROWAN MPIEXEC "MPIEXEC_FLAGS" CAMPAIGN DIRECTORY
set -euo pipefail
orowan=$1 mpiexec=$2 flags=$3 campaign=$4 directory=$5
rm -rf "$directory"
mkdir -p "$directory"
cd "$directory"
# shellcheck disable=SC2086  # the flags are words
"$mpiexec" $flags -np 2 "$orowan" run "$campaign"
"$orowan" reduce tiny.h5 --csv tiny.csv
