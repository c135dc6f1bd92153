#!/bin/bash
# An orowan campaign on a Slurm cluster: one job, many MPI ranks, requeued through time limits
# until the campaign is done (slurm/README.md explains the resources and the reasoning).
#
#   sbatch slurm/campaign.sbatch campaigns/paper.yaml
#   sbatch --ntasks=128 --time=12:00:00 slurm/campaign.sbatch campaigns/paper.yaml
#
# Every job segment runs `mpirun -np $SLURM_NTASKS orowan run CAMPAIGN` in the background.
# At the time-limit warning (--signal=B:USR1@T reaches only this batch shell) or on
# `scancel -s USR1 -b JOBID`, the shell sends SIGUSR1 to mpirun, which forwards it to every
# rank; each worker checkpoints at its next step and `orowan run` exits 3. The shell then
# requeues the job (`scontrol requeue`); the next segment resumes from the store and the
# checkpoints beside it. It stops requeueing when:
#   - the campaign is complete (orowan exit 0): the job ends COMPLETED with exit 0;
#   - the input is bad (exit 2) or, in the first segment, the store is in use by another job
#     (exit 4);
#   - the job was stopped by SIGTERM/SIGINT (scancel without -s, preemption, the hard limit):
#     the ranks still checkpoint; submit the job again to continue;
#   - OROWAN_MAX_STALLED consecutive segments made no progress (a run that crashes the engine
#     every time, a broken node, ...), or the job was requeued OROWAN_MAX_REQUEUES times.
# Runs that blow up (NaN, escaping particles) do not stop anything: the engine marks them
# failed in the store and finishes the others.
#
# Environment (optional; sbatch hands the submitting shell's environment to the job):
#   OROWAN               the orowan binary (default: `orowan` on PATH), e.g. $PWD/build/orowan
#   OROWAN_CAMPAIGN      campaign YAML (default: the first argument, else campaigns/paper.yaml),
#                        relative to the job's working directory (the submit directory)
#   OROWAN_STORE         its store, only for the progress check (default: the campaign's
#                        `store:` key, relative to the working directory)
#   OROWAN_LAUNCHER      launcher and rank count (default: "mpirun -np $SLURM_NTASKS"), e.g.
#                        "mpirun --oversubscribe -np 65" with --ntasks=64: one worker per core
#                        plus the idle master, the shape `orowan plan` assumes (README), or
#                        "srun --mpi=pmix". Plain srun and --mpi=pmi2 do not launch Debian's
#                        Open MPI (it has no Slurm PMI).
#   OROWAN_MPIRUN_FLAGS  extra launcher flags, split at spaces (default: none), e.g.
#                        "--bind-to core"
#   OROWAN_RUN_FLAGS     extra flags for `orowan run`, split at spaces (default: none)
#   OROWAN_MAX_STALLED   segments in a row without progress before giving up (default: 3)
#   OROWAN_MAX_REQUEUES  requeues before giving up (default: 200)
#
#SBATCH --job-name=orowan
#SBATCH --ntasks=64
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=500M
#SBATCH --time=24:00:00
#SBATCH --signal=B:USR1@300
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=orowan-%j.out

set -uo pipefail  # no -e: exit codes are inspected below

log() {
  printf '%s campaign.sbatch job %s segment %s: %s\n' "$(date -u +%FT%TZ)" \
    "${SLURM_JOB_ID:-none}" "${SLURM_RESTART_COUNT:-0}" "$*" >&2
}

orowan=${OROWAN:-orowan}
campaign=${OROWAN_CAMPAIGN:-${1:-campaigns/paper.yaml}}
read -ra launcher <<<"${OROWAN_LAUNCHER:-mpirun -np ${SLURM_NTASKS:-1}}"
read -ra launcher_flags <<<"${OROWAN_MPIRUN_FLAGS:-}"
read -ra run_flags <<<"${OROWAN_RUN_FLAGS:-}"
max_stalled=${OROWAN_MAX_STALLED:-3}
max_requeues=${OROWAN_MAX_REQUEUES:-200}

# The top-level `store:` of a campaign file (plain YAML scalar, optionally quoted).
campaign_store() {
  awk '/^store:/ {
         sub(/^store:[ \t]*/, ""); sub(/[ \t]+#.*$/, ""); sub(/[ \t]+$/, "");
         gsub(/^["\047]|["\047]$/, ""); print; exit
       }' "$1" 2>/dev/null
}
store=${OROWAN_STORE:-$(campaign_store "$campaign")}
# Consecutive segments without progress, kept across requeues (same job id).
state_file=.orowan-slurm-${SLURM_JOB_ID:-local}.stalled

# A digest of everything that changes when the campaign moves forward: the run table's status
# and steps_done columns (docs/store.md) and the checkpoint files beside the store (size and
# modification time: a signalled worker always writes one). Equal digests before and after a
# segment mean the segment achieved nothing. Read without a lock (no writer is running).
progress_digest() {
  [[ -n $store && -f $store ]] || {
    echo "no store"
    return
  }
  {
    if command -v h5dump >/dev/null &&
      HDF5_USE_FILE_LOCKING=FALSE h5dump -d /results/runs/status -d /results/runs/steps_done \
        "$store" 2>/dev/null; then
      :
    else
      # Without h5dump: orowan's own view, less its line about the lock (which names the
      # pid of the last holder and would change even when nothing else did).
      "$orowan" status "$store" 2>&1 | grep -v '^campaign '
    fi
    if [[ -d $store.checkpoints ]]; then
      find "$store.checkpoints" -type f -printf '%P %s %T@\n' | sort
    fi
  } | md5sum | cut -d' ' -f1
}

# Whether the last segment stopped cleanly (README, "Exit codes under mpirun"): no campaign
# holds the store and no run is left `running` in it (a clean stop checkpoints every running
# run and marks it pending; a crash or a SIGKILL leaves it running, which `orowan status`
# shows as "interrupted"). Needed because mpirun exits 1 after SIGTERM even when every rank
# checkpointed and exited 3.
stopped_cleanly() {
  [[ -n $store && -f $store && ! -e $store.lock ]] || return 1
  local runs
  runs=$("$orowan" status --summary "$store" 2>/dev/null | grep '^runs') || return 1
  [[ $runs =~ (^|[^0-9])0\ interrupted ]]
}

stop_signal=""
launcher_pid=""
# SIGUSR1 is what `orowan run` takes as "checkpoint and exit". mpirun forwards SIGUSR1 to the
# ranks as it is, but answers SIGTERM by killing the ranks (SIGTERM, then SIGKILL after
# odls_base_sigkill_timeout), and then exits 1 whatever the ranks did; so every stop request
# reaching this shell goes to mpirun as SIGUSR1.
# shellcheck disable=SC2317  # called from the traps
forward_stop() {
  stop_signal=$1
  log "got SIG$1: asking the ranks to checkpoint and exit (SIGUSR1 to launcher pid ${launcher_pid:-none})"
  [[ -n $launcher_pid ]] && kill -USR1 "$launcher_pid" 2>/dev/null
}
trap 'forward_stop USR1' USR1
trap 'forward_stop TERM' TERM
trap 'forward_stop INT' INT

digest_before=$(progress_digest)
started=$SECONDS
log "starting: ${launcher[*]} ${launcher_flags[*]} $orowan run ${run_flags[*]} $campaign (store ${store:-unknown})"
"${launcher[@]}" "${launcher_flags[@]}" "$orowan" run "${run_flags[@]}" "$campaign" &
launcher_pid=$!
# A stop request that came before the launcher's pid was known is passed on now.
[[ -n $stop_signal ]] && kill -USR1 "$launcher_pid" 2>/dev/null
# A trapped signal interrupts `wait` (status > 128) while the launcher still runs: wait again
# until it has really exited, then its status is the campaign's.
while :; do
  wait "$launcher_pid"
  status=$?
  kill -0 "$launcher_pid" 2>/dev/null || break
done
log "orowan run exited with $status after $((SECONDS - started)) s"

case $status in
  0)
    log "campaign complete"
    rm -f "$state_file"
    exit 0
    ;;
  2)
    log "bad input (see the message above): not requeueing"
    exit 2
    ;;
  4)
    # In a first segment another job really holds the store. In a requeued one the lock may
    # be our own previous segment's, left by a hard kill on another node: the engine takes it
    # over once its heartbeat is older than 120 s, so try again (the stall limit still applies).
    if ((${SLURM_RESTART_COUNT:-0} == 0)); then
      log "the store is in use by another orowan run: not requeueing"
      exit 4
    fi
    log "the store's lock is held (a previous segment's, after a hard kill?): trying again later"
    ;;
esac
if [[ $status == 1 ]] && stopped_cleanly; then
  # mpirun itself got SIGTERM (exit 1 whatever the ranks did), yet every run is checkpointed.
  log "exit 1 from the launcher, but the store shows a clean stop (lock released, no run left" \
    "running): interrupted, not failed"
  status=3
fi
if [[ $stop_signal == TERM || $stop_signal == INT ]]; then
  if [[ $status != 3 ]]; then
    log "stopped by SIG$stop_signal, but not cleanly (exit $status, runs left running):" \
      "the next submission resumes them from their last checkpoints"
    exit 1
  fi
  log "stopped by SIG$stop_signal (scancel, preemption or the hard time limit): not requeueing;" \
    "the campaign resumes where it stopped when it is submitted again"
  exit 3
fi
if [[ -z ${SLURM_JOB_ID:-} ]]; then
  log "not running under Slurm: run again to resume"
  exit "$status"
fi

stalled=$(cat "$state_file" 2>/dev/null || echo 0)
if [[ $(progress_digest) == "$digest_before" ]]; then
  stalled=$((stalled + 1))
  log "no progress in this segment ($stalled in a row; limit $max_stalled)"
else
  stalled=0
fi
echo "$stalled" >"$state_file"
if ((stalled >= max_stalled)); then
  log "giving up: $stalled segments in a row made no progress (last exit $status)"
  exit 1
fi
if ((${SLURM_RESTART_COUNT:-0} >= max_requeues)); then
  log "giving up: requeued $max_requeues times (OROWAN_MAX_REQUEUES) and runs remain"
  exit 3
fi
log "runs remain: requeueing job $SLURM_JOB_ID"
if ! scontrol requeue "$SLURM_JOB_ID"; then
  log "scontrol requeue failed: submit the job again to resume"
fi
exit 3
