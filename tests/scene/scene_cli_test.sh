#!/usr/bin/env bash
# brdfsim scene from the command line: the outputs appear, metrics.json carries the counts, the
# trace FST is written, and bad input exits 2 naming the problem.
# Usage: scene_cli_test.sh BRDFSIM SCENES_DIR WORK_DIR
set -uo pipefail
b=$(realpath "$1") scenes=$(realpath "$2") work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fails=0
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }
expect_error() {  # CODE PATTERN CMD...
  local code=$1 pat=$2; shift 2
  "$@" > out.txt 2> err.txt
  local rc=$?
  [ "$rc" -eq "$code" ] || { bad "$* exited $rc, expected $code"; cat err.txt; return; }
  grep -q -- "$pat" err.txt || { bad "$*: stderr lacks '$pat'"; cat err.txt; }
}

# A small copy of the mesh scene (its OBJ paths are relative to the scene file).
mkdir -p sc && cp -r "$scenes/meshes" sc/ && sed 's/"width": 1280, "height": 720/"width": 96, "height": 54/' \
  "$scenes/meshes.json" > sc/small.json
$b scene sc/small.json --out o --engine rtl --trace-pixel 58,26 > run.txt || { bad "scene run"; cat run.txt; }
for f in reference.png hardware.png diff_heatmap.png side_by_side.png metrics.json pixel_58_26.fst; do
  [ -s "o/$f" ] || bad "missing o/$f"
done
for key in '"distinct_inputs_simulated"' '"culled"' '"sent"' '"cycles"' '"psnr_db"' '"simulate"'; do
  grep -q -- "$key" o/metrics.json || bad "metrics.json lacks $key"
done
grep -q "distinct (cos_code, n) simulated" run.txt || bad "summary table"
# The pixel's FST holds the unit's ports (fst2vcd ships with gtkwave).
if command -v fst2vcd > /dev/null; then
  # Through a file: grep -q closing the pipe early would fail the pipeline under pipefail.
  fst2vcd o/pixel_58_26.fst > pixel.vcd 2> /dev/null
  grep -q "in_cos_i" pixel.vcd || bad "pixel_58_26.fst does not read back"
fi
# A pixel whose fragments are all culled (the matte floor, specular off) gets no FST, and says why.
$b scene sc/small.json --out o3 --engine golden --trace-pixel 0,53 > run3.txt || bad "golden run"
grep -q "sends nothing to the unit" run3.txt || bad "culled trace pixel not explained"

expect_error 2 "available: paper, " $b scene sc/small.json --out o2 --arch fast
# Every architecture's RTL can be traced (one harness for all).
$b scene sc/small.json --out o5 --arch exp2log2 --engine rtl --trace-pixel 58,26 > run5.txt || bad "exp2log2 trace run"
[ -s o5/pixel_58_26.fst ] || bad "exp2log2 trace: no FST written"
# Another architecture renders through its own RTL.
$b scene sc/small.json --out o4 --arch exp2log2 > run4.txt || bad "exp2log2 run"
grep -q "exp2log2" o4/metrics.json || bad "exp2log2 not recorded in metrics.json"
$b scene sc/small.json --out o6 --arch faithful > run6.txt || bad "faithful run"
grep -q "faithful" o6/metrics.json || bad "faithful not recorded in metrics.json"
expect_error 2 "trace-pixel '1,x'" $b scene sc/small.json --out o2 --trace-pixel 1,x
expect_error 2 "outside the 96x54 image" $b scene sc/small.json --out o2 --trace-pixel 96,0
expect_error 2 "engine" $b scene sc/small.json --out o2 --engine verilog
sed 's/"n": 64/"n": 0/' sc/small.json > sc/bad.json
expect_error 2 "objects\[1\].material.n: expected an integer 1..1000" $b scene sc/bad.json --out o2
sed 's#meshes/torus.obj#meshes/none.obj#' sc/small.json > sc/bad2.json
expect_error 2 "objects\[1\].file: cannot read" $b scene sc/bad2.json --out o2
[ ! -e o2/metrics.json ] || bad "a failed run left o2/metrics.json"

[ "$fails" -eq 0 ] && echo "scene cli: all passed" && exit 0
exit 1
