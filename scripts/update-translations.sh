#!/usr/bin/env bash
# Refreshes the translations after source strings changed (a tr() added, edited or removed, or a
# scene's title or description): regenerates the list of the gallery's texts, runs lupdate over
# ui/ and app/ into resources/translations/fieldlab_fr.ts (every message) and fieldlab_en.ts (the
# plural forms only), and lists the French messages still to translate. Messages that left the
# sources are dropped; a changed one comes back unfinished, with lupdate's guess from the old text.
# Then translate them (linguist-qt6, or by hand: fill <translation> and remove type="unfinished"),
# rebuild, and run `ctest -R translations`, which fails while any is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

# Qt's own tool directory (as the build finds lrelease: resources/translations/translations.cmake).
lupdate=${LUPDATE:-$(qtpaths6 --query QT_INSTALL_BINS 2>/dev/null)/lupdate}
[ -x "$lupdate" ] || { echo "update-translations: $lupdate not found (apt-get install qt6-l10n-tools, or set LUPDATE)" >&2; exit 1; }

dir=resources/translations
cmake -DSCENES_DIR=resources/scenes -DOUTPUT="$dir/gallery_strings.h" -P scripts/gallery_strings.cmake
sources=(ui app "$dir")  # $dir: gallery_strings.h and preset_strings.h
"$lupdate" -silent -locations none -no-obsolete -source-language en -target-language fr_FR \
  "${sources[@]}" -ts "$dir/fieldlab_fr.ts"
"$lupdate" -silent -locations none -no-obsolete -pluralonly -source-language en -target-language en \
  "${sources[@]}" -ts "$dir/fieldlab_en.ts"

for ts in "$dir/fieldlab_fr.ts" "$dir/fieldlab_en.ts"; do
  count=$(grep -c 'type="unfinished"' "$ts" || true)
  if [ "$count" -gt 0 ]; then
    echo "$ts: $count message(s) to translate:"
    # The source line before each unfinished translation.
    grep -B4 'type="unfinished"' "$ts" | sed -n 's/^ *<source>\(.*\)<\/source>$/  \1/p' |
      sed "s/&lt;/</g; s/&gt;/>/g; s/&quot;/\"/g; s/&apos;/'/g; s/&amp;/\&/g"
  else
    echo "$ts: complete"
  fi
done
