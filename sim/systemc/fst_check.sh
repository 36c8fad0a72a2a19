#!/usr/bin/env bash
# An FST of a short two-unit run is written, converts with fst2vcd, declares the output port
# and holds value changes of it.
# Usage: fst_check.sh BRDF_SC_PIPELINE WORKDIR
set -euo pipefail
sc=$1 dir=$2
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
rm -rf "$dir" && mkdir -p "$dir"
"$sc" --transactions 300 --units 2 --stall 0.3 --seed 3 --fst "$dir/run.fst" > "$dir/run.log"
test -s "$dir/run.fst"
fst2vcd "$dir/run.fst" > "$dir/run.vcd"
decl=$(grep -c 'out_spec_o' "$dir/run.vcd")
changes=$(grep -c '^b[01]' "$dir/run.vcd")
echo "fst_check: $decl out_spec_o declarations, $changes vector value changes"
[ "$decl" -ge 2 ] && [ "$changes" -ge 300 ]
