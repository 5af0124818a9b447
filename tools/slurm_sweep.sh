#!/usr/bin/env bash
# A rotorlab sweep (or study) as a SLURM batch job over MPI ranks (docs/sweeps.md):
#   sbatch tools/slurm_sweep.sh configs/sweeps/caradonna_tung_collective.yaml out/ct_sweep
#   sbatch --nodes=4 --ntasks-per-node=16 --cpus-per-task=2 tools/slurm_sweep.sh SWEEP.yaml DIR
#   ROTORLAB_COMMAND=study sbatch tools/slurm_sweep.sh configs/abc/study.yaml out/abc_study
# One MPI rank per task; each rank runs one point at a time with --cpus-per-task OpenMP threads
# (OMP_NUM_THREADS is the rank's allocation). Rank 0 hands out the points, gathers the rows and
# writes DIR/sweep.csv and the plot. DIR should be on a file system all nodes share (a study's
# report needs it; a sweep's table does not, but its point folders and logs then stay on the
# node that ran them). The job's exit code is the sweep's: 0 every point ran, 1 a point failed,
# 2 bad input.
#SBATCH --job-name=rotorlab-sweep
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=8
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=%x-%j.out
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: sbatch tools/slurm_sweep.sh SWEEP.yaml DIR   (ROTORLAB_COMMAND=study for a study)" >&2
  exit 2
fi
file=$1 out=$2
command=${ROTORLAB_COMMAND:-sweep}
case "$command" in sweep|study) ;; *) echo "slurm_sweep.sh: ROTORLAB_COMMAND must be sweep or study, not '$command'" >&2; exit 2;; esac
root=${SLURM_SUBMIT_DIR:-$(cd "$(dirname "$0")/.." && pwd)}
rotorlab=${ROTORLAB:-$root/build/bin/rotorlab}

export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
# srun does not take --cpus-per-task from sbatch (SLURM >= 22.05): pass it on
export SRUN_CPUS_PER_TASK=${SLURM_CPUS_PER_TASK:-1}

# srun starts the ranks through PMIx (Debian's Open MPI is built with it); where the cluster's
# SLURM has no PMIx plugin, use Open MPI's launcher inside the allocation instead:
#   mpirun --map-by ppr:${SLURM_NTASKS_PER_NODE}:node:PE=${SLURM_CPUS_PER_TASK} "$rotorlab" ...
exec srun --mpi=pmix --cpu-bind=cores "$rotorlab" "$command" "$file" -o "$out" --force
