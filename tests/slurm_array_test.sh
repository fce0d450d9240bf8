#!/usr/bin/env bash
# The accuracy study as a Slurm job array on a single-node cluster brought up from Debian's packages
# (scripts/setup.sh --slurm): munged, slurmctld and slurmd on localhost, each with its key, state,
# spool, logs and ports in this test's own folder. scripts/accuracy_cost.py plans two points of the
# LNEC study for 0.02 simulated seconds, the slurm_array.sh it writes is submitted as it is, the test
# waits for both array tasks and collects the study: both points completed, each run by its own task.
#   tests/slurm_array_test.sh FLUME      (exit 77 where Slurm or munge is not installed, or where no
#                                         cgroup file system is mounted)
set -euo pipefail
flume="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
repo="$(cd "$(dirname "$0")/.." && pwd)"
for tool in munged munge slurmctld slurmd sbatch squeue sinfo; do
  if ! command -v "$tool" > /dev/null; then
    echo "slurm test: $tool is not installed (scripts/setup.sh --slurm)"
    exit 77
  fi
done
# Slurm 22.05's slurmd needs a cgroup file system even with proctrack/linuxproc and task/none; a chroot
# without /sys (as ../shared/tools/fresh-check's tree) has none, and the cluster cannot come up there.
if ! grep -qs " /sys/fs/cgroup " /proc/mounts; then
  echo "slurm test: slurmd cannot run here: no cgroup file system is mounted at /sys/fs/cgroup"
  exit 77
fi
work="$(mktemp -d)"
stop_cluster() {
  local rc=$?
  if [[ $rc -ne 0 ]]; then
    for log in "$work"/log/*.log "$work"/munge/munged.log "$work"/study/slurm_*.out; do
      [[ -f $log ]] && { echo "--- $log"; tail -20 "$log"; }
    done
  fi
  for pid in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
    [[ -f $pid ]] && kill "$(cat "$pid")" 2> /dev/null || true
  done
  sleep 1
  rm -rf "$work"
  exit $rc
}
trap stop_cluster EXIT
mkdir -p "$work"/{munge,state,spool,log}
chmod 700 "$work/munge"
head -c 1024 /dev/urandom > "$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
# --force: munged refuses to start as root or with its key outside /etc/munge otherwise.
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/seed"
read -r ctld_port slurmd_port < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
user="$(id -un)"
cat > "$work/slurm.conf" <<EOF
ClusterName=coflume_test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
SlurmUser=$user
SlurmdUser=$user
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=flume Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$work/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N localhost
for _ in $(seq 60); do
  [[ "$(sinfo -h -o %t 2> /dev/null)" == idle ]] && break
  sleep 1
done
[[ "$(sinfo -h -o %t)" == idle ]] || { echo "slurm test: the node did not come up"; exit 1; }

study="$work/study"
/usr/bin/python3 "$repo/scripts/accuracy_cost.py" plan --study "$study" --base repulsive_corrected \
  --only res_H10 res_H15 --end-time 0.02 --threads 1 --flume "$flume" --slurm-time 0:10:00 > /dev/null
grep -q -- "--array=1-2" "$study/slurm_array.sh"
job="$(sbatch --parsable "$study/slurm_array.sh")"
for _ in $(seq 300); do
  [[ -z "$(squeue -h -j "$job" 2> /dev/null)" ]] && break
  sleep 1
done
[[ -z "$(squeue -h -j "$job")" ]] || { echo "slurm test: job $job still queued or running after 300 s"; exit 1; }
# Each array task ran its own line of commands.txt (the point's log names its run folder).
for task in 1 2; do
  test -f "$study/slurm_${job}_${task}.out"
done
for point in res_H10 res_H15; do
  grep -q '"status": "completed"' "$study/$point/run/manifest.json"
done
/usr/bin/python3 "$repo/scripts/accuracy_cost.py" collect --study "$study" --base repulsive_corrected \
  --only res_H10 res_H15 --end-time 0.02 --store none > /dev/null 2>&1
/usr/bin/python3 - "$study/results.json" <<'EOF'
import json, sys
results = {r["name"]: r for r in json.load(open(sys.argv[1]))}
assert sorted(results) == ["res_H10", "res_H15"], sorted(results)
for name, r in results.items():
    assert r["status"] == "completed" and r["steps"] > 0, (name, r["status"], r.get("steps"))
EOF
echo "slurm test: the study's two points ran as tasks 1 and 2 of array job $job and were collected"
