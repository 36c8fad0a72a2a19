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

# The copy keeps the tree's shape: the pages in docs/, the front page (README.md) above them.
rm -rf "$work" && mkdir -p "$work/docs" && cd "$work"
cp "$docs/../README.md" "$work/"
top=$work
work=$top/docs
cp -r "$docs/templates" "$docs/data" "$work/" && cp "$docs"/*.md "$work/"
# edited PAGE ROW SED ORIGIN: PAGE with SED applied to line ROW must fail --check (exit 1) with a
# message naming the page, ORIGIN (its table or value) and the line; the page is restored after.
edited() {
  local page=$1 row=$2 expr=$3 origin=$4 rc
  [ -n "$row" ] || { bad "no line to edit in $page"; return; }
  cp "$page" "$page.orig"
  sed -i "${row}${expr}" "$page"
  "$b" docs --check --data "$work/data" --out "$work" 2> err.txt
  rc=$?
  [ "$rc" = 1 ] && grep -q "$(basename "$page"): $origin disagrees with its data at line $row" err.txt ||
    bad "$page line $row edited: exit $rc, $(cat err.txt)"
  mv "$page.orig" "$page"
}
page=$work/results-accuracy.md
# A results table (the first accuracy row's vectors column), a topic page's table (stability's
# borders), a number in a topic page's prose (correct-rounding's exact ties).
edited "$page" "$(grep -n '^| [a-z].* | [0-9,]* | [0-9,]* |' "$page" | head -1 | cut -d: -f1)" \
  's/| \([0-9]\)/| 9\1/' "table accuracy"
edited "$work/stability.md" "$(grep -n '^| 31/32 |' "$work/stability.md" | head -1 | cut -d: -f1)" \
  's/| 31\/32 |/| 31\/33 |/' "table borders"
prose=$work/correct-rounding.md
edited "$prose" "$(grep -n ' exact ties\.$' "$prose" | head -1 | cut -d: -f1)" \
  's/\([0-9]\) exact ties/\19 exact ties/' "value hardest.json /ties"
edited "$top/README.md" "$(grep -n 'max abs error [0-9.]*, at n' "$top/README.md" | head -1 | cut -d: -f1)" \
  's/max abs error 0\./max abs error 1./' "value sweep/paper.json /max_abs"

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

# Both kinds of page edited again and left so: `brdfsim docs` must rewrite them.
sed -i 's/ exact ties\./ exact tie./' "$prose"
sed -i 's/^| paper |/| paper? |/' "$page"
sed -i 's/^# brdfsim$/# brdfsim?/' "$top/README.md"
cmp -s "$page" "$docs/results-accuracy.md" && bad "the accuracy page was not edited"
"$b" docs --data "$work/data" --out "$work" > /dev/null || bad "docs on the copy"
"$b" docs --check --data "$work/data" --out "$work" > /dev/null ||
  bad "--check after docs rewrote the page"
cmp -s "$page" "$docs/results-accuracy.md" || bad "the rewritten page differs from the committed"
cmp -s "$prose" "$docs/correct-rounding.md" || bad "the rewritten topic page differs from the committed"
cmp -s "$top/README.md" "$docs/../README.md" || bad "the rewritten README differs from the committed"

[ "$fails" = 0 ] && echo "docs check: all passed" || echo "docs check: $fails failed"
exit $((fails > 0))
