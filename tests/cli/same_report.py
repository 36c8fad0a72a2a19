#!/usr/bin/env python3
"""Two sweep reports (sweep.json, brdfsim merge --json) are equal in every field but wall_s,
provenance and the fields named: exit 0, else 1 after naming the fields that differ. The one
comparison of the shard, kill-and-resume and Slurm tests.
usage: same_report.py A.json B.json [FIELD,FIELD...]"""
import json
import sys

named = sys.argv[3] if len(sys.argv) > 3 else ""
skip = {"wall_s", "provenance"} | set(filter(None, named.split(",")))
a, b = (json.load(open(p)) for p in sys.argv[1:3])
bad = sorted(k for k in set(a) | set(b) if k not in skip and a.get(k) != b.get(k))
if bad:
    print("differ in:", ", ".join(bad))
    sys.exit(1)
