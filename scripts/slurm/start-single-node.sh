#!/usr/bin/env bash
# Start a single-node Slurm cluster (controller and compute daemon on this host) without
# systemd, for CI and for trying `roadgrip sweep --slurm` on a workstation. Needs root.
# Installs the Debian packages slurmctld, slurmd, slurm-client and munge when missing.
# Idempotent: a cluster that already answers is left as it is.
# Usage: scripts/slurm/start-single-node.sh   (exit 0 when the node is idle and ready)
set -euo pipefail

log() { echo "slurm-single-node: $*"; }

if [ "$(id -u)" -ne 0 ]; then
  log "must run as root (it installs packages and starts daemons)"; exit 1
fi
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null \
   || ! command -v sbatch >/dev/null || ! command -v munged >/dev/null; then
  log "installing slurmctld slurmd slurm-client munge"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurmctld slurmd slurm-client munge >/dev/null
fi

if scontrol ping 2>/dev/null | grep -q "is UP" && sinfo -h -o %T 2>/dev/null | grep -Eq "idle|mixed|alloc"; then
  log "already running: $(sinfo -h -o '%N %T %c CPUs')"; exit 0
fi

# --- munge: the authentication Slurm's daemons and clients share --------------------------
mkdir -p /etc/munge /var/lib/munge /var/log/munge /run/munge
if [ ! -s /etc/munge/munge.key ]; then
  if command -v mungekey >/dev/null; then mungekey --create --keyfile=/etc/munge/munge.key
  else dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none; fi
fi
chown -R munge:munge /etc/munge /var/lib/munge /var/log/munge /run/munge
chmod 0700 /etc/munge && chmod 0400 /etc/munge/munge.key
if ! pgrep -x munged >/dev/null; then
  runuser -u munge -- /usr/sbin/munged
fi
munge -n | unmunge >/dev/null || { log "munge does not authenticate"; exit 1; }

# --- slurm.conf: this host as controller and the only node ---------------------------------
HOST=$(hostname -s)
# The node line as slurmd sees the hardware: a mismatch would drain the node.
NODE_LINE=$(slurmd -C | head -n 1)
mkdir -p /etc/slurm /var/spool/slurmctld /var/spool/slurmd /var/log/slurm
cat > /etc/slurm/slurm.conf <<CONF
# Written by scripts/slurm/start-single-node.sh
ClusterName=roadgrip
SlurmctldHost=${HOST}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
# No cgroups in containers: Linux process tracking, no task binding, CPUs as the resource.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
SlurmdTimeout=300
${NODE_LINE} State=UNKNOWN
PartitionName=debug Nodes=${HOST} Default=YES MaxTime=INFINITE State=UP
CONF

pgrep -x slurmctld >/dev/null || slurmctld
pgrep -x slurmd >/dev/null || slurmd

# --- wait until the controller answers and the node is idle --------------------------------
for _ in $(seq 1 60); do
  if scontrol ping 2>/dev/null | grep -q "is UP"; then break; fi
  sleep 1
done
scontrol ping | grep -q "is UP" || { log "slurmctld does not answer (see /var/log/slurm/slurmctld.log)"; exit 1; }
for i in $(seq 1 60); do
  STATE=$(sinfo -h -n "$HOST" -o %T 2>/dev/null | head -n 1)
  case "$STATE" in
    idle|mixed|allocated) log "ready: $(sinfo -h -o '%N %T %c CPUs')"; exit 0 ;;
    down*|drain*|unknown*) [ "$i" -gt 5 ] && scontrol update nodename="$HOST" state=resume 2>/dev/null || true ;;
  esac
  sleep 1
done
log "node $HOST is not idle: $(sinfo -h -o '%N %T %E' 2>&1) (see /var/log/slurm/slurmd.log)"
exit 1
