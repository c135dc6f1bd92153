#!/bin/bash
# `cmake --install BUILD --prefix P` gives P/bin/orowan (which runs), the Python package
# (reader and figures module) in P/share/orowan/python/ where `orowan reduce` looks for it
# (bin/../share/orowan/python), the shipped campaigns in P/share/orowan/campaigns/ (spin-audit/
# included), README.md and docs/ in P/share/doc/orowan/ and the batch script in
# P/share/orowan/slurm/; the installed binary runs and reduces the installed tiny campaign.
# Usage: install_test.sh CMAKE BUILD_DIR
set -euo pipefail
CMAKE=$1 BUILD=$2
PREFIX=$(mktemp -d "${TMPDIR:-/tmp}/orowan_install_test.XXXXXX")
trap 'rm -rf "$PREFIX"' EXIT
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

"$CMAKE" --install "$BUILD" --prefix "$PREFIX" >"$PREFIX.log" 2>&1 || { cat "$PREFIX.log"; rm -f "$PREFIX.log"; fail "cmake --install"; }
rm -f "$PREFIX.log"
for file in bin/orowan share/orowan/python/orowan/figures/__init__.py \
  share/orowan/python/orowan/figures/__main__.py share/orowan/campaigns/tiny.yaml \
  share/orowan/campaigns/paper.yaml share/orowan/campaigns/spin-audit/study.yaml \
  share/doc/orowan/README.md share/doc/orowan/docs/campaigns.md share/doc/orowan/docs/store.md \
  share/orowan/python/pyproject.toml share/orowan/python/orowan/store.py \
  share/orowan/slurm/campaign.sbatch; do
  [[ -f $PREFIX/$file ]] || fail "$file is not installed"
done
[[ -x $PREFIX/bin/orowan ]] || fail "bin/orowan is not executable"
version=$("$PREFIX/bin/orowan" --version) || fail "the installed orowan --version failed"
[[ $version == *git* ]] || fail "unexpected --version: $version"
# The installed binary plans an installed campaign (its store goes to the working directory).
(cd "$PREFIX" && "$PREFIX/bin/orowan" plan share/orowan/campaigns/tiny.yaml >/dev/null) ||
  fail "the installed orowan cannot plan the installed tiny campaign"
# `orowan reduce` finds the installed package from bin/../share/orowan/python, not the source
# tree's: with /bin/true standing in for Python it logs the module and package it would run.
mkdir "$PREFIX/work"
(cd "$PREFIX/work" && "$PREFIX/bin/orowan" run "$PREFIX/share/orowan/campaigns/tiny.yaml" \
  >run.log 2>&1) || { cat "$PREFIX/work/run.log"; fail "the installed orowan cannot run tiny.yaml"; }
(cd "$PREFIX/work" && OROWAN_PYTHON=/bin/true "$PREFIX/bin/orowan" reduce tiny.h5 >reduce.log 2>&1) ||
  { cat "$PREFIX/work/reduce.log"; fail "reduce with the installed orowan"; }
grep -q "figures: /bin/true -m orowan.figures tiny.h5 --out .* (orowan from $PREFIX/share/orowan/python)" \
  "$PREFIX/work/reduce.log" ||
  { cat "$PREFIX/work/reduce.log"; fail "reduce does not use the installed figures module"; }
echo "PASS ($version)"
