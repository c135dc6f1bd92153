# shellcheck shell=bash
# A throwaway single-node Slurm cluster on localhost, private to one test (source this file).
#
#   local_cluster_start DIR [CPUS]
#                             munged + slurmctld + slurmd with every file under DIR; exports
#                             SLURM_CONF so that sbatch, squeue, scontrol, scancel talk to it.
#                             The node offers CPUS cpus (default: nproc); more than the machine
#                             has oversubscribes it (SlurmdParameters=config_overrides)
#   local_cluster_stop        stops the daemons this shell started, by pid, and waits for them
#
# Nothing is shared with a system Slurm or munge: munged gets its own key and socket
# (AuthInfo=socket=...), the daemons listen on free ports picked at start, state, spool, logs
# and pid files live in DIR. Needs root (SlurmUser=root, munged runs as the munge user) and
# the Debian 12 packages slurmctld slurmd slurm-client munge (Slurm 22.05). No systemd is
# involved: up and idle in about a second. cred_expire=10 shortens the requeue delay (the
# default 120 s is the credential lifetime of the old job).

local_cluster_pids=()

# Prints a TCP port that no socket uses (from /proc/net/tcp*: no iproute2 needed).
local_cluster_free_port() {
  local port hex
  for _ in $(seq 200); do
    port=$((20000 + RANDOM % 40000))
    hex=$(printf '%04X' "$port")
    if ! awk 'NR > 1 { print $2 }' /proc/net/tcp /proc/net/tcp6 2>/dev/null |
      grep -qi ":$hex\$"; then
      echo "$port"
      return 0
    fi
  done
  echo "local_cluster: no free TCP port found" >&2
  return 1
}

# Waits up to $2 seconds for the command $1 (a string) to succeed.
local_cluster_wait_for() {
  local command=$1 seconds=$2
  local deadline=$((SECONDS + seconds))
  until eval "$command" >/dev/null 2>&1; do
    ((SECONDS < deadline)) || return 1
    sleep 0.2
  done
}

local_cluster_start() {
  local dir=$1 cpus=${2:-$(nproc)}
  mkdir -p "$dir"/{munge,state,spool,log}
  chmod 755 "$dir"
  runuser -u munge -- test -x "$dir" || {
    echo "local_cluster: the munge user cannot reach $dir (make its parents searchable)" >&2
    return 1
  }
  # munged refuses group/world-writable directories and a key it does not own.
  chown munge:munge "$dir/munge"
  chmod 711 "$dir/munge"  # the socket needs search permission for all
  runuser -u munge -- mungekey --create --keyfile="$dir/munge/munge.key"
  runuser -u munge -- munged --socket="$dir/munge/munge.socket" \
    --key-file="$dir/munge/munge.key" --pid-file="$dir/munge/munged.pid" \
    --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" || return 1
  local_cluster_wait_for "test -s '$dir/munge/munged.pid'" 10 || {
    echo "local_cluster: munged did not start; see $dir/munge/munged.log" >&2
    return 1
  }
  local_cluster_pids+=("$(cat "$dir/munge/munged.pid")")
  # Through the same socket Slurm uses (AuthInfo below): credentials encode and decode.
  munge --socket="$dir/munge/munge.socket" -n | unmunge --socket="$dir/munge/munge.socket" \
    >/dev/null || {
    echo "local_cluster: munge credentials do not round-trip" >&2
    return 1
  }

  local controller_port node_port memory_mb
  controller_port=$(local_cluster_free_port) || return 1
  node_port=$(local_cluster_free_port) || return 1
  # RealMemory must cover what jobs request with --mem-per-cpu; leave 1 GiB to the system.
  memory_mb=$(($(awk '/^MemTotal:/ {print int($2 / 1024)}' /proc/meminfo) - 1024))
  cat >"$dir/slurm.conf" <<EOF
ClusterName=oroventest
SlurmctldHost=localhost
SlurmctldPort=$controller_port
SlurmdPort=$node_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket,cred_expire=${LOCAL_CLUSTER_CRED_EXPIRE:-10}
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
KillWait=10
MinJobAge=600
SlurmdParameters=config_overrides
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory_mb State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$dir/slurm.conf
  # In the foreground (-D) behind &, so that $! is the daemon itself.
  slurmctld -D -i -f "$SLURM_CONF" >"$dir/log/slurmctld.stderr" 2>&1 &
  local_cluster_pids+=($!)
  slurmd -D -N localhost -f "$SLURM_CONF" >"$dir/log/slurmd.stderr" 2>&1 &
  local_cluster_pids+=($!)
  local_cluster_wait_for "sinfo -h -n localhost -o %t | grep -qx idle" 30 || {
    echo "local_cluster: node localhost not idle after 30 s; logs in $dir/log" >&2
    sinfo >&2 || true
    return 1
  }
}

local_cluster_stop() {
  local pid
  for pid in "${local_cluster_pids[@]}"; do
    kill -TERM "$pid" 2>/dev/null || true
  done
  for pid in "${local_cluster_pids[@]}"; do
    # munged is not our child (it daemonised), so `wait` cannot reap it: poll its pid instead.
    for _ in $(seq 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.2
    done
    if kill -0 "$pid" 2>/dev/null; then
      echo "local_cluster: pid $pid still alive after SIGTERM, sending SIGKILL" >&2
      kill -KILL "$pid" 2>/dev/null || true
    fi
    wait "$pid" 2>/dev/null || true
  done
  local_cluster_pids=()
}
