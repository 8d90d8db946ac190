#!/usr/bin/env bash
# A one-node Slurm cluster on this machine for as long as a command runs:
#
#   tools/slurm/local_cluster.sh [-- ] COMMAND [ARGS...]
#
# As root on Debian 12 with `slurm-wlm` and `munge` installed (tools/setup.sh
# installs them), it starts munged, slurmctld and slurmd with every path (key,
# sockets, spool, state, logs, pid files, slurm.conf) in a fresh temporary
# folder, exports SLURM_CONF so that sbatch, squeue and sinfo talk to that
# cluster, runs COMMAND, stops the three daemons by their pid files and returns
# COMMAND's exit status. Nothing outside the temporary folder is changed, so it
# runs beside a system Slurm or another copy of itself (it picks free ports).
#
# Exit status 77 (CTest's skip) when it cannot run here: not root (nor sudo
# without a password), or Slurm or munge missing -- except under CI=true,
# where that is a failure (status 1), since tools/setup.sh installs them.
# LAGR_SLURM_KEEP=1 keeps the temporary folder (logs) after the command.
set -euo pipefail
if [ "${1:-}" = "--" ]; then shift; fi
if [ $# -eq 0 ]; then
  echo "usage: $0 [--] COMMAND [ARGS...]" >&2
  exit 2
fi

cannot_run() {
  echo "local_cluster: $1" >&2
  if [ "${CI:-}" = "true" ]; then exit 1; fi
  echo "local_cluster: skipped (set CI=true to make this a failure)" >&2
  exit 77
}
if [ "$(id -u)" -ne 0 ]; then
  # As tools/setup.sh does, use sudo where it needs no password.
  if command -v sudo >/dev/null && sudo -n true 2>/dev/null; then
    exec sudo -n --preserve-env "$0" "$@"
  fi
  cannot_run "must run as root, or with sudo (slurmd starts jobs as their user)"
fi
export PATH="$PATH:/usr/sbin"
for program in munged mungekey slurmctld slurmd sbatch squeue sinfo; do
  command -v "$program" >/dev/null || cannot_run "$program not found: install slurm-wlm and munge (tools/setup.sh)"
done
id munge >/dev/null 2>&1 || cannot_run "no user 'munge' (install the munge package)"

dir=$(mktemp -d /tmp/lagr-slurm.XXXXXX)
chmod 755 "$dir"
mkdir -p "$dir/munge" "$dir/spool" "$dir/state" "$dir/log"
chown munge:munge "$dir/munge"
chmod 755 "$dir/munge"  # the socket folder must be searchable by all

# A port nobody listens on, from `base` upwards.
free_port() {
  local p=$1
  while (: </dev/tcp/127.0.0.1/"$p") 2>/dev/null; do p=$((p + 1)); done
  echo "$p"
}
ctld_port=$(free_port $((6817 + RANDOM % 2000 * 2)))
slurmd_port=$(free_port $((ctld_port + 1)))
host=$(hostname -s)

pids=()
stop_cluster() {
  local status=$?
  for pid_file in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    if [ -s "$pid_file" ]; then
      local pid
      pid=$(cat "$pid_file")
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
  done
  if [ "$status" -ne 0 ] || [ "${LAGR_SLURM_KEEP:-}" = "1" ]; then
    echo "local_cluster: logs kept in $dir" >&2
  else
    rm -rf "$dir"
  fi
  exit "$status"
}
trap stop_cluster EXIT
trap 'exit 130' INT TERM

# munge: its own key and socket, run as the munge user (munged refuses keys and
# folders it does not own).
runuser -u munge -- mungekey --create --keyfile="$dir/munge/munge.key"
runuser -u munge -- munged --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed"

cat >"$dir/slurm.conf" <<CONF
ClusterName=lagr-local
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmdSpoolDir=$dir/spool
StateSaveLocation=$dir/state
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"

slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"

# Up when the node is idle (or mixed/allocated: another job already on it).
for _ in $(seq 300); do
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null || true)
  case "$state" in idle* | mixed* | allocated*) break ;; esac
  sleep 0.1
done
case "${state:-}" in
  idle* | mixed* | allocated*) echo "local_cluster: node $host $state (ports $ctld_port/$slurmd_port, $dir)" >&2 ;;
  *)
    echo "local_cluster: the node did not come up (state '${state:-}'); logs:" >&2
    tail -n 20 "$dir"/log/*.log "$dir/munge/munged.log" >&2 || true
    exit 1
    ;;
esac

set +e
"$@"
status=$?
set -e
exit "$status"
