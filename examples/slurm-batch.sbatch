#!/bin/bash
# A zgear batch on a SLURM cluster: every rank takes the next design (or sizing spec) as it comes
# free, rank 0 writes DIR/summary.csv and summary.json. DIR must be on a file system all nodes
# share (the ranks write their items' outputs and done markers there). A re-submission skips the
# items already finished with unchanged inputs, so a job that hit its time limit is resumed by
# submitting it again.
#   sbatch examples/slurm-batch.sbatch designs/*.yaml
#SBATCH --job-name=zgear-batch
#SBATCH --ntasks=64             # ranks: one item at a time each
#SBATCH --cpus-per-task=1       # zgear's solver is single-threaded in a batch item
#SBATCH --time=02:00:00
#SBATCH --output=zgear-batch-%j.log
set -euo pipefail
out=${ZGEAR_BATCH_OUT:-$HOME/zgear-batch}
mkdir -p "$out"
# srun starts the ranks (OpenMPI built with SLURM/PMIx support); `mpirun -n "$SLURM_NTASKS"`
# works as well where srun is not set up for MPI.
srun zgear batch "$@" --out "$out"
