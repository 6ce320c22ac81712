#!/usr/bin/env bash
# Every citation stays inside the repository (issue 20, part 5):
#  1. no tracked file cites the founders' brief outside the tree (its name, or a path to
#     ../shared/ or /work/shared/);
#  2. every docs/<page>.md that a tracked file names exists.
#   citations_test.sh <source dir>
set -euo pipefail
cd "$1"
self=tests/docs/citations_test.sh
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files | grep -v -x "$self")
else
  mapfile -t files < <(find . -path ./build -prune -o -path './build-*' -prune -o -path ./.git \
    -prune -o -type f -print | sed 's|^\./||' | grep -v -x "$self")
fi
status=0
outside='design[.]md|[.][.]/shared/|/work/shared'
if hits=$(grep -I -n -E "$outside" "${files[@]}"); then
  echo "cites a file outside the repository:"
  echo "$hits"
  status=1
fi
# docs/<page>.md written out, and bare <page>.md links inside docs/.
while IFS=: read -r file page; do
  [[ -f $page ]] || { echo "$file: names $page, which does not exist"; status=1; }
done < <(grep -I -o -H -E 'docs/[A-Za-z0-9_-]+[.]md' "${files[@]}" | sort -u)
while IFS=: read -r file page; do
  [[ -f docs/$page ]] || { echo "$file: links $page, which does not exist in docs/"; status=1; }
done < <(grep -o -H -E '\]\([A-Za-z0-9_-]+[.]md' docs/*.md | sed 's/](//' | sort -u)
exit $status
