#!/usr/bin/env bash
# A Slurm controller and node on this machine, in one folder, for the Slurm executor's tests
# (docs/cluster.md). Daemons run as root and are ended by PID.
#   local-slurm.sh start DIR   starts munged, slurmctld, slurmd; prints the SLURM_CONF path
#   local-slurm.sh stop DIR    ends them by PID
set -euo pipefail
cmd="$1"
D="$2"

stop() {
  # First end every job of this test cluster, so no slurmstepd outlives its slurmd.
  if [[ -f "$D/slurm.conf" ]]; then
    SLURM_CONF="$D/slurm.conf" scancel --user="$(id -un)" 2>/dev/null || true
    for _ in $(seq 30); do
      [[ -z "$(SLURM_CONF="$D/slurm.conf" squeue -h -t RUNNING,COMPLETING 2>/dev/null)" ]] && break
      sleep 0.2
    done
  fi
  for pidfile in "$D"/run/slurmd-localhost.pid "$D"/run/slurmctld.pid "$D"/munge/run/munged.pid; do
    [[ -f "$pidfile" ]] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
}

if [[ "$cmd" == stop ]]; then
  stop
  exit 0
fi
[[ "$cmd" == start ]] || { echo "usage: local-slurm.sh start|stop DIR" >&2; exit 2; }

mkdir -p "$D"/{run,log,state,spool,munge/run}
chmod 755 "$D" "$D/munge" "$D/munge/run"
mungekey --create --keyfile="$D/munge/munge.key" --force >/dev/null 2>&1 || mungekey -c -k "$D/munge/munge.key" -f
chmod 600 "$D/munge/munge.key"
munged --key-file="$D/munge/munge.key" --socket="$D/munge/run/munge.socket.2" \
       --pid-file="$D/munge/run/munged.pid" --seed-file="$D/munge/munge.seed" \
       --log-file="$D/log/munged.log" --force

cpus=$(nproc)
cat > "$D/slurm.conf" <<CONF
ClusterName=flutterlab-test
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$D/munge/run/munge.socket.2
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool/slurmd-%n
SlurmctldPidFile=$D/run/slurmctld.pid
SlurmdPidFile=$D/run/slurmd-%n.pid
SlurmctldLogFile=$D/log/slurmctld.log
SlurmdLogFile=$D/log/slurmd-%n.log
SlurmctldPort=16817
SlurmdPort=16818
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$D/slurm.conf"
slurmctld -f "$SLURM_CONF" -i
slurmd -f "$SLURM_CONF" -N localhost
for _ in $(seq 100); do
  if sinfo -h -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then
    echo "$SLURM_CONF"
    exit 0
  fi
  sleep 0.2
done
echo "slurm did not come up; see $D/log" >&2
stop
exit 1
