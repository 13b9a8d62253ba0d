#!/usr/bin/env bash
# Assembles the parts of slurm-render.sh into one frame; submitted by slurm-submit.sh as a job
# that starts only after every render task succeeded (--dependency=afterok:ARRAY_JOB_ID):
#   sbatch --dependency=afterok:1234 scripts/cluster/slurm-merge.sh PARTS_DIR OUT.exr|OUT.png
#SBATCH --job-name=glint-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=glint-merge-%j.log
set -euo pipefail

if [ $# -ne 2 ]; then
  echo "usage: sbatch --dependency=afterok:ARRAY_JOB $0 PARTS_DIR OUT.exr|OUT.png" >&2
  exit 2
fi
# glint merge checks that the parts tile the frame with the same settings, so a missing or stale
# part fails the job with a message instead of producing a wrong image.
"${GLINT:-glint}" merge "$1"/part_*.exr -o "$2"
