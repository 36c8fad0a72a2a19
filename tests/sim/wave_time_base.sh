#!/usr/bin/env bash
# brdfsim wave traces in the unit's own time: at --clock-mhz F the VCD's clk_i rises every
# 10^6 / F ps in a 1 ps timescale (10 ns at the default 100 MHz), and the .gtkw zoom keeps the
# same clocks per pixel (2^-zoom = 1.6 x the period in ps). The expected periods are computed
# here from F, not read from the code.
# Usage: wave_time_base.sh BRDFSIM WORKDIR
set -euo pipefail
b=$1 dir=$2
rm -rf "$dir" && mkdir -p "$dir"
check() {  # check OUT_STEM PERIOD_PS [brdfsim wave options...]
  local stem=$1 period=$2
  shift 2
  "$b" wave --n 1,1000 --cos 16380:16384 --vcd --out "$dir/$stem.vcd" "$@" > /dev/null
  python3 - "$dir/$stem.vcd" "$dir/$stem.gtkw" "$period" <<'PY'
import math, re, sys
vcd, gtkw, period = open(sys.argv[1]).read(), open(sys.argv[2]).read(), int(sys.argv[3])
scale = re.search(r"\$timescale\s+(\S+)\s+\$end", vcd).group(1)
assert scale == "1ps", f"timescale {scale}, want 1ps"
clk = re.search(r"\$var wire\s+1 (\S+) clk_i \$end", vcd).group(1)
t, rises = 0, []
for line in vcd.split("$enddefinitions", 1)[1].splitlines():
    if line.startswith("#"):
        t = int(line[1:])
    elif line == "1" + clk:
        rises.append(t)
steps = [b - a for a, b in zip(rises, rises[1:])]
# The harness's reset holds clk_i high over its cycles (no falling edge is driven there), so a
# gap may span whole clocks; every other rise is one period after the last.
ok = len(rises) > 10 and steps.count(period) >= len(steps) - 2 and all(s % period == 0 for s in steps)
assert ok, f"clk_i rises {len(rises)} times, steps {sorted(set(steps))}, want {period}"
zoom = float(re.search(r"^\*(-?[0-9.]+) ", gtkw, re.M).group(1))
assert abs(2 ** -zoom - 1.6 * period) < 1e-6 * period, f"gtkw zoom {zoom} for period {period}"
print(f"wave_time_base: {len(rises)} rising edges {period} ps apart, timescale 1ps, zoom {zoom:.3f}")
PY
}
check default 10000
check f250 4000 --clock-mhz 250
check f33 30304 --clock-mhz 33   # 30303.03 ps, rounded to even ps
"$b" wave --n 1 --cos 0:3 --clock-mhz 0 --out "$dir/x.fst" > "$dir/bad.txt" 2>&1 && exit 1
grep -q -- "--clock-mhz" "$dir/bad.txt"
echo "wave_time_base: --clock-mhz 0 refused"
