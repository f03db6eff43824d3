#!/bin/bash
# One campaign over MPI ranks (docs/cluster.md). Submit it again after a time limit: --resume
# completes the folder, on whatever number of ranks the new job has.
#   sbatch mpi-campaign.sbatch CAMPAIGN.toml
#SBATCH --job-name=splash-campaign
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=32      # one rank a core: impacts are the unit of work, a rank runs one at a time
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --signal=TERM@120         # SIGTERM two minutes before the limit: the ranks stop taking impacts,
                                  # those in flight finish and rank 0 writes them (SIGKILL comes later)
#SBATCH --output=%x-%j.log
set -euo pipefail
campaign="${1:?usage: sbatch mpi-campaign.sbatch CAMPAIGN.toml}"
# Every rank reads the campaign file; rank 0 alone writes the results folder and the packing cache
# that the file names: both on a file system that outlives the job (the cache is reused next time).
# --resume on a fresh folder runs everything; on a stopped one, what is missing.
srun --kill-on-bad-exit=1 splash-calibrate run --resume --threads "${SLURM_CPUS_PER_TASK:-1}" "$campaign"
