#!/usr/bin/env bash
# brdfsim's command-line behaviour: --help everywhere, exit code 2 with a message naming the bad
# value for bad input and no partial output file, eval through both engines, shard + merge equal
# to one run, and a waveform that reads back. Usage: cli_test.sh BRDFSIM WORK_DIR
set -uo pipefail
b=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fails=0 passes=0
ok() { passes=$((passes + 1)); }
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }

# expect_error CODE PATTERN CMD...: exit code CODE and stderr matching PATTERN.
expect_error() {
  local code=$1 pat=$2; shift 2
  "$@" > out.txt 2> err.txt
  local rc=$?
  if [ "$rc" -ne "$code" ]; then bad "$* exited $rc, expected $code"; cat err.txt; return; fi
  if ! grep -q -- "$pat" err.txt; then bad "$*: stderr lacks '$pat'"; cat err.txt; return; fi
  ok
}

for sub in "" sweep eval wave merge info coeffs paper gen gen-rtl borders tradeoff gen-arch-rtl budget hardest formal mutate models docs; do
  # shellcheck disable=SC2086
  if $b $sub --help > help.txt 2>&1 && grep -qi "usage" help.txt; then ok; else bad "$sub --help"; fi
done

# gen refuses a root that is not a brdfsim tree, naming it.
expect_error 2 "no-such-tree: not a brdfsim tree" $b gen --check --root no-such-tree

# info --json carries the formats and the latency.
$b info --json > info.json || bad "info --json"
for key in '"cos"' '"frac_bits": 14' '"n"' '"max": 1000' '"out"' '"latency_cycles"'; do
  grep -q -- "$key" info.json && ok || bad "info --json lacks $key"
done

# eval: both engines agree and keep the input order.
printf '16384 1\n16000 8\n# a comment\n\n-5 1000\n20000 0\n16383 1023\n' > v.txt
$b eval --engine golden -i v.txt > g.txt && $b eval --engine rtl -i v.txt > r.txt || bad "eval runs"
cmp -s g.txt r.txt && ok || bad "eval rtl != golden"
[ "$(wc -l < g.txt)" -eq 5 ] && ok || bad "eval line count"

# --arch knobs: the syntax in --help; a bad knob names itself and its range (exit 2); a missing
# toolchain is named (exit 2); an off-manifest configuration is built once, then found.
$b sweep --help | grep -q "FAMILY:KEY=VALUE" && ok || bad "sweep --help lacks the knob syntax"
expect_error 2 "knob l (index bits of the log2 (faithful: g) table) of exp2log2 must be 1..14, not 20" \
  $b sweep --arch exp2log2:w=17,l=20 --golden-only --n 1 --out never
expect_error 2 "exp2log2 has no knob 'q'" $b eval --arch exp2log2:q=3 -i v.txt
expect_error 2 "knob w (input width in bits) of paper must be 16..16, not 17" $b eval --arch paper:w=17 -i v.txt
expect_error 2 "unknown architecture 'exp3log3:w=16'" $b eval --arch exp3log3:w=16 -i v.txt
# An empty model cache of its own: a rerun in the same build tree must build the model again.
export XDG_CACHE_HOME="$work/xdg-cache"
expect_error 2 "needs Verilator" env PATH=/nonexistent "$b" sweep --arch exp2log2:w=13,l=5,e=5,f=17 --n 1 \
  --quiet --no-plots --out nv
$b models --arch exp2log2:w=13,l=5,e=5,f=17 --model single > m1.txt 2> m1.err || bad "models builds"
grep -q "building the RTL model exp2log2:w=13,l=5,e=5,f=17" m1.err && ok || bad "models: no build line"
$b models --arch exp2log2:w=13,l=5,e=5,f=17 --model single > m2.txt 2> m2.err || bad "models again"
[ ! -s m2.err ] && cmp -s m1.txt m2.txt && ok || bad "models: the second use built again"
[ -f "$(awk '{print $3}' m2.txt)" ] && ok || bad "models: no model.so at the printed path"
unset XDG_CACHE_HOME
grep -q '^16384 1 32768 0$' g.txt && ok || bad "eval 1.0 -> 32768"
grep -q '^20000 0 32768 3$' g.txt && ok || bad "eval flags for cos > 1 and n = 0"

# --arch faithful on eval: both engines agree; t = 1 gives exactly 1.0, cos <= 0 gives 0, and
# t = 1/2 at n = 3 gives exactly 1/8 (the x = 0 path: a power of two is exact).
printf '16384 1000\n8192 3\n0 5\n16383 1000\n1 1\n' > vf.txt
$b eval --arch faithful --engine golden -i vf.txt > gf.txt && $b eval --arch faithful --engine rtl -i vf.txt > rf.txt ||
  bad "eval --arch faithful runs"
cmp -s gf.txt rf.txt && ok || bad "eval --arch faithful: rtl != golden"
grep -q '^16384 1000 32768 0$' gf.txt && ok || bad "faithful: 1.0^1000 -> 32768"
grep -q '^8192 3 4096 0$' gf.txt && ok || bad "faithful: 0.5^3 -> 4096"
grep -q '^0 5 0 0$' gf.txt && ok || bad "faithful: cos 0 -> 0"

# budget: the faithful margin is printed; an architecture without a budget is refused by name.
expect_error 2 "exp2log2: no error budget" $b budget --arch exp2log2
expect_error 2 "unknown architecture 'nope'" $b budget --arch nope

# not_nearest: the sweep's count at n = 2 and 5 equals Python's own exact rounding of faithful's
# eval outputs (ties up), so the metric cannot silently count nothing.
python3 -c 'for n in (2, 5):
  for c in range(1, 16385): print(c, n)' > nn_in.txt
$b eval --arch faithful --engine golden -i nn_in.txt > nn_out.txt || bad "eval for not_nearest"
$b sweep --arch faithful --golden-only --n 2,5 --cos 1:16384 --quiet --no-plots --out nn > /dev/null ||
  bad "sweep for not_nearest"
if python3 - <<'EOF'
import json, sys
want = {2: 0, 5: 0}
for line in open("nn_out.txt"):
    c, n, spec, _ = map(int, line.split())
    s = 14 * n - 15
    want[n] += spec != (c ** n + (1 << (s - 1))) >> s
got = {e["n"]: e["not_nearest"] for e in json.load(open("nn/sweep.json"))["per_n"]}
sys.exit(0 if got == want and want[2] > 0 else f"not_nearest {got}, Python counts {want}")
EOF
then ok; else bad "sweep's not_nearest differs from Python's count"; fi

# hardest: n = 2's 128 exact ties in the JSON; an illegal n is refused by name, nothing written.
$b hardest --n 2,5 --no-plots --out hard > /dev/null 2>&1 || bad "hardest --n 2,5"
python3 -c 'import json,sys; j=json.load(open("hard/hardest.json")); sys.exit(j["ties"] != 128 or j["per_n"][1]["hardest"][0]["cos_code"] != 12642)' &&
  ok || bad "hardest.json: not 128 ties at n = 2 and cos 12642 first at n = 5"
expect_error 2 "n 1001 is not a legal exponent" $b hardest --n 1001 --out hard_bad
[ ! -e hard_bad/hardest.json ] && ok || bad "hardest --n 1001 wrote a report"

# Bad eval input: exit 2, the bad value named, nothing written.
printf '1 2\nabc 5\n' > bad1.txt
expect_error 2 "bad cos code 'abc'" $b eval -i bad1.txt -o never.txt
[ ! -e never.txt ] && ok || bad "eval left never.txt behind"
printf '40000 5\n' > bad2.txt
expect_error 2 "bad cos code '40000'" $b eval -i bad2.txt
printf '1 1024\n' > bad3.txt
expect_error 2 "bad n code '1024'" $b eval -i bad3.txt
printf '1 2 3\n' > bad4.txt
expect_error 2 "line 1" $b eval -i bad4.txt
expect_error 2 "no-such-file" $b eval -i no-such-file.txt
expect_error 2 "engine" $b eval --engine verilog -i v.txt
expect_error 2 "cannot write" $b eval -i v.txt -o /nonexistent-dir/x.txt

# Bad options: exit 2 with the value named.
expect_error 2 "bad --n value 'x'" $b sweep --n x --out s
expect_error 2 "bad --n value '5000'" $b sweep --n 5000 --out s
expect_error 2 "bad --cos value '5:1'" $b sweep --cos 5:1 --out s
expect_error 2 "bad shard '3/2'" $b sweep --shard 3/2 --out s
expect_error 2 "bad shard 'x'" $b sweep --shard x --out s
expect_error 2 "threads" $b sweep --threads abc --out s
expect_error 2 "cannot" $b sweep --n 1 --cos 0:10 --out /proc/brdfsim-no
expect_error 2 "--n" $b coeffs --n 0
# formal and mutate: the configuration, the folder and the counts are checked before any tool runs.
expect_error 2 "unknown architecture 'nope'" $b formal --arch nope --out f
expect_error 2 "no brdf.f in 'no-such-rtl'" $b formal --arch paper --rtl-dir no-such-rtl --out f
[ ! -e f ] && ok || bad "a refused formal left its --out directory behind"
expect_error 2 "unknown architecture 'nope'" $b mutate --arch nope --out m
expect_error 2 "mutants" $b mutate --mutants 0 --out m
expect_error 2 "out" $b mutate --arch paper
[ ! -e m ] && ok || bad "a refused mutate left its --out directory behind"
# ... and the rest of the bad inputs: non-numeric and out-of-range values, bad shard specs,
# unreadable and unwritable paths. None of them may leave the --out directory behind.
expect_error 2 "Value 0.9" $b coeffs --n 5 --target 0.9
expect_error 2 "Value abc" $b coeffs --n 5 --target abc
expect_error 2 "Value 999" $b sweep --threads 999 --out s
expect_error 2 "bad --cos value 'a:b'" $b sweep --cos a:b --out s
expect_error 2 "bad --cos value '-40000:0'" $b sweep --cos -40000:0 --out s
expect_error 2 "bad shard '1/0'" $b sweep --shard 1/0 --out s
expect_error 2 "bad shard '-1/2'" $b sweep --shard -1/2 --out s
expect_error 2 "bad shard '0/2/3'" $b sweep --shard 0/2/3 --out s
expect_error 2 "cannot write '/nonexistent-dir/x.json'" $b sweep --n 1 --cos 0:10 --quiet --no-plots \
  --json /nonexistent-dir/x.json --out s
[ ! -e s ] && ok || bad "a refused sweep left its --out directory behind"
mkdir -p a_dir
expect_error 2 "cannot read 'a_dir'" $b eval -i a_dir  # a directory opens, then fails to read
printf 'x 1\n' | { expect_error 2 "stdin: line 1: bad cos code 'x'" $b eval -o never2.txt; }
[ ! -e never2.txt ] && ok || bad "eval from stdin left never2.txt behind"
expect_error 2 "cannot write '/nonexistent-dir/w.fst'" $b wave --n 1 --cos 0:3 --out /nonexistent-dir/w.fst
[ -z "$(ls /nonexistent-dir 2> /dev/null)" ] && ok || bad "wave wrote into /nonexistent-dir"

# borders: the stability report as JSON, every width used within the declared one.
$b borders --json > borders.json || bad "borders --json"
python3 - borders.json <<'PY' && ok || bad "borders --json content"
import json, sys
j = json.load(open(sys.argv[1]))
assert [(b["n_lo"], b["n_hi"]) for b in j["borders"]] == [(31, 32), (63, 64), (255, 256)]
names = [w["name"] for w in j["widths"]]
assert names == ["u", "psi", "A", "B", "s1", "h1", "s2", "f"], names
assert all(w["needed"] <= w["declared"] for w in j["widths"])
PY

# Shards merged equal one run (exact statistics), and truncated JSON is refused.
slice="--n 0-3,31-33,1000-1001 --cos 16000:16384 --quiet --no-plots"
$b sweep $slice --out full > /dev/null || bad "sweep full slice"
$b sweep $slice --shard 0/2 --out s0 > /dev/null || bad "sweep shard 0"
$b sweep $slice --shard 1/2 --out s1 > /dev/null || bad "sweep shard 1"
$b merge s0/sweep.json s1/sweep.json --json merged.json 2> /dev/null || bad "merge"
python3 "$here/same_report.py" full/sweep.json merged.json wall_s,shards,threads > /dev/null && ok ||
  bad "merged report differs from the single run"
head -c 200 s0/sweep.json > trunc.json
expect_error 2 "trunc.json" $b merge trunc.json s1/sweep.json --json m2.json
[ ! -e m2.json ] && ok || bad "merge left m2.json behind"
expect_error 2 "overlap" $b merge s0/sweep.json s0/sweep.json
expect_error 2 "cannot read 'no-such.json'" $b merge no-such.json s1/sweep.json
expect_error 2 "cannot read 'a_dir'" $b merge a_dir s1/sweep.json
expect_error 2 "cannot write '/nonexistent-dir/m.json'" $b merge s0/sweep.json s1/sweep.json \
  --json /nonexistent-dir/m.json
expect_error 2 "cannot write '/nonexistent-dir/m.csv'" $b merge s0/sweep.json s1/sweep.json \
  --json m3.json --csv /nonexistent-dir/m.csv
[ ! -e m3.json ] && ok || bad "merge left m3.json behind"

# Every sweep report names its architecture, paper included; merge refuses to join two
# architectures (naming both and both files), and reads a report without the field as paper.
grep -q '"arch": "paper"' s0/sweep.json && ok || bad "sweep.json of the paper unit lacks \"arch\": \"paper\""
grep -q '"arch": "paper"' merged.json && ok || bad "merged report lacks its arch"
$b sweep $slice --shard 1/2 --arch lyon --out s1_lyon > /dev/null || bad "sweep --arch lyon shard 1"
grep -q '"arch": "lyon"' s1_lyon/sweep.json && ok || bad "sweep.json of lyon lacks its arch"
expect_error 2 "different architectures: 's0/sweep.json' is arch 'paper', 's1_lyon/sweep.json' is arch 'lyon'" \
  $b merge s0/sweep.json s1_lyon/sweep.json --json m4.json
[ ! -e m4.json ] && ok || bad "a refused merge left m4.json behind"
python3 - s1/sweep.json old_s1.json <<'PY' || bad "cannot write a report without arch"
import json, sys
j = json.load(open(sys.argv[1]))
del j["arch"]
json.dump(j, open(sys.argv[2], "w"))
PY
$b merge s0/sweep.json old_s1.json --json m5.json 2> /dev/null && ok || bad "merge of a report without arch (paper)"
expect_error 2 "'old_s1.json' is arch 'paper', 's1_lyon/sweep.json' is arch 'lyon'" \
  $b merge old_s1.json s1_lyon/sweep.json
expect_error 2 "'s1_lyon/sweep.json' is arch 'lyon', 'old_s1.json' is arch 'paper'" \
  $b merge s1_lyon/sweep.json old_s1.json

# tradeoff: its flags documented, bad values refused before any sweep.
$b tradeoff --help > th.txt 2>&1
for flag in --devices --skip-pnr --skip-synth --quick --cache --jobs; do
  grep -q -- "$flag" th.txt && ok || bad "tradeoff --help lacks $flag"
done
expect_error 2 "cannot create directory '/proc/brdfsim-cache'" $b tradeoff --cache /proc/brdfsim-cache --out t_bad
expect_error 2 "unknown iCE40 device 'ecp5'" $b tradeoff --devices hx8k,ecp5 --out t_bad
expect_error 2 "names no device" $b tradeoff --devices , --out t_bad
expect_error 2 "unknown architecture 'nope'" $b tradeoff --arch nope --out t_bad
[ ! -e t_bad ] && ok || bad "a refused tradeoff left its --out directory behind"
# Without place and route: no Fmax, so latency_ns and throughput_mps are null, not made up.
$b tradeoff --quick --skip-synth --quiet --no-plots --arch lyon --out t_q > /dev/null || bad "tradeoff --quick"
python3 - t_q/tradeoff.json <<'PY' && ok || bad "tradeoff.json without place and route"
import json, sys
r = json.load(open(sys.argv[1]))[0]
assert r["arch"] == "lyon" and r["latency_cycles"] == 4, r
assert r["fmax_mhz"] is None and r["latency_ns"] is None and r["throughput_mps"] is None, r
assert r["ice40"] == [], r
PY

# A waveform of a slice that reads back, with its save file.
$b wave --n 32 --cos 16370:16384 --out w.fst > /dev/null 2>&1 || bad "wave"
[ -s w.fst ] && [ -s w.gtkw ] && ok || bad "wave wrote no w.fst / w.gtkw"
if fst2vcd w.fst > w_back.vcd 2> /dev/null && grep -q 'out_spec_o' w_back.vcd; then ok; else bad "w.fst does not read back"; fi
$b wave --n 32 --cos 16370:16384 --vcd --out w2.vcd > /dev/null 2>&1 && grep -q '\$enddefinitions' w2.vcd && ok || bad "wave --vcd"
expect_error 2 "too many" $b wave --n all --cos all --out big.fst

echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
