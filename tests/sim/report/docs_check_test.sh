#!/usr/bin/env bash
# `brdfsim docs --check`: the committed pages agree with their committed JSON; a copy with one
# number edited (in a results table, in a topic page's table, in a topic page's prose) fails
# naming the page, the table or field and the line; bad input exits 2 and writes nothing;
# `brdfsim docs` rewrites the edited pages.
# usage: docs_check_test.sh BRDFSIM DOCS_DIR WORK_DIR
set -uo pipefail
b=$1 docs=$2 work=$3
fails=0
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }

"$b" docs --check --data "$docs/data" --out "$docs" ||
  bad "the committed pages disagree with docs/data"

rm -rf "$work" && mkdir -p "$work" && cd "$work"
cp -r "$docs/templates" "$docs/data" "$work/" && cp "$docs"/*.md "$work/"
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

# A topic page made from a template: its borders table, then a number of its prose.
topic=$work/stability.md
row=$(grep -n '^| 31/32 |' "$topic" | head -1 | cut -d: -f1)
[ -n "$row" ] || bad "no 31/32 row in $topic"
cp "$topic" stability.orig
sed -i "${row}s/| 31\/32 |/| 31\/33 |/" "$topic"
"$b" docs --check --data "$work/data" --out "$work" 2> err.txt
rc=$?
[ "$rc" = 1 ] && grep -q "stability.md: table borders disagrees with its data at line $row" err.txt ||
  bad "an edited topic table: exit $rc, $(cat err.txt)"
cp stability.orig "$topic"
prose=$work/correct-rounding.md
row=$(grep -n ' exact ties\.$' "$prose" | head -1 | cut -d: -f1)
[ -n "$row" ] || bad "no line of exact ties in $prose"
sed -i "${row}s/\([0-9]\) exact ties/\19 exact ties/" "$prose"
"$b" docs --check --data "$work/data" --out "$work" 2> err.txt
rc=$?
[ "$rc" = 1 ] && grep -q "correct-rounding.md: value hardest.json /ties disagrees with its data at line $row" err.txt ||
  bad "an edited number in a topic page's prose: exit $rc, $(cat err.txt)"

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
cmp -s "$prose" "$docs/correct-rounding.md" || bad "the rewritten topic page differs from the committed"

[ "$fails" = 0 ] && echo "docs check: all passed" || echo "docs check: $fails failed"
exit $((fails > 0))
