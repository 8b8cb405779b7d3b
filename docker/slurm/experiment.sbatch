#!/bin/bash
# An experiment as a Slurm job array: array task i plays shard i of N
# (`hamr-manager run-shard`) and writes its bundle to OUT/shard-<i>-of-<N>;
# then import the bundles into a manager (`hamrctl experiment import
# OUT/shard-*`, docs/cluster.md). The array must be 0-(N-1):
#
#   sbatch --array=0-9 docker/slurm/experiment.sbatch PLAN.json OUT
#
# PLAN.json and OUT must be on a file system every node sees. The programs
# come from HAMR_MANAGER (default: hamr-manager on PATH, which finds
# hamr-sim and hamr-agent next to itself); with the image on a cluster
# that runs containers through Apptainer, for instance:
#   HAMR_MANAGER="apptainer exec hamr.sif hamr-manager" sbatch ...
# Add %K after the array (--array=0-9%4) to run at most K shards at once.
# Shards on one node lease disjoint UDP port ranges by their index
# (run-shard's default --port-base, docs/bundles.md).
#SBATCH --job-name=hamr-experiment
#SBATCH --cpus-per-task=2
#SBATCH --output=hamr-experiment-%A_%a.out
set -euo pipefail

if (($# != 2)); then
  echo "usage: sbatch --array=0-(N-1) $0 PLAN.json OUT" >&2
  exit 2
fi
plan=$1
out=$2
if [[ -z ${SLURM_ARRAY_TASK_ID:-} ]]; then
  echo "experiment.sbatch: not an array task; submit with --array=0-(N-1)" >&2
  exit 2
fi
# N is the array's size, 0-(N-1) (an array of other indices would leave
# shards out), or HAMR_SHARDS to play some shards of N again:
#   HAMR_SHARDS=10 sbatch --array=3,7 docker/slurm/experiment.sbatch PLAN.json OUT
if [[ -n ${HAMR_SHARDS:-} ]]; then
  shards=$HAMR_SHARDS
  if ! [[ $shards =~ ^[1-9][0-9]*$ ]] || ((SLURM_ARRAY_TASK_MAX >= shards)); then
    echo "experiment.sbatch: HAMR_SHARDS=$shards does not cover the array's" \
         "$SLURM_ARRAY_TASK_MIN-$SLURM_ARRAY_TASK_MAX" >&2
    exit 2
  fi
else
  shards=$((SLURM_ARRAY_TASK_MAX + 1))
  if ((SLURM_ARRAY_TASK_MIN != 0 || SLURM_ARRAY_TASK_COUNT != shards)); then
    echo "experiment.sbatch: the array must be 0-(N-1), got" \
         "$SLURM_ARRAY_TASK_MIN-$SLURM_ARRAY_TASK_MAX with $SLURM_ARRAY_TASK_COUNT tasks" \
         "(HAMR_SHARDS=N to play some shards of N)" >&2
    exit 2
  fi
fi
shard=$SLURM_ARRAY_TASK_ID

mkdir -p "$out"
read -r -a manager <<<"${HAMR_MANAGER:-hamr-manager}"
exec "${manager[@]}" run-shard --plan "$plan" --shard "$shard" --of "$shards" \
    --out "$out/shard-$shard-of-$shards"
