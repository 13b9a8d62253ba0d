#!/usr/bin/env bash
# Renders SCENE as N tiles on a Slurm cluster, then merges them, from a login node:
#   scripts/cluster/slurm-submit.sh N SCENE PARTS_DIR OUT.exr|OUT.png [glint render flags...]
# e.g. scripts/cluster/slurm-submit.sh 16 /shared/scenes/city.gltf /shared/parts/city city.exr \
#        --res 3840x2160 --spp 1024 --integrator path
# Paths must be on a shared file system. Prints the two job ids.
set -euo pipefail

if [ $# -lt 4 ]; then
  echo "usage: $0 N SCENE PARTS_DIR OUT.exr|OUT.png [glint render flags...]" >&2
  exit 2
fi
tiles=$1 scene=$2 parts=$3 out=$4
shift 4
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$parts"
rm -f "$parts"/part_*.exr  # Parts of an earlier run must not be merged with this one's.
render=$(sbatch --parsable --array=0-$((tiles - 1)) "$here/slurm-render.sh" "$scene" "$parts" "$@")
merge=$(sbatch --parsable --dependency=afterok:"${render%%;*}" "$here/slurm-merge.sh" "$parts" "$out")
echo "render array job $render, merge job $merge"
