#!/usr/bin/env bash
# End-to-end test of the Slurm recipe on a real single-node cluster on this machine:
# installs Debian's slurm-wlm and munge when missing, starts munged (unless one runs),
# slurmctld and slurmd from a throw-away configuration, submits a sweep as a 4-task array
# with its merge (scripts/slurm/submit.sh), waits, and checks that the merged files equal a
# single-process run of the same sweep byte for byte. Stops only the daemons it started.
#
#   scripts/slurm/test_local_cluster.sh        (as root; after cargo build --release)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
sweep_bin="$root/target/release/sweep"
[ -x "$sweep_bin" ] || { echo "build first: cargo build --release --bin sweep" >&2; exit 1; }
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null
fi

work=$(mktemp -d /tmp/quadsim-slurm.XXXXXX)
started=()
cleanup() {
  for pid in "${started[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${started[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  rm -rf "$work"
}
trap cleanup EXIT

# munge: the key the package made, the daemon as the munge user.
if [ ! -s /etc/munge/munge.key ]; then
  (command -v mungekey >/dev/null && mungekey --create --keyfile=/etc/munge/munge.key) ||
    dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key status=none
  chown munge:munge /etc/munge/munge.key && chmod 400 /etc/munge/munge.key
fi
if ! pgrep -x munged >/dev/null; then
  mkdir -p /run/munge /var/log/munge /var/lib/munge && chown munge:munge /run/munge /var/log/munge /var/lib/munge
  runuser -u munge -- /usr/sbin/munged
  for _ in $(seq 50); do [ -s /run/munge/munged.pid ] && break; sleep 0.1; done
  started+=("$(cat /run/munge/munged.pid)")
fi

host=$(hostname)
mkdir -p "$work/state" "$work/spool" "$work/log"
conf="$work/slurm.conf"
cat > "$conf" <<CONF
ClusterName=quadsim
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$conf"
/usr/sbin/slurmctld -f "$conf"
for _ in $(seq 100); do [ -s "$work/slurmctld.pid" ] && break; sleep 0.1; done
started+=("$(cat "$work/slurmctld.pid")")
/usr/sbin/slurmd -f "$conf"
for _ in $(seq 100); do [ -s "$work/slurmd.pid" ] && break; sleep 0.1; done
started+=("$(cat "$work/slurmd.pid")")
for _ in $(seq 100); do sinfo -h -o %t 2>/dev/null | grep -q idle && break; sleep 0.2; done
sinfo -h -o "%P %t %D" | grep -q idle || { echo "the node did not come up:" >&2; cat "$work/log/"*.log >&2; exit 1; }

cat > "$work/sweep.toml" <<'TOML'
scenario = "hover_step"
runs = 16
seed = 5
models = ["full"]

[[vary]]
parameter = "airframe.mass_scale"
distribution = { normal = { mean = 1.0, std = 0.1, min = 0.7, max = 1.3 } }

[[vary]]
parameter = "initial.roll_deg"
distribution = { uniform = { min = -10, max = 10 } }
TOML
t0=$(date +%s.%N)
QUADSIM_SWEEP="$sweep_bin" "$root/scripts/slurm/submit.sh" "$work/sweep.toml" 4 "$work/cluster"
for _ in $(seq 600); do
  [ -z "$(squeue -h -o %i)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -o %i)" ] || { echo "jobs still queued after 2 min:" >&2; squeue >&2; exit 1; }
t1=$(date +%s.%N)
"$sweep_bin" "$work/sweep.toml" --quiet --out "$work/single" >/dev/null
for f in sweep.runs.csv sweep.runs.parquet sweep.summary.md; do
  if ! cmp -s "$work/single/$f" "$work/cluster/$f"; then
    echo "FAIL: $f from the 4-task array and merge differs from one process" >&2
    ls -la "$work/cluster" >&2; cat "$work/cluster"/slurm-*.out >&2 || true
    exit 1
  fi
done
echo "slurm: 4-task array and merge finished in $(awk "BEGIN { printf \"%.1f\", $t1 - $t0 }") s; the merged files equal one process's byte for byte"
