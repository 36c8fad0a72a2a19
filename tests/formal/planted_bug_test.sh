#!/usr/bin/env bash
# The proof can fail: a protocol bug planted in a scratch copy of rtl/ must make `brdfsim formal`
# exit 1 with a counterexample trace (VCD), naming the broken property. Two bugs, one at a time:
#   drop:  the valid line shifts on a stall, so a waiting result is lost (P1, P5, P4);
#   tag:   the flags line shifts on a stall, so a result leaves with another's tag (P4, P1).
# Each must fail on a property the bug breaks; which of them the solver's first counterexample
# reaches depends on the netlist's naming (a new generate branch in brdf_unit moved the tag bug's
# first failure from p4_tag to p1_stable), so the last argument lists them.
# Usage: planted_bug_test.sh BRDFSIM SOURCE_DIR WORK_DIR
set -euo pipefail
brdfsim=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
unit=rtl/common/brdf_unit.sv

plant() {  # name, sed expression, the properties one of which must fail (a|b)
  local name=$1 expr=$2 prop=$3 dir="$work/$1"
  mkdir -p "$dir" && cp -r "$src/rtl" "$dir/rtl"
  sed -i "$expr" "$dir/$unit"
  if cmp -s "$src/$unit" "$dir/$unit"; then
    echo "FAIL $name: the sed expression changed nothing (brdf_unit.sv moved on?)"; exit 1
  fi
  set +e
  "$brdfsim" formal --arch paper --rtl-dir "$dir/rtl" --out "$dir/out" > "$dir/formal.out" 2>&1
  local rc=$?
  set -e
  if [ "$rc" -ne 1 ]; then echo "FAIL $name: formal exited $rc, want 1"; cat "$dir/formal.out"; exit 1; fi
  if ! ls "$dir"/out/paper/*_cex.vcd > /dev/null 2>&1; then echo "FAIL $name: no counterexample VCD"; exit 1; fi
  local hit
  hit=$(grep -oE "\"($prop)\"" "$dir/out/formal.json" | head -1 | tr -d '"') || true
  if [ -z "$hit" ]; then
    echo "FAIL $name: none of $prop is among the failed properties"; cat "$dir/out/formal.txt"; exit 1
  fi
  echo "ok $name: proof fails on $hit with $(ls "$dir"/out/paper/*_cex.vcd | xargs -n1 basename | tr '\n' ' ')"
}

plant drop 's/assign valid_d = en ? {valid_q\[LatencyCycles-2:0\], in_valid_i} : valid_q;/assign valid_d = {valid_q[LatencyCycles-2:0], in_valid_i};/' p1_stable
plant tag 's/assign flags_d = en ? {flags_q\[(LatencyCycles-1)\*FlagWidth-1:0\], flags_in} : flags_q;/assign flags_d = {flags_q[(LatencyCycles-1)*FlagWidth-1:0], flags_in};/' 'p4_tag|p1_stable'
