#!/bin/bash
# The cluster path under a real Slurm: a tiny campaign submitted through slurm/campaign.sbatch
# is stopped and requeued at least twice and must end with the same store as the campaign run
# straight through with mpirun.
#
#   campaign_through_requeues.sh OROWAN_BINARY SOURCE_DIR
#
# What it does, on a private single-node Slurm (tests/slurm/local_cluster.sh) in a temp dir:
#   1. a job with a campaign file that does not exist ends FAILED with exit 2, not requeued;
#      a job whose every segment fails without progress (fault injection: OROWAN=false) is
#      requeued, and given up after OROWAN_MAX_STALLED = 2 segments: FAILED, exit 1;
#   2. campaigns/tiny.yaml, its shear runs made 10 times longer (200,000 steps, a few seconds
#      each, so that a stop lands in the middle of runs), run straight through:
#      `mpirun -np 3 orowan run tiny.yaml`;
#   3. the same campaign as one Slurm job of 3 tasks with a 3 minute limit and the time-limit
#      warning at 60 s (--signal=B:USR1@60). Twice, 1.5 s after the segment's first progress
#      (the store or a checkpoint changed: orowan is computing and handles signals), the test
#      sends the warning on demand (`scancel -s USR1 -b`), and after each requeue removes the
#      requeue delay (`scontrol update StartTime=now`). (Slurm sends the warning itself "up to
#      60 seconds earlier than specified" (sbatch(1)), so 60 s into a segment at the earliest;
#      these segments are shorter, and never signalled during MPI start-up, when a SIGUSR1
#      would kill a rank.) The job must end COMPLETED, exit 0, with
#      Restarts >= 2, every segment but the last ending in orowan's checkpoint-and-exit (exit
#      3), each stopped segment leaving the checkpoint of a run in progress;
#   4. `h5diff reference slurm /results /results` finds no difference (h5diff without -d/-p
#      compares exactly: bit for bit), every run's status in the store is done, and
#      `orowan status` says so.
# It leaves nothing behind: the daemons it started are stopped by pid, any process still
# carrying this test's marker variable is killed by pid, Open MPI's shared-memory segments
# and session directories (pointed into private directories) are removed with the temp dir.
#
# Exit codes: 0 passed, 1 failed, 77 skipped (Slurm or munge not installed, or not root; CTest
# reports SKIPPED through the test's SKIP_RETURN_CODE property).
set -uo pipefail

skip() {
  echo "SKIPPED: $*" >&2
  exit 77
}
fail() {
  echo "FAILED: $*" >&2
  exit 1
}
note() { echo "[slurm test $(date +%T)] $*" >&2; }

(($# == 2)) || fail "usage: $0 OROWAN_BINARY SOURCE_DIR"
orowan=$(realpath "$1")
source_dir=$(realpath "$2")
sbatch_script=$source_dir/slurm/campaign.sbatch
tiny=$source_dir/campaigns/tiny.yaml

export PATH=$PATH:/usr/sbin:/sbin  # the daemons live there
missing=()
for program in slurmctld slurmd sbatch scontrol scancel sinfo munged mungekey munge; do
  command -v "$program" >/dev/null || missing+=("$program")
done
((${#missing[@]} == 0)) ||
  skip "Slurm/munge not installed (no ${missing[*]}); scripts/setup --with-slurm installs" \
    "slurmctld slurmd slurm-client munge"
(($(id -u) == 0)) || skip "the local Slurm needs root (SlurmUser=root, munged as munge)"
for program in mpirun h5diff h5dump; do
  command -v "$program" >/dev/null || fail "$program not found (scripts/setup installs it)"
done
[[ -x $orowan ]] || fail "no orowan binary at $orowan"
[[ -f $tiny ]] || fail "no campaign $tiny"
[[ -f $sbatch_script ]] || fail "no $sbatch_script"

# shellcheck source-path=SCRIPTDIR source=local_cluster.sh
source "$source_dir/tests/slurm/local_cluster.sh"

work=$(mktemp -d /tmp/orowan-slurm-test.XXXXXX)
chmod 711 "$work"  # munged runs as the munge user below it
shared_memory=$(mktemp -d /dev/shm/orowan-slurm-test.XXXXXX)
# Every process of this test (the jobs too: sbatch passes the environment on) carries it.
export OROWAN_SLURM_TEST_MARKER=$work
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
# Open MPI's shared-memory segments and session directories go where the test can remove them
# (by default /dev/shm/vader_segment.* and /tmp/ompi.*, which a killed job leaves behind).
export OMPI_MCA_btl_vader_backing_directory=$shared_memory
export OMPI_MCA_orte_tmpdir_base=$work/ompi
mkdir -p "$work/ompi"

# Sets `marked` to the pids of the processes, other than this shell, that carry this test's
# marker. Builtins only: a forked helper would carry the marker too.
find_marked_processes() {
  marked=()
  local environ pid variables variable
  for environ in /proc/[0-9]*/environ; do
    pid=${environ#/proc/}
    pid=${pid%/environ}
    [[ $pid == "$$" ]] && continue
    mapfile -d '' variables 2>/dev/null <"$environ" || continue
    for variable in "${variables[@]}"; do
      if [[ $variable == "OROWAN_SLURM_TEST_MARKER=$work" ]]; then
        marked+=("$pid")
        break
      fi
    done
  done
}

cleanup() {
  local status=$?
  trap - EXIT
  if [[ -n ${SLURM_CONF:-} ]]; then
    # (timeout: a controller that never came up would make them retry for minutes)
    timeout 20 scancel --full --signal=KILL --user=root 2>/dev/null
    # shellcheck disable=SC2016  # evaluated later, by local_cluster_wait_for
    local_cluster_wait_for \
      '[[ -z $(timeout 5 squeue -h -t running,completing 2>/dev/null) ]]' 30
  fi
  local_cluster_stop
  local pid leftovers
  find_marked_processes
  leftovers=${marked[*]}
  for pid in "${marked[@]}"; do
    note "killing leftover process $pid: $(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null)"
    kill -KILL "$pid" 2>/dev/null
  done
  if ((status != 0 && status != 77)); then
    for log in "$work"/slurm/job.out "$work"/cluster/log/slurmctld.log; do
      [[ -f $log ]] && {
        echo "----- last lines of $log" >&2
        tail -n 60 "$log" >&2
      }
    done
  fi
  if [[ -n ${OROWAN_SLURM_TEST_KEEP:-} ]]; then
    note "kept $work"
  else
    rm -rf "$work"
  fi
  rm -rf "$shared_memory"
  if [[ -n $leftovers ]]; then
    echo "FAILED: processes were left running: $leftovers" >&2
    status=1
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'echo "FAILED: interrupted by a signal" >&2; exit 1' TERM INT HUP  # cleanup runs on exit

job_field() {  # job_field JOB FIELD: one field of `scontrol show job`
  scontrol show job "$1" 2>/dev/null | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n1
}
# Waits until the job's state is one of the |-separated states $2, for at most $3 seconds.
wait_for_state() {
  local job=$1 states=$2 seconds=$3
  local deadline=$((SECONDS + seconds))
  while ((SECONDS < deadline)); do
    [[ $(job_field "$job" JobState) =~ ^($states)$ ]] && return 0
    sleep 0.3
  done
  return 1
}
# A requeued job may start again only once its old credential has expired (cred_expire: 10 s
# on this cluster; it restarted 27 s after the requeue by itself, at the scheduler's next
# pass). That credential is revoked with a one-second resolution, so a restart within the same
# second is refused ("Job credential revoked") and fails the job: wait two seconds, then start
# it now.
start_requeued_job_now() {
  local job=$1
  wait_for_state "$job" "PENDING|RUNNING|COMPLETED|FAILED" 60 || fail "job $job stuck after requeue"
  [[ $(job_field "$job" JobState) == PENDING && $(job_field "$job" Restarts) != 0 ]] || return 0
  sleep 2
  # Refused only if the job has started by itself meanwhile.
  scontrol update JobId="$job" StartTime=now ||
    [[ $(job_field "$job" JobState) != PENDING ]] || fail "scontrol update StartTime=now failed"
}
# Waits up to $2 seconds for the job to end, starting it at once whenever it is requeued.
wait_for_end() {
  local job=$1 seconds=$2
  local deadline=$((SECONDS + seconds))
  while ((SECONDS < deadline)); do
    case $(job_field "$job" JobState) in
      FAILED | COMPLETED | CANCELLED | TIMEOUT) return 0 ;;
      PENDING) start_requeued_job_now "$job" ;;
    esac
    sleep 0.3
  done
  return 1
}
# A digest of what changes when the campaign moves forward (as in slurm/campaign.sbatch): the
# run table's status and steps_done columns and the checkpoint files.
progress_digest() {
  local store=$1
  {
    [[ -f $store ]] && HDF5_USE_FILE_LOCKING=FALSE h5dump -d /results/runs/status \
      -d /results/runs/steps_done "$store" 2>/dev/null
    [[ -d $store.checkpoints ]] && find "$store.checkpoints" -type f -printf '%P %s %T@\n' | sort
  } | md5sum
}
campaign_store() {
  awk '/^store:/ { sub(/^store:[ \t]*/, ""); sub(/[ \t]+#.*$/, ""); sub(/[ \t]+$/, "");
                   gsub(/^["\047]|["\047]$/, ""); print; exit }' "$1"
}
store_name=$(campaign_store "$tiny")
[[ -n $store_name ]] || fail "$tiny has no store: key"

note "starting munged, slurmctld, slurmd in $work/cluster"
local_cluster_start "$work/cluster" 3 || fail "could not bring up the local Slurm"

# 1. Bad input ends the job without a requeue.
mkdir -p "$work/bad"
bad_job=$(OROWAN=$orowan sbatch --parsable --chdir="$work/bad" --ntasks=1 --mem-per-cpu=100M \
  --time=1 --output="$work/bad/job.out" "$sbatch_script" no-such-campaign.yaml) ||
  fail "sbatch refused the job"
wait_for_end "$bad_job" 60 ||
  fail "job $bad_job with a missing campaign did not end: $(job_field "$bad_job" JobState)"
[[ $(job_field "$bad_job" JobState) == FAILED && $(job_field "$bad_job" ExitCode) == 2:0 &&
  $(job_field "$bad_job" Restarts) == 0 ]] ||
  fail "job with a missing campaign: state $(job_field "$bad_job" JobState) exit" \
    "$(job_field "$bad_job" ExitCode) restarts $(job_field "$bad_job" Restarts); expected" \
    "FAILED, 2:0, 0 ($(cat "$work/bad/job.out"))"
note "a missing campaign: job FAILED with exit 2 and no requeue, as expected"

mkdir -p "$work/stalled"
cp "$tiny" "$work/stalled/tiny.yaml"
stalled_job=$(OROWAN=$(type -P false) OROWAN_MAX_STALLED=2 sbatch --parsable \
  --chdir="$work/stalled" --ntasks=1 --mem-per-cpu=100M --time=1 \
  --output="$work/stalled/job.out" "$sbatch_script" tiny.yaml) || fail "sbatch refused the job"
wait_for_end "$stalled_job" 90 ||
  fail "job $stalled_job failing without progress did not end: $(job_field "$stalled_job" JobState)"
if ! [[ $(job_field "$stalled_job" JobState) == FAILED &&
  $(job_field "$stalled_job" ExitCode) == 1:0 && $(job_field "$stalled_job" Restarts) == 1 ]] ||
  ! grep -q 'giving up: 2 segments in a row made no progress' "$work/stalled/job.out"; then
  fail "job failing without progress: state $(job_field "$stalled_job" JobState) exit" \
    "$(job_field "$stalled_job" ExitCode) restarts $(job_field "$stalled_job" Restarts);" \
    "expected FAILED, 1:0, 1 ($(cat "$work/stalled/job.out"))"
fi
note "segments without progress: requeued once, given up after the second, as expected"

# 2. The reference: straight through.
mkdir -p "$work/reference" "$work/slurm"
shear_steps=${OROWAN_SLURM_TEST_SHEAR_STEPS:-200000}
sed -E "s/^([[:space:]]*shear_steps:)[[:space:]]*[0-9]+/\1 $shear_steps/" "$tiny" \
  >"$work/reference/tiny.yaml"
grep -qE "^[[:space:]]*shear_steps: $shear_steps( |$)" "$work/reference/tiny.yaml" ||
  fail "could not set shear_steps in a copy of $tiny"
cp "$work/reference/tiny.yaml" "$work/slurm/tiny.yaml"
note "reference: mpirun -np 3 orowan run tiny.yaml"
reference_started=$SECONDS
(cd "$work/reference" && mpirun -np 3 "$orowan" run tiny.yaml >run.log 2>&1)
status=$?
((status == 0)) || fail "reference run exited with $status: $(tail -n 20 "$work/reference/run.log")"
note "reference done in $((SECONDS - reference_started)) s"

# 3. Through Slurm, interrupted and requeued.
job=$(OROWAN=$orowan sbatch --parsable --chdir="$work/slurm" --ntasks=3 --mem-per-cpu=200M \
  --time=3 --signal=B:USR1@60 --output="$work/slurm/job.out" "$sbatch_script" tiny.yaml) ||
  fail "sbatch refused the job"
note "submitted job $job"
slurm_store=$work/slurm/$store_name
forced=0
checkpointed_stops=0
deadline=$((SECONDS + 420))
while ((SECONDS < deadline)); do
  wait_for_state "$job" "RUNNING|COMPLETED|FAILED|CANCELLED|TIMEOUT|PENDING" 60 ||
    fail "job $job: unexpected state $(job_field "$job" JobState)"
  state=$(job_field "$job" JobState)
  case $state in
    COMPLETED | FAILED | CANCELLED | TIMEOUT) break ;;
    PENDING)
      start_requeued_job_now "$job"
      wait_for_state "$job" "RUNNING|COMPLETED|FAILED|CANCELLED|TIMEOUT" 120 ||
        fail "job $job pending for 2 minutes: $(job_field "$job" Reason)"
      continue
      ;;
  esac
  restarts=$(job_field "$job" Restarts)
  segment_running() {
    [[ $(job_field "$job" JobState) == RUNNING && $(job_field "$job" Restarts) == "$restarts" ]]
  }
  stopped_here=false
  if ((forced < 2)); then
    # Only once the segment has made progress: then orowan has installed its signal handlers
    # (a SIGUSR1 during MPI start-up would kill a rank instead of checkpointing it).
    digest=$(progress_digest "$slurm_store")
    progress_deadline=$((SECONDS + 60))
    while segment_running && [[ $(progress_digest "$slurm_store") == "$digest" ]]; do
      ((SECONDS < progress_deadline)) || fail "segment $restarts made no progress in 60 s"
      sleep 0.2
    done
    sleep 1.5
    segment_running || continue
    note "segment $restarts: scancel -s USR1 -b $job"
    scancel -s USR1 -b "$job" || fail "scancel -s USR1 -b failed"
    forced=$((forced + 1))
    stopped_here=true
  fi
  # Until this segment ends (requeued: PENDING, or the campaign is complete).
  segment_deadline=$((SECONDS + 150))
  while segment_running; do
    ((SECONDS < segment_deadline)) || fail "segment $restarts of job $job did not end in 150 s"
    sleep 0.3
  done
  if $stopped_here; then
    # Runs in progress leave <store>.checkpoints/<run id>.h5 (relaxed states are in relaxed/).
    in_progress=$(find "$slurm_store.checkpoints" -maxdepth 1 -name '*.h5' 2>/dev/null | wc -l)
    note "segment $restarts stopped with $in_progress run(s) checkpointed in progress"
    ((in_progress > 0)) && checkpointed_stops=$((checkpointed_stops + 1))
  fi
done
state=$(job_field "$job" JobState)
restarts=$(job_field "$job" Restarts)
exit_code=$(job_field "$job" ExitCode)
note "job $job: $state, exit $exit_code, restarts $restarts"
[[ $state == COMPLETED && $exit_code == 0:0 ]] ||
  fail "job $job ended $state with exit $exit_code, expected COMPLETED with 0:0"
((restarts >= 2)) ||
  fail "job $job was requeued $restarts times, expected at least 2 (the campaign finished" \
    "before it could be interrupted twice?)"
interrupted=$(grep -c 'orowan run exited with 3 ' "$work/slurm/job.out")
other_exits=$(grep 'orowan run exited with ' "$work/slurm/job.out" | grep -vcE 'exited with (0|3) ')
completed=$(grep -c 'orowan run exited with 0 ' "$work/slurm/job.out")
((interrupted == restarts && other_exits == 0 && completed == 1)) ||
  fail "segments: $interrupted checkpoint-and-exit, $completed complete, $other_exits other" \
    "endings; expected $restarts, 1, 0"
grep -q 'got SIGUSR1' "$work/slurm/job.out" || fail "the batch shell never reported SIGUSR1"
((checkpointed_stops == forced)) ||
  fail "only $checkpointed_stops of $forced stops left a run checkpointed in progress"

# 4. The same results, every run done.
reference_store=$work/reference/$store_name
h5diff "$reference_store" "$slurm_store" /results /results ||
  fail "h5diff: the requeued campaign's /results differ from the uninterrupted campaign's"
note "h5diff: /results identical"
# h5py, not h5dump's text: the dataset's attributes (units, description) print DATA blocks too.
statuses=$(HDF5_USE_FILE_LOCKING=FALSE /usr/bin/python3 -c '
import sys, h5py
print("\n".join(str(v) for v in h5py.File(sys.argv[1], "r")["/results/runs/status"][()]))
' "$slurm_store")
run_count=$(wc -l <<<"$statuses")
not_done=$(grep -vcx 2 <<<"$statuses")
((run_count > 0 && not_done == 0)) ||
  fail "store: $not_done of $run_count runs are not done (status 2): $(tr '\n' ' ' <<<"$statuses")"
status_output=$("$orowan" status --summary "$slurm_store" 2>&1) ||
  fail "orowan status exited with $?: $status_output"
echo "$status_output" >&2
# app/status_command.cpp: "runs      N total: D done, R running|interrupted, P pending, F failed"
grep -qE "^runs +$run_count total: $run_count done, 0 [a-z]+, 0 pending, 0 failed$" \
  <<<"$status_output" || fail "orowan status does not report all $run_count runs done"
note "all $run_count runs done; passed"
