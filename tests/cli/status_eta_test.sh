#!/bin/bash
# `orowan status`'s ETA against the time the campaign really took: a campaign of some 20-40 s
# on one worker (tests/cli/campaigns/eta.yaml) is polled every second; the first ETA read once
# a quarter of the cost model's work is done must be within a factor 2 of the time the job then
# still took. The ETA counts only this job (its start from the lock file), so it must also name
# that start, within a few seconds of the launch.
# Usage: status_eta_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/../engine/campaign_test_lib.sh"
CAMPAIGN="$(cd "$(dirname "$0")" && pwd)/campaigns/eta.yaml"

launched=$(date +%s)
start_ranks 2 "$CAMPAIGN" --store eta.h5 2>run.log
job_process_start=$(start_time "$JOB_PID")
reading=""
while still_running "$JOB_PID" "$job_process_start"; do
  sleep 1
  [[ -n $reading ]] && continue
  [[ -f eta.h5.lock ]] || continue
  "$OROWAN" status eta.h5 --json >now.json 2>>status.err || continue
  now=$(date +%s)
  reading=$("$PYTHON" - now.json "$now" <<'PY' || true
import json, sys
timing = json.load(open(sys.argv[1]))["timing"]
done, left = timing["job_core_seconds"], timing["remaining_core_seconds"]
if timing["eta_basis"] == "measured throughput" and done >= 0.25 * (done + left):
    print(sys.argv[2], timing["eta_seconds"], timing["job_start_utc"])
PY
)
done
wait_job "$JOB_PID" || { cat run.log; fail "the campaign failed"; }
finished=$(date +%s)
[[ -n $reading ]] || fail "no measured ETA was read while the campaign ran ($((finished - launched)) s)"
read -r read_at eta job_start <<<"$reading"
"$PYTHON" - "$read_at" "$eta" "$job_start" "$launched" "$finished" <<'PY' || fail "ETA off"
import calendar, sys, time
read_at, eta, job_start, launched, finished = sys.argv[1:6]
read_at, eta, launched, finished = int(read_at), float(eta), int(launched), int(finished)
start = calendar.timegm(time.strptime(job_start, "%Y-%m-%dT%H:%M:%SZ"))
assert abs(start - launched) <= 3, ("job start", job_start, launched)
real = max(finished - read_at, 1)
print(f"ETA {eta:.1f} s read {read_at - launched} s after the launch; the job took {real} s more")
assert 0.5 <= eta / real <= 2.0, (eta, real)
PY
echo "PASS"
