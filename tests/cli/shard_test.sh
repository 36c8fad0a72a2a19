#!/usr/bin/env bash
# Why: the usage page's sharded sweep (GNU parallel, then brdfsim merge) and the Slurm array that
# scripts/slurm-sweep writes must give the bits of one run. The usage page's own lines are run,
# narrowed to 2 shards and a slice of n codes so the test takes seconds.
# usage: shard_test.sh BRDFSIM USAGE_MD SLURM_SWEEP
set -euo pipefail
brdfsim=$(realpath "$1")
usage=$(realpath "$2")
slurm_sweep=$(realpath "$3")
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
slice=(--n 1-12,500-507 --cos=-64:16384)

command -v parallel >/dev/null || { echo "FAIL: GNU parallel missing (scripts/install-deps.sh installs it)"; exit 1; }
run_line=$(grep -m1 '^parallel build/brdfsim sweep --shard {}/4 ' "$usage") || {
  echo "FAIL: the usage page has no 'parallel build/brdfsim sweep --shard {}/4' line"; exit 1; }
merge_line=$(grep -m1 '^build/brdfsim merge s0.json s1.json s2.json s3.json ' "$usage") || {
  echo "FAIL: the usage page has no 'build/brdfsim merge s0.json ... s3.json' line"; exit 1; }
# 4 shards -> 2, this build's executable, the slice right after `sweep`.
run_line=${run_line//build\/brdfsim sweep/\"\$brdfsim\" sweep ${slice[*]}}
run_line=${run_line/\{\}\/4/\{\}\/2}
run_line=${run_line/::: 0 1 2 3/::: 0 1}
merge_line=${merge_line/build\/brdfsim/\"\$brdfsim\"}
merge_line=${merge_line/s0.json s1.json s2.json s3.json/s0.json s1.json}
echo "+ $run_line"
eval "$run_line"
echo "+ $merge_line"
eval "$merge_line" >/dev/null
"$brdfsim" sweep "${slice[@]}" --quiet --no-plots --json one.json --out one >/dev/null

# Same JSON except what describes the run, not the result: wall time, the thread count and the
# list of shards joined. Same per-n CSV, byte for byte.
same() { python3 "$here/same_report.py" "$1" "$2" wall_s,threads,shards; }
same one.json all.json || { echo "FAIL: usage page's merge of 2 shards differs from one run"; exit 1; }
cmp one/per_n.csv all.csv || { echo "FAIL: merged per_n CSV differs from one run's"; exit 1; }
# The comparison can fail: one shard alone is not the whole run.
"$brdfsim" merge s0.json --json half.json >/dev/null
if same one.json half.json >/dev/null; then echo "FAIL: the comparison does not see a missing shard"; exit 1; fi

# The Slurm array script, each task run here as Slurm would (SLURM_ARRAY_TASK_ID = k).
"$slurm_sweep" --brdfsim "$brdfsim" 2 slurm "${slice[@]}" > array.sbatch
grep -q '^#SBATCH --array=0-1$' array.sbatch || { echo "FAIL: no '#SBATCH --array=0-1' line"; cat array.sbatch; exit 1; }
for k in 0 1; do SLURM_ARRAY_TASK_ID=$k bash array.sbatch >/dev/null; done
"$brdfsim" merge slurm/s0.json slurm/s1.json --json slurm/all.json >/dev/null
same one.json slurm/all.json || { echo "FAIL: the Slurm array's merge differs from one run"; exit 1; }
if "$slurm_sweep" 0 slurm 2>/dev/null; then echo "FAIL: slurm-sweep took 0 shards"; exit 1; fi
msg=$("$slurm_sweep" 0 slurm 2>&1 || true)
[[ "$msg" == *"SHARDS '0'"* ]] || { echo "FAIL: slurm-sweep's message does not name '0': $msg"; exit 1; }
echo "PASS: 2 shards (GNU parallel, as docs/usage.md writes it; and the Slurm array) merge to one run"
