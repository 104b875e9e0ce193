#!/usr/bin/env bash
# Submits an Isolab tolerance study to Slurm: one array task per shard, then a merge job that
# runs when every shard has succeeded (afterok). Prints the job ids.
#
#   installer/slurm/submit.sh PROJECT --samples N --shards S [--out DIR] [--limit L]
#                             [--only K1,K2,…] [--wait] -- TOLERANCE-ARGS…
#
#   PROJECT         a project file or example:NAME
#   --samples N     samples of the whole study
#   --shards S      array tasks (shard K runs the samples i with i mod S = K)
#   --out DIR       where shard-K.jsonl, the logs and summary.json go (default: ./tolerance-out)
#   --limit L       at most L shards running at once (--array=0-(S-1)%L)
#   --only K1,K2    submit only these shards (to complete a study after failed shards)
#   --wait          wait for the merge job and exit with its status
#   after --        the rest of the isolab tolerance arguments: --vary PATH=DIST (at least one),
#                   --seed S, --fn-only
#
# ISOLAB names the executable (default: isolab on the PATH); it must be reachable from the
# compute nodes, as must PROJECT and DIR.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
usage() {
  sed -n '5,8p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2
  echo "see the comment at the top of $0" >&2
  exit 2
}
die() { echo "submit.sh: $*" >&2; exit 2; }

project="" samples="" shards="" out="tolerance-out" limit="" only="" wait=0
[ $# -gt 0 ] || usage
while [ $# -gt 0 ]; do
  case "$1" in
    --samples) samples="${2:-}"; shift 2 || usage ;;
    --shards) shards="${2:-}"; shift 2 || usage ;;
    --out) out="${2:-}"; shift 2 || usage ;;
    --limit) limit="${2:-}"; shift 2 || usage ;;
    --only) only="${2:-}"; shift 2 || usage ;;
    --wait) wait=1; shift ;;
    --) shift; break ;;
    -h|--help) usage ;;
    -*) die "unknown option $1" ;;
    *) [ -z "$project" ] || die "one PROJECT only, got \"$project\" and \"$1\""; project="$1"; shift ;;
  esac
done
extra=("$@")
[ -n "$project" ] || die "missing PROJECT"
[[ "$samples" =~ ^[1-9][0-9]*$ ]] || die "--samples: expected a whole number >= 1, got \"$samples\""
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || die "--shards: expected a whole number >= 1, got \"$shards\""
[ -z "$limit" ] || [[ "$limit" =~ ^[1-9][0-9]*$ ]] || die "--limit: expected a whole number >= 1"
[ -z "$only" ] || [[ "$only" =~ ^[0-9]+(,[0-9]+)*$ ]] || die "--only: expected K1,K2,…"
printf '%s\n' "${extra[@]}" | grep -q -- '^--vary' || die "give the parameters to vary after --, e.g. -- --vary added[0].stiffness=normal:1%"

isolab="${ISOLAB:-$(command -v isolab || true)}"
[ -n "$isolab" ] && [ -x "$isolab" ] || die "isolab not found (put it on the PATH or set ISOLAB)"
isolab="$(cd "$(dirname "$isolab")" && pwd)/$(basename "$isolab")"
if [ "${project#example:}" = "$project" ]; then
  [ -r "$project" ] || die "$project: cannot read the project"
  project="$(cd "$(dirname "$project")" && pwd)/$(basename "$project")"
fi
mkdir -p "$out/logs"
out="$(cd "$out" && pwd)"

# Check every argument once here (one sample, no harmonic balance) rather than in S failed tasks.
if ! "$isolab" tolerance "$project" "${extra[@]}" --samples "$samples" --shard "0/$samples" \
    --fn-only > /dev/null; then
  die "isolab tolerance refused these arguments (see above)"
fi

array="0-$((shards - 1))"
if [ -n "$only" ]; then
  for k in ${only//,/ }; do
    [ "$k" -lt "$shards" ] || die "--only: shard $k is not below --shards $shards"
  done
  array="$only"
fi
[ -n "$limit" ] && array="$array%$limit"
script="$here/isolab-tolerance.sbatch"

array_id=$(sbatch --parsable --array="$array" --export="ALL,ISOLAB=$isolab" \
  --output="$out/logs/shard-%a.log" "$script" shard "$out" "$shards" "$samples" "$project" -- "${extra[@]}")
array_id="${array_id%%;*}"
merge_id=$(sbatch --parsable --dependency="afterok:$array_id" --kill-on-invalid-dep=yes \
  --export="ALL,ISOLAB=$isolab" --output="$out/logs/merge.log" "$script" merge "$out")
merge_id="${merge_id%%;*}"
echo "array job $array_id (shards $array of $shards)"
echo "merge job $merge_id -> $out/summary.json"

[ $wait -eq 1 ] || exit 0
# Wait for the merge job (squeue first, then its final state while the controller keeps it).
while :; do
  state=$(scontrol show job -o "$merge_id" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
  case "$state" in
    COMPLETED) exit 0 ;;
    FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE|PREEMPTED)
      echo "submit.sh: merge job $merge_id ended $state (a shard failed? isolab merge $out/shard-*.jsonl lists the missing samples)" >&2
      exit 1 ;;
    "") echo "submit.sh: merge job $merge_id is no longer known to Slurm" >&2; exit 1 ;;
  esac
  sleep 1
done
