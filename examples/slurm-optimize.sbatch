#!/bin/bash
# One sizing search on a SLURM cluster: the search's first-round starts (search.starts of them
# per count combination) run one per rank, rank 0 calibrating first and, once every start is
# done, running the whole search from the ranks' caches (the confirmations on rank 0): the
# result is the one a single process gives. DIR must be on a file system all nodes share (each
# rank writes DIR/cache.rank-R.jsonl there). A job that hit its time limit resumes from the
# caches when submitted again.
#   sbatch examples/slurm-optimize.sbatch designs/ztva-prototype-spec.yaml
#SBATCH --job-name=zgear-optimize
#SBATCH --ntasks=8              # no more than the spec's starts x count combinations is used
#SBATCH --cpus-per-task=2       # an analysis runs its independent steps on two threads
#SBATCH --time=01:00:00
#SBATCH --output=zgear-optimize-%j.log
set -euo pipefail
out=${ZGEAR_OPTIMIZE_OUT:-$HOME/zgear-optimize}
mkdir -p "$out"
srun zgear optimize "$1" --out "$out"
