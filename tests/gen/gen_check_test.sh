#!/usr/bin/env bash
# Why: `brdfsim gen --check` is the guard that no generated file drifts from its generator and
# that nothing orphaned is built; this proves it can fail. In a scratch copy of rtl/ and model/:
# the copy passes, then one changed table entry fails it, then an orphan file fails it.
# Usage: gen_check_test.sh BRDFSIM SOURCE_DIR WORK_DIR
set -euo pipefail
brdfsim=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fails=0
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }
fresh() { rm -rf "$work/tree" && mkdir -p "$work/tree" && cp -r "$src/rtl" "$src/model" "$work/tree/"; }

fresh
"$brdfsim" gen --check --fast --root "$work/tree" > "$work/ok.txt" 2>&1 || { bad "a clean copy fails"; cat "$work/ok.txt"; }

# One table entry changed: one hex digit of the arccos table's first chunk (word 0's base).
python3 - "$work/tree/rtl/common/brdf_rom_pkg.sv" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
m = re.search(r"      0: chunk = ChunkBits'\(\d+'h[0-9a-f]*([0-9a-f])\);  // TabAcos", s)
d = m.group(1)
s = s[:m.start(1)] + ("1" if d == "0" else "0") + s[m.end(1):]
open(p, "w").write(s)
PY
cmp -s "$src/rtl/common/brdf_rom_pkg.sv" "$work/tree/rtl/common/brdf_rom_pkg.sv" && bad "the edit did not change the table"
rc=0; "$brdfsim" gen --check --fast --root "$work/tree" > "$work/entry.txt" 2>&1 || rc=$?
[ "$rc" = 1 ] || bad "a changed table entry: exit $rc, want 1"
grep -q "differs: rtl/common/brdf_rom_pkg.sv" "$work/entry.txt" || bad "the changed table is not named"

# An orphan: a module nothing lists or generates (as a deleted configuration would leave).
fresh
printf 'module brdf_orphan;\nendmodule\n' > "$work/tree/rtl/arch/e2l/brdf_orphan.sv"
rc=0; "$brdfsim" gen --check --fast --root "$work/tree" > "$work/orphan.txt" 2>&1 || rc=$?
[ "$rc" = 1 ] || bad "an orphan file: exit $rc, want 1"
grep -q "orphan: rtl/arch/e2l/brdf_orphan.sv" "$work/orphan.txt" || bad "the orphan is not named"

# And gen itself repairs a changed file (then the check passes again).
"$brdfsim" gen --root "$work/tree" --fast > /dev/null 2>&1 || bad "gen --fast failed"
rm "$work/tree/rtl/arch/e2l/brdf_orphan.sv"
"$brdfsim" gen --check --fast --root "$work/tree" > /dev/null 2>&1 || bad "gen did not restore the tree"

[ "$fails" = 0 ] && echo "gen --check: passes on a clean copy, fails on a changed entry and on an orphan"
exit "$fails"
