#!/usr/bin/env bash
# Bad options and bad input are refused with exit code 2 and a message that names the value;
# an injected fault (a test of the scoreboard) makes the run fail with exit code 1.
# Usage: bad_options.sh BRDF_SC_PIPELINE WORKDIR
set -uo pipefail
prog=$1 dir=$2
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
rm -rf "$dir" && mkdir -p "$dir"
. "$(dirname "$0")/expect_exit.sh"

expect 2 "1.5" --stall 1.5
expect 2 "-0.1" --gap -0.1
expect 2 "0" --units 0
expect 2 "abc" --transactions abc
expect 2 "foo" --dispatch foo
expect 2 "-3" --clock-mhz -3
expect 2 "1e+07" --clock-mhz 1e7
expect 2 "$dir/none.txt" --fragments "$dir/none.txt"
printf '100 5\n5 2000\n' > "$dir/bad.txt"
expect 2 "line 2: bad n code '2000'" --fragments "$dir/bad.txt"
printf '100\n' > "$dir/bad2.txt"
expect 2 "line 1: expected 'cos_code n_code', got 1 fields" --fragments "$dir/bad2.txt"
expect 2 "--fragments" --fragments "$dir/bad.txt" --transactions 5
expect 2 "$dir/no/such/dir/r.json" -n 10 --json "$dir/no/such/dir/r.json"

# The scoreboard catches each kind of fault (and the run exits 1).
expect 1 "lost 1" -n 2000 --stall 0.3 --inject-fault drop
expect 1 "duplicated 1" -n 2000 --stall 0.3 --inject-fault duplicate
expect 1 "mismatches 1," -n 2000 --stall 0.3 --inject-fault corrupt
expect 1 "MISMATCH unit 0" -n 2000 --stall 0.3 --inject-fault corrupt
expect 0 "result: PASS" -n 2000 --stall 0.3

[ "$fail" -eq 0 ] && echo "bad_options: all refused as expected"
exit "$fail"
