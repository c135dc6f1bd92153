#!/bin/bash
# Colour escapes (ESC, 0x1b) in the log only where they make sense (app/logging.hpp):
#   - `mpirun -np 3 orowan run` redirected to a file (Open MPI gives the ranks a pseudo-terminal):
#     none;
#   - on a terminal (script(1) makes one): with --color always some, with NO_COLOR=1 and
#     --color auto none, with --color never none.
# Usage: log_color_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/../engine/campaign_test_lib.sh"

has_escape() { LC_ALL=C grep -q $'\x1b' "$1"; }

run_ranks 3 "$CAMPAIGNS/engine_small.yaml" --store small.h5 >mpirun.log 2>&1 ||
  { cat mpirun.log; fail "mpirun -np 3 orowan run"; }
grep -q "complete" mpirun.log || { cat mpirun.log; fail "no log of the campaign"; }
! has_escape mpirun.log || fail "colour escapes in the redirected log of mpirun -np 3"

# On a terminal: `orowan status` of a file that is no store logs one error.
echo "not a store" >notes.txt
on_terminal() {  # log, "VARIABLE=value ..." (or ""), orowan's global options...
  local log=$1 environment=$2
  shift 2
  script -qec "env $environment $OROWAN $* status notes.txt" /dev/null >"$log" 2>&1 || true
  grep -q "notes.txt: not an orowan store" "$log" || { cat "$log"; fail "no message on the terminal for: $environment $*"; }
}
unset OMPI_COMM_WORLD_SIZE OMPI_COMM_WORLD_RANK PMI_SIZE PMIX_RANK SLURM_JOB_ID NO_COLOR
on_terminal always.log "" --color always
has_escape always.log || fail "--color always on a terminal gave no colour (the check is blind)"
on_terminal auto.log "" --color auto
has_escape auto.log || fail "--color auto on a terminal gave no colour"
on_terminal no_color.log "NO_COLOR=1" --color auto
! has_escape no_color.log || fail "colour escapes with NO_COLOR=1 and --color auto"
on_terminal launcher.log "OMPI_COMM_WORLD_SIZE=3"
! has_escape launcher.log || fail "colour escapes under a launcher (OMPI_COMM_WORLD_SIZE set)"
on_terminal slurm.log "SLURM_JOB_ID=17"
! has_escape slurm.log || fail "colour escapes in a Slurm job"
on_terminal never.log "" --color never
! has_escape never.log || fail "colour escapes with --color never"
echo "PASS"
