#!/usr/bin/env bash
# One shard of an Isolab tolerance study per array task, or (outside an array) the merge of
# every shard into one summary. installer/slurm/submit.sh submits both; by hand:
#
#   sbatch --array=0-7%4 isolab-tolerance.sbatch shard OUTDIR 8 SAMPLES PROJECT -- TOLERANCE-ARGS…
#   sbatch --dependency=afterok:ARRAYID isolab-tolerance.sbatch merge OUTDIR
#
# A shard task runs
#   isolab tolerance PROJECT --samples SAMPLES --shard $SLURM_ARRAY_TASK_ID/SHARDS
#                    --out OUTDIR/shard-K.jsonl TOLERANCE-ARGS…
# (SHARDS is given, not taken from SLURM_ARRAY_TASK_COUNT, so that re-running only some array
# tasks, e.g. --array=3,5, keeps the split). The merge task writes OUTDIR/summary.json and
# OUTDIR/summary.txt; when samples are missing it lists them and fails.
# ISOLAB names the executable (default: isolab on the PATH).
#SBATCH --job-name=isolab-tolerance
#SBATCH --cpus-per-task=1
set -euo pipefail
isolab="${ISOLAB:-isolab}"
mode="${1:?usage: isolab-tolerance.sbatch shard OUTDIR SHARDS SAMPLES PROJECT -- ARGS… | merge OUTDIR}"
out="${2:?missing OUTDIR}"
case "$mode" in
  shard)
    shards="${3:?missing SHARDS}"
    samples="${4:?missing SAMPLES}"
    project="${5:?missing PROJECT}"
    shift 5
    [ "${1:-}" = "--" ] && shift
    k="${SLURM_ARRAY_TASK_ID:?not an array task (submit with --array)}"
    exec "$isolab" tolerance "$project" "$@" --samples "$samples" --shard "$k/$shards" \
      --threads "${SLURM_CPUS_PER_TASK:-1}" --out "$out/shard-$k.jsonl"
    ;;
  merge)
    shopt -s nullglob
    files=("$out"/shard-*.jsonl)
    if [ ${#files[@]} -eq 0 ]; then
      echo "isolab-tolerance: no shard files in $out" >&2
      exit 1
    fi
    status=0
    "$isolab" merge "${files[@]}" --json > "$out/summary.json.part" || status=$?
    mv "$out/summary.json.part" "$out/summary.json"
    [ $status -eq 0 ] && "$isolab" merge "${files[@]}" > "$out/summary.txt"
    exit $status
    ;;
  *)
    echo "isolab-tolerance: unknown mode \"$mode\" (shard or merge)" >&2
    exit 2
    ;;
esac
