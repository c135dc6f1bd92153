#!/bin/bash
# `orowan plan`'s memory estimate against the memory `orowan run` really takes: the maximum
# resident set size (getrusage of the child) of a serial run of a campaign with one large
# crystal (1000 x 200 cells, ~202k particles; one relaxation and one shear run of a few hundred
# steps), with and without friction, and of campaigns/tiny.yaml (the process alone). The
# estimate for `orowan run` without mpirun must be within a factor 1.3 of the measurement
# (measured on the development machine: 244 MB estimated / 250 MB measured with friction,
# 160 / 189 MB without, 34.3 / 32.1 MB for tiny.yaml).
# Usage: plan_memory_test.sh OROWAN MPIEXEC "MPIEXEC_FLAGS"
OROWAN=$1 MPIEXEC=$2 MPIEXEC_FLAGS=$3
source "$(dirname "$0")/../engine/campaign_test_lib.sh"

for friction in 0 0.1; do
  cat >big_$friction.yaml <<YAML
name: big
store: big_$friction.h5
material: {density: 1000, diameter: 1.0e-3, youngs_modulus: 1.0e6, poisson_ratio: 0.45}
time_step: 8.9e-6
protocol: {relaxation_steps: 100, shear_steps: 200, record_interval: 20, checkpoint_interval: 100}
grid:
  sizes: [[1000, 200]]
  alpha: [0.05]
  shear_rate: [1]
  friction: [$friction]
  restitution: [0.4]
YAML
done
cp "$HERE/../../campaigns/tiny.yaml" tiny.yaml

for campaign in big_0 big_0.1 tiny; do
  "$OROWAN" plan $campaign.yaml >$campaign.plan 2>$campaign.err || { cat $campaign.err; fail "plan"; }
  grep -A3 "^memory per rank" $campaign.plan
  "$PYTHON" - "$OROWAN" $campaign <<'PY' || fail "$campaign: estimate and measured RSS differ"
import re, resource, subprocess, sys
orowan, campaign = sys.argv[1:3]
plan = open(campaign + ".plan").read()
match = re.search(r"; ([0-9.]+) (kB|MB|GB) for `orowan run` without mpirun", plan)
assert match, plan
estimated = float(match.group(1)) * {"kB": 1e3, "MB": 1e6, "GB": 1e9}[match.group(2)]
with open(campaign + ".log", "w") as log:
    subprocess.run([orowan, "run", campaign + ".yaml"], check=True, stdout=log, stderr=log)
measured = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024.0  # kB on Linux
ratio = estimated / measured
print(f"{campaign}: estimated {estimated / 1e6:.1f} MB, measured max RSS {measured / 1e6:.1f} MB, "
      f"ratio {ratio:.2f}")
assert 1 / 1.3 <= ratio <= 1.3, ratio
PY
done
echo "PASS"
