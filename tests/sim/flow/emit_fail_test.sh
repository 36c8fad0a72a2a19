#!/usr/bin/env bash
# The emitted bench can fail: one wrong expected spec in the vector file makes it print FAIL and
# exit non-zero under Icarus and Verilator; bad input to `brdfsim emit` (unknown arch, bad knob,
# unwritable --out) exits 2, names the bad value and writes nothing.
# Usage: emit_fail_test.sh BRDFSIM WORK
set -euo pipefail
brdfsim=$1 work=$2
ulimit -c 0  # Verilator's $fatal aborts: no core files
rm -rf "$work"
mkdir -p "$work"
expect_exit2() {  # expect_exit2 NEEDLE ARGS...: exit code 2, NEEDLE in the message, nothing written
  local needle=$1 rc=0
  shift
  "$brdfsim" emit "$@" > "$work/bad.out" 2>&1 || rc=$?
  [ "$rc" = 2 ] || { echo "FAIL: emit $* exited $rc, not 2"; cat "$work/bad.out"; exit 1; }
  grep -qF -- "$needle" "$work/bad.out" || { echo "FAIL: emit $*: no '$needle' in:"; cat "$work/bad.out"; exit 1; }
}
expect_exit2 "nosuch" --arch nosuch --out "$work/x"
expect_exit2 "knob l" --arch exp2log2:w=16,l=40 --out "$work/x"
touch "$work/afile"
expect_exit2 "$work/afile/sub" --arch paper --out "$work/afile/sub"
mkdir "$work/other" && touch "$work/other/keep.txt"
expect_exit2 "$work/other" --arch paper --out "$work/other"
left=$(find "$work" -mindepth 1 | sort | tr '\n' ' ')
[ "$left" = "$work/afile $work/bad.out $work/other $work/other/keep.txt " ] ||
  { echo "FAIL: bad input left files behind: $left"; exit 1; }

"$brdfsim" emit --arch paper --out "$work/ip" > /dev/null
cd "$work/ip"
# The third vector's expected spec, one higher: a wrong golden value the bench must catch.
hit=$(grep -vn '^//' brdf_unit_vectors.hex | sed -n 3p)  # "LINE:cos n spec flags"
read -r cos n spec flags <<< "${hit#*:}"
sed "${hit%%:*}s/.*/$cos $n $(printf %x $((16#$spec + 1))) $flags/" brdf_unit_vectors.hex > bad.hex
[ "$(diff brdf_unit_vectors.hex bad.hex | grep -c '^>')" = 1 ] || { echo "FAIL: the planted error"; exit 1; }
check_fail() {  # check_fail NAME CMD...: exit non-zero, FAIL with 1 mismatch printed
  local name=$1 rc=0
  shift
  "$@" +vectors=bad.hex > "$name.out" 2>&1 || rc=$?
  [ "$rc" != 0 ] || { echo "FAIL: $name exited 0 on a wrong expected value"; cat "$name.out"; exit 1; }
  grep -q '^FAIL: 1 mismatches' "$name.out" || { echo "FAIL: $name printed no FAIL line"; cat "$name.out"; exit 1; }
  echo "emit bench, $name: $(grep '^FAIL' "$name.out") (exit $rc)"
}
iverilog -g2012 -o tb.vvp -c brdf.f tb_brdf_unit.sv
check_fail icarus vvp -n tb.vvp
verilator --binary --timing --timescale 1ns/1ps -f brdf.f tb_brdf_unit.sv --top-module tb_brdf_unit -Mdir obj > verilator.log 2>&1
check_fail verilator obj/Vtb_brdf_unit
