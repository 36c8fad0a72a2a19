#!/usr/bin/env bash
# The same RTL under Icarus Verilog (four-state): brdf_unit through brdf_unit_tb.sv, random and
# corner vectors, compared line by line with `brdfsim eval --engine golden`. By default the
# paper's unit; ARCH (a 16-bit configuration) with its brdf_unit parameters as NAME=VALUE.
# Usage: icarus_run.sh BRDFSIM RTL_DIR WORK_DIR [COUNT [ARCH [NAME=VALUE...]]]
set -euo pipefail
brdfsim=$1 rtl=$2 work=$3 count=${4:-20000} arch=${5:-paper}
shift $(($# < 5 ? $# : 5))
params=()
for p in "$@"; do params+=("-Pbrdf_unit_tb.$p"); done
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
# Corner vectors, then seeded random ones (half of them near cos = 1).
{
  for c in -32768 -16384 -1 0 1 2 8192 16382 16383 16384 16385 32767; do
    for n in 0 1 2 31 32 63 64 255 256 999 1000 1001 1023; do echo "$c $n"; done
  done
  awk -v count="$count" 'BEGIN { srand(12345); for (i = 0; i < count; i++) {
      c = (rand() < 0.5) ? int(rand() * 65536) - 32768 : 16384 - int(rand() * 512);
      print c, int(rand() * 1024) } }'
} > "$work/vectors.txt"
total=$(wc -l < "$work/vectors.txt")
awk '{ c = $1 < 0 ? $1 + 65536 : $1; printf "%07x\n", c * 1024 + $2 }' "$work/vectors.txt" > "$work/vectors.hex"
"$brdfsim" eval --engine golden --arch "$arch" --input "$work/vectors.txt" | awk '{ print $3, $4 }' > "$work/expected.txt"
files=$(grep -v '^#' "$rtl/brdf.f" | sed "s|^|$rtl/|")
# shellcheck disable=SC2086
iverilog -g2012 -o "$work/tb.vvp" -s brdf_unit_tb "${params[@]}" $files "$here/brdf_unit_tb.sv"
vvp -n "$work/tb.vvp" +vectors="$work/vectors.hex" +count="$total" +out="$work/icarus.txt"
if ! cmp -s "$work/expected.txt" "$work/icarus.txt"; then
  echo "FAIL: Icarus output differs from the golden model:"
  diff "$work/expected.txt" "$work/icarus.txt" | head -20
  exit 1
fi
echo "icarus: $arch, $total vectors bit-exact against the golden model"
