#!/bin/bash
# The objects of the kernel's hot loops, one per instruction-set level (kernel/kernel_loops.cpp),
# define no symbol outside their own namespace (kernel/isa_namespace.hpp): otherwise the linker
# could resolve a baseline caller to the AVX-512 copy of an inline function or template, which
# crashes on a CPU without AVX-512. Checked with nm on each object, on the mangled names (a
# name in orowan::kernel::ISA starts with _ZN6orowan6kernel<length of ISA><ISA>):
#   - every defined global or weak symbol of the object of level ISA is in orowan::kernel::ISA,
#     except its one entry point orowan::kernel::ISA_kernel_loops();
#   - the object defines the pair loop there (so the check looks at the right code);
#   - no two objects define a global symbol of the same name.
# Usage: kernel_loop_symbols_test.sh ISA=OBJECT [ISA=OBJECT ...]
set -euo pipefail
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
all_symbols=$(mktemp)
trap 'rm -f "$all_symbols"' EXIT
for pair in "$@"; do
  isa=${pair%%=*} object=${pair#*=}
  [[ -f $object ]] || fail "no object $object"
  # Defined symbols with global (upper case) or weak/unique (V, W, u) binding.
  symbols=$(nm --defined-only "$object" | awk '$2 ~ /^[A-Zuvw]$/ { print $3 }')
  namespace="_ZN6orowan6kernel${#isa}${isa}"
  entry="_ZN6orowan6kernel$((${#isa} + 13))${isa}_kernel_loopsEv"
  grep -q "^${namespace}.*compute_pair_forces" <<<"$symbols" ||
    fail "$isa: the pair loop is not in orowan::kernel::$isa in $object"
  grep -qx "$entry" <<<"$symbols" || fail "$isa: no entry point $entry in $object"
  foreign=$(grep -v -e "^${namespace}" -e "^${entry}$" <<<"$symbols" || true)
  [[ -z $foreign ]] || fail "$isa: $object defines symbols outside orowan::kernel::$isa:
$(c++filt <<<"$foreign")"
  echo "$symbols" >>"$all_symbols"
  echo "$isa: $(wc -l <<<"$symbols") symbols, all in orowan::kernel::$isa"
done
shared=$(sort "$all_symbols" | uniq -d)
[[ -z $shared ]] || fail "symbols defined by more than one level's object: $shared"
echo "PASS"
