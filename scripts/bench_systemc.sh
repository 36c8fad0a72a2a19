#!/usr/bin/env bash
# SystemC-versus-C++-harness speed ratio, measured in one run: the same N random fragments
# (RandomFragments, same seed) at full rate, no gaps, no back-pressure, every result checked
# against the golden model, through
#   1. the SystemC pipeline (brdf_sc_pipeline, 1 unit): source, FIFOs, dispatcher, Verilated
#      SystemC model, golden reference, scoreboard, sink;
#   2. the plain C++ harness (brdf_harness_bench): RtlUnit::stream(), the path of
#      `brdfsim eval --engine rtl`, and RtlUnit::run_full_rate(), the sweep's loop.
# Wall times are of the simulation loops only (no elaboration, no file I/O). A benchmark: it
# prints its figures and asserts no time.
# Usage: scripts/bench_systemc.sh [N] [BUILD_DIR]   (default N = 1000000, BUILD_DIR = build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
n=${1:-1000000}
build=${2:-$root/build}
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$build/sim/systemc/brdf_sc_pipeline" --transactions "$n" --seed 1 --json "$tmp/sc.json" > /dev/null
"$build/sim/systemc/brdf_harness_bench" "$n" 1 > "$tmp/cpp.json"

python3 - "$tmp/sc.json" "$tmp/cpp.json" <<'PY'
import json, sys
sc = json.load(open(sys.argv[1])); cpp = json.load(open(sys.argv[2]))
n = sc["transactions"]
assert sc["pass"] and cpp["mismatches"] == 0 and cpp["vectors"] == n
s, f = cpp["stream"], cpp["run_full_rate"]
print(f"bench_systemc: {n} random fragments, full rate, each checked against the golden model")
def line(name, wall, cycles):
    print(f"  {name:<28} {wall:8.3f} s  {n / wall / 1e6:7.3f} M results/s  ({cycles} cycles)")
line("SystemC pipeline (1 unit)", sc["wall_s"], sc["cycles"])
line("C++ harness stream()", s["wall_s"], s["cycles"])
line("C++ harness run_full_rate()", f["wall_s"], f["cycles"])
print(f"  ratio SystemC / stream()        = {sc['wall_s'] / s['wall_s']:.1f}x slower")
print(f"  ratio SystemC / run_full_rate() = {sc['wall_s'] / f['wall_s']:.1f}x slower")
PY
