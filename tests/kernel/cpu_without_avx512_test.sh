#!/bin/bash
# A binary with the AVX-512 path on a CPU without AVX-512: qemu-user emulating a Haswell (AVX2
# and FMA, no AVX-512; an AVX-512 instruction there stops the program with SIGILL). Asserts:
#   - `orowan --version` reports the baseline path chosen by auto, and no AVX-512;
#   - OROWAN_KERNEL_PATH=v4 is refused before any work, with the reason;
#   - a small frictional simulation runs to the end on the baseline path, records it in its
#     store's /provenance, and its /results equal bit for bit those of the same simulation run
#     natively with OROWAN_KERNEL_PATH forced to the baseline (x86-64-v3).
# Usage: cpu_without_avx512_test.sh OROWAN QEMU_X86_64 (empty: skipped, exit 77)
set -euo pipefail
OROWAN=$1 QEMU=${2:-}
if [[ -z $QEMU || ! -x $QEMU ]]; then
  echo "SKIP: qemu-x86_64 is not installed (apt-get install qemu-user)"
  exit 77
fi
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
work=$(mktemp -d "${TMPDIR:-/tmp}/orowan_no_avx512.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
emulated() { "$QEMU" -cpu Haswell "$OROWAN" "$@"; }
simulation=(simulate --N_x 8 --N_y 4 --relaxation-steps 400 --shear-steps 400
  --record-interval 50 --friction 0.1 --color never)

version=$(env -u OROWAN_KERNEL_PATH "$QEMU" -cpu Haswell "$OROWAN" --version)
grep -q "kernel path x86-64-v3 (OROWAN_KERNEL_PATH=auto; built: x86-64-v3, x86-64-v4; CPU has AVX-512: no)" \
  <<<"$version" || fail "emulated --version: $version"

code=0
OROWAN_KERNEL_PATH=v4 emulated "${simulation[@]}" -o refused.h5 >refused.log 2>&1 || code=$?
[[ $code != 0 ]] || fail "OROWAN_KERNEL_PATH=v4 was not refused"
grep -q "x86-64-v4 needs a CPU with AVX-512" refused.log || { cat refused.log; fail "no reason"; }
[[ ! -e refused.h5 ]] || fail "a refused simulation wrote a store"

env -u OROWAN_KERNEL_PATH "$QEMU" -cpu Haswell "$OROWAN" "${simulation[@]}" -o emulated.h5 \
  >emulated.log 2>&1 || { cat emulated.log; fail "the emulated simulation failed"; }
OROWAN_KERNEL_PATH=v3 "$OROWAN" "${simulation[@]}" -o native.h5 >native.log 2>&1 ||
  { cat native.log; fail "the native simulation failed"; }
/usr/bin/python3 - emulated.h5 <<'PY' || fail "emulated.h5 does not record the baseline path"
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    path = f["/provenance"].attrs["kernel_path"]
    path = path.decode() if isinstance(path, bytes) else path
    assert path == "x86-64-v3", path
PY
h5diff emulated.h5 native.h5 /results /results || fail "emulated and native /results differ"
echo "PASS"
