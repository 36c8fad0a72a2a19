#!/bin/sh
# A small `brdfsim design` from an empty cache (8-bit input, Yosys generic cells, one finalist),
# checked by another command: `brdfsim sweep` of the winner that design.json names must meet the
# target with 0 mismatches over every input, at the max abs design reported, and the table must
# print the same manifest line.
# Usage: design_run.sh BRDFSIM WORKDIR
set -eu
brdfsim=$1 dir=$2
lsb=200
rm -rf "$dir"
mkdir -p "$dir"
"$brdfsim" design --max-lsb $lsb --cos-width 8 --device generic --finalists 1 --quiet \
  --out "$dir/out" --cache "$dir/cache" >"$dir/table.txt"
cat "$dir/table.txt"
field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['winner'][sys.argv[2]])" "$dir/out/design.json" "$1"; }
arch=$(field arch)
grep -qF "manifest line: $(field manifest_line)" "$dir/table.txt"
"$brdfsim" sweep --arch "$arch" --quiet --no-plots --out "$dir/sweep"
python3 - "$dir/sweep/sweep.json" "$dir/out/design.json" $lsb <<'PY'
import json, sys
s, d, lsb = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), float(sys.argv[3])
assert s["mismatches"] == 0, s["mismatches"]
assert s["vectors"] == 256 * 1024, s["vectors"]
assert s["max_abs"] <= lsb / 32768, s["max_abs"]
assert d["winner"]["max_abs"] == s["max_abs"], (d["winner"]["max_abs"], s["max_abs"])
PY
echo "design_run: $arch meets max abs <= $lsb LSB (brdfsim sweep: 0 mismatches)"
