#!/usr/bin/env bash
# A sweep on a Slurm cluster: avalon-sweep under srun, rank 0 hands out the runs and writes the
# results, every other rank simulates (one forked process per run). Submit from the repository:
#
#   sbatch scripts/sweep-slurm.sbatch assets/sweeps/cross_current.toml sweep-output
#
# The repository, the build and the output directory must be on a file system every node sees
# (each rank reads the sweep, scenario and vehicle files; rank 0 alone writes DIR). If the job
# dies or hits its time limit, submit it again with the same arguments: it resumes, skipping the
# runs already in DIR/results.db. Open MPI must be built with Slurm (PMIx) support, as Debian's is.
#SBATCH --job-name=avalon-sweep
#SBATCH --ntasks=65              # 64 workers and rank 0 (which mostly waits)
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=avalon-sweep-%j.log
set -euo pipefail
sweep=${1:?usage: sbatch scripts/sweep-slurm.sbatch SWEEP.toml [OUT_DIR]}
out=${2:-sweep-output}
srun --mpi=pmix build/demo/sweep/avalon-sweep "$sweep" --out "$out"
