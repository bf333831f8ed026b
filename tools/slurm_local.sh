#!/usr/bin/env bash
# A real single-node Slurm on this machine, for trying tools/batch_slurm.sh
# (docs/reliability.md "A real cluster"; CI runs tools/slurm_check.sh on it).
#   tools/slurm_local.sh start    install slurm-wlm and munge (as root) when
#                                 missing, write a one-node config under
#                                 $STRIDER_SLURM_DIR (default /tmp/strider-slurm),
#                                 start munged, slurmctld and slurmd, wait until
#                                 the node is idle; prints the SLURM_CONF to export
#   tools/slurm_local.sh stop     stop them
# The daemons run as root with no cgroups (proctrack/linuxproc, task/none),
# which containers allow. Job credentials live 15 s, not Slurm's 120: a
# requeued job waits that long before it may start again, and on one local
# node nothing needs longer to launch a step.
set -euo pipefail
dir="${STRIDER_SLURM_DIR:-/tmp/strider-slurm}"
conf="$dir/slurm.conf"
cmd="${1:-}"
case "$cmd" in
  start) ;;
  stop)
    for p in slurmd slurmctld munged; do
      [[ "$(cat "/proc/$(cat "$dir/$p.pid" 2>/dev/null)/comm" 2>/dev/null)" == "$p" ]] && kill "$(cat "$dir/$p.pid")" || true
    done
    exit 0
    ;;
  *) sed -n '2,12p' "$0" >&2; exit 2 ;;
esac
[[ $(id -u) -eq 0 ]] || { echo "slurm_local.sh: the daemons run as root here (containers, CI)" >&2; exit 2; }
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  echo "slurm_local.sh: installing slurm-wlm and munge ..." >&2
  { apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends slurm-wlm munge; } >/dev/null
fi
mkdir -p "$dir"/{state,spool,log,munge}
chmod 755 "$dir/munge"  # munged wants the socket's folder searchable by all
host="$(hostname -s)"
cpus="$(nproc)"
mem=$(($(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 512))
cat >"$conf" <<CONF
ClusterName=strider-local
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CryptoType=crypto/munge
AuthInfo=socket=$dir/munge/munge.socket,cred_expire=15
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldPort=6917
SlurmdPort=6918
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
SchedulerType=sched/backfill
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
# Is daemon $1 running from its pid file (the comm check skips a stale pid reused by another process)?
running() { [[ -f "$dir/$1.pid" ]] && [[ "$(cat "/proc/$(cat "$dir/$1.pid")/comm" 2>/dev/null)" == "$1" ]]; }
[[ -f "$dir/munge/munge.key" ]] || { dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 2>/dev/null; chmod 400 "$dir/munge/munge.key"; }
if ! running munged; then
  munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" --pid-file="$dir/munged.pid" \
    --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munge.seed" </dev/null >/dev/null 2>&1
fi
export SLURM_CONF="$conf"
running slurmctld || slurmctld -c </dev/null >/dev/null 2>&1  # daemons keep no handle on our output
running slurmd || slurmd -c </dev/null >/dev/null 2>&1
for ((i = 0; i < 60; i++)); do
  state="$(sinfo -h -n "$host" -o %T 2>/dev/null || true)"
  [[ "$state" == idle* || "$state" == mixed* ]] && { echo "export SLURM_CONF=$conf"; exit 0; }
  sleep 1
done
echo "slurm_local.sh: the node did not come up (state '${state:-?}'; logs in $dir/log/)" >&2
exit 1
