#!/usr/bin/env bash
# A real single-node Slurm cluster (no mock): started here as root on loopback, the tolerance
# study submitted with installer/slurm/submit.sh (array of shards + afterok merge job), the
# merged summary compared byte for byte with the unsharded run; then a lost shard: merge lists
# its samples, submit.sh --only re-runs it, and the summary is complete again. The daemons are
# stopped by their pids on exit.
#   test_slurm.sh ISOLAB_EXE SOURCE_DIR [SAMPLES] [SHARDS…]
# SAMPLES defaults to 40, SHARDS to 4; several SHARDS values time each (installer/dev.sh
# cluster-test: 400 samples with 1, 2 and 8 shards).
set -euo pipefail
isolab="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
src="$2"
samples="${3:-40}"
shift 3 2>/dev/null || shift $#
shard_counts=("$@")
[ ${#shard_counts[@]} -gt 0 ] || shard_counts=(4)
vary=(--vary "added[0].stiffness=normal:1%" --vary "original[0].stiffness=normal:1%")
project="example:carrella-qzs"

. "$src/tests/installer/slurm_cluster.sh"
tmp="$(mktemp -d /tmp/isolab-slurm-test.XXXXXX)"
chmod 755 "$tmp" # munged (user munge) must reach its socket folder
trap 'cluster_stop; rm -rf "$tmp"' EXIT
cluster_start "$tmp/cluster"
echo "slurm: single-node cluster up ($(sinfo -h -o '%N %c CPUs %t'))"

t0=$(date +%s.%N)
"$isolab" tolerance "$project" "${vary[@]}" --samples "$samples" --json > "$tmp/whole.json"
t1=$(date +%s.%N)
printf 'unsharded isolab tolerance, %s samples: %.1f s\n' "$samples" "$(awk "BEGIN { print $t1 - $t0 }")"

for shards in "${shard_counts[@]}"; do
  out="$tmp/out-$shards"
  t0=$(date +%s.%N)
  ISOLAB="$isolab" bash "$src/installer/slurm/submit.sh" "$project" --samples "$samples" \
    --shards "$shards" --limit 2 --out "$out" --wait -- "${vary[@]}" || {
    for f in "$out"/logs/*.log; do echo "--- $f" >&2; tail -n 20 "$f" >&2; done
    echo "FAIL: the Slurm study with $shards shards did not complete" >&2
    exit 1
  }
  t1=$(date +%s.%N)
  printf 'slurm, %s samples in %s shards (2 CPUs): %.1f s from submission to summary\n' \
    "$samples" "$shards" "$(awk "BEGIN { print $t1 - $t0 }")"
  if ! cmp "$tmp/whole.json" "$out/summary.json"; then
    diff "$tmp/whole.json" "$out/summary.json" >&2 || true
    echo "FAIL: the merged summary of $shards shards differs from the unsharded run" >&2
    exit 1
  fi
  [ "$(ls "$out"/shard-*.jsonl | wc -l)" -eq "$shards" ] || { echo "FAIL: not $shards shard files" >&2; exit 1; }
done

# A shard lost: merge names its samples and the shard, exit 1; re-running only it completes.
shards="${shard_counts[-1]}"
out="$tmp/out-$shards"
[ "$shards" -ge 2 ] || { echo "ok"; exit 0; }
rm "$out/shard-1.jsonl" "$out/summary.json"
set +e
"$isolab" merge "$out"/shard-*.jsonl > /dev/null 2> "$tmp/merge.err"
code=$?
set -e
[ $code -eq 1 ] || { echo "FAIL: merge with a shard missing exited $code, not 1" >&2; exit 1; }
grep -q -- "--shard 1/$shards" "$tmp/merge.err" || { echo "FAIL: merge did not name shard 1: $(cat "$tmp/merge.err")" >&2; exit 1; }
ISOLAB="$isolab" bash "$src/installer/slurm/submit.sh" "$project" --samples "$samples" \
  --shards "$shards" --only 1 --out "$out" --wait -- "${vary[@]}"
cmp "$tmp/whole.json" "$out/summary.json" || { echo "FAIL: re-running shard 1 did not complete the study" >&2; exit 1; }
echo "ok: merged summaries equal the unsharded run; a lost shard is listed and re-run"
