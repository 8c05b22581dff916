#!/usr/bin/env bash
# The report's simulation sweep on a Slurm cluster: a job array of `harness eval --shard K/N
# --records FILE` (one shard per array task), then a job that runs after all of them have
# succeeded and makes the report from their records with `harness report --from-records`.
# Every shard runs the same binary on a shared file system, so the records carry one stamp
# and the merge accepts them; the report is the one `cargo run --release` would write.
#
# Usage, from the workspace root after `cargo build --release`:
#   scripts/slurm-sweep.sh [SEEDS] [SHARDS] [OUT]
#     SEEDS   the half-open seed range (default 0..50, the committed report's)
#     SHARDS  array tasks (default 16)
#     OUT     folder for the records and, under OUT/report, the report (default sweep)
# Extra sbatch options (partition, account, time) go in SBATCH_OPTIONS, for example
#   SBATCH_OPTIONS="--partition=short --time=00:30:00" scripts/slurm-sweep.sh 0..200 32
set -euo pipefail

seeds=${1:-0..50}
shards=${2:-16}
out=${3:-sweep}
harness=${HARNESS:-target/release/harness}
cpus=${CPUS_PER_SHARD:-2}

if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]]; then
    echo "slurm-sweep: SHARDS must be a positive number, got '$shards'" >&2
    exit 2
fi
if [ ! -x "$harness" ]; then
    echo "slurm-sweep: $harness not found: run \`cargo build --release\` first (or set HARNESS)" >&2
    exit 2
fi
command -v sbatch >/dev/null || { echo "slurm-sweep: sbatch not found (is this a Slurm login node?)" >&2; exit 2; }
mkdir -p "$out"
read -r -a extra <<<"${SBATCH_OPTIONS:-}"

array=$(sbatch --parsable "${extra[@]}" --job-name=reuse-sweep --array="0-$((shards - 1))" \
    --cpus-per-task="$cpus" --output="$out/shard-%a.log" \
    --wrap="$harness eval --seeds $seeds --shard \$SLURM_ARRAY_TASK_ID/$shards --jobs $cpus --records $out/shard-\$SLURM_ARRAY_TASK_ID.jsonl")
report=$(sbatch --parsable "${extra[@]}" --job-name=reuse-report --dependency="afterok:$array" \
    --output="$out/report.log" \
    --wrap="$harness report --from-records $out/shard-*.jsonl --out $out/report")
echo "submitted shards as job $array (array 0-$((shards - 1))) and the report as job $report"
echo "the report will be in $out/report; \`$harness eval merge $out/shard-*.jsonl\` prints the success table"
