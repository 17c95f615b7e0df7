#!/usr/bin/env bash
# A study as a Slurm job array: every array task runs one shard (entrobot reads the shard
# from SLURM_ARRAY_TASK_ID / _MIN / _COUNT), and a merge job, submitted with a dependency
# on the whole array, joins the shards into the files a single-machine run writes.
#
# Submit it (not with sbatch: it submits itself) from the directory where results go:
#
#   ENTROBOT=/path/to/entrobot SHARDS=16 TRIALS=100000 RUNS=20 SEED=1 OUT=study \
#     bash scripts/slurm/study.sbatch
#
# Every variable is optional (defaults below). Extra study flags (e.g. --config FILE) go in
# STUDY_ARGS. An interrupted task is finished with `entrobot study --resume OUT/shard-I-of-N`;
# the merge refuses missing, duplicate or mismatched shards.
#SBATCH --job-name=entrobot-study
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail

ENTROBOT=${ENTROBOT:-entrobot}
SHARDS=${SHARDS:-4}
TRIALS=${TRIALS:-1000}
RUNS=${RUNS:-20}
SEED=${SEED:-1}
OUT=${OUT:-study}
STUDY_ARGS=${STUDY_ARGS:-}
CPUS=${CPUS:-1}

if [[ "${1:-}" == "--task" ]]; then
  # One array task: its shard goes to OUT/shard-I-of-N.
  # shellcheck disable=SC2086
  exec "$ENTROBOT" study --trials "$TRIALS" --runs "$RUNS" --seed "$SEED" \
    --threads "${SLURM_CPUS_PER_TASK:-$CPUS}" --out "$OUT" $STUDY_ARGS
fi
if [[ "${1:-}" == "--merge" ]]; then
  shards=()
  for i in $(seq 1 "$SHARDS"); do shards+=("$OUT/shard-$i-of-$SHARDS"); done
  exec "$ENTROBOT" merge "${shards[@]}" --out "$OUT/merged"
fi

# Submit the array, then the merge after every task of it has succeeded.
export ENTROBOT SHARDS TRIALS RUNS SEED OUT STUDY_ARGS CPUS
array=$(sbatch --parsable --array="1-$SHARDS" --cpus-per-task="$CPUS" \
  --export=ALL "$0" --task)
array=${array%%;*}
merge=$(sbatch --parsable --dependency="afterok:$array" --job-name=entrobot-merge \
  --output="slurm-%x-%j.out" --export=ALL "$0" --merge)
merge=${merge%%;*}
echo "array job $array ($SHARDS shards), merge job $merge -> $OUT/merged"
