#!/usr/bin/env bash
# Refreshes translations/reachstim_{de,it}.ts from the tr() / translate() texts in app/ and widgets/,
# then prints how many messages of each file still need a translation (and which, with --list).
#   scripts/update-translations.sh [--list]
# Translate the unfinished ones in Qt Linguist (/usr/lib/qt6/bin/linguist translations/*.ts) or any
# editor, remove type="unfinished", and run tests/app/translations (ctest -R translations) to check.
# Texts that lupdate cannot see (task JSON files) are listed in app/gui/task_texts.cpp.
# The options (-I . -no-obsolete -locations none) are the ones tst_translations uses: keep them in step.
set -euo pipefail
cd "$(dirname "$0")/.."
LUPDATE=${LUPDATE:-/usr/lib/qt6/bin/lupdate}
[[ -x $LUPDATE ]] || LUPDATE=$(command -v lupdate) || {
  echo "lupdate not found: apt-get install qt6-l10n-tools" >&2
  exit 1
}
ts_files=(translations/reachstim_de.ts translations/reachstim_it.ts)
"$LUPDATE" -silent -I . -no-obsolete -locations none -source-language en app widgets -ts "${ts_files[@]}"

status=0
for ts in "${ts_files[@]}"; do
  n=$(grep -c 'type="unfinished"' "$ts" || true)
  total=$(grep -c '<message' "$ts" || true)
  echo "$ts: $n of $total messages unfinished"
  if [[ $n -gt 0 ]]; then
    status=1
    if [[ ${1:-} == --list ]]; then
      # The source text of each unfinished message, with its context.
      awk '/<name>/ { gsub(/.*<name>|<\/name>.*/, ""); ctx = $0 }
           /<source>/ { src = $0; sub(/.*<source>/, "", src); sub(/<\/source>.*/, "", src) }
           /type="unfinished"/ { gsub(/&apos;/, "\047", src); gsub(/&quot;/, "\"", src); gsub(/&lt;/, "<", src)
                                 gsub(/&gt;/, ">", src); gsub(/&amp;/, "\\&", src); print "  [" ctx "] " src }' "$ts"
    fi
  fi
done
exit $status
