#!/usr/bin/env bash
# A fragment-file run of the SystemC pipeline gives, byte for byte, the output of the plain C++
# harness (`brdfsim eval --engine rtl`) for the same file: with 1 unit and with 4 units, under
# random gaps and back-pressure. The file is the pipeline's own random stream (full-range codes
# and scene-like cos near 1.0), or BRDF_SCENE_FRAGMENTS if set (a scene's --dump-fragments file).
# Usage: fragments_vs_harness.sh BRDF_SC_PIPELINE BRDFSIM WORKDIR
set -euo pipefail
sc=$1 brdfsim=$2 dir=$3
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
rm -rf "$dir" && mkdir -p "$dir"

frags=$dir/fragments.txt
if [ -n "${BRDF_SCENE_FRAGMENTS:-}" ]; then
  frags=$BRDF_SCENE_FRAGMENTS
else
  "$sc" --transactions 20000 --seed 5 --dump-fragments "$dir/stream.txt" > /dev/null
  # A comment and a blank line, as a hand-written or generated file may have.
  { echo "# synthetic fragment stream: brdf_sc_pipeline --seed 5"; echo; cat "$dir/stream.txt"; } \
    > "$frags"
fi

"$brdfsim" eval --engine rtl --input "$frags" --output "$dir/harness.txt"
"$sc" --fragments "$frags" --stall 0.3 --gap 0.1 --seed 21 --out-results "$dir/sc_1unit.txt" \
  > "$dir/sc_1unit.log"
"$sc" --fragments "$frags" --units 4 --stall 0.3 --seed 22 --out-results "$dir/sc_4units.txt" \
  > "$dir/sc_4units.log"
cmp "$dir/harness.txt" "$dir/sc_1unit.txt"
cmp "$dir/harness.txt" "$dir/sc_4units.txt"
echo "fragments_vs_harness: $(wc -l < "$dir/harness.txt") results identical (1 and 4 units)"
