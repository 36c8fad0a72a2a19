#!/usr/bin/env bash
# Synthesises brdf_unit with Yosys' generic flow; fails on a latch or on any Yosys error, and
# prints the cell count. NAME=VALUE arguments set brdf_unit's parameters (a configuration).
# Usage: yosys_synth.sh RTL_DIR [NAME=VALUE...]
set -euo pipefail
rtl=$1
shift
chparam=""
for p in "$@"; do chparam+="chparam -set ${p%%=*} ${p#*=} brdf_unit; "; done
files=$(grep -v '^#' "$rtl/brdf.f" | sed "s|^|$rtl/|" | tr '\n' ' ')
log=$(mktemp)
trap 'rm -f "$log"' EXIT
yosys -q -p "read_verilog -sv $files; $chparam synth -top brdf_unit; check -assert; tee -o /dev/stdout stat" > "$log"
if grep -qi 'latch' "$log"; then
  echo "FAIL: latch inferred"; grep -i latch "$log"; exit 1
fi
grep -E 'Number of cells' "$log" | tail -1
