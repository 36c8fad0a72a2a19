#!/usr/bin/env bash
# Why: a sweep killed at any point and resumed, any number of times, must give the bits of one
# uninterrupted run, and a checkpoint that is not this sweep's must be refused.
# The paper unit's whole sweep (1,024 n codes, 67,108,864 vectors) on 2 threads, a checkpoint
# every 0.05 s: SIGKILL at random times until at least KILLS (default 5) kills hit a running
# sweep whose checkpoint grew, then a resume to the end; sweep.json equal but for wall_s,
# per_n.csv byte for byte. The same with 2 shards, shard 1 killed (SIGKILL) and resumed, merged.
# SIGTERM and SIGINT: a last checkpoint and exit code 75. Refused with exit code 2, the file
# left as it was: other options, another build of brdfsim, a corrupt file.
# usage: kill_resume_test.sh BRDFSIM WORK_DIR [KILLS]
set -uo pipefail
b=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
work=$2
kills_wanted=${3:-5}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
seed=${BRDF_KILL_SEED:-$(( $(date +%s) % 32768 ))}
RANDOM=$seed
echo "kill_resume: seed $seed (BRDF_KILL_SEED=$seed repeats the kill times)"
fail() { echo "FAIL: $*"; exit 1; }
opts=(--quiet --no-plots --threads 2)
run=("${opts[@]}" --checkpoint-every 0.2)

# Equal reports: every field but wall_s (and those named in $3, comma-separated).
same() { python3 "$here/same_report.py" "$@"; }
# n codes held by a checkpoint (0 when there is none).
held() {
  [ -f "$1" ] || { echo 0; return; }
  python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["result"]["n_codes"]))' "$1"
}
# An exec that starts brdfsim with SIGINT at its default: a background job of a script
# inherits it ignored, and an ignored signal never reaches the sweep.
sigdfl() { exec python3 -c 'import os,signal,sys; signal.signal(signal.SIGINT, signal.SIG_DFL); os.execv(sys.argv[1], sys.argv[1:])' "$@"; }
# Waits until the sweep of PID runs: its checkpoint writer and workers are threads, started after
# the signals are taken over (a signal before that ends the process as usual).
sweeping() {
  for _ in $(seq 200); do
    [ "$(ls "/proc/$1/task" 2> /dev/null | wc -l)" -ge 3 ] && return 0
    sleep 0.05
  done
  fail "the sweep of process $1 did not start"
}

start=$(date +%s%N)
"$b" sweep "${run[@]}" --out one > /dev/null || fail "uninterrupted sweep"
[ ! -e one/checkpoint.json ] || fail "a finished sweep left its checkpoint"
# A fifth of this run's time: the signals below come that long after a start.
span_ms=$(( ($(date +%s%N) - start) / 5000000 ))

# Seconds from a sweep's start to a signal that finds some n codes done on a busy machine (each
# thread loads its model first) and leaves most: 0.3 s and a fifth of the uninterrupted run.
after_start() { awk -v ms="$span_ms" 'BEGIN { print 0.3 + ms / 1000 }'; }

# kill_until OUT N ARGS...: SIGKILL `sweep ARGS --out OUT --resume` until N kills hit a sweep
# whose checkpoint held more n codes than the last one but not all, then let it finish. Each kill
# comes at a random point of the 0.05 s after the run's first checkpoint write (a new file: a new
# inode), so it lands in a running sweep on a quiet machine and on a busy one alike. A sweep that
# finishes before its N kills is started again from nothing.
kill_run=("${opts[@]}" --checkpoint-every 0.05)
inode() { stat -c %i "$1" 2> /dev/null || echo none; }
kill_until() {
  local out=$1 want=$2; shift 2
  local kills=0 tries=0 last=0 pid now before
  while [ "$kills" -lt "$want" ]; do
    tries=$((tries + 1))
    [ "$tries" -le $((want * 8)) ] || fail "$out: only $kills of $want kills in $tries tries"
    before=$(inode "$out/checkpoint.json")
    "$b" sweep "$@" "${kill_run[@]}" --out "$out" --resume > /dev/null 2>> "$out.log" &
    pid=$!
    while kill -0 "$pid" 2> /dev/null && [ "$(inode "$out/checkpoint.json")" = "$before" ]; do sleep 0.005; done
    sleep "0.0$(printf %02d $((RANDOM % 50)))"
    if ! kill -0 "$pid" 2> /dev/null; then
      wait "$pid" || fail "$out: sweep failed before the kill"
      echo "  $out finished before $want kills: again from the start"
      rm -rf "$out" "$out.log"
      kills=0 last=0
      continue
    fi
    kill -KILL "$pid"
    wait "$pid" 2> /dev/null
    now=$(held "$out/checkpoint.json")
    [ "$now" -ge "$last" ] || fail "$out: the checkpoint went back from $last to $now n codes"
    echo "  SIGKILL $tries ($out): checkpoint holds $now n codes"
    if [ "$now" -gt "$last" ] && [ "$now" -lt "$total" ]; then kills=$((kills + 1)); fi
    last=$now
  done
  "$b" sweep "$@" "${run[@]}" --out "$out" --resume > /dev/null 2>> "$out.log" || fail "$out: the last resume"
  [ ! -e "$out/checkpoint.json" ] || fail "$out: the finished sweep left its checkpoint"
  echo "  $out: $kills kills, $(grep -c 'resumed from' "$out.log") resumes"
}

total=1024
kill_until k "$kills_wanted"
same one/sweep.json k/sweep.json || fail "killed and resumed sweep.json differs from one run"
cmp one/per_n.csv k/per_n.csv || fail "killed and resumed per_n.csv differs from one run"

# Sharded: shard 0 runs through, shard 1 is killed and resumed; the merge equals one run.
"$b" sweep --shard 0/2 "${run[@]}" --json s0.json --out s0 > /dev/null || fail "shard 0"
total=512
kill_until s1 2 --shard 1/2 --json s1.json
"$b" merge s0.json s1.json --json all.json --csv all.csv 2> /dev/null || fail "merge of the shards"
same one/sweep.json all.json shards || fail "merged shards (one killed) differ from one run"
cmp one/per_n.csv all.csv || fail "merged per_n.csv differs from one run's"
if same one/sweep.json s0.json shards > /dev/null; then fail "the comparison does not see a missing shard"; fi

# SIGTERM and SIGINT: a last checkpoint, exit code 75, the message naming the file.
for sig in TERM INT; do
  rm -rf t
  sigdfl "$b" sweep "${opts[@]}" --checkpoint-every 60 --out t > /dev/null 2> t.err &
  pid=$!
  sweeping "$pid"
  sleep "$(after_start)"
  kill -"$sig" "$pid"
  wait "$pid"
  rc=$?
  [ "$rc" -eq 75 ] || fail "SIG$sig: exit code $rc, expected 75 ($(cat t.err))"
  grep -q "SIG$sig: stopped; checkpoint 't/checkpoint.json'" t.err || fail "SIG$sig message: $(cat t.err)"
  n=$(held t/checkpoint.json)
  [ "$n" -gt 0 ] && [ "$n" -lt 1024 ] || fail "SIG$sig: the last checkpoint holds $n n codes"
  echo "  SIG$sig: exit 75, checkpoint of $n n codes (none written before it: every 60 s)"
done
"$b" sweep "${run[@]}" --out t --resume > /dev/null 2> t.err || fail "resume after SIGINT"
same one/sweep.json t/sweep.json || fail "resumed after SIGINT differs from one run"

# Bad options: exit code 2, the value named.
"$b" sweep "${opts[@]}" --checkpoint-every 0 --resume --out x > /dev/null 2> err.txt
[ $? -eq 2 ] && grep -q -- "--resume needs --checkpoint-every above 0" err.txt || fail "--resume without checkpoints: $(cat err.txt)"
[ ! -e x ] || fail "a refused sweep created its --out directory"
"$b" sweep "${opts[@]}" --checkpoint-every=-1 --out x > /dev/null 2> err.txt
[ $? -eq 2 ] && grep -q -- "--checkpoint-every" err.txt || fail "--checkpoint-every -1: $(cat err.txt)"

# Refusals: exit code 2, the reason named, the checkpoint left as it was.
sigdfl "$b" sweep "${opts[@]}" --checkpoint-every 60 --out r > /dev/null 2>&1 &
pid=$!
sweeping "$pid"
sleep "$(after_start)"
kill -TERM "$pid"
wait "$pid"
[ -f r/checkpoint.json ] || fail "no checkpoint to refuse"
cp r/checkpoint.json keep.json
refused() {
  local pat=$1; shift
  "$@" > /dev/null 2> err.txt
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$* exited $rc, expected 2: $(cat err.txt)"
  grep -q -- "$pat" err.txt || fail "$*: message lacks '$pat': $(cat err.txt)"
  cmp -s r/checkpoint.json keep.json || fail "$*: the refused checkpoint changed"
  [ ! -e r/sweep.json ] || fail "$*: a refused resume wrote a report"
  echo "  refused: $(head -c 150 err.txt)"
}
refused "other options: n_codes" "$b" sweep "${run[@]}" --n 0-511 --out r --resume
refused "other options: engine" "$b" sweep "${run[@]}" --golden-only --out r --resume
refused "other options: cos_range" "$b" sweep "${run[@]}" --cos=-100:100 --out r --resume
refused "other options: shard" "$b" sweep "${run[@]}" --shard 1/2 --out r --resume
# Another build: the same executable with one byte more is another file, and still runs.
cp "$b" other-build && printf x >> other-build
refused "another build of the models" ./other-build sweep "${run[@]}" --out r --resume
python3 - <<'EOF'
import json
j = json.load(open("keep.json"))
j["arch"] = "faithful"
json.dump(j, open("arch.json", "w"))
j = json.load(open("keep.json"))
j["result"]["per_n"][0]["count"] += 1  # a changed figure: the hash no longer matches
json.dump(j, open("edited.json", "w"))
EOF
for f in arch edited truncated garbage; do
  case $f in
    truncated) head -c 500 keep.json > r/checkpoint.json ;;
    garbage) echo '[1, 2, 3]' > r/checkpoint.json ;;
    *) cp $f.json r/checkpoint.json ;;
  esac
  cp r/checkpoint.json keep.json
  case $f in
    arch) pat="is of architecture \"faithful\"" ;;
    edited) pat="corrupt: its result does not match its hash" ;;
    truncated) pat="corrupt: not valid JSON" ;;
    garbage) pat="not a brdfsim sweep checkpoint" ;;
  esac
  refused "$pat" "$b" sweep "${run[@]}" --out r --resume
done
echo "PASS: killed $kills_wanted+ times and resumed, and a killed shard, equal one run; signals exit 75; bad checkpoints refused"
