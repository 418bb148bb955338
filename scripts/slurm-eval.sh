#!/usr/bin/env bash
# A chromaplan eval sweep as a Slurm job array: one array task per shard, then a
# merge job that runs when every shard has succeeded.
#
#   scripts/slurm-eval.sh SHARDS OUTDIR WORLD|DIR... [eval options, e.g. --trials 10 --seed 1]
#
# submits
#   array job  (0..SHARDS-1): chromaplan eval WORLDS... --shard $SLURM_ARRAY_TASK_ID/SHARDS
#                             --json OUTDIR/shard-<i>.json
#   merge job  (afterok):     chromaplan eval merge OUTDIR/shard-*.json
#                             --json OUTDIR/eval.json --report OUTDIR/eval.md
# Every shard gets the same command line, as `eval merge` requires. Slurm logs go
# to OUTDIR/logs/. Environment:
#   CHROMAPLAN  the binary (default build/release/app/chromaplan, made absolute)
#   JOBS        threads per shard (--jobs and --cpus-per-task; default 1)
#   SBATCH_ARGS extra sbatch options for both jobs (partition, time, account...)
# The script itself runs on the login node; it only calls sbatch.
set -euo pipefail

if [ $# -lt 3 ]; then
  sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
shards=$1
outdir=$2
shift 2
case "$shards" in '' | *[!0-9]* | 0) echo "slurm-eval: SHARDS must be a positive integer" >&2; exit 2 ;; esac
command -v sbatch >/dev/null || { echo "slurm-eval: sbatch not found (is this a Slurm login node?)" >&2; exit 2; }

root=$(cd "$(dirname "$0")/.." && pwd)
bin=$(realpath "${CHROMAPLAN:-$root/build/release/app/chromaplan}")
[ -x "$bin" ] || { echo "slurm-eval: $bin is not executable (set CHROMAPLAN)" >&2; exit 2; }
jobs=${JOBS:-1}
mkdir -p "$outdir/logs"
outdir=$(realpath "$outdir")
# The eval arguments, shell-quoted once, so paths with spaces survive sbatch --wrap.
args=$(printf '%q ' "$@")
read -r -a extra <<<"${SBATCH_ARGS:-}"

array=$(sbatch --parsable "${extra[@]}" --job-name=chromaplan-eval --array="0-$((shards - 1))" \
  --cpus-per-task="$jobs" --output="$outdir/logs/shard-%a.out" \
  --wrap="$(printf '%q' "$bin") eval $args --jobs $jobs --shard \$SLURM_ARRAY_TASK_ID/$shards \
--json $(printf '%q' "$outdir")/shard-\$SLURM_ARRAY_TASK_ID.json --force")
array=${array%%;*}
merge=$(sbatch --parsable "${extra[@]}" --job-name=chromaplan-eval-merge --dependency="afterok:$array" \
  --output="$outdir/logs/merge.out" \
  --wrap="$(printf '%q' "$bin") eval merge $(printf '%q' "$outdir")/shard-*.json \
--json $(printf '%q' "$outdir")/eval.json --report $(printf '%q' "$outdir")/eval.md --force")
echo "slurm-eval: array job $array ($shards shards), merge job ${merge%%;*}; results in $outdir/eval.json"
