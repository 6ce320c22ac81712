#!/bin/bash
# ahcsim sweep as a Slurm job array: array task K (of N) runs shard K/N of the sweep into
# OUTDIR/shard-K; when all tasks are done, `ahcsim merge` combines the shards into exactly the
# table an unsharded run writes (docs/sweep.md, "Slurm").
#
#   sbatch --array=0-7 scenarios/slurm/sweep.sbatch SWEEP.toml OUTDIR
#   # then, once the array has finished (or as a dependent job):
#   ahcsim merge OUTDIR/shard-* -o OUTDIR/merged
#   sbatch --dependency=afterok:<array job id> --wrap "ahcsim merge OUTDIR/shard-* -o OUTDIR/merged"
#
# Each task uses the CPUs Slurm gives it (-j $SLURM_CPUS_PER_TASK). The ahcsim binary is
# $AHCSIM if set, else `ahcsim` on PATH, else build/bin/ahcsim in the submit directory. A task
# that is cancelled or killed resumes where it stopped when resubmitted (finished cases are
# skipped).
#SBATCH --job-name=ahcsim-sweep
#SBATCH --array=0-1
#SBATCH --cpus-per-task=2
#SBATCH --output=ahcsim-sweep-%A_%a.out
set -euo pipefail

sweep=${1:?usage: sbatch [--array=0-N] sweep.sbatch SWEEP.toml OUTDIR}
out=${2:?usage: sbatch [--array=0-N] sweep.sbatch SWEEP.toml OUTDIR}
: "${SLURM_ARRAY_TASK_ID:?run this script with sbatch --array}"

if [ -n "${AHCSIM:-}" ]; then
  ahcsim=$AHCSIM
elif command -v ahcsim > /dev/null; then
  ahcsim=$(command -v ahcsim)
else
  ahcsim=${SLURM_SUBMIT_DIR:-.}/build/bin/ahcsim
fi

# Shards are 1-based and follow the array index from its first value (--array=0-N or 1-N).
k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0} + 1))
n=${SLURM_ARRAY_TASK_COUNT:?}
echo "ahcsim sweep $sweep: shard $k/$n on $(hostname -s), ${SLURM_CPUS_PER_TASK:-1} CPUs"
exec "$ahcsim" sweep "$sweep" --shard "$k/$n" -j "${SLURM_CPUS_PER_TASK:-1}" -o "$out/shard-$k" \
  --quiet
