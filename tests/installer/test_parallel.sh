#!/usr/bin/env bash
# GNU parallel on one machine, as the README shows it: 4 tolerance shards through
#   parallel --joblog LOG --halt now,fail=1 isolab tolerance … --shard {}/4 --out shard-{}.jsonl
# then isolab merge; the summary must equal the unsharded run byte for byte. Then a shard that
# fails on its first try: parallel halts, merge lists the missing samples (exit 1),
# parallel --resume-failed re-runs what failed or never ran, and the study is complete.
#   test_parallel.sh ISOLAB_EXE
set -euo pipefail
isolab="$1"
command -v parallel >/dev/null || { echo "FAIL: GNU parallel is not installed (installer/setup.sh)" >&2; exit 1; }
tmp="$(mktemp -d /tmp/isolab-parallel-test.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
study=(example:carrella-qzs --vary "added[0].stiffness=normal:1%" --vary "original[0].stiffness=uniform:+-1%" --samples 24 --seed 3)

"$isolab" tolerance "${study[@]}" --json > whole.json
parallel --will-cite --joblog run.log --halt now,fail=1 \
  "$isolab" tolerance "${study[@]}" --threads 1 --shard {}/4 --out shard-{}.jsonl ::: 0 1 2 3 > /dev/null
"$isolab" merge shard-*.jsonl --json > merged.json
cmp whole.json merged.json || { diff whole.json merged.json >&2; echo "FAIL: merged != unsharded" >&2; exit 1; }
[ "$(tail -n +2 run.log | awk '$7 != 0' | wc -l)" -eq 0 ] || { echo "FAIL: joblog shows a failure" >&2; exit 1; }

# Shard 2 fails on its first try (a flag file makes the second one succeed); -j1 keeps the
# order fixed, so shard 3 never starts.
mkdir retry && cd retry
cat > run-shard.sh <<SH
#!/usr/bin/env bash
if [ "\$1" = 2 ] && [ ! -e failed-once ]; then touch failed-once; exit 3; fi
exec $(printf '%q ' "$isolab" tolerance "${study[@]}") --threads 1 --shard "\$1/4" --out "shard-\$1.jsonl"
SH
chmod +x run-shard.sh
set +e
parallel --will-cite -j1 --joblog run.log --halt now,fail=1 \
  ./run-shard.sh {} ::: 0 1 2 3 > /dev/null
code=$?
set -e
[ $code -ne 0 ] || { echo "FAIL: parallel did not report the failed shard" >&2; exit 1; }
[ ! -e shard-3.jsonl ] || { echo "FAIL: --halt now,fail=1 still ran shard 3" >&2; exit 1; }
set +e
"$isolab" merge shard-*.jsonl --json > incomplete.json 2> merge.err
code=$?
set -e
[ $code -eq 1 ] || { echo "FAIL: merge of an incomplete study exited $code, not 1" >&2; exit 1; }
grep -q "12 of 24 samples are missing: 2, 3, 6, 7, 10, 11, 14, 15, 18, 19, 22, 23" merge.err ||
  { echo "FAIL: merge did not list the missing samples: $(cat merge.err)" >&2; exit 1; }
parallel --will-cite -j1 --joblog run.log --resume-failed --halt now,fail=1 \
  ./run-shard.sh {} ::: 0 1 2 3 > /dev/null
"$isolab" merge shard-*.jsonl --json > merged.json
cmp ../whole.json merged.json || { echo "FAIL: the resumed study != unsharded" >&2; exit 1; }
echo "ok: 4 shards through GNU parallel merge to the unsharded summary; a failed shard resumes"
