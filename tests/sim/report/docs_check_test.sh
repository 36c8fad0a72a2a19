#!/usr/bin/env bash
# `brdfsim docs --check`: the committed results pages agree with their committed JSON; a copy
# with one number edited fails naming the page, the table and the line; bad input exits 2 and
# writes nothing; `brdfsim docs` rewrites the edited page.
# usage: docs_check_test.sh BRDFSIM DOCS_DIR WORK_DIR
set -uo pipefail
b=$1 docs=$2 work=$3
fails=0
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }

"$b" docs --check --data "$docs/data" --out "$docs" ||
  bad "the committed pages disagree with docs/data"

rm -rf "$work" && mkdir -p "$work" && cd "$work"
cp -r "$docs/templates" "$docs/data" "$work/" && cp "$docs"/results*.md "$work/"
page=$work/results-accuracy.md
# The first row of the accuracy table: its vectors column, one digit changed.
row=$(grep -n '^| [a-z].* | [0-9,]* | [0-9,]* |' "$page" | head -1 | cut -d: -f1)
[ -n "$row" ] || bad "no accuracy row in $page"
sed -i "${row}s/| \([0-9]\)/| 9\1/" "$page"
"$b" docs --check --data "$work/data" --out "$work" 2> err.txt
rc=$?
[ "$rc" = 1 ] || bad "an edited table: exit $rc, not 1"
grep -q "results-accuracy.md: table accuracy disagrees with its data at line $row" err.txt ||
  bad "the message names neither the page, the table nor line $row: $(cat err.txt)"

# Bad input: exit 2, the bad value named, no page touched.
cp "$page" before.md
"$b" docs --data "$work/nowhere" --out "$work" 2> err.txt
rc=$?
[ "$rc" = 2 ] && grep -q "nowhere" err.txt ||
  bad "a missing --data: exit $rc, $(cat err.txt)"
mv "$work/data/hardest.json" "$work/hardest.json.away"
"$b" docs --data "$work/data" --out "$work" 2> err.txt
rc=$?
[ "$rc" = 2 ] && grep -q "hardest.json" err.txt ||
  bad "a missing JSON file: exit $rc, $(cat err.txt)"
cmp -s before.md "$page" || bad "a refused run changed $page"
mv "$work/hardest.json.away" "$work/data/hardest.json"

"$b" docs --data "$work/data" --out "$work" > /dev/null || bad "docs on the copy"
"$b" docs --check --data "$work/data" --out "$work" > /dev/null ||
  bad "--check after docs rewrote the page"
cmp -s "$page" "$docs/results-accuracy.md" || bad "the rewritten page differs from the committed"

[ "$fails" = 0 ] && echo "docs check: all passed" || echo "docs check: $fails failed"
exit $((fails > 0))
