#!/usr/bin/env bash
# `orowan claims` reads a store's /results/reduced and the CSV that `orowan reduce` wrote from
# it into the same rows: the verdict tables (CSV form, every number) are identical.
# Usage: claims_store_and_csv_test.sh OROWAN CLAIMS_FILE STORE CSV
set -euo pipefail
orowan=$1 claims=$2 store=$3 csv=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$orowan" claims "$claims" "runs=$store" --format csv > "$work/from_store.csv"
"$orowan" claims "$claims" "runs=$csv" --format csv > "$work/from_csv.csv"
lines=$(wc -l < "$work/from_store.csv")
if (( lines < 3 )); then
  echo "FAIL: expected a verdict row per claim, got $lines lines" >&2
  exit 1
fi
if ! diff "$work/from_store.csv" "$work/from_csv.csv"; then
  echo "FAIL: the store and its CSV give different verdicts" >&2
  exit 1
fi
echo "OK: $((lines - 1)) claims, identical from the store and from its CSV"
