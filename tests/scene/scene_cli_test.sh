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

expect_error 2 "unknown architecture 'fast' (known: paper, " $b scene sc/small.json --out o2 --arch fast
# Every architecture's RTL can be traced (one harness for all).
$b scene sc/small.json --out o5 --arch exp2log2 --engine rtl --trace-pixel 58,26 > run5.txt || bad "exp2log2 trace run"
[ -s o5/pixel_58_26.fst ] || bad "exp2log2 trace: no FST written"
# Another architecture renders through its own RTL.
$b scene sc/small.json --out o4 --arch exp2log2 > run4.txt || bad "exp2log2 run"
grep -q "exp2log2" o4/metrics.json || bad "exp2log2 not recorded in metrics.json"
grep -q '"latency_cycles": 3' o4/metrics.json || bad "exp2log2's metrics.json does not give its own latency (3)"
$b scene sc/small.json --out o6 --arch faithful > run6.txt || bad "faithful run"
grep -q "faithful" o6/metrics.json || bad "faithful not recorded in metrics.json"
expect_error 2 "trace-pixel '1,x'" $b scene sc/small.json --out o2 --trace-pixel 1,x
expect_error 2 "outside the 96x54 image" $b scene sc/small.json --out o2 --trace-pixel 96,0
expect_error 2 "engine" $b scene sc/small.json --out o2 --engine verilog
sed 's/"n": 64/"n": 0/' sc/small.json > sc/bad.json
expect_error 2 "objects\[1\].material.n: expected an integer 1..1000" $b scene sc/bad.json --out o2
sed 's#meshes/torus.obj#meshes/none.obj#' sc/small.json > sc/bad2.json
expect_error 2 "objects\[1\].file: sc/meshes/none.obj: cannot read the OBJ file" $b scene sc/bad2.json --out o2
[ ! -e o2 ] || bad "a failed run left the directory o2"

# ---- an OBJ/MTL file directly: default camera and lights, per-material report ----
$b scene "$scenes/obj/showcase.obj" --out obj --size 96x54 --engine rtl > obj.txt || { bad "obj run"; cat obj.txt; }
for key in '"materials"' '"reason_off": "illum 1 has no highlight"' '"reason_off": "Ks = 0"' \
           '"fragments_sent"' '"distinct_inputs"' '"n_values_seen"' '"ray_cast_lighting"' '"ignored"'; do
  grep -q -- "$key" obj/metrics.json || bad "obj metrics.json lacks $key"
done
grep -q "matte_by_illum .* off: illum 1 has no highlight" obj.txt || bad "obj table: per-material line"
grep -q "n values the unit saw: 1 10 30 100 301 1000" obj.txt || bad "obj table: n values"
# --camera and --light override the defaults.
$b scene "$scenes/obj/showcase.obj" --out obj2 --size 96x54 --engine golden \
  --camera "0,3,14:0,0,0:35" --light "point:-5,8,10" --light "dir:0,-1,-1:0.3,0.3,0.3" > obj2.txt || bad "obj overrides"
cmp -s obj/hardware.png obj2/hardware.png && bad "--camera/--light changed nothing"
# A JSON scene that includes the OBJ with its MTL materials.
$b scene "$scenes/obj_in_json.json" --out objj --size 96x54 > objj.txt || bad "obj in json"
grep -q '"name": "ns1000"' objj/metrics.json || bad "obj in json: MTL materials missing"

# Real files nobody here wrote (Debian's assimp-testmodels): spider's materials all have Ks 0
# (nothing may reach the unit), regr01's have Ns 0 with illum 2 (n = 1, highlights on).
assimp=/usr/share/assimp/models/OBJ
$b scene "$assimp/spider.obj" --out spider --size 96x54 > spider.txt || bad "spider.obj run"
grep -q '"sent": 0,' spider/metrics.json || bad "spider.obj: fragments sent with every Ks = 0"
grep -q "map_Kd ignored (texture)" spider.txt || bad "spider.obj: ignored textures not listed"
$b scene "$assimp/regr01.obj" --out regr --size 96x54 > regr.txt || bad "regr01.obj run"
grep -q "n values the unit saw: 1$" regr.txt || bad "regr01.obj: Ns 0 must reach the unit as n = 1"
grep -q '"below_1": [1-9]' regr/metrics.json || bad "regr01.obj: Ns clamps not counted"

# ---- bad OBJ/MTL input: exit 2 naming file and line, no output directory ----
mkdir -p bad && cp "$scenes/obj/showcase.obj" bad/nomtl.obj
expect_error 2 "bad/nomtl.obj:2: mtllib 'showcase.mtl': cannot read 'bad/showcase.mtl'" $b scene bad/nomtl.obj --out x1
expect_error 2 "bad/none.obj: cannot read the OBJ file" $b scene bad/none.obj --out x1
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0,5 1\nf 1 2 3\n' > bad/num.obj
expect_error 2 "bad/num.obj:4: bad number '0,5' in 'v'" $b scene bad/num.obj --out x1
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n' > bad/index.obj
expect_error 2 "bad/index.obj:5: vertex index 9 out of range (3 defined so far)" $b scene bad/index.obj --out x1
printf 'v 0 0 0\nv 1 0 0\n' > bad/empty.obj
expect_error 2 "bad/empty.obj: empty mesh" $b scene bad/empty.obj --out x1
printf 'mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > bad/badmtl.obj
printf 'newmtl a\nKs 1 1 1\nillum two\n' > bad/m.mtl
expect_error 2 "bad/m.mtl:3: illum expects an integer 0..10, got 'two'" $b scene bad/badmtl.obj --out x1
expect_error 2 "\-\-camera '1,2:0,0,0:30'" $b scene "$scenes/obj/showcase.obj" --out x1 --camera 1,2:0,0,0:30
expect_error 2 "\-\-light 'spot:1,2,3'" $b scene "$scenes/obj/showcase.obj" --out x1 --light spot:1,2,3
expect_error 2 "\-\-size '64'" $b scene "$scenes/obj/showcase.obj" --out x1 --size 64
[ ! -e x1 ] || bad "a failed OBJ run left the directory x1"

# ---- a sequence: frames, contact sheet, per-frame cache figures, per-frame streams ----
$b scene "$scenes/obj/showcase.obj" --out seq --size 64x36 --engine rtl --frames 3 --orbit 10 \
  --dump-fragments seq/f.txt > seq.txt || { bad "sequence run"; cat seq.txt; }
for f in frame_000.png frame_001.png frame_002.png frames.png metrics.json f_000.txt f_002.txt; do
  [ -s "seq/$f" ] || bad "missing seq/$f"
done
for key in '"per_frame"' '"new_inputs_simulated"' '"cache_hits"' '"distinct_inputs_simulated_total"'; do
  grep -q -- "$key" seq/metrics.json || bad "sequence metrics.json lacks $key"
done
expect_error 2 "trace-pixel traces one frame" $b scene "$scenes/obj/showcase.obj" --out x2 --frames 2 --trace-pixel 1,1

# ---- scenes as their files make them: a Ke lamp, the camera rule, glTF with its camera ----
$b scene "$scenes/obj/cornell.obj" --out cb --size 96x54 --light-samples 4 > cb.txt || { bad "cornell run"; cat cb.txt; }
grep -q "camera: rule: the open side +z" cb.txt || bad "cornell: not seen from its open side"
grep -q '"source": "emitters (1 x 4 samples)"' cb/metrics.json || bad "cornell: lights not its lamp's 4 samples"
grep -q "Ke ignored" cb.txt && bad "cornell: Ke still ignored"
gl="$scenes/gltf/clearcoat.gltf"
$b scene "$gl" --out gl --size 96x54 --engine rtl --trace-pixel 18,26 --dump-fragments gl/f.txt > gl.txt \
  || { bad "gltf run"; cat gl.txt; }
grep -q "clearcoat_red  *clearcoat  *510  *510 " gl.txt || bad "gltf table: the clearcoat lobe and its n"
grep -q "clearcoat_red  *base  *13.4321  *13 " gl.txt || bad "gltf table: the base lobe and its n"
grep -q '"lobe": "clearcoat"' gl/metrics.json || bad "gltf metrics.json: no lobe"
grep -q "camera: the file's; lights: the file's (2)" gl.txt || bad "gltf: not its own camera and lights"
[ -s gl/pixel_18_26.fst ] && [ -s gl/f.txt ] || bad "gltf: --trace-pixel or --dump-fragments wrote nothing"
grep -q '"lobe": "clearcoat"' <(python3 -c 'import json,sys; print(json.dumps(json.load(open(sys.argv[1]))["trace_pixel"]))' gl/metrics.json) \
  || bad "gltf: the traced pixel shows no clearcoat fragment"
$b scene "$gl" --out glseq --size 64x36 --frames 2 --dump-fragments glseq/f.txt > glseq.txt || bad "gltf sequence"
[ -s glseq/frame_001.png ] && [ -s glseq/f_001.txt ] || bad "gltf sequence: files missing"
ga=/usr/share/assimp/models/glTF2
expect_error 2 "$ga/IndexOutOfRange/IndexOutOfRange.gltf: Some faces had out-of-range indices" $b scene "$ga/IndexOutOfRange/IndexOutOfRange.gltf" --out x3
expect_error 2 "$ga/MissingBin/BoxTextured.gltf: GLTF: could not open referenced file" $b scene "$ga/MissingBin/BoxTextured.gltf" --out x3
expect_error 2 "$ga/wrongTypes/badArray.gltf: .* was not of type \"array\"" $b scene "$ga/wrongTypes/badArray.gltf" --out x3
expect_error 2 "$ga/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb: .*not finite" $b scene "$ga/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb" --out x3
expect_error 2 "bad/none.glb: cannot read the glTF file" $b scene bad/none.glb --out x3
expect_error 2 "light-samples" $b scene "$gl" --out x3 --light-samples 0
[ ! -e x3 ] || bad "a failed glTF run left the directory x3"

[ "$fails" -eq 0 ] && echo "scene cli: all passed" && exit 0
exit 1
