#!/usr/bin/env bash
# CTest docs_index: the README's documentation table links every file under docs/, and every
# docs/ file it links exists.
#   docs_index_test.sh SOURCE_DIR
set -euo pipefail
cd "$1"
status=0
while IFS= read -r -d '' doc; do
  grep -qF "]($doc)" README.md || { echo "docs_index: README.md does not list $doc" >&2; status=1; }
done < <(find docs -name '*.md' -print0 | sort -z)
while IFS= read -r link; do
  [ -e "$link" ] || { echo "docs_index: README.md links a missing $link" >&2; status=1; }
done < <(grep -oE '\]\(docs/[^)#]+' README.md | cut -c3-)
exit "$status"
