#!/usr/bin/env bash
# One shard of a dpc_campaign Monte Carlo campaign per task of a Slurm job array.
#
#   sbatch --array=0-99 campaign-array.sbatch DPC_CAMPAIGN SHARDS_DIR [dpc_campaign options...]
#   # once every task has completed:
#   DPC_CAMPAIGN merge --out CAMPAIGN_DIR SHARDS_DIR/*
#
# The array's size is the number of shards: task I runs `--shard I/N` with N the array's task
# count and writes SHARDS_DIR/I/runs.csv. To rerun single tasks of an earlier array, give N
# in DPC_CAMPAIGN_SHARDS: sbatch --array=17,42 --export=ALL,DPC_CAMPAIGN_SHARDS=100 ...
# The options (--runs, --seed, --config, --steps, --precision) must be the same in every
# task; the merge refuses shards of different campaigns. Each task flies its runs on
# --cpus-per-task threads.
#SBATCH --job-name=dpc-campaign
#SBATCH --cpus-per-task=1
#SBATCH --output=dpc-campaign-%A_%a.out
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "campaign-array.sbatch: usage: sbatch --array=0-(N-1) campaign-array.sbatch DPC_CAMPAIGN SHARDS_DIR [dpc_campaign options...]" >&2
  exit 2
fi
exe=$1 shards_dir=$2
shift 2
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "campaign-array.sbatch: not a job array task (submit with sbatch --array=0-(N-1))" >&2
  exit 2
fi
# By default the shard count comes from the array itself, so that the two cannot disagree;
# that holds only for an array of 0..N-1 in steps of 1.
task=${SLURM_ARRAY_TASK_ID}
if [ -n "${DPC_CAMPAIGN_SHARDS:-}" ]; then
  count=${DPC_CAMPAIGN_SHARDS}
  if ! [[ "${count}" =~ ^[1-9][0-9]*$ ]] || [ "${task}" -ge "${count}" ]; then
    echo "campaign-array.sbatch: task ${task} is not a shard of DPC_CAMPAIGN_SHARDS='${count}' (needs 0 <= task < N)" >&2
    exit 2
  fi
else
  count=${SLURM_ARRAY_TASK_COUNT}
  if [ "${SLURM_ARRAY_TASK_MIN}" != 0 ] || [ "${SLURM_ARRAY_TASK_MAX}" != $((count - 1)) ]; then
    echo "campaign-array.sbatch: the array is ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX} with ${count} tasks;" \
      "it must be --array=0-$((count - 1)) (one task per shard), or DPC_CAMPAIGN_SHARDS must give the shard count" >&2
    exit 2
  fi
fi
exec "${exe}" --threads "${SLURM_CPUS_PER_TASK:-1}" "$@" \
  --shard "${task}/${count}" --out "${shards_dir}/${task}"
