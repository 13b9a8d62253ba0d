#!/usr/bin/env bash
# A real, one-node Slurm cluster on this machine: munged, slurmctld and slurmd started from a
# scratch folder with a generated slurm.conf (loopback only, ports of their own), then
# scripts/cluster/slurm-submit.sh renders a scene as an array of tasks and a dependent merge
# job, whose frame must equal a full render bit for bit. The daemons are stopped on every exit
# path, and the test fails if any of its processes is left. Skipped (exit 77) without the
# Debian packages (slurm-wlm, munge) or root. What it does not prove: several nodes, and a
# shared file system between them (see docs/farm.md).
# Usage: slurm_test.sh GLINT SOURCE_DIR WORK_DIR
set -uo pipefail
# shellcheck source=../app/cli_helpers.sh
source "$(dirname "$0")/../app/cli_helpers.sh" "$@"

for tool in munged slurmctld slurmd sbatch squeue sinfo; do
  if ! command -v "$tool" >/dev/null && [ ! -x "/usr/sbin/$tool" ]; then
    echo "SKIP: $tool is not installed (Debian packages slurm-wlm and munge)"
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP: the daemons of a one-node cluster need root here"
  exit 77
fi
export PATH=$PATH:/usr/sbin

# Unix socket paths must stay short: the daemons' folder lives in /tmp, named for this run.
cluster=$(mktemp -d /tmp/glint-slurm.XXXXXX)
chmod 755 "$cluster"
mkdir -p "$cluster/state" "$cluster/spool"
port=$((20000 + RANDOM % 20000))

stop_cluster() {
  local name pid
  for name in slurmd slurmctld munged; do
    pid=$(cat "$cluster/$name.pid" 2>/dev/null) || continue
    kill "$pid" 2>/dev/null
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  # Job steps that outlived their daemon.
  pkill -9 -f "slurmstepd.*glintnode" 2>/dev/null
}
leftovers() { pgrep -a -f "$cluster" | grep -v pgrep; }
on_exit() {
  local status=$?
  stop_cluster
  sleep 0.5
  if leftovers >/dev/null; then
    echo "FAIL: processes left behind: $(leftovers)"
    status=1
  fi
  echo "after: $(pgrep -c -f 'munged|slurmctld|slurmd|slurmstepd' || true) cluster daemons running"
  rm -rf "$cluster"
  exit "$status"
}
trap on_exit EXIT
echo "before: $(pgrep -c -f 'munged|slurmctld|slurmd' || true) cluster daemons running"

dd if=/dev/urandom of="$cluster/munge.key" bs=1024 count=1 status=none
chmod 400 "$cluster/munge.key"
munged --force --key-file="$cluster/munge.key" --socket="$cluster/munge.socket" \
  --pid-file="$cluster/munged.pid" --log-file="$cluster/munged.log" \
  --seed-file="$cluster/munged.seed" || { fail "munged did not start: $(tail -3 "$cluster/munged.log")"; exit 1; }

cat >"$cluster/slurm.conf" <<CONF
ClusterName=glinttest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$cluster/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SlurmdParameters=config_overrides
MpiDefault=none
ReturnToService=2
StateSaveLocation=$cluster/state
SlurmdSpoolDir=$cluster/spool
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
SlurmctldLogFile=$cluster/slurmctld.log
SlurmdLogFile=$cluster/slurmd.log
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
# slurm-render.sh asks for 4 CPUs a task; config_overrides lets this node promise 8.
NodeName=glintnode NodeAddr=127.0.0.1 CPUs=8 State=UNKNOWN
PartitionName=glint Nodes=glintnode Default=YES MaxTime=INFINITE State=UP OverSubscribe=YES
CONF
export SLURM_CONF=$cluster/slurm.conf
slurmctld -c || { fail "slurmctld did not start: $(tail -5 "$cluster/slurmctld.log")"; exit 1; }
slurmd -N glintnode || { fail "slurmd did not start: $(tail -5 "$cluster/slurmd.log")"; exit 1; }
ready=""
for _ in $(seq 150); do
  if sinfo -h -N -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then ready=1; break; fi
  sleep 0.2
done
[ -n "$ready" ] && pass || { fail "the node never became idle: $(sinfo -N 2>&1; tail -5 "$cluster/slurmd.log")"; exit 1; }

# The frame, by the cluster: 3 tiles and the merge that waits for them.
scene=$src/scenes/cornell_box.gltf
settings=(--res 64x36 --integrator path --max-depth 3 --spp 2 --seed 5)
"$glint" render "$scene" -o full.exr "${settings[@]}" -q || fail "full render failed"
submitted=$(GLINT=$glint bash "$src/scripts/cluster/slurm-submit.sh" 3 "$scene" "$work/parts" \
  "$work/frame.exr" "${settings[@]}" 2>&1)
echo "$submitted"
merge=$(grep -oE 'merge job [0-9]+' <<<"$submitted" | awk '{print $3}')
render=$(grep -oE 'render array job [0-9]+' <<<"$submitted" | awk '{print $4}')
[ -n "$merge" ] && [ -n "$render" ] && pass || { fail "slurm-submit.sh: $submitted"; exit 1; }
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$render,$merge" 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -j "$render,$merge" 2>/dev/null)" ] && pass || fail "jobs still queued: $(squeue)"
logs() { for f in "$work"/glint-*.log; do echo "--- $f"; tail -5 "$f"; done; tail -5 "$cluster/slurmctld.log"; }
[ "$(ls "$work"/parts/part_*.exr 2>/dev/null | wc -l)" -eq 3 ] && pass ||
  fail "the array did not write 3 parts: $(logs)"
if [ -f frame.exr ]; then
  idiff -fail 0 -failpercent 0 -hardfail 0 -warn 0 full.exr frame.exr >/dev/null 2>&1 && pass ||
    fail "the cluster's frame differs from the full render"
else
  fail "the merge job wrote no frame: $(logs)"
fi

# A job that fails makes the merge never run, and says why in its log.
submitted=$(GLINT=$glint bash "$src/scripts/cluster/slurm-submit.sh" 2 "$src/tests/data/gltf/bad/invalid_json.gltf" \
  "$work/bad_parts" "$work/bad.exr" --res 16x9 2>&1)
bad_render=$(grep -oE 'render array job [0-9]+' <<<"$submitted" | awk '{print $4}')
bad_merge=$(grep -oE 'merge job [0-9]+' <<<"$submitted" | awk '{print $3}')
for _ in $(seq 300); do
  state=$(squeue -h -j "$bad_render" -o '%T' 2>/dev/null)
  [ -z "$state" ] && break
  sleep 0.2
done
[ ! -e bad.exr ] && pass || fail "a frame was merged from failed renders"
grep -qs "invalid_json.gltf" "$work"/glint-render-"$bad_render"_*.log && pass ||
  fail "the failed task's log does not name the file: $(logs)"
# The merge waits on a dependency that can never be met: cancel it, as a user would.
[ -n "$bad_merge" ] && scancel "$bad_merge" 2>/dev/null
finish
