#!/usr/bin/env bash
# `brdfsim emit` hands over IP that stands alone: for each configuration, the folder is emitted,
# copied elsewhere and, from the copy alone, the emitted bench passes under Icarus and Verilator,
# `verilator --lint-only -Wall` is clean and Yosys synthesises brdf_unit without a latch.
# Usage: emit_test.sh BRDFSIM WORK ARCH...
set -euo pipefail
brdfsim=$1 work=$2
shift 2
ulimit -c 0  # Verilator's $fatal aborts: no core files
mkdir -p "$work"
for arch in "$@"; do
  safe=$(echo "$arch" | tr ':,=' '_-_')
  rm -rf "$work/$safe" "$work/$safe.copy"
  "$brdfsim" emit --arch "$arch" --out "$work/$safe" > "$work/$safe.emit.log"
  cp -r "$work/$safe" "$work/$safe.copy"
  ip=$(mktemp -d)
  trap 'rm -rf "$ip"' EXIT
  cp -r "$work/$safe.copy/." "$ip"
  # No path back into the repository or the emit folder.
  if grep -rlF -e "$(cd "$(dirname "$0")/../../.." && pwd)" -e "$work" "$ip"; then
    echo "FAIL: $arch: the emitted files name a path outside the folder"; exit 1
  fi
  cd "$ip"
  iverilog -g2012 -o tb.vvp -c brdf.f tb_brdf_unit.sv > icarus.log 2>&1 || { cat icarus.log; exit 1; }
  vvp -n tb.vvp > icarus.out 2>&1 || { echo "FAIL: $arch: Icarus run"; cat icarus.out; exit 1; }
  grep -q '^PASS: .* 0 mismatches' icarus.out || { echo "FAIL: $arch: Icarus"; cat icarus.out; exit 1; }
  verilator --lint-only -Wall waivers.vlt -f brdf.f --top-module brdf_unit > lint.log 2>&1 ||
    { echo "FAIL: $arch: lint"; cat lint.log; exit 1; }
  verilator --binary --timing --timescale 1ns/1ps -f brdf.f tb_brdf_unit.sv --top-module tb_brdf_unit \
    -Mdir obj > verilator.log 2>&1 || { echo "FAIL: $arch: Verilator build"; tail -20 verilator.log; exit 1; }
  obj/Vtb_brdf_unit > verilator.out 2>&1 || { echo "FAIL: $arch: Verilator run"; cat verilator.out; exit 1; }
  grep -q '^PASS: .* 0 mismatches' verilator.out || { echo "FAIL: $arch: Verilator"; cat verilator.out; exit 1; }
  yosys -q -p "read_verilog -sv $(tr '\n' ' ' < brdf.f); synth -top brdf_unit; check -assert; tee -q -o stat.txt stat" \
    > yosys.log 2>&1 || { echo "FAIL: $arch: Yosys"; tail -20 yosys.log; exit 1; }
  if grep -qi latch yosys.log stat.txt; then echo "FAIL: $arch: latch inferred"; exit 1; fi
  echo "emit $arch: Icarus $(head -1 icarus.out)"
  echo "emit $arch: Verilator $(head -1 verilator.out); lint clean; Yosys $(grep 'Number of cells' stat.txt | tail -1 | tr -s ' ')"
  cd - > /dev/null
  rm -rf "$ip" "$work/$safe.copy"
  trap - EXIT
done
