#!/bin/bash
# One campaign as a job array of independent parts, for clusters without MPI or with short queues for
# small jobs (docs/cluster.md). Each element runs part K of N (the impacts whose id % N == K - 1) on
# the cores of one node; once all are complete, merge them:
#   jobid=$(sbatch --parsable array-campaign.sbatch CAMPAIGN.toml)
#   sbatch --dependency=afterok:$jobid --wrap "splash-calibrate merge CAMPAIGN.toml --parts 16"
# An element stopped by a time limit is completed by resubmitting it (sbatch --array=K ...).
#SBATCH --job-name=splash-part
#SBATCH --array=1-16
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=8
#SBATCH --time=02:00:00
#SBATCH --signal=TERM@120         # SIGTERM before the limit: the impacts in flight finish and are written
#SBATCH --output=%x-%A-%a.log
set -euo pipefail
campaign="${1:?usage: sbatch array-campaign.sbatch CAMPAIGN.toml}"
# Every part pours or loads the packings the campaign names: pour them once beforehand into a cache on a
# shared file system (splash-calibrate run --packings-only CAMPAIGN.toml), or each part pours its own.
splash-calibrate run --resume --threads "$SLURM_CPUS_PER_TASK" \
  --part "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" "$campaign"
