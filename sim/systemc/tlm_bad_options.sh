#!/usr/bin/env bash
# brdf_tlm refuses bad options and input with exit code 2 and a message naming the value.
# Usage: tlm_bad_options.sh BRDF_TLM WORKDIR
set -uo pipefail
prog=$1 dir=$2
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
rm -rf "$dir" && mkdir -p "$dir"
. "$(dirname "$0")/expect_exit.sh"
printf '100 5\n16384 1000\n' > "$dir/ok.txt"
expect 0 "Usage" --help
expect 2 "--fragments" --fidelity lt
expect 2 "$dir/none.txt" --fragments "$dir/none.txt"
printf '100 5\n5 2000\n' > "$dir/bad.txt"
expect 2 "line 2: bad n code '2000'" --fragments "$dir/bad.txt"
expect 2 "xx" --fragments "$dir/ok.txt" --fidelity xx
expect 2 "nosuch" --fragments "$dir/ok.txt" --arch nosuch
expect 2 "0" --fragments "$dir/ok.txt" --block 0
expect 2 "4097" --fragments "$dir/ok.txt" --block 4097
expect 2 "1e+07" --fragments "$dir/ok.txt" --clock-mhz 1e7
expect 2 "$dir/no/dir/r.txt" --fragments "$dir/ok.txt" --out-results "$dir/no/dir/r.txt"
expect 0 '"pass":true' --fragments "$dir/ok.txt" --fidelity ca
[ "$fail" -eq 0 ] && echo "tlm_bad_options: all refused as expected"
exit "$fail"
