#!/usr/bin/env bash
# One tile of a frame per Slurm array task; run through slurm-submit.sh, or by hand:
#   sbatch --array=0-7 scripts/cluster/slurm-render.sh SCENE PARTS_DIR [glint render flags...]
# Task I of an array of N renders --tile I/N to PARTS_DIR/part_I.exr. SCENE (with its textures
# and buffers) and PARTS_DIR must be on a file system every node sees, and glint must be on the
# nodes' PATH (or set GLINT=/path/to/glint). Every task must get the same flags and the same
# glint build, or glint merge will refuse the parts.
#SBATCH --job-name=glint-render
#SBATCH --cpus-per-task=4
#SBATCH --output=glint-render-%A_%a.log
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=0-N-1 $0 SCENE PARTS_DIR [glint render flags...]" >&2
  exit 2
fi
scene=$1
parts=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?not in a Slurm job array (submit with sbatch --array=0-N-1)}"
: "${SLURM_ARRAY_TASK_COUNT:?not in a Slurm job array}"
# --array=0-N-1 numbers the tasks 0..N-1, which is what --tile I/N expects.
if [ "${SLURM_ARRAY_TASK_MIN:-0}" -ne 0 ] ||
  [ "${SLURM_ARRAY_TASK_MAX:-0}" -ne $((SLURM_ARRAY_TASK_COUNT - 1)) ]; then
  echo "$0: the array must be 0-$((SLURM_ARRAY_TASK_COUNT - 1)) with no gaps or steps" >&2
  exit 2
fi

threads=()
if [ -n "${SLURM_CPUS_PER_TASK:-}" ]; then threads=(--threads "$SLURM_CPUS_PER_TASK"); fi
mkdir -p "$parts"
"${GLINT:-glint}" render "$scene" -o "$parts/part_${SLURM_ARRAY_TASK_ID}.exr" -q "${threads[@]}" \
  --tile "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" "$@"
