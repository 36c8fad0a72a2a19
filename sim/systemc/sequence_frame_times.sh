#!/usr/bin/env bash
# The SystemC pipeline on each frame of a sequence: `brdfsim scene ... --frames N
# --dump-fragments DIR/f.txt` writes one fragment stream per frame (DIR/f_NNN.txt); each goes
# through brdf_sc_pipeline, which checks every result against the golden reference and gives the
# frame time at the clock. Prints one line per frame and writes DIR/frame_times.json.
# Usage: sequence_frame_times.sh BRDF_SC_PIPELINE DIR [UNITS [CLOCK_MHZ]]
set -euo pipefail
sc=$1 dir=$2 units=${3:-1} mhz=${4:-100}
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
shopt -s nullglob
streams=("$dir"/*_[0-9][0-9][0-9].txt)
if [ "${#streams[@]}" -eq 0 ]; then
  echo "sequence_frame_times: no per-frame streams (*_NNN.txt) in '$dir'" >&2
  exit 2
fi
printf "%-12s %12s %12s %14s  %s\n" stream fragments cycles "frame time ms" result
json="[" sep=""
for f in "${streams[@]}"; do
  name=$(basename "$f" .txt)
  "$sc" --fragments "$f" --units "$units" --clock-mhz "$mhz" --label "$name" \
    --json "$dir/$name.sc.json" > "$dir/$name.sc.log"
  # One report per frame: transactions, cycles, simulated seconds, pass.
  read -r n cyc sim pass < <(python3 -c 'import json,sys; j=json.load(open(sys.argv[1]));
print(j["transactions"], j["cycles"], j["simulated_s"], j["pass"])' "$dir/$name.sc.json")
  printf "%-12s %12s %12s %14.4f  %s\n" "$name" "$n" "$cyc" "$(python3 -c "print($sim * 1e3)")" \
    "$([ "$pass" = True ] && echo PASS || echo FAIL)"
  ok=$([ "$pass" = True ] && echo true || echo false)
  json="$json$sep{\"stream\": \"$name\", \"fragments\": $n, \"cycles\": $cyc,"
  json="$json \"frame_time_s\": $sim, \"pass\": $ok}" sep=","
  [ "$pass" = True ] || { echo "sequence_frame_times: $name failed (see $dir/$name.sc.log)" >&2; exit 1; }
done
echo "$json]" > "$dir/frame_times.json"
echo "sequence_frame_times: ${#streams[@]} frames, $units unit(s) at $mhz MHz -> $dir/frame_times.json"
