#!/usr/bin/env bash
# `pip install python/` into a venv that sees Debian's h5py (--system-site-packages), offline
# (--no-build-isolation --no-index: setuptools from Debian), then `import orowan` from a folder
# outside the repository reads a store with the installed package, not the source tree's.
#   test_install.sh PYTHON_PROJECT STORE WORK_DIRECTORY
set -euo pipefail
project=$1 store=$2 work=$3
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
rm -rf "$work"
mkdir -p "$work"
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
# pip builds in the folder it is given: a copy, so the source tree keeps no build/ or egg-info
cp -r "$project" "$work/project"
"$work/venv/bin/pip" install --quiet --no-build-isolation --no-index "$work/project" ||
  fail "pip install $project"
rm -rf "$work/project"
cd "$work"
location=$(env -u PYTHONPATH "$work/venv/bin/python" -c 'import orowan; print(orowan.__file__)')
[[ $location == "$work/venv/"* ]] || fail "orowan imported from $location, not the venv"
summary=$(env -u PYTHONPATH "$work/venv/bin/python" - "$store" <<'PYTHON'
import sys
import orowan
with orowan.open_store(sys.argv[1]) as store:
    runs = store.runs()
    print(len(runs), (runs["kind"] == "shear").sum(), (runs["status"] == "done").sum())
PYTHON
)
[[ $summary == "10 8 10" ]] || fail "installed reader read '$summary' from $store, expected '10 8 10'"
echo "PASS: orowan installed into a venv and imported from $location"
