#!/usr/bin/env bash
# brdfsim mutate --resume: a second run into the same --out reuses every survivor's verdict (no
# exhaustive sweep again) and writes the same grades; a verdict file of another netlist is not
# reused. Schlick, 20 mutants, seed 3: one survivor, equivalent.
#   mutate_resume_test.sh BRDFSIM OUT
set -euo pipefail
bin=$1
out=$2
rm -rf "$out"
run() { "$bin" mutate --arch schlick --mutants 20 --seed 3 --out "$out/m" "$@" 2> "$out/log"; }
mkdir -p "$out"
run > /dev/null
grep -q "exhaustive sweep of survivor" "$out/log" || { echo "FAIL: the first run classified nothing"; exit 1; }
strip() { python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); j.pop("seconds"); print(json.dumps(j, sort_keys=True))' "$1"; }
strip "$out/m/mutation.json" > "$out/first.json"
run --resume > /dev/null
grep -q "from the earlier run" "$out/log" || { echo "FAIL: --resume swept again"; cat "$out/log"; exit 1; }
if grep -q "exhaustive sweep of survivor" "$out/log"; then echo "FAIL: --resume swept a survivor"; exit 1; fi
strip "$out/m/mutation.json" > "$out/second.json"
cmp "$out/first.json" "$out/second.json" || { echo "FAIL: the resumed grades differ"; exit 1; }
# A verdict written for another netlist (its hash line changed) is classified again.
for f in "$out"/m/work/verdicts/*; do sed -i '1s/.*/0/' "$f"; done
run --resume > /dev/null
grep -q "exhaustive sweep of survivor" "$out/log" || { echo "FAIL: a stale verdict was reused"; exit 1; }
echo "PASS: resumed without sweeping, same grades; a stale verdict swept again"
