#!/usr/bin/env bash
# README's Layout table matches the tree (issue 20, part 5): every path it names exists, it names
# every top-level entry, every src/ and plugins/ folder once, and every docs/ page.
#   readme_layout_test.sh <source dir>
set -euo pipefail
cd "$1"
table=$(awk '/^## Layout$/ {on = 1; next} on && /^## / {exit} on && /^\|/' README.md)
[[ -n $table ]] || { echo "README.md has no Layout table"; exit 1; }
# First column: the paths the rows are about.
rows=$(sed -n 's/^| \([^|]*\) |.*/\1/p' <<<"$table" | grep -v -x -e 'path' -e '---')
mapfile -t paths < <(grep -o '`[^`]*`' <<<"$rows" | tr -d '`')
status=0
for p in "${paths[@]}"; do
  [[ -e $p ]] || { echo "Layout names $p, which does not exist"; status=1; }
done
named() { printf '%s\n' "${paths[@]}" | grep -c -x -F "$1" || true; }
expect_once() {
  local n
  n=$(named "$1")
  [[ $n == 1 ]] || { echo "Layout has $n rows for $1 (expected 1)"; status=1; }
}
for d in */; do
  [[ $d == build*/ ]] && continue
  case $d in src/ | plugins/) ;; *) expect_once "$d" ;; esac
done
for d in src/*/ plugins/*/; do expect_once "$d"; done
for f in CMakeLists.txt .clang-format .gitignore .ci/run; do expect_once "$f"; done
docs_row=$(grep '^| `docs/` |' <<<"$table")
for page in docs/*.md; do
  [[ $docs_row == *"\`$(basename "$page")\`"* ]] || { echo "Layout's docs/ row lacks $page"; status=1; }
done
exit $status
