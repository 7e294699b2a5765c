#!/usr/bin/env bash
# A one-node Slurm cluster on localhost for the sweep's Slurm tests (Debian's slurm-wlm and
# munge, run as root): `slurm_cluster.sh start DIR` writes DIR/slurm.conf (state, spool, logs
# and pid files under DIR, proctrack/linuxproc, task/none, select/cons_tres, free ports),
# starts munged (own key and socket), slurmctld and slurmd, and waits until sinfo shows the
# node idle; prints `export SLURM_CONF=...` for the caller. `slurm_cluster.sh stop DIR`
# stops the three daemons by the pids they wrote.
set -euo pipefail
cmd="${1:?usage: $0 start|stop DIR}"
dir="$(cd "${2:?usage: $0 start|stop DIR}" && pwd)"

freePort() {
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

stopAll() {
  for name in slurmd slurmctld munged; do
    local pidfile="$dir/$name.pid"
    [[ -s "$pidfile" ]] || continue
    local pid
    pid="$(cat "$pidfile")"
    if kill "$pid" 2>/dev/null; then
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
    rm -f "$pidfile"
  done
}

writeConf() {
  local cpus ctld slurmd
  cpus="$(nproc)"
  ctld="$(freePort)"
  slurmd="$(freePort)"
  mkdir -p "$dir/state" "$dir/spool" "$dir/log"
  cat >"$dir/slurm.conf" <<CONF
ClusterName=pfslamtest
SlurmctldHost=localhost
SlurmctldPort=$ctld
SlurmdPort=$slurmd
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
KillWait=2
NodeName=localhost CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
}

startDaemons() {
  head -c 1024 /dev/urandom >"$dir/munge.key"
  chmod 600 "$dir/munge.key"
  munged --force --socket="$dir/munge.socket" --key-file="$dir/munge.key" \
    --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munged.seed"
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -i -f "$SLURM_CONF"
  slurmd -f "$SLURM_CONF"
}

waitIdle() {
  for _ in $(seq 300); do
    if [[ "$(sinfo -h -n localhost -o %t 2>/dev/null)" == idle ]]; then return 0; fi
    sleep 0.1
  done
  echo "slurm_cluster: node did not become idle in 30 s; logs in $dir/log" >&2
  sinfo >&2 || true
  return 1
}

case "$cmd" in
  start)
    chmod 700 "$dir"
    writeConf
    startDaemons
    waitIdle || { stopAll; exit 1; }
    echo "export SLURM_CONF=$dir/slurm.conf"
    ;;
  stop) stopAll ;;
  *) echo "usage: $0 start|stop DIR" >&2; exit 2 ;;
esac
