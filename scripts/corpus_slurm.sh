#!/usr/bin/env bash
# One corpus shard per Slurm array task; merge the shards when the array is done:
#   sbatch --array=1-4 scripts/corpus_slurm.sh build/corpus out/corpus
#   build/app/cli/glissade-cli bench --merge out/corpus/shard_*.jsonl
#SBATCH --job-name=glissade-corpus
#SBATCH --cpus-per-task=2
#SBATCH --output=glissade-corpus-%a.log
set -euo pipefail
corpus=${1:?corpus folder}
out=${2:?output folder}
mkdir -p "$out"
exec build/app/cli/glissade-cli bench --corpus "$corpus" --half "${HALF:-all}" \
  --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" \
  --jsonl "$out/shard_${SLURM_ARRAY_TASK_ID}.jsonl"
